//! A one-blade rotor on a revolute joint to the ground (issue 14, U3 H2:
//! the flexhub-scene README's example): no gravity, no motor, so nothing
//! acts about the axis and the energy is conserved by the equations.
//!
//! Inserting the beam folds its rigid mass into the hub and moves the
//! centre of mass off the joint axis. rapier's `linvel` is the centre's
//! velocity, so before the fix a hub given only `angvel` turned about its
//! old centre, off the joint: the joint's first impulse took 13 % of the
//! energy at `dt = 1e-4` (867 -> 756 J), and the coupled step turned that
//! jump into noise at larger steps (867 -> 1593 J in 1 s at `dt = 5e-3`,
//! the hub rate -7.8 to 12.7 rad/s). Insertion now keeps the host's rigid
//! motion (the velocity of each of its points).
//!
//! The reference for the energy is rapier itself: the rigid twin, a body
//! with the very mass properties rapier holds for the hooked hub (beam
//! folded in) on the same joint, without the beam. Its energy error is
//! rapier's joint solve's, first order in `dt` (its velocity-level
//! constraint and position correction; measured 0.71, 0.14 J over 1 s at
//! 5e-3, 1e-3 s: order 1.0). The hooked rotor must converge the same way:
//! its energy error falls at first order too, and what it adds to the
//! twin's stays within the `f32` storage bound of rapier's velocities
//! (`N eps32` of the energy over `N` steps).
//! `cargo test --release -p flexhub-rapier --test hook_unbalanced -- --nocapture` prints the table.

use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{frame_about, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

const RATE: f32 = 2.0;

/// The README's rotor without gravity: a ball hub (r = 0.3 m, 2000
/// kg/m^3) at 2 rad/s about world `y` on a revolute joint to the ground,
/// one 5 m beam (10 kg/m, EI 1e6 N m^2, 4 modes) along `x`.
fn hooked(dt: f32) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = dt;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub = world.insert_body(
        RigidBodyBuilder::dynamic()
            .angvel(Vector::new(0.0, RATE, 0.0))
            .gyroscopic_forces_enabled(false)
            .can_sleep(false),
    );
    world.insert_collider(ColliderBuilder::ball(0.3).density(2000.0), Some(hub));
    world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Y));
    let mut beams = FlexBodySet::new();
    let beam = FlexBeamBuilder::new(5.0, 10.0, 1.0e6).hub_radius(0.3).modes(4).build().expect("beam");
    let frame = frame_about(Vector::Y, Vector::X, Vector::ZERO).expect("frame");
    beams.insert(beam, hub, frame, &mut world.bodies, &world.colliders).expect("insert");
    (world, beams, hub)
}

/// The rigid twin of [`hooked`]'s hub: rapier's mass properties of the
/// hooked hub (beam folded in) on a body without collider or beam, with
/// the hooked hub's velocities after insertion, on the same joint.
fn twin(dt: f32) -> (PhysicsWorld, RigidBodyHandle) {
    let (w, _, h) = hooked(dt);
    let rb = &w.bodies[h];
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = dt;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub = world.insert_body(
        RigidBodyBuilder::dynamic()
            .additional_mass_properties(rb.mass_properties().local_mprops)
            .linvel(rb.linvel())
            .angvel(rb.angvel())
            .gyroscopic_forces_enabled(false)
            .can_sleep(false),
    );
    world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Y));
    // (rapier computes the mass properties at the first step; the energy
    // at the start needs them now)
    world.bodies[hub].recompute_mass_properties_from_colliders(&world.colliders);
    (world, hub)
}

fn kinetic(rb: &RigidBody) -> f64 {
    f64::from(rb.kinetic_energy())
}

/// Over 1 s at `dt`: the hooked rotor's largest energy error, the rigid
/// twin's, the largest gap between the two, and the hub's rate range.
fn run(dt: f32) -> (f64, f64, f64, [f64; 2]) {
    let (mut world, mut beams, hub) = hooked(dt);
    let (mut tw, th) = twin(dt);
    let e0 = beams.energy(hub, &world.bodies).expect("hub");
    let t0 = kinetic(&tw.bodies[th]);
    let (mut hook_err, mut twin_err, mut gap) = (0.0_f64, 0.0_f64, 0.0_f64);
    let mut rates = [f64::INFINITY, f64::NEG_INFINITY];
    for _ in 0..(1.0 / dt).round() as usize {
        beams.step_world(&mut world).expect("step");
        tw.step();
        let dh = beams.energy(hub, &world.bodies).expect("hub") - e0;
        let dtw = kinetic(&tw.bodies[th]) - t0;
        hook_err = hook_err.max(dh.abs());
        twin_err = twin_err.max(dtw.abs());
        gap = gap.max((dh - dtw).abs());
        let wy = f64::from(world.bodies[hub].angvel().y);
        rates = [rates[0].min(wy), rates[1].max(wy)];
    }
    println!(
        "dt {dt:.6}: E0 {e0:.4} J, |dE| hooked {hook_err:.4e}, rigid twin {twin_err:.4e}, gap {gap:.4e}, \
         rate {:.5}..{:.5}",
        rates[0], rates[1]
    );
    (hook_err / e0, twin_err / t0, gap / e0, rates)
}

#[test]
fn insertion_keeps_the_hosts_motion() {
    let (world, _, hub) = hooked(0.005);
    let rb = &world.bodies[hub];
    // The centre moved off the axis (0.507 m), the joint's anchor (the
    // body's origin) stays at rest, the rate is the user's.
    let c = rb.center_of_mass();
    assert!((f64::from(c.x) - 0.507).abs() < 1e-3, "{c:?}");
    let anchor = rb.velocity_at_point(Vector::ZERO);
    // f32 round-off of omega x c (0.5 m at 2 rad/s).
    assert!(anchor.length() < 1e-6, "{anchor:?}");
    assert_eq!(rb.angvel(), Vector::new(0.0, RATE, 0.0));
}

#[test]
fn a_one_blade_rotor_conserves_energy_to_rapiers_joint_error() {
    let steps = [0.005_f32, 0.0025, 0.00125];
    let runs: Vec<_> = steps.iter().map(|&dt| run(dt)).collect();
    for (k, pair) in runs.windows(2).enumerate() {
        let (a, b) = (&pair[0], &pair[1]);
        let order = |x: f64, y: f64| (x / y).log2();
        let (hook, twin) = (order(a.0, b.0), order(a.1, b.1));
        println!("dt {} -> {}: order hooked {hook:.3}, twin {twin:.3}", steps[k], steps[k + 1]);
        // rapier's joint error is first order; the hooked rotor's too.
        assert!((0.8..1.25).contains(&twin), "twin order {twin}");
        assert!((0.8..1.25).contains(&hook), "hooked order {hook}");
    }
    // What the beam adds to rapier's error is within the f32 storage of
    // the hub's velocities: each step rounds the rate (relative eps32 / 2,
    // the energy by eps32), added linearly over the N steps of 1 s
    // (measured: 6.9e-3, 3.8e-3, 5.3e-3 J, 0.7-3 % of rapier's own error).
    for (r, &dt) in runs.iter().zip(&steps) {
        let bound = f64::from(f32::EPSILON) / f64::from(dt);
        assert!(r.2 < bound, "dt {dt}: gap {} > N eps32 = {bound}", r.2);
    }
    // The hub rate stays near 2 rad/s (the elastic exchange's wobble: the
    // beam's in-plane deflection trades rate with the hub).
    for r in &runs {
        assert!(r.3[0] > 1.99 && r.3[1] < 2.01, "{:?}", r.3);
    }
    // And the energy error itself is rapier's size: at 5 ms below 1e-3.
    assert!(runs[0].0 < 1e-3, "{}", runs[0].0);
}
