//! A spinning rotor on a free body whose shaft tilts (the host turns about
//! an axis off the frames' `z`), under rapier's gravity: the tilt drives
//! the blades' modes (gyroscopic flap loads that the spin-axis coupling
//! would not see), the run stays bounded, the linear momentum follows
//! gravity's impulse, and neither dynamic step allocates after warm-up.
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{rotor_frames, FlexBodySet, HostCoupling};
use flexhub_rapier::rapier::prelude::*;
use flexhub_test_support::CountingAllocator;

mod support;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

/// A hub (ball, 0.5 m) spinning at 6 rad/s about its shaft (world `z`)
/// with two 4 m blades (first mode 16 rad/s), the shaft tilting at
/// 0.5 rad/s about world `x`; rapier's gravity.
fn tilting_rotor() -> (PhysicsWorld, FlexBodySet, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    let body =
        world.insert_body(RigidBodyBuilder::dynamic().can_sleep(false).angvel(Vector::new(0.5, 0.0, 6.0)));
    world.insert_collider(ColliderBuilder::ball(0.5).density(500.0), Some(body));
    let mut beams = FlexBodySet::new();
    for frame in rotor_frames(Vector::Z, Vector::X, Vector::ZERO, 2).unwrap() {
        let b = FlexBeamBuilder::new(4.0, 1.0, 2000.0).hub_radius(0.5).modes(3).build().unwrap();
        beams.insert(b, body, frame, &mut world.bodies, &world.colliders).unwrap();
    }
    (world, beams, body)
}

/// 20 s at dt = 1/60. Bounds: the flap deflection stays below the static
/// deflection under the gyroscopic load `2 Omega_tilt Omega_spin x` per
/// unit mass without the centrifugal stiffening (a triangular load
/// `w = 24 N/m` at the tip: `11 w l^4 / (120 EI)` = 0.28 m), and within the
/// model's range (no warning); it is not zero (the tilt reaches the
/// modes). Linear momentum: `P(t) = P(0) + M g t` up to rapier's f32
/// rounding of the velocity, worst case once per solver substep and
/// once per write (`N (4 + 1) eps_32 / 2` relative, the speed being
/// `g t` itself).
#[test]
fn a_tilting_rotor_stays_bounded_and_its_tilt_drives_the_flap() {
    let (mut world, mut beams, body) = tilting_rotor();
    let dt = f64::from(world.integration_parameters.dt);
    let g = f64::from(world.gravity.y);
    let steps = 1200;
    beams.step_world(&mut world).unwrap();
    let (p0, _) = beams.momentum(body, &world.bodies).unwrap();
    let mass = f64::from(world.bodies[body].mass());
    let (mut flap, mut lag, mut dp) = (0.0_f64, 0.0_f64, 0.0_f64);
    for k in 1..steps {
        beams.step_world(&mut world).unwrap();
        assert!(beams.warnings().is_empty(), "{:?}", beams.warnings());
        for &b in beams.beams_on(body) {
            let [_, y, z] = beams[b].beam().tip_deflection();
            flap = flap.max(z.abs());
            lag = lag.max(y.abs());
        }
        let (p, _) = beams.momentum(body, &world.bodies).unwrap();
        let expected = p0.y + mass * g * k as f64 * dt;
        dp = dp.max((p.y - expected).abs() / (mass * g * k as f64 * dt).abs());
    }
    let bound = steps as f64 * 5.0 * 0.5 * f64::from(f32::EPSILON);
    println!("tilting rotor, 20 s: max flap {flap:.4} m, max lag {lag:.4} m, |P - P0 - M g t| / |M g t| = {dp:.2e} (bound {bound:.1e})");
    let static_gyro = 11.0 * (2.0 * 0.5 * 6.0 * 4.0) * 4.0_f64.powi(4) / (120.0 * 2000.0);
    assert!(flap < static_gyro && flap > 1e-4, "flap {flap} (static gyroscopic {static_gyro})");
    assert!(dp <= bound, "linear momentum off gravity's impulse by {dp:.3e}");
}

/// Allocations of the beams' step of `mode` in 100 steps after three
/// warm-up steps (the free step's first one initialises the beams'
/// momenta). Before each beams' step the host is touched once through
/// `RigidBodySet::get_mut`, as any user code setting a force would: rapier
/// hands its list of modified bodies to its pipeline at each step and the
/// first `get_mut` after that allocates a new one, whoever makes it. The
/// count is then the hook's own.
fn allocations_per_100_steps(mode: HostCoupling) -> u64 {
    let (mut world, mut beams, body) = tilting_rotor();
    beams.set_host_coupling(body, mode).unwrap();
    support::allocations_per_100_steps(&mut world, &mut beams, body)
}

/// Neither dynamic step allocates after warm-up: every buffer is sized at
/// attach time (theory page, "Cost").
#[test]
fn the_dynamic_steps_allocate_nothing_after_warm_up() {
    let (free, spin) =
        (allocations_per_100_steps(HostCoupling::Free), allocations_per_100_steps(HostCoupling::SpinAxis));
    println!("allocations in 100 steps: free {free}, spin axis {spin}");
    assert_eq!((free, spin), (0, 0), "allocations in 100 steps (free, spin axis)");
}
