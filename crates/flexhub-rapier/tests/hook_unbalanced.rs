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
//! The joint error is second order in the spin: at 2, 5 and 10 rad/s
//! (the spins the docs and scenes cover) it is the theory page's table,
//! `0.034` to `0.036 s` times `omega^2 dt` of the energy in 1 s. And the
//! known failure beside it: the hub rate's swing grows when the hub turns
//! by 0.05 rad or more per step, and stays bounded at 0.025.
//! `cargo test --release -p flexhub-rapier --test hook_unbalanced -- --nocapture` prints the tables.

use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{frame_about, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

const RATE: f32 = 2.0;

/// The README's rotor without gravity: a ball hub (r = 0.3 m, 2000
/// kg/m^3) at 2 rad/s about world `y` on a revolute joint to the ground,
/// one 5 m beam (10 kg/m, EI 1e6 N m^2, 4 modes) along `x`.
fn hooked(dt: f32) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle) {
    hooked_at(dt, RATE)
}

/// [`hooked`] with the hub started at `rate` \[rad/s\].
fn hooked_at(dt: f32, rate: f32) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = dt;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub = world.insert_body(
        RigidBodyBuilder::dynamic()
            .angvel(Vector::new(0.0, rate, 0.0))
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
fn twin(dt: f32, rate: f32) -> (PhysicsWorld, RigidBodyHandle) {
    let (w, _, h) = hooked_at(dt, rate);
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
    run_at(dt, RATE)
}

/// [`run`] with the hub started at `rate`.
fn run_at(dt: f32, rate: f32) -> (f64, f64, f64, [f64; 2]) {
    let (mut world, mut beams, hub) = hooked_at(dt, rate);
    let (mut tw, th) = twin(dt, rate);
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

/// The joint error at the spins the docs and scenes cover (the
/// flexhub-scene README's 2 rad/s, `rotor_y_up.toml`'s 6, U6's 10 rad/s
/// one-blade rotor of issue 14, L8), over 1 s: the relative energy error
/// of the hooked rotor, as the plugin's theory ("Limits", the unbalanced
/// hub) tabulates it, `[rate][dt]` for 2, 5, 10 rad/s and 5, 2.5, 1.25 ms.
const ENERGY_ERROR: [[f64; 3]; 3] =
    [[7.1e-4, 3.5e-4, 1.8e-4], [4.4e-3, 2.2e-3, 1.1e-3], [1.7e-2, 8.7e-3, 4.4e-3]];

#[test]
fn the_joint_error_is_first_order_in_dt_and_second_order_in_the_spin() {
    let steps = [0.005_f32, 0.0025, 0.00125];
    for (rate, table) in [2.0_f32, 5.0, 10.0].into_iter().zip(ENERGY_ERROR) {
        for (&dt, documented) in steps.iter().zip(table) {
            let (hook, twin, gap, _) = run_at(dt, rate);
            let law = hook / (f64::from(rate * rate) * f64::from(dt) * 1.0);
            println!("{rate} rad/s, dt {dt}: hooked {hook:.3e}, twin {twin:.3e}, gap {gap:.2e}, E / (w^2 dt t) {law:.4} s");
            // The table's two digits, and its law: 0.034 to 0.036 s w^2 dt per second.
            let unit = 10f64.powi(documented.log10().floor() as i32 - 1);
            assert!(
                (hook - documented).abs() <= unit / 2.0,
                "{rate} rad/s, dt {dt}: {hook:e} is not {documented:e}"
            );
            assert!((0.034..=0.036).contains(&law), "{rate} rad/s, dt {dt}: {law}");
            // It is rapier's: what the beam adds stays within the f32
            // storage bound (as at 2 rad/s above), but at 10 rad/s and 5
            // ms, where the hub rate's swing grows (next test): 3.1e-5.
            let bound = f64::from(f32::EPSILON) / f64::from(dt);
            if (rate, dt) != (10.0, 0.005) {
                assert!(gap < bound, "{rate} rad/s, dt {dt}: gap {gap:e} > N eps32 = {bound:e}");
            }
        }
    }
}

/// The largest minus the smallest hub rate over the first and the last
/// 0.25 s of 3 s \[rad/s\].
fn rate_swings(dt: f32, rate: f32) -> (f64, f64) {
    let (mut world, mut beams, hub) = hooked_at(dt, rate);
    let steps = (3.0 / dt).round() as usize;
    let window = (0.25 / dt).round() as usize;
    let (mut first, mut last) = ([f64::INFINITY, f64::NEG_INFINITY], [f64::INFINITY, f64::NEG_INFINITY]);
    for k in 0..steps {
        beams.step_world(&mut world).expect("step");
        let wy = f64::from(world.bodies[hub].angvel().y);
        let range = if k < window {
            &mut first
        } else if k >= steps - window {
            &mut last
        } else {
            continue;
        };
        *range = [range[0].min(wy), range[1].max(wy)];
    }
    (first[1] - first[0], last[1] - last[0])
}

/// Still failing (the plugin's theory, "Limits"): the unbalanced hub's
/// rate swings about its drifting mean, and the swing grows when the hub
/// turns by about 0.05 rad or more per step (`rate dt`): at 10 rad/s and
/// 5 ms it is 12 times larger after 3 s, with no warning (at 15 and 20
/// rad/s the deflection warning comes after 2.2 and 1 s, and the rotor
/// then tumbles); at 0.025 rad per step it stays bounded.
#[test]
fn the_unbalanced_hubs_rate_swing_grows_past_0_05_rad_per_step() {
    let growth = |dt: f32, rate: f32| {
        let (first, last) = rate_swings(dt, rate);
        println!("{rate} rad/s, dt {dt}: swing {first:.4} -> {last:.4} rad/s, x{:.2}", last / first);
        last / first
    };
    assert!(growth(0.005, 10.0) > 10.0);
    assert!(growth(0.0025, 20.0) > 10.0);
    assert!(growth(0.00125, 20.0) < 1.0);
    assert!(growth(0.0025, 10.0) < 1.5);
}
