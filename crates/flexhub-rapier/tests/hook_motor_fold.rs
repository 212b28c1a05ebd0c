//! The host's joint motor folded into the coupled step (issue 14; theory
//! page, "Joint motors", M4-M7): `FlexBodySet::step_world` solves the
//! motor's impulse with the hub rate and switches the motor off for
//! rapier's step, so a light hub whose explicit motor gain was far past
//! the limit 2 spins up to its target without alternating; the motor is
//! given back to the user exactly; a second motor on the same host is not
//! folded and keeps the explicit gain check.
//! (rapier's own motor law against the fold's on a rigid hub: the unit
//! test of `flex_body::motor`.)
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{rotor_frames, FlexBodyError, FlexBodySet, FlexBodyWarning};
use flexhub_rapier::rapier::prelude::*;

const TORQUE: Real = 2000.0;

/// The new user's Y-up rotor of `tests/hook_joints.rs` (ball hub of
/// `density`, two 5 m blades, 4 modes; at density 100 `J_N = 3.02 kg m^2`
/// of `J = 993 kg m^2`), started at `w0` rad/s, its joint's velocity motor
/// to 6 rad/s of `damping` 1/s and 2000 N m at most; `motors` such joints
/// between the ground and the hub.
fn rotor(
    dt: Real,
    density: Real,
    damping: Real,
    w0: Real,
    motors: usize,
) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle, Vec<ImpulseJointHandle>) {
    let mut world = PhysicsWorld::new();
    world.integration_parameters.dt = dt;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub = world.insert_body(
        RigidBodyBuilder::dynamic()
            .angvel(Vector::new(0.0, w0, 0.0))
            .gyroscopic_forces_enabled(false)
            .can_sleep(false),
    );
    world.insert_collider(ColliderBuilder::ball(0.3).density(density), Some(hub));
    let joints = (0..motors)
        .map(|_| {
            let joint =
                RevoluteJointBuilder::new(Vector::Y).motor_velocity(6.0, damping).motor_max_force(TORQUE);
            world.insert_impulse_joint(ground, hub, joint)
        })
        .collect();
    let mut bodies = FlexBodySet::new();
    for frame in rotor_frames(Vector::Y, Vector::X, Vector::ZERO, 2).expect("frames") {
        let beam = FlexBeamBuilder::new(5.0, 10.0, 1.0e6).hub_radius(0.3).modes(4).build().expect("beam");
        bodies.insert(beam, hub, frame, &mut world.bodies, &world.colliders).expect("insert");
    }
    (world, bodies, hub, joints)
}

/// Below it the hub rate has settled (`tests/hook_joints.rs`' `SETTLED`:
/// the f32 rounding of a 6 rad/s rate times the solver's iterations and
/// the modes' ringing, measured 1e-4 - 3e-3 rad/s).
const SETTLED: f64 = 1e-2;

/// The light hub at 1/60 with damping 2 1/s had the explicit gain
/// `G / J_N = 10.7` (its rate alternated by up to 19 rad/s,
/// `tests/hook_joints.rs`). Folded, from rest: while the motor is at its
/// bound the total axial momentum grows by exactly `2000 h` per step (the
/// rigid spin-up's closed form with the total inertia, `P = 2000 t`),
/// within one rounding of the stored rate per step (`Real`: `f32` by
/// default) and the coupled step's Newton tolerance on the rate
/// (`16 eps_64` of it, what is left with `f64`: measured 1.1e-10 of the
/// 3960 kg m^2/s at 1.98 s, 2.3e-16 of it per step); then it settles
/// to its target. The hub's own rate rings about the rotor's mean rate
/// (the collective lead-lag mode, which the impulsive start excites on
/// the light hub; the implicit midpoint rule keeps it undamped): that
/// ringing does not grow.
#[test]
fn a_light_hub_past_the_old_gain_limit_spins_up_to_its_target() {
    const J: f64 = 993.0;
    let torque = f64::from(TORQUE);
    for (dt, damping) in [(1.0 / 60.0, 2.0), (1.0 / 60.0, 0.5), (0.01, 1.0)] {
        let (mut world, mut bodies, hub, _) = rotor(dt, 100.0, damping, 0.0, 1);
        let (h, c) = (f64::from(dt), f64::from(damping));
        let p0 = bodies.axial_momentum(hub, &world.bodies).expect("momentum");
        // the rigid rotor leaves the bound at 6 - 2000 / (J c), at t_end
        let t_end = (6.0 - torque / (J * c)) * J / torque;
        let steps = (10.0 / h).round() as usize;
        let (mut last, mut early, mut late, mut worst_p) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
        let (mut sum, mut count) = (0.0, 0.0);
        let mut bound = 0.0;
        for k in 1..=steps {
            bodies.step_world(&mut world).expect("step");
            assert!(bodies.warnings().is_empty(), "{:?}", bodies.warnings());
            let t = k as f64 * h;
            let w = f64::from(world.bodies[hub].angvel().y);
            let p = bodies.axial_momentum(hub, &world.bodies).expect("momentum");
            // (well within the bound's time: the hub's ringing moves the end)
            if t <= 0.8 * t_end {
                worst_p = worst_p.max((p - p0 - torque * t).abs());
                bound = k as f64 * (0.5 * f64::from(Real::EPSILON) + 16.0 * f64::EPSILON) * p.abs();
            }
            let change = (w - last).abs();
            if k as f64 * h <= 1.0 {
                early = early.max(change);
            } else if k + (1.0 / h).round() as usize > steps {
                late = late.max(change);
                (sum, count) = (sum + w, count + 1.0);
            }
            last = w;
        }
        let mean = sum / count;
        println!(
            "dt {dt} damping {damping}: |P - 2000 t| {worst_p:.3e} (bound {bound:.3e}) to {:.2} s, \
             mean rate over the last second {mean:.5}, step change {early:.2e} (first second), {late:.2e} (last)",
            0.8 * t_end
        );
        assert!(
            bound > 0.0 && worst_p <= bound,
            "dt {dt} damping {damping}: momentum off 2000 t by {worst_p}"
        );
        assert!(late <= early, "dt {dt} damping {damping}: the ringing grows: {early} -> {late}");
        // the rigid rotor's distance to the target at 9 s, 2000 / (J c) e^(-c (9 - t_end))
        let residue = torque / (J * c) * (-c * (9.0 - t_end)).exp();
        assert!((mean - 6.0).abs() <= residue + SETTLED, "dt {dt} damping {damping}: mean rate {mean}");
    }
}

/// The folded motor is not checked (it is implicit), so `check_joints`
/// and `step_world` say nothing of it; a second motor on the same host
/// stays rapier's, explicit, and is checked: the light hub's gain 10.7.
#[test]
fn only_a_motor_the_fold_does_not_take_is_checked() {
    let (world, bodies, _, _) = rotor(1.0 / 60.0, 100.0, 2.0, 6.0, 1);
    assert!(bodies.check_joints(&world).expect("no error").is_empty());
    let (mut world, mut bodies, hub, joints) = rotor(1.0 / 60.0, 100.0, 2.0, 6.0, 2);
    let warnings = bodies.check_joints(&world).expect("a warning");
    match warnings.as_slice() {
        [FlexBodyWarning::MotorGainTooHigh { body, joint, gain, .. }] => {
            assert_eq!(*body, hub);
            assert!(joints.contains(joint));
            assert!((gain - 10.7).abs() < 0.1, "{gain}");
        }
        other => panic!("expected one MotorGainTooHigh, got {other:?}"),
    }
    bodies.set_strict(true);
    assert!(matches!(bodies.step_world(&mut world), Err(FlexBodyError::MotorGainTooHigh { .. })));
}

/// The motor is switched off for rapier's step only: after `step_world`
/// the joint is bit for bit what the user set, and a refused step leaves
/// it untouched too.
#[test]
fn the_motor_is_given_back_exactly() {
    let (mut world, mut bodies, hub, joints) = rotor(1.0 / 60.0, 100.0, 2.0, 0.0, 1);
    let before = world.impulse_joints.get(joints[0]).expect("joint").data;
    for _ in 0..10 {
        bodies.step_world(&mut world).expect("step");
        assert_eq!(world.impulse_joints.get(joints[0]).expect("joint").data, before);
    }
    assert!(bodies.axial_momentum(hub, &world.bodies).expect("momentum") > 0.0, "the motor acted");
    // rapier stepped alone (with the motor: it writes its impulse back):
    // the next step is refused, and the joint is left as it was
    world.step();
    let before = world.impulse_joints.get(joints[0]).expect("joint").data;
    assert!(matches!(bodies.step_world(&mut world), Err(FlexBodyError::StepOrder { .. })));
    assert_eq!(world.impulse_joints.get(joints[0]).expect("joint").data, before);
}
