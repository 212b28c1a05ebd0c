//! What `FlexBodySet::step_world` checks of a spin-axis host's joints
//! (issue 14, item 3): a beam frame whose `z` is not along the host's
//! revolute joint axis is refused (`FrameOffJointAxis`), and a joint
//! motor the coupled step does not fold in (theory page, "Joint motors":
//! here a second motor on the host's axis) whose explicit gain per step
//! `G / J_N` passes the analysis' stability limit 2 is a warning
//! (`MotorGainTooHigh`, an error in strict mode).
//! The bound is checked against the motion of an explicit motor: the same
//! rotor with its one motor stepped with the low-level `FlexBodySet::step`
//! (which cannot see joints, so rapier applies the motor after the coupled
//! step) falls into a step-to-step oscillation of the hub rate above the
//! limit and settles below it. With `step_world` that motor is folded in
//! and settles at every gain (`tests/hook_motor_fold.rs`).
//! `cargo test --release -p flexhub-rapier --test hook_joints -- --ignored --nocapture` prints the scan.
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{frame_about, rotor_frames, FlexBodyError, FlexBodySet, FlexBodyWarning};
use flexhub_rapier::rapier::prelude::*;

/// The new user's Y-up rotor (issue 14, U2 section 1): a ball hub
/// (r = 0.3 m, `density`) on a revolute joint about world `y` with a
/// velocity motor to 6 rad/s of `damping` \[1/s\] (acceleration-based,
/// 2000 N m at most), two 5 m blades (10 kg/m, EI 1e6 N m^2, 4 modes,
/// omega_1 = 44.5 rad/s) at `frames`, default gravity, started at
/// 6 rad/s (the motor only holds the speed); `motors` such joints.
fn rotor_with(
    dt: Real,
    density: Real,
    damping: Real,
    frames: &[Pose],
    motors: usize,
) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    world.integration_parameters.dt = dt;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub = world.insert_body(
        RigidBodyBuilder::dynamic()
            .angvel(Vector::new(0.0, 6.0, 0.0))
            .gyroscopic_forces_enabled(false)
            .can_sleep(false),
    );
    world.insert_collider(ColliderBuilder::ball(0.3).density(density), Some(hub));
    for _ in 0..motors {
        let joint = RevoluteJointBuilder::new(Vector::Y).motor_velocity(6.0, damping).motor_max_force(2000.0);
        world.insert_impulse_joint(ground, hub, joint);
    }
    let mut bodies = FlexBodySet::new();
    for &frame in frames {
        let beam = FlexBeamBuilder::new(5.0, 10.0, 1.0e6).hub_radius(0.3).modes(4).build().expect("beam");
        bodies.insert(beam, hub, frame, &mut world.bodies, &world.colliders).expect("insert");
    }
    (world, bodies, hub)
}

/// The rotor with one motor.
fn rotor(
    dt: Real,
    density: Real,
    damping: Real,
    frames: &[Pose],
) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle) {
    rotor_with(dt, density, damping, frames, 1)
}

fn y_up_frames() -> Vec<Pose> {
    rotor_frames(Vector::Y, Vector::X, Vector::ZERO, 2).expect("frames")
}

/// The gain per step that `step_world` reports at its first step for the
/// motor it does not fold in, a second one on the rotor's joint axis (its
/// warning; 0 if none), and that strict mode refuses it.
fn reported_gain(dt: Real, density: Real, damping: Real) -> f64 {
    let (mut world, mut bodies, _) = rotor_with(dt, density, damping, &y_up_frames(), 2);
    bodies.step_world(&mut world).expect("a warning, not an error");
    let gain = match bodies.warnings().first() {
        None => 0.0,
        Some(&FlexBodyWarning::MotorGainTooHigh { gain, .. }) => gain,
        Some(w) => panic!("unexpected warning {w}"),
    };
    let (mut world, mut bodies, hub) = rotor_with(dt, density, damping, &y_up_frames(), 2);
    bodies.set_strict(true);
    let before = *world.bodies[hub].position();
    match bodies.step_world(&mut world) {
        Ok(()) => assert_eq!(gain, 0.0),
        Err(FlexBodyError::MotorGainTooHigh { gain: g, .. }) => {
            assert_eq!(g, gain);
            assert_eq!(*world.bodies[hub].position(), before, "stepped");
        }
        Err(e) => panic!("unexpected error {e}"),
    }
    gain
}

/// The largest step-to-step change of the hub rate over the last second
/// of 6 s, stepped with the low-level step (no joint checks) \[rad/s\].
fn alternation(dt: Real, density: Real, damping: Real) -> f64 {
    let (mut world, mut bodies, hub) = rotor(dt, density, damping, &y_up_frames());
    let steps = (6.0 / dt).round() as usize;
    let (mut last, mut worst) = (f64::from(world.bodies[hub].angvel().y), 0.0f64);
    for k in 0..steps {
        bodies.step(f64::from(dt), world.gravity, &mut world.bodies).expect("step");
        world.step();
        let w = f64::from(world.bodies[hub].angvel().y);
        if k as Real * dt > 5.0 {
            worst = worst.max((w - last).abs());
        }
        last = w;
    }
    worst
}

#[test]
fn a_frame_off_the_revolute_axis_is_refused_naming_beam_and_joint() {
    // the z-up habit on a Y-up rotor: frames about z, the joint about y
    let z_up = rotor_frames(Vector::Z, Vector::X, Vector::ZERO, 2).expect("frames");
    let (mut world, mut bodies, hub) = rotor(1.0 / 60.0, 100.0, 0.0, &z_up);
    let before = *world.bodies[hub].position();
    match bodies.step_world(&mut world) {
        Err(FlexBodyError::FrameOffJointAxis { body, cos, joint_axis, .. }) => {
            assert_eq!(body, hub);
            assert!(cos < 1e-6, "z is normal to the joint axis: cos {cos}");
            assert!((joint_axis[1].abs() - 1.0).abs() < 1e-6, "the joint axis is world y: {joint_axis:?}");
        }
        other => panic!("expected FrameOffJointAxis, got {other:?}"),
    }
    // nothing stepped
    assert_eq!(*world.bodies[hub].position(), before);
    // the message names the fix
    let (mut world, mut bodies, _) = rotor(1.0 / 60.0, 100.0, 0.0, &z_up);
    let msg = bodies.step_world(&mut world).expect_err("refused").to_string();
    assert!(msg.contains("frame_about") && msg.contains("revolute joint"), "{msg}");
    // the right frames step
    let (mut world, mut bodies, _) = rotor(1.0 / 60.0, 100.0, 0.0, &y_up_frames());
    bodies.step_world(&mut world).expect("frames along the joint axis");
}

#[test]
fn an_arm_frame_about_y_on_a_joint_about_z_is_refused() {
    // U2 section 2: a link on a revolute joint about world z, its forearm
    // beam attached with frame z along world y
    for (axis, refused) in [(Vector::Y, true), (Vector::Z, false)] {
        let mut world = PhysicsWorld::new();
        let ground = world.insert_body(RigidBodyBuilder::fixed());
        let link = world.insert_body(RigidBodyBuilder::dynamic().gyroscopic_forces_enabled(false));
        world.insert_collider(ColliderBuilder::cuboid(0.5, 0.05, 0.05).mass(27.0), Some(link));
        world.insert_impulse_joint(ground, link, RevoluteJointBuilder::new(Vector::Z));
        let mut bodies = FlexBodySet::new();
        let beam = FlexBeamBuilder::new(1.5, 2.0, 2000.0).hub_radius(1.0).modes(3).build().expect("beam");
        let frame = frame_about(axis, Vector::X, Vector::ZERO).expect("frame");
        bodies.insert(beam, link, frame, &mut world.bodies, &world.colliders).expect("insert");
        let r = bodies.step_world(&mut world);
        assert_eq!(
            matches!(r, Err(FlexBodyError::FrameOffJointAxis { .. })),
            refused,
            "axis {axis:?}: {r:?}"
        );
        if !refused {
            r.expect("frame along the joint axis");
        }
    }
}

/// Below the limit the hub rate settles to round-off: its step-to-step
/// change stays below `SETTLED` (measured 1e-4 - 3e-3 rad/s, the f32
/// rounding of a 6 rad/s rate, 5e-7, times the solver's iterations and
/// the modes' ringing); above it the alternation grows until the motor
/// saturates, `ALTERNATING` (measured 1.3 - 19 rad/s).
const SETTLED: f64 = 1e-2;
const ALTERNATING: f64 = 1.0;

#[test]
fn a_motor_past_the_gain_limit_is_flagged_and_alternates() {
    // (dt, hub density, motor damping 1/s, predicted gain G / J_N): the
    // user's light hub (J_N = 3.02 kg m^2) at 1/60 and 0.01 and the heavy
    // one (J_N = 10.76) at 1/60, on both sides of the limit
    for (dt, density, damping, gain) in [
        (1.0 / 60.0, 100.0, 0.5, 2.72),
        (1.0 / 60.0, 100.0, 2.0, 10.7),
        (1.0 / 60.0, 2000.0, 2.0, 3.04),
        (0.01, 100.0, 1.0, 3.26),
    ] {
        let reported = reported_gain(dt, density, damping);
        assert!(
            (reported - gain).abs() < 0.01 * gain,
            "dt {dt} density {density} damping {damping}: {reported}"
        );
        let alt = alternation(dt, density, damping);
        assert!(alt > ALTERNATING, "dt {dt} density {density} damping {damping}: alternation {alt}");
    }
    // the message gives the limits
    let (mut world, mut bodies, _) = rotor_with(1.0 / 60.0, 100.0, 2.0, &y_up_frames(), 2);
    bodies.step_world(&mut world).expect("a warning");
    let msg = bodies.warnings()[0].to_string();
    assert!(msg.contains("stability limit 2") && msg.contains("dt <="), "{msg}");
}

#[test]
fn a_motor_within_the_gain_limit_is_accepted_and_settles() {
    // gains 1.09 (light hub, 1/60), 1.53 (heavy, 1/60), 1.84 (the shipped
    // rotor_y_up.toml's heavy hub at dt = 0.01), 1.09 (light, 1/600)
    for (dt, density, damping) in
        [(1.0 / 60.0, 100.0, 0.2), (1.0 / 60.0, 2000.0, 1.0), (0.01, 2000.0, 2.0), (1.0 / 600.0, 100.0, 2.0)]
    {
        assert_eq!(reported_gain(dt, density, damping), 0.0, "dt {dt} density {density} damping {damping}");
        let alt = alternation(dt, density, damping);
        assert!(alt < SETTLED, "dt {dt} density {density} damping {damping}: alternation {alt}");
        let (mut world, mut bodies, _) = rotor_with(dt, density, damping, &y_up_frames(), 2);
        for _ in 0..60 {
            bodies.step_world(&mut world).expect("accepted");
        }
    }
}

/// The scan behind the tests below: reported gain and measured alternation.
#[test]
#[ignore = "prints the scan (asserts only that it runs)"]
fn scan_motor_gain_against_the_motion() {
    for (dt, density) in [
        (1.0 / 60.0, 100.0),
        (1.0 / 60.0, 2000.0),
        (1.0 / 240.0, 100.0),
        (1.0 / 600.0, 100.0),
        (0.01, 2000.0),
        (0.01, 100.0),
    ] {
        for damping in [0.1, 0.2, 0.5, 1.0, 2.0, 5.0] {
            let g = reported_gain(dt, density, damping);
            let alt = alternation(dt, density, damping);
            println!(
                "dt {dt:.5} density {density} damping {damping}: gain {g:.3} alternation {alt:.3e} rad/s"
            );
        }
    }
}

#[test]
#[ignore = "prints rapier's motor fraction"]
fn scan_rapier_motor_fraction() {
    for (k, c) in [
        (0.0, 0.5),
        (0.0, 5.0),
        (0.0, 50.0),
        (0.0, 400.0),
        (0.0, 5000.0),
        (2.0e3, 4.0e2),
        (2.0e3, 1.0e2),
        (1.0e4, 1.0e2),
    ] {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        let ground = world.insert_body(RigidBodyBuilder::fixed());
        let hub = world.insert_body(
            RigidBodyBuilder::dynamic().angvel(Vector::new(0.0, 0.0, 1.0)).gyroscopic_forces_enabled(false),
        );
        world.insert_collider(ColliderBuilder::ball(0.3).density(100.0), Some(hub));
        let joint = RevoluteJointBuilder::new(Vector::Z).motor(0.0, 0.0, k, c);
        world.insert_impulse_joint(ground, hub, joint);
        world.step();
        let w = world.bodies[hub].angvel().z;
        println!("k {k} c {c}: rapier fraction {}", 1.0 - w);
    }
}

/// U3 (issue 14, M3): a beam origin 0.3 m off the axis of the hub's
/// revolute joint (`origin = [0.3, 0, 0]`) ran and blew up silently
/// (E = -41797 J at 0.3 s): the coupled step turns the beam about the
/// axis through its frame origin. It is refused, by `check_joints` before
/// any step and by `step_world`; an origin moved along the axis is on it.
#[test]
fn a_frame_origin_off_the_revolute_axis_is_refused() {
    let off = rotor_frames(Vector::Y, Vector::X, Vector::new(0.3, 0.0, 0.0), 2).expect("frames");
    let (mut world, mut bodies, hub) = rotor(1.0 / 60.0, 100.0, 0.0, &off);
    let before = *world.bodies[hub].position();
    let expect_off = |r: Result<_, FlexBodyError>| match r {
        Err(FlexBodyError::OriginOffJointAxis { body, distance, tolerance, joint_axis, .. }) => {
            assert_eq!(body, hub);
            // f32 frames: 0.3 m to ~1e-7
            assert!((distance - 0.3).abs() < 1e-6, "{distance}");
            // sqrt(2e-6) of the reach 5.3 m
            assert!((tolerance - 2e-6_f64.sqrt() * 5.3).abs() < 1e-12, "{tolerance}");
            assert!((joint_axis[1] - 1.0).abs() < 1e-6, "{joint_axis:?}");
        }
        other => panic!("expected OriginOffJointAxis, got {other:?}"),
    };
    expect_off(bodies.check_joints(&world).map(|_| ()));
    expect_off(bodies.step_world(&mut world));
    assert_eq!(*world.bodies[hub].position(), before, "nothing stepped");
    let msg = bodies.step_world(&mut world).expect_err("refused").to_string();
    assert!(msg.contains("off the axis") && msg.contains("hub_radius"), "{msg}");
    // along the axis: on it
    let along = rotor_frames(Vector::Y, Vector::X, Vector::new(0.0, 0.4, 0.0), 2).expect("frames");
    let (mut world, mut bodies, _) = rotor(1.0 / 60.0, 100.0, 0.0, &along);
    assert!(bodies.check_joints(&world).expect("on the axis").is_empty());
    bodies.step_world(&mut world).expect("an origin on the axis steps");
}

/// U4 (issue 14, H1): a beam on a dynamic block welded to the ground by a
/// fixed joint blew up within three steps, and the dt the error asked for
/// shrank with dt (the coupled step turned the block about the beam's
/// frame `z` while the weld held it). Such a host is refused, by
/// `check_joints` before any step and by `step_world`, and nothing is
/// stepped; the same block with the weld disabled is not refused by it.
#[test]
fn a_host_welded_by_a_fixed_joint_is_refused() {
    let mut world = PhysicsWorld::new();
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let block = world.insert_body(RigidBodyBuilder::dynamic());
    world.insert_collider(ColliderBuilder::cuboid(0.1, 0.1, 0.1).mass(10.0), Some(block));
    let weld = world.insert_impulse_joint(ground, block, FixedJointBuilder::new());
    let mut bodies = FlexBodySet::new();
    let beam = FlexBeamBuilder::new(1.5, 2.0, 2000.0).tip_mass(0.5).modes(3).build().expect("beam");
    let link =
        bodies.insert(beam, block, Pose::IDENTITY, &mut world.bodies, &world.colliders).expect("insert");
    let before = *world.bodies[block].position();
    let expect_welded = |r: Result<(), FlexBodyError>| match r {
        Err(FlexBodyError::HostWelded { beam, body, joint }) => {
            assert_eq!((beam, body, joint), (link, block, weld));
        }
        other => panic!("expected HostWelded, got {other:?}"),
    };
    expect_welded(bodies.check_joints(&world).map(|_| ()));
    expect_welded(bodies.step_world(&mut world));
    assert_eq!(*world.bodies[block].position(), before, "nothing stepped");
    let msg = bodies.step_world(&mut world).expect_err("refused").to_string();
    assert!(msg.contains("locks every rotation") && msg.contains("attach the beam to that body"), "{msg}");
    world.impulse_joints.get_mut(weld, true).expect("weld").data.set_enabled(false);
    assert!(bodies.check_joints(&world).is_ok(), "a disabled weld holds nothing");
}

/// A new user's "motor off", `motor_position(target, 0.0, 0.0)`: rapier
/// takes the inverse of the zero gains as 0, so the motor row has no
/// compliance and holds the joint still, a weld about the one free axis
/// (the link stayed at -0.005 rad where a free one swung to -0.017 in
/// 0.1 s, and the beam left its model in 34 steps). Refused before any
/// step, as a weld is; with damping, or with the motor's force bound set
/// to 0 (the motor removed), the link swings freely under gravity.
#[test]
fn a_motor_with_zero_gains_is_a_lock_and_refused() {
    let arm = |motor: RevoluteJointBuilder| {
        let mut world = PhysicsWorld::new();
        let ground = world.insert_body(RigidBodyBuilder::fixed());
        let link = world.insert_body(RigidBodyBuilder::dynamic());
        world.insert_collider(
            ColliderBuilder::cuboid(0.5, 0.05, 0.05).translation(Vector::new(0.5, 0.0, 0.0)).mass(20.0),
            Some(link),
        );
        let joint = world.insert_impulse_joint(ground, link, motor);
        let mut beams = FlexBodySet::new();
        let beam = FlexBeamBuilder::new(1.5, 2.0, 800.0).hub_radius(1.0).modes(3).build().expect("beam");
        let handle =
            beams.insert(beam, link, Pose::IDENTITY, &mut world.bodies, &world.colliders).expect("insert");
        (world, beams, link, joint, handle)
    };
    let locked = RevoluteJointBuilder::new(Vector::Z).motor_position(0.0, 0.0, 0.0);
    let (mut world, mut beams, link, joint, handle) = arm(locked);
    let before = *world.bodies[link].position();
    match beams.step_world(&mut world) {
        Err(FlexBodyError::MotorLocksJoint { beam, body, joint: j }) => {
            assert_eq!((beam, body, j), (handle, link, joint));
        }
        other => panic!("expected MotorLocksJoint, got {other:?}"),
    }
    assert!(matches!(beams.check_joints(&world), Err(FlexBodyError::MotorLocksJoint { .. })));
    assert_eq!(*world.bodies[link].position(), before, "nothing stepped");
    world.impulse_joints.get_mut(joint, true).expect("joint").data.set_motor_max_force(JointAxis::AngX, 0.0);
    for _ in 0..6 {
        beams.step_world(&mut world).expect("a joint whose motor is removed is free");
    }
    assert!(world.bodies[link].angvel().z < -0.1, "it swings down: {}", world.bodies[link].angvel().z);
    let damped = RevoluteJointBuilder::new(Vector::Z).motor_position(0.0, 0.0, 50.0);
    let (mut world, mut beams, ..) = arm(damped);
    for _ in 0..6 {
        beams.step_world(&mut world).expect("a damped motor is no lock");
    }
}

/// A coned blade (its frame turned 1 degree about its own `y`) and a
/// pitched one (10 degrees about its own `x`) on the Y-up rotor's joint:
/// both turn the frame's `z` off the joint's axis, and both are refused
/// (the model's bending planes are the rotor's plane and its normal; the
/// README says blade pitch and coning are not modelled on a jointed hub).
#[test]
fn coned_or_pitched_blades_on_a_jointed_hub_are_refused() {
    let [a, b] = y_up_frames()[..] else { panic!("two frames") };
    for (turn, what) in [
        (Rotation::from_rotation_y(Real::to_radians(1.0)), "coned"),
        (Rotation::from_rotation_x(Real::to_radians(10.0)), "pitched"),
    ] {
        let frames = [Pose::from_parts(a.translation, a.rotation * turn), b];
        let (mut world, mut bodies, hub) = rotor(1.0 / 60.0, 100.0, 1.0, &frames);
        match bodies.step_world(&mut world) {
            Err(FlexBodyError::FrameOffJointAxis { body, .. }) => assert_eq!(body, hub),
            other => panic!("{what}: expected FrameOffJointAxis, got {other:?}"),
        }
    }
}
