//! Invariant: no silent misuse of the hook. Each mistake a new user makes
//! is a typed error (or a readable warning) at the call that makes it:
//! a step too long for the coupled step of a dynamic host (the beams'
//! lowest mode and the hub's turn need `rate * dt <= 2`), a diverging
//! Linear beam on a dynamic host (the same `LinearDivergence` as on a
//! kinematic one, unless opted in), a frame whose `z` is not a free
//! rotation axis of its host, the beams and rapier not stepped in
//! lock-step (rapier alone between two `step_world`s, the beams twice;
//! exactly, from the host's state bit for bit), and a beam
//! drooping outside the small-deflection range (a warning, an error in
//! strict mode; a light hub whose model inertia would turn negative is
//! refused instead of running away, and so is a free host whose model
//! inertia is not positive definite). The generalized-alpha integrator
//! runs on every host (once refused on a spin axis). Modal damping on a dynamic host
//! decays a free vibration as `exp(-zeta omega_1 t)` and keeps the
//! angular momentum about the axis.
mod support;

use ::nalgebra::{DVector, Vector3};
use flexhub_beam::{BaseMotion, BeamError, FlexBeamBuilder, Integrator, Model};
use flexhub_rapier::flex_body::{
    FlexBodyError, FlexBodySet, FlexBodyWarning, StepRate, DEFLECTION_HARD_LIMIT, DEFLECTION_LIMIT,
};
use flexhub_rapier::rapier::prelude::*;

/// Rotates the beam's base `z` onto world `y` (a Y-up rotor), blade at `angle` about it.
fn y_up(angle: f32) -> Pose {
    Pose::from_rotation(
        Rotation::from_rotation_x(-std::f32::consts::FRAC_PI_2) * Rotation::from_rotation_z(angle),
    )
}

/// A ball hub (0.3 m, `density`) free to spin about world `y` only, at `rate`.
fn y_hub(world: &mut PhysicsWorld, density: f32, rate: f32) -> RigidBodyHandle {
    let hub = world.insert_body(
        RigidBodyBuilder::dynamic()
            .lock_translations()
            .enabled_rotations(false, true, false)
            .angvel(Vector::new(0.0, rate, 0.0))
            .gyroscopic_forces_enabled(false)
            .can_sleep(false),
    );
    world.insert_collider(ColliderBuilder::ball(0.3).density(density), Some(hub));
    hub
}

/// The README's stiff blade: 5 m, 10 kg/m, EI = 1e6 N m^2 (omega_1 = 44 rad/s).
fn stiff() -> FlexBeamBuilder {
    FlexBeamBuilder::new(5.0, 10.0, 1.0e6).hub_radius(0.3).modes(4)
}

/// The issue's light blade: Kane's 10 m, 1.2 kg/m, EI = 14000 N m^2 (omega_1 = 3.8 rad/s).
fn kane() -> FlexBeamBuilder {
    FlexBeamBuilder::new(10.0, 1.2, 14000.0).hub_radius(0.3).modes(4)
}

/// A two-blade Y-up rotor on a `y_hub`.
fn rotor(
    world: &mut PhysicsWorld,
    blade: FlexBeamBuilder,
    density: f32,
    rate: f32,
) -> (FlexBodySet, RigidBodyHandle) {
    let hub = y_hub(world, density, rate);
    let mut beams = FlexBodySet::new();
    for angle in [0.0, std::f32::consts::PI] {
        beams.insert(blade.build().unwrap(), hub, y_up(angle), &mut world.bodies, &world.colliders).unwrap();
    }
    (beams, hub)
}

#[test]
fn a_step_longer_than_the_coupled_step_allows_is_refused() {
    // The issue's dt = 0.5 and 0.25 s against omega_1 = 44 rad/s: limit 2 / omega_1 = 0.045 s.
    for dt in [0.5, 0.25] {
        let mut world = PhysicsWorld::new();
        world.integration_parameters.dt = dt;
        let (mut beams, hub) = rotor(&mut world, stiff(), 2000.0, 2.0);
        let omega_1 = stiff().build().unwrap().lowest_frequency();
        match beams.step_world(&mut world) {
            Err(FlexBodyError::StepTooLong { body, dt: d, limit, rate, .. }) => {
                assert_eq!((body, d, rate), (hub, f64::from(dt), omega_1));
                assert!((limit - 2.0 / omega_1).abs() <= 1e-15 * limit, "{limit}");
            }
            other => panic!("dt = {dt}: expected StepTooLong, got {other:?}"),
        }
    }
    // The hub's own turn: 150 rad/s at 60 Hz is 2.5 rad per step.
    let mut world = PhysicsWorld::new();
    let (mut beams, _) = rotor(&mut world, stiff(), 2000.0, 150.0);
    let err = beams.step_world(&mut world).unwrap_err();
    assert!(matches!(err, FlexBodyError::StepTooLong { what: StepRate::HubRate, .. }), "{err}");
    // rapier's default 1/60 s is inside both limits.
    let mut world = PhysicsWorld::new();
    let (mut beams, _) = rotor(&mut world, stiff(), 2000.0, 2.0);
    for _ in 0..60 {
        beams.step_world(&mut world).unwrap();
    }
}

#[test]
fn a_diverging_linear_beam_is_refused_on_a_dynamic_host_as_on_a_kinematic_one() {
    // 6 rad/s is above the Linear blade's first frequency (3.8 rad/s): it diverges in plane.
    let linear = kane().model(Model::Linear);
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let (mut beams, _) = rotor(&mut world, linear, 2000.0, 6.0);
    let dynamic = beams.step_world(&mut world).unwrap_err();
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let hub =
        world.insert_body(RigidBodyBuilder::kinematic_velocity_based().angvel(Vector::new(0.0, 6.0, 0.0)));
    let mut kin = FlexBodySet::new();
    kin.insert(linear.build().unwrap(), hub, y_up(0.0), &mut world.bodies, &world.colliders).unwrap();
    let kinematic = kin.step_world(&mut world).unwrap_err();
    for err in [&dynamic, &kinematic] {
        assert!(
            matches!(err, FlexBodyError::Beam(BeamError::LinearDivergence { eigenvalue, .. }) if *eigenvalue < 0.0),
            "{err}"
        );
    }
    // Opted in, it steps (and diverges, as asked).
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let (mut beams, _) = rotor(&mut world, linear.allow_divergence(true), 2000.0, 6.0);
    for _ in 0..10 {
        beams.step_world(&mut world).unwrap();
    }
}

#[test]
fn a_frame_whose_z_is_not_a_free_rotation_axis_is_refused_at_insertion() {
    let mut world = PhysicsWorld::new();
    let hub = y_hub(&mut world, 2000.0, 0.0);
    let mut beams = FlexBodySet::new();
    // The issue's mistake: hub free about world y, frame z along world z.
    let err =
        beams.insert(stiff().build().unwrap(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders);
    match err {
        Err(FlexBodyError::AxisNotFree { body, axis, locked }) => {
            assert_eq!((body, locked), (hub, [true, false, true]));
            assert!((axis[2] - 1.0).abs() < 1e-6, "{axis:?}");
        }
        other => panic!("expected AxisNotFree, got {other:?}"),
    }
    assert!(beams.is_empty() && beams.beams_on(hub).is_empty());
    beams.insert(stiff().build().unwrap(), hub, y_up(0.0), &mut world.bodies, &world.colliders).unwrap();
    // A host with every rotation free takes any frame; one with none free takes none.
    let free = world.insert_body(RigidBodyBuilder::dynamic());
    world.insert_collider(ColliderBuilder::ball(0.3).density(2000.0), Some(free));
    beams
        .insert(stiff().build().unwrap(), free, Pose::IDENTITY, &mut world.bodies, &world.colliders)
        .unwrap();
    let stuck = world.insert_body(RigidBodyBuilder::dynamic().lock_rotations());
    world.insert_collider(ColliderBuilder::ball(0.3).density(2000.0), Some(stuck));
    let err = beams.insert(stiff().build().unwrap(), stuck, y_up(0.0), &mut world.bodies, &world.colliders);
    assert!(matches!(err, Err(FlexBodyError::AxisNotFree { locked: [true, true, true], .. })), "{err:?}");
}

#[test]
fn beams_and_rapier_out_of_lock_step_are_detected() {
    let dt = 1.0 / 60.0;
    let fresh = || {
        let mut world = PhysicsWorld::new();
        let (mut beams, _) = rotor(&mut world, stiff(), 2000.0, 2.0);
        for _ in 0..3 {
            beams.step_world(&mut world).unwrap();
        }
        (world, beams)
    };
    let order = |r: Result<(), FlexBodyError>| match r {
        Err(FlexBodyError::StepOrder { what, .. }) => what,
        other => panic!("expected StepOrder, got {other:?}"),
    };
    // rapier stepped without the beams (once, or the frame's step_world
    // followed by a stray world.step()).
    let (mut world, mut beams) = fresh();
    world.step();
    assert!(order(beams.step_world(&mut world)).contains("rapier was stepped without the beams"));
    // Nothing was stepped by the refused call; after forgetting the history the next step is taken.
    beams.forget_step_history();
    beams.step_world(&mut world).unwrap();
    // The beams stepped twice with no rapier step in between.
    let (mut world, mut beams) = fresh();
    beams.step(dt, world.gravity, &mut world.bodies).unwrap();
    assert!(order(beams.step(dt, world.gravity, &mut world.bodies)).contains("stepped again"));
    // The low-level pair in order is fine.
    world.step();
    beams.step(dt, world.gravity, &mut world.bodies).unwrap();
    world.step();
    // A kinematic host turning on its targets: the beams stepped twice.
    let mut world = PhysicsWorld::new();
    let hub = world.insert_body(RigidBodyBuilder::kinematic_position_based());
    let mut kin = FlexBodySet::new();
    kin.insert(stiff().build().unwrap(), hub, y_up(0.0), &mut world.bodies, &world.colliders).unwrap();
    for k in 1..=3 {
        world.bodies[hub].set_next_kinematic_rotation(Rotation::from_rotation_y(0.05 * k as f32));
        kin.step_world(&mut world).unwrap();
    }
    world.bodies[hub].set_next_kinematic_rotation(Rotation::from_rotation_y(0.2));
    kin.step(dt, world.gravity, &mut world.bodies).unwrap();
    assert!(order(kin.step(dt, world.gravity, &mut world.bodies)).contains("stepped again"));
    // A host at rest is never refused (there is nothing to see, nothing to get wrong).
    let mut world = PhysicsWorld::new();
    let (mut beams, _) = rotor(&mut world, stiff(), 2000.0, 0.0);
    beams.step(dt, Vector::ZERO, &mut world.bodies).unwrap();
    beams.step(dt, Vector::ZERO, &mut world.bodies).unwrap();
}

/// The issue's scene: two Kane blades on a ball hub of density 100, Y-up,
/// rapier's default gravity, the hub spun up to 6 rad/s by a 1.7e3 N m
/// torque (what the issue's saturated joint motor applied; that motor,
/// damping 1e4 1/s, is itself refused since `MotorGainTooHigh`, as it
/// alternates once it leaves saturation: `tests/hook_joints.rs`);
/// returns the largest `|tip| / length` and hub rate seen, the first
/// step with a warning, and how the run ended.
fn issue_scene(strict: bool) -> (f64, f64, Option<usize>, Result<(), FlexBodyError>) {
    let mut world = PhysicsWorld::new();
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub =
        world.insert_body(RigidBodyBuilder::dynamic().gyroscopic_forces_enabled(false).can_sleep(false));
    world.insert_collider(ColliderBuilder::ball(0.3).density(100.0), Some(hub));
    world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Y));
    let mut beams = FlexBodySet::new();
    beams.set_strict(strict);
    let mut blades = Vec::new();
    for angle in [0.0, std::f32::consts::PI] {
        blades.push(
            beams
                .insert(kane().build().unwrap(), hub, y_up(angle), &mut world.bodies, &world.colliders)
                .unwrap(),
        );
    }
    let (mut tip, mut rate, mut warned) = (0.0_f64, 0.0_f64, None);
    for k in 0..600 {
        let spin = world.bodies[hub].angvel().y;
        world.bodies[hub].reset_torques(true);
        if spin < 6.0 {
            world.bodies[hub].add_torque(Vector::new(0.0, 1.7e3, 0.0), true);
        }
        let result = beams.step_world(&mut world);
        for &b in &blades {
            let [_, v, w] = beams[b].beam().tip_deflection();
            tip = tip.max(v.hypot(w) / 10.0);
        }
        rate = rate.max(f64::from(world.bodies[hub].angvel().length()));
        if warned.is_none() && !beams.warnings().is_empty() {
            warned = Some(k);
            let text = beams.warnings()[0].to_string();
            assert!(text.contains("small-deflection limit"), "{text}");
            assert!(matches!(beams.warnings()[0], FlexBodyWarning::LargeDeflection { ratio, limit, .. }
                if ratio > limit && limit == DEFLECTION_LIMIT));
        }
        if result.is_err() {
            return (tip, rate, warned, result);
        }
    }
    (tip, rate, warned, Ok(()))
}

#[test]
fn the_light_rotor_under_gravity_warns_and_stops_with_a_typed_error_instead_of_running_away() {
    let (tip, rate, warned, end) = issue_scene(false);
    println!("issue scene: max tip / length {tip:.3}, max rate {rate:.3} rad/s, first warning at step {warned:?}, end {end:?}");
    // The blades bend past the small-deflection range: warned about it.
    let warned = warned.expect("no warning");
    // Then a typed error, never a silent runaway: at the latest when a
    // tip is displaced sideways by more than the blade's length.
    match end {
        Err(FlexBodyError::LargeDeflection { ratio, limit, .. }) => {
            assert!(limit == DEFLECTION_HARD_LIMIT && ratio > limit, "{ratio} {limit}");
        }
        // (since session 17 the effective inertia's refusal, theory page
        // H12, comes first here: at 11 % and 5.6 rad/s)
        Err(
            FlexBodyError::InertiaNotPhysical { .. }
            | FlexBodyError::EffectiveInertiaNotPhysical { .. }
            | FlexBodyError::StepTooLong { .. },
        ) => {}
        other => panic!("expected a typed error, got {other:?} (tip / length {tip}, rate {rate})"),
    }
    // Strict mode: the first warning is the error.
    let (_, _, strict_warned, end) = issue_scene(true);
    assert_eq!(strict_warned, Some(warned));
    assert!(
        matches!(end, Err(FlexBodyError::LargeDeflection { ratio, limit, .. }) if limit == DEFLECTION_LIMIT && ratio > limit),
        "{end:?}"
    );
}

#[test]
fn modal_damping_on_a_dynamic_host_decays_a_free_vibration_and_keeps_the_axial_momentum() {
    // One mode: its out-of-plane amplitude decays as exp(-zeta omega_1 t)
    // at any spin (module docs of flexhub_beam::damping); 240 Hz so that
    // the midpoint rule's decay-rate error (omega h)^2 / 4 is small.
    let (zeta, dt, steps) = (0.02, 1.0 / 240.0, 480);
    let blade = stiff().modes(1).damping(zeta);
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = dt as f32;
    let hub = y_hub(&mut world, 2000.0, 2.0);
    let mut beams = FlexBodySet::new();
    let mut handles = Vec::new();
    for angle in [0.0, std::f32::consts::PI] {
        let mut beam = blade.build().unwrap();
        let q = DVector::from_vec(vec![0.0, 0.01]);
        beam.set_state(0.0, q, DVector::zeros(2), &BaseMotion::constant_spin(Vector3::new(0.0, 0.0, 2.0)))
            .unwrap();
        handles.push(beams.insert(beam, hub, y_up(angle), &mut world.bodies, &world.colliders).unwrap());
    }
    let b = beams[handles[0]].beam();
    let m = b.matrices();
    let (mass, k, gw) = (m.mass[(0, 0)], m.stiffness_z[(0, 0)], m.geometric_spin[(0, 0)]);
    let omega_1 = b.lowest_frequency();
    let sigma = zeta * omega_1;
    let amp = |beams: &FlexBodySet, spin: f64| {
        let s = beams[handles[0]].beam().state();
        let omega_d = ((k + spin * spin * gw) / mass - sigma * sigma).sqrt();
        s.q[1].hypot((s.v[1] + sigma * s.q[1]) / omega_d)
    };
    let a0 = amp(&beams, 2.0);
    let p0 = beams.axial_momentum(hub, &world.bodies).unwrap();
    for _ in 0..steps {
        beams.step_world(&mut world).unwrap();
    }
    let spin = f64::from(world.bodies[hub].angvel().y);
    let measured = (amp(&beams, spin) / a0).ln();
    let exact = -sigma * dt * steps as f64;
    let wh = (k / mass).sqrt() * dt;
    assert!(((measured - exact) / exact).abs() <= wh * wh, "decay exponent {measured} vs {exact}");
    // The damping force is internal: the momentum about the axis keeps the
    // README's f32 bound (rapier's rate rounded once per step).
    let p = beams.axial_momentum(hub, &world.bodies).unwrap();
    assert!(((p - p0) / p0).abs() < 1e-5, "momentum {p0} -> {p}");
}

#[test]
fn a_second_order_beam_is_refused_at_insertion() {
    // The hook advances the modes with the first-order equations itself:
    // the SecondOrder model is refused, not run as Stiffened.
    let mut world = PhysicsWorld::new();
    let hub = y_hub(&mut world, 2000.0, 2.0);
    let mut beams = FlexBodySet::new();
    let beam = kane().model(Model::SecondOrder).build().unwrap();
    let err = beams.insert(beam, hub, y_up(0.0), &mut world.bodies, &world.colliders).unwrap_err();
    assert!(matches!(err, FlexBodyError::UnsupportedModel { model: Model::SecondOrder }), "{err}");
    assert!(beams.is_empty());
}

/// A light free ball (0.1 m, density 10: 0.04 kg, 1.7e-4 kg m^2) with one
/// 10 m Stiffened blade (4 modes, no gravity, at rest) started bent in
/// plane to a tip deflection of `ratio` of its length (first mode).
fn bent_boom(ratio: f64) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle) {
    support::bent_blade_on_ball(ratio, 10.0)
}

/// A free host's inertia (host plus beams about the centre of mass) must
/// stay positive definite: a blade bent to 90 % of its length (inside
/// `DEFLECTION_HARD_LIMIT`) on a light free body is refused at its first
/// step (measured: the model's smallest principal inertia is -33 kg m^2,
/// the undeformed body's 1.7e-4), one bent 30 % steps (+12.5 kg m^2).
#[test]
fn a_free_host_whose_model_inertia_is_not_positive_is_refused() {
    let (mut world, mut beams, body) = bent_boom(0.9);
    let end = beams.step_world(&mut world);
    println!("bent 90 %: {end:?}");
    match end {
        Err(FlexBodyError::InertiaNotPhysical { body: b, inertia, host, axis }) => {
            assert!(b == body && inertia < 0.0 && host == 0.0, "{inertia} {host}");
            assert!((axis.iter().map(|x| x * x).sum::<f64>() - 1.0).abs() < 1e-12, "{axis:?}");
        }
        other => panic!("expected InertiaNotPhysical, got {other:?}"),
    }
    let (mut world, mut beams, _) = bent_boom(0.3);
    beams.step_world(&mut world).unwrap();
}

#[test]
fn the_game_integrator_runs_on_spin_axis_kinematic_and_free_hosts() {
    // Before session 16: refused at insertion on every dynamic host; in
    // session 16 refused at the first step of a host stepped on its spin
    // axis (here one with locked axes, two balanced blades). Since session
    // 17 the spin-axis balance takes generalized-alpha trials (theory
    // page, G6-G7): the host steps.
    let mut world = PhysicsWorld::new();
    let (mut beams, hub) = rotor(&mut world, kane().integrator(Integrator::game()), 2000.0, 2.0);
    let game = || kane().integrator(Integrator::game()).build().unwrap();
    let handle = beams.beams_on(hub)[0];
    beams.step_world(&mut world).unwrap();
    assert!(beams[handle].beam().state().time > 0.0, "stepped");
    // On a kinematic host it is the beam's own integrator, and accepted.
    let kinematic = world.insert_body(RigidBodyBuilder::kinematic_position_based());
    let mut others = FlexBodySet::new();
    others.insert(game(), kinematic, y_up(0.0), &mut world.bodies, &world.colliders).unwrap();
    others.step_world(&mut world).unwrap();
    // On a free host (no joint, no locked axis) the free step takes it.
    let free = world.insert_body(RigidBodyBuilder::dynamic().can_sleep(false));
    world.insert_collider(ColliderBuilder::ball(0.3).density(2000.0), Some(free));
    let mut floating = FlexBodySet::new();
    let h = floating.insert(game(), free, y_up(0.0), &mut world.bodies, &world.colliders).unwrap();
    floating.step_world(&mut world).unwrap();
    assert!(floating[h].beam().state().time > 0.0);
}
