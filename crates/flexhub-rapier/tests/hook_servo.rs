//! Hubs driven by torques that depend on the hub's own angle or rate
//! (servos, springs, gravity on an unbalanced arm). A torque rapier
//! applies after the hook's coupled step reaches the beam one step late,
//! a lag that is not conservative for an angle-dependent torque; the
//! torques the hook can read before rapier's step (user torque and force,
//! gravity) are therefore taken into the coupled step and pre-compensated
//! in the rate written back, with the share rapier's 4 solver substeps
//! apply before the hub moves (module docs of `flexhub_rapier::flex_body`,
//! "Limits"). The host's joint motor is folded into the coupled step by
//! `step_world` (theory page, "Joint motors", M4-M7). These tests pin down the
//! measured stable ranges ("stable": energy gain below 10 % over 10 s;
//! `cargo test --release -p flexhub-rapier --test hook_servo -- --ignored --nocapture`
//! prints the scans):
//!
//! * an undamped user spring servo `tau = k (theta_0 - theta)` on a
//!   balanced rotor (hub 5.2 kg m^2, blades 20.8 kg m^2) at `dt = 1/60` is
//!   stable up to k = 3.5e3 N m/rad (1.3e4 at 120 Hz, 4.0e4 at 240 Hz:
//!   an explicit `omega h` limit); tested at half of it, and with
//!   damping (k = 2e3, d = 1e2; damping 10-300 N m s/rad is stable up to
//!   k = 1e4);
//! * the moderate rapier position servo of `examples/hook_arm.rs`
//!   (k = 2e3 N m/rad, d = 4e2 N m s/rad) tracks its target and its
//!   response does not grow; folded, stiff and undamped ones are bounded
//!   too (every (k, d) of the scan, k = 5e2-4e4 1/s^2, d = 0-4e3 1/s:
//!   the last third's tip peak within 1.5 % of the first two thirds',
//!   the servo's periodic forced response; before the fold, rapier's
//!   motor acting after the coupled step was stable only with
//!   d = 1e2-4e2 for k <= 2e3, d = 1e2 up to k = 1e4, never at k = 4e4
//!   or d = 0);
//! * an unbalanced arm swinging freely under gravity gains no energy
//!   beyond the bounded `O(omega h)` oscillation of rapier's first-order
//!   integrator (`omega` the pendulum frequency).
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;

mod support;

const DT: f32 = 1.0 / 60.0;

/// Target of the servos: +-60 degrees at 0.8 rad/s.
fn target(t: f32) -> f32 {
    60f32.to_radians() * (0.8 * t).sin()
}

/// Peak of `f` over the first two thirds and over the last third of `steps`.
struct Peaks {
    early: f64,
    late: f64,
}

impl Peaks {
    fn add(&mut self, k: usize, steps: usize, x: f64) {
        let p = if 3 * k < 2 * steps { &mut self.early } else { &mut self.late };
        *p = p.max(x.abs());
    }
}

/// Balanced two-blade rotor (hub 5.2 kg m^2, two 2 m blades at R = 1 m)
/// on locked translations, released at rest 0.3 rad from the set point of
/// the user spring-damper torque `tau = k (0.3 - theta) - d Omega`: the largest relative
/// energy gain `max (E - E_0) / E_0` over 10 s, `E` the rotor's energy plus
/// `1/2 k (theta - 0.3)^2`; `None` if the hook reports an error.
fn spring_rotor(k: f32, d: f32, dt: f32) -> Option<f64> {
    let mut world = support::world(dt);
    let hub = support::locked_hub(&mut world, 0.0);
    world.insert_collider(ColliderBuilder::ball(0.5).density(100.0), Some(hub));
    let mut beams = FlexBodySet::new();
    for a in [0.0, std::f32::consts::PI] {
        let b = FlexBeamBuilder::new(2.0, 1.2, 560.0).hub_radius(1.0).modes(4).build().unwrap();
        let frame = Pose::from_rotation(Rotation::from_rotation_z(a));
        beams.insert(b, hub, frame, &mut world.bodies, &world.colliders).unwrap();
    }
    let set_point = 0.3;
    let energy = |beams: &FlexBodySet, world: &PhysicsWorld| {
        let theta = f64::from(world.bodies[hub].rotation().to_scaled_axis().z);
        beams.energy(hub, &world.bodies).unwrap() + 0.5 * f64::from(k) * (theta - set_point).powi(2)
    };
    let e0 = energy(&beams, &world);
    let mut gain = 0.0_f64;
    for _ in 0..(10.0 / dt).round() as usize {
        let rb = &mut world.bodies[hub];
        let theta = f64::from(rb.rotation().to_scaled_axis().z);
        let tau = f64::from(k) * (set_point - theta) - f64::from(d * rb.angvel().z);
        rb.reset_torques(true);
        rb.add_torque(Vector::new(0.0, 0.0, tau as f32), true);
        beams.step_world(&mut world).ok()?;
        gain = gain.max((energy(&beams, &world) - e0) / e0);
        if !gain.is_finite() || gain > 1e6 {
            return None;
        }
    }
    Some(gain)
}

/// "Stable over 10 s" in the scans: energy gain below 10 %.
const STABLE_GAIN: f64 = 0.1;

/// The arm of `examples/hook_arm.rs` (link 1 m, 20.5 kg; beam 2 m at R = 1 m,
/// 4 modes) on a revolute joint under gravity, with a rapier position
/// motor `(k, d)` following `target` (`None`: no motor). Returns peak tip
/// deflection, peak tracking error, and the energy of the swing relative
/// to `m g d_c` (min, max of `E - E_0`).
struct ArmRun {
    tip: Peaks,
    tracking: Peaks,
    energy: (f64, f64),
    /// Pendulum frequency `sqrt(m g d_c / J)` \[rad/s\].
    omega: f64,
}

fn arm(motor: Option<(f32, f32)>, dt: f32) -> Option<ArmRun> {
    let g = 9.81;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::new(0.0, -g as f32, 0.0);
    world.integration_parameters.dt = dt;
    let mut joint = RevoluteJointBuilder::new(Vector::Z);
    if let Some((k, d)) = motor {
        joint = joint.motor_position(0.0, k, d);
    }
    let (link, joint) = support::arm_link(&mut world, joint);
    let mut beams = FlexBodySet::new();
    let b = FlexBeamBuilder::new(2.0, 1.2, 560.0).hub_radius(1.0).modes(4).build().unwrap();
    let handle = beams.insert(b, link, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    let rb = &world.bodies[link];
    let (m, dc) = (f64::from(rb.mass()), f64::from(rb.center_of_mass().x));
    let j = f64::from(rb.mass_properties().local_mprops.principal_inertia().z) + m * dc * dc;
    let scale = m * g * dc;
    let energy = |beams: &FlexBodySet, world: &PhysicsWorld| {
        let rb = &world.bodies[link];
        beams.energy(link, &world.bodies).unwrap() + m * g * f64::from(rb.center_of_mass().y)
    };
    let e0 = energy(&beams, &world);
    let steps = (10.0 / dt).round() as usize;
    let mut run = ArmRun {
        tip: Peaks { early: 0.0, late: 0.0 },
        tracking: Peaks { early: 0.0, late: 0.0 },
        energy: (0.0, 0.0),
        omega: (scale / j).sqrt(),
    };
    for s in 1..=steps {
        let t = target(s as f32 * dt);
        if let Some((k, d)) = motor {
            let data = &mut world.impulse_joints.get_mut(joint, true).unwrap().data;
            data.set_motor_position(JointAxis::AngX, t, k, d);
        }
        beams.step_world(&mut world).ok()?;
        run.tip.add(s, steps, beams[handle].beam().tip_deflection()[1]);
        let angle = world.bodies[link].rotation().to_scaled_axis().z;
        run.tracking.add(s, steps, f64::from(angle - t));
        if s > 1 {
            let de = (energy(&beams, &world) - e0) / scale;
            run.energy = (run.energy.0.min(de), run.energy.1.max(de));
        }
        if !run.tip.late.is_finite() || run.tip.late.max(run.tip.early) > 1e3 {
            return None;
        }
    }
    Some(run)
}

#[test]
fn undamped_user_spring_servo_at_half_the_measured_limit_is_stable() {
    let gain = spring_rotor(1.75e3, 0.0, DT).expect("diverged");
    println!("user spring k = 1.75e3, dt = 1/60: max energy gain over 10 s {gain:.3e}");
    assert!(gain <= STABLE_GAIN, "energy gain {gain}");
}

#[test]
fn damped_user_spring_servo_in_the_measured_band_is_stable() {
    let gain = spring_rotor(2.0e3, 1.0e2, DT).expect("diverged");
    println!("user spring-damper k = 2e3, d = 1e2, dt = 1/60: max energy gain over 10 s {gain:.3e}");
    assert!(gain <= STABLE_GAIN, "energy gain {gain}");
}

#[test]
fn moderate_rapier_position_servo_tracks_its_target() {
    let run = arm(Some((2.0e3, 4.0e2)), DT).expect("diverged");
    println!(
        "arm servo k = 2e3, d = 4e2: peak tip {:.3e} / {:.3e} m, tracking error {:.3e} / {:.3e} rad",
        run.tip.early, run.tip.late, run.tracking.early, run.tracking.late
    );
    assert!(run.tip.late <= run.tip.early, "response grows");
    // The servo's steady lag at 0.8 rad/s: d / k * 0.8 * amplitude ~ 0.17 rad; allow 0.25.
    assert!(run.tracking.late <= 0.25, "tracking error {}", run.tracking.late);
}

/// Folded into the coupled step, rapier's position servo is bounded where
/// it grew when rapier applied it after the step (undamped, stiff, and
/// overdamped: `A <= 0`, its law at the floor of M5): the response of the
/// last third grows by less than `STABLE_GAIN` over the first two thirds'.
#[test]
fn stiff_undamped_and_overdamped_folded_servos_are_bounded() {
    for (k, d) in [(1.0e4, 0.0), (4.0e4, 0.0), (4.0e4, 1.0e2), (2.0e3, 1.0e3), (5.0e2, 4.0e3)] {
        let run = arm(Some((k, d)), DT).expect("diverged");
        println!(
            "arm servo k = {k:e}, d = {d:e}: peak tip {:.3e} / {:.3e} m, tracking error {:.3e} / {:.3e} rad",
            run.tip.early, run.tip.late, run.tracking.early, run.tracking.late
        );
        assert!(run.tip.late <= (1.0 + STABLE_GAIN) * run.tip.early, "k {k} d {d}: response grows");
    }
}

#[test]
fn unbalanced_arm_under_gravity_gains_no_energy() {
    let run = arm(None, DT).expect("diverged");
    let bound = 0.5 * run.omega * f64::from(DT);
    println!(
        "free arm under gravity: E - E0 in [{:.3e}, {:.3e}] m g d_c (gain bound omega h / 2 = {bound:.3e}), peak tip {:.3e} m",
        run.energy.0, run.energy.1, run.tip.early.max(run.tip.late)
    );
    assert!(run.energy.1 <= bound, "energy gain {} > {bound}", run.energy.1);
}

/// The measured limits quoted above (slow: about a minute).
#[test]
#[ignore = "scan of the stability limits; run with --ignored --nocapture"]
fn servo_stability_limits() {
    for dt in [1.0f32 / 60.0, 1.0 / 120.0, 1.0 / 240.0] {
        let mut largest = 0.0;
        for i in 0..40 {
            let k = 50.0 * 1.25f32.powi(i);
            match spring_rotor(k, 0.0, dt) {
                Some(gain) if gain <= STABLE_GAIN => largest = k,
                _ => break,
            }
        }
        println!("explicit spring, dt = 1/{:.0}: largest stable k = {largest:.0} N m/rad", 1.0 / dt);
    }
    for k in [5e2f32, 1e3, 2e3, 5e3, 1e4, 4e4] {
        let row: Vec<String> = [0.0f32, 1e1, 3e1, 1e2, 3e2, 1e3]
            .iter()
            .map(|&d| {
                let ok = spring_rotor(k, d, DT).is_some_and(|gain| gain <= STABLE_GAIN);
                format!("d {d:>5}: {}", if ok { "stable" } else { "UNSTABLE" })
            })
            .collect();
        println!("rotor spring-damper k = {k:>6}: {}", row.join(", "));
    }
    for k in [5e2f32, 1e3, 2e3, 5e3, 1e4, 4e4] {
        let row: Vec<String> = [0.0f32, 1e2, 4e2, 1e3, 4e3]
            .iter()
            .map(|&d| {
                let ok = arm(Some((k, d)), DT)
                    .is_some_and(|r| r.tip.late <= (1.0 + STABLE_GAIN) * r.tip.early && r.tip.early < 1.0);
                format!("d {d:>5}: {}", if ok { "stable" } else { "UNSTABLE" })
            })
            .collect();
        println!("rapier position motor k = {k:>6}: {}", row.join(", "));
    }
}
