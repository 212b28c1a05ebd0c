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

/// A rotor about the horizontal world `z` in gravity (`-y`, in the plane
/// of rotation: the blades bend under their weight once per turn), its
/// hub spinning at 6 rad/s: dynamic on a revolute joint to the ground
/// whose motor has zero gains and a target velocity of 6 rad/s
/// (`driven`), or kinematic, velocity-based, at 6 rad/s (the rate
/// prescribed exactly). Returns the world, the beams and the hub.
fn speed_driven_rotor(dt: Real, driven: bool) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    world.integration_parameters.dt = dt;
    let spin = Vector::new(0.0, 0.0, 6.0);
    let hub = if driven {
        let ground = world.insert_body(RigidBodyBuilder::fixed());
        let hub = world.insert_body(
            RigidBodyBuilder::dynamic().angvel(spin).gyroscopic_forces_enabled(false).can_sleep(false),
        );
        let joint = RevoluteJointBuilder::new(Vector::Z).motor_velocity(6.0, 0.0);
        world.insert_impulse_joint(ground, hub, joint);
        hub
    } else {
        world.insert_body(RigidBodyBuilder::kinematic_velocity_based().angvel(spin))
    };
    world.insert_collider(ColliderBuilder::ball(0.3).density(100.0), Some(hub));
    let mut bodies = FlexBodySet::new();
    for frame in rotor_frames(Vector::Z, Vector::X, Vector::ZERO, 2).expect("frames") {
        let beam = FlexBeamBuilder::new(5.0, 10.0, 1.0e6).hub_radius(0.3).modes(4).build().expect("beam");
        bodies.insert(beam, hub, frame, &mut world.bodies, &world.colliders).expect("insert");
    }
    (world, bodies, hub)
}

/// rapier solves a motor with zero stiffness and zero damping as a rigid
/// row (`MotorModel::combine_coefficients` takes the inverse of the zero
/// gains as 0: no compliance), so with a target velocity it is a rigid
/// speed drive. Before, the hook did not fold it and took its gain for 0
/// (the soft row's fraction `s / (1 + s)` at `s = 0`): rapier's rigid row
/// after the coupled step, on a light hub (`J_N` about 3 kg m^2 of the
/// rotor's 1e3), alternated (the low-level step, which folds nothing,
/// shows it: `unfolded_zero_gain_drive`). Folded, it holds the hub at its
/// target, within the law's floor `A = 1e-6` of the rate (the blades'
/// exchange is far below `J_row` times it) plus a rounding of the stored
/// rate; and the blades bend as on a kinematic hub that prescribes the
/// rate exactly. The two differ by the kinematic step's first-order
/// sampling of gravity at the step's start (its direction lags the
/// step's midpoint by `omega h / 2`, so the quasi-static bending under it
/// by at most that share of the tip's amplitude): measured 4.4e-4 m of
/// 1.5e-2 m at 1/60 s, halving with `dt` (ratio 2.00 down to 1/480).
#[test]
fn a_zero_gain_speed_drive_holds_the_rate_as_a_kinematic_hub() {
    let mut offs = Vec::new();
    for dt in [1.0 / 60.0, 1.0 / 120.0, 1.0 / 240.0, 1.0 / 480.0] {
        let steps = (2.0 / dt).round() as usize;
        let (mut world, mut bodies, hub) = speed_driven_rotor(dt, true);
        let (mut twin, mut twin_bodies, _) = speed_driven_rotor(dt, false);
        assert!(bodies.check_joints(&world).expect("no error").is_empty(), "the drive is folded");
        let (mut rate_off, mut tip_off, mut tip_max) = (0.0_f64, 0.0_f64, 0.0_f64);
        for k in 0..steps {
            let step = bodies.step_world(&mut world);
            assert!(step.is_ok(), "dt {dt}, step {k}: {step:?}");
            twin_bodies.step_world(&mut twin).expect("kinematic step");
            rate_off = rate_off.max((f64::from(world.bodies[hub].angvel().z) - 6.0).abs());
            for ((_, a), (_, b)) in bodies.iter().zip(twin_bodies.iter()) {
                let (ta, tb) = (a.beam().tip_deflection(), b.beam().tip_deflection());
                let d = (0..3).map(|i| (ta[i] - tb[i]).powi(2)).sum::<f64>().sqrt();
                tip_off = tip_off.max(d);
                tip_max = tip_max.max(tb.iter().map(|x| x * x).sum::<f64>().sqrt());
            }
        }
        let h = f64::from(dt);
        println!(
            "dt {h:.5}: rate off 6 by {rate_off:.3e} rad/s, tip off the kinematic hub's by {tip_off:.3e} m \
             (tip up to {tip_max:.3e} m)"
        );
        assert!(tip_max > 1e-2, "the blades bend under their weight: {tip_max}");
        let rate_bound = 1e-6 * 6.0 + 4.0 * f64::from(Real::EPSILON) * 6.0;
        assert!(rate_off <= rate_bound, "dt {h}: rate off by {rate_off} > {rate_bound}");
        assert!(tip_off <= 6.0 * h / 2.0 * tip_max, "dt {h}: tip off by {tip_off}");
        offs.push(tip_off);
    }
    // first order: the difference halves with the step
    for pair in offs.windows(2) {
        let ratio = pair[0] / pair[1];
        assert!((1.9..=2.1).contains(&ratio), "{offs:?}");
    }
}

#[test]
#[ignore = "prints the zero-gain drive without the fold (the low-level step)"]
fn unfolded_zero_gain_drive() {
    let dt = 1.0 / 60.0;
    let (mut world, mut bodies, hub) = speed_driven_rotor(dt, true);
    for k in 0..120 {
        let step = bodies.step(f64::from(dt), world.gravity, &mut world.bodies);
        let w = world.bodies[hub].angvel().z;
        println!("step {k}: {step:?}, hub rate {w}");
        if step.is_err() {
            break;
        }
        world.step();
    }
}

/// Not folded (a second motorised joint on the host), the zero-gain drive
/// is rapier's rigid row after the coupled step: its gain per step is the
/// whole rotor's inertia over the hub's fast one, `J / J_N` (993.4 / 3.02
/// kg m^2 on this hub), at any step, so the warning gives no step that
/// would do (`limit_dt` 0). (Before, the check took its fraction for 0 and
/// said nothing.)
#[test]
fn an_unfolded_zero_gain_drive_is_flagged_at_any_step() {
    let (mut world, bodies, hub) = speed_driven_rotor(1.0 / 60.0, true);
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Z).motor_velocity(6.0, 0.0));
    let warnings = bodies.check_joints(&world).expect("a warning");
    match warnings.as_slice() {
        [FlexBodyWarning::MotorGainTooHigh { body, joint, gain, limit_dt, .. }] => {
            // (the fold takes the first in rapier's `attached_joints` order)
            assert_eq!(*body, hub);
            assert!(world.impulse_joints.get(*joint).is_some());
            let expected = 993.4 / 3.02;
            assert!((gain / expected - 1.0).abs() < 1e-2, "{gain} against {expected}");
            assert_eq!(*limit_dt, 0.0);
        }
        other => panic!("expected one MotorGainTooHigh, got {other:?}"),
    }
}
