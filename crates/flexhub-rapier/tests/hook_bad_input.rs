//! Bad input to the hook is a typed error, never a panic or a silently
//! wrong scene: attaching to a missing body, non-finite or degenerate
//! frames, a dynamic host without mass, mass-only additional mass, beams
//! with different spin axes on one dynamic host, prescribing the motion
//! of a dynamic host, bad step sizes, hosts removed behind the set's back,
//! and stale beam handles. Property tests (seeded) feed random and
//! adversarial values (NaN, infinities, zero, negative, huge) to the
//! attach frame, the host's type, mass and spin, the step size and
//! gravity: every call returns a typed error or succeeds, never panics,
//! and a successful step leaves every beam and host state finite.
use flexhub_beam::ParamError;
use flexhub_beam::{BaseMotion, FlexBeam, FlexBeamBuilder};
use flexhub_rapier::flex_body::{FlexBodyError, FlexBodySet, HostCoupling};
use flexhub_rapier::rapier::prelude::*;
use proptest::prelude::*;

fn beam() -> FlexBeam {
    FlexBeamBuilder::new(2.0, 1.0, 100.0).modes(2).build().unwrap()
}

fn world_with_hub() -> (PhysicsWorld, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    let hub = world.insert_body(RigidBodyBuilder::dynamic());
    world.insert_collider(ColliderBuilder::ball(0.3).density(1000.0), Some(hub));
    (world, hub)
}

#[test]
fn missing_body_is_an_error() {
    let (mut world, hub) = world_with_hub();
    world.remove_body(hub);
    let mut beams = FlexBodySet::new();
    let err = beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap_err();
    assert_eq!(err, FlexBodyError::MissingBody { body: hub });
    assert!(beams.is_empty());
}

#[test]
fn non_finite_or_degenerate_frames_are_errors() {
    let (mut world, hub) = world_with_hub();
    let mut beams = FlexBodySet::new();
    let bad = [
        (Pose::from_translation(Vector::new(f32::NAN, 0.0, 0.0)), "translation.x"),
        (Pose::from_translation(Vector::new(0.0, 0.0, f32::INFINITY)), "translation.z"),
        (Pose::from_parts(Vector::ZERO, Rotation::from_xyzw(0.0, f32::NAN, 0.0, 1.0)), "rotation.y"),
        (Pose::from_parts(Vector::ZERO, Rotation::from_xyzw(0.0, 0.0, 0.0, 0.0)), "rotation.norm"),
    ];
    for (frame, field) in bad {
        match beams.insert(beam(), hub, frame, &mut world.bodies, &world.colliders) {
            Err(FlexBodyError::NonFiniteFrame { name, .. }) => assert_eq!(name, field),
            other => panic!("{field}: expected NonFiniteFrame, got {other:?}"),
        }
    }
    assert!(beams.is_empty());
}

/// A scaled quaternion would scale the folded inertia by `|q|^4` (a new
/// user's `(0, 0, 0, 2)`: 4x the rotor's energy, no error); rounding of
/// a unit quaternion built in `f32` is accepted.
#[test]
fn a_non_unit_rotation_is_refused_and_a_rounded_unit_one_accepted() {
    let (mut world, hub) = world_with_hub();
    let mut beams = FlexBodySet::new();
    for (q, norm) in [([0.0, 0.0, 0.0, 2.0], 2.0), ([0.0, 0.0, 0.3, 1.0], 1.09_f64.sqrt())] {
        let frame = Pose::from_parts(Vector::ZERO, Rotation::from_xyzw(q[0], q[1], q[2], q[3]));
        match beams.insert(beam(), hub, frame, &mut world.bodies, &world.colliders) {
            Err(FlexBodyError::NonUnitRotation { norm: n }) => assert!((n - norm).abs() < 1e-6, "{n}"),
            other => panic!("{q:?}: expected NonUnitRotation, got {other:?}"),
        }
    }
    assert!(beams.is_empty());
    let eps = f32::EPSILON;
    let rounded = Pose::from_parts(Vector::ZERO, Rotation::from_xyzw(0.0, 0.0, 0.0, 1.0 + 8.0 * eps));
    assert!(beams.insert(beam(), hub, rounded, &mut world.bodies, &world.colliders).is_ok());
    let turned = Pose::from_rotation(Rotation::from_rotation_x(0.7));
    assert!(beams.insert(beam(), hub, turned, &mut world.bodies, &world.colliders).is_ok());
}

#[test]
fn zero_mass_dynamic_host_is_an_error_but_a_massless_kinematic_host_is_fine() {
    let mut world = PhysicsWorld::new();
    let free = world.insert_body(RigidBodyBuilder::dynamic());
    let driven = world.insert_body(RigidBodyBuilder::kinematic_position_based());
    let mut beams = FlexBodySet::new();
    let err = beams.insert(beam(), free, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap_err();
    assert!(
        matches!(err, FlexBodyError::ZeroMassHost { body, mass } if body == free && mass == 0.0),
        "{err:?}"
    );
    assert!(beams.insert(beam(), driven, Pose::IDENTITY, &mut world.bodies, &world.colliders).is_ok());
    // Mass-only additional mass cannot be combined with the folded beam.
    let heavy = world.insert_body(RigidBodyBuilder::dynamic().additional_mass(5.0));
    let err = beams.insert(beam(), heavy, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap_err();
    assert_eq!(err, FlexBodyError::AdditionalMassOnly { body: heavy });
}

#[test]
fn beams_on_a_dynamic_host_must_share_the_spin_axis() {
    let (mut world, hub) = world_with_hub();
    let mut beams = FlexBodySet::new();
    beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    // Anti-parallel z is fine (the sign is tracked), a tilted one is not.
    let flipped = Pose::from_rotation(Rotation::from_rotation_x(std::f32::consts::PI));
    beams.insert(beam(), hub, flipped, &mut world.bodies, &world.colliders).unwrap();
    // On a host coupled about the spin axis only; a free host takes any frame.
    beams.set_host_coupling(hub, HostCoupling::SpinAxis).unwrap();
    let tilted = Pose::from_rotation(Rotation::from_rotation_x(0.3));
    let err = beams.insert(beam(), hub, tilted, &mut world.bodies, &world.colliders).unwrap_err();
    assert!(matches!(err, FlexBodyError::NonParallelAxes { body, .. } if body == hub), "{err:?}");
    assert_eq!(beams.len(), 2);
    beams.set_host_coupling(hub, HostCoupling::Free).unwrap();
    beams.insert(beam(), hub, tilted, &mut world.bodies, &world.colliders).unwrap();
    assert_eq!(beams.len(), 3);
}

#[test]
fn prescribing_a_dynamic_host_and_bad_steps_are_errors() {
    let (mut world, hub) = world_with_hub();
    let mut beams = FlexBodySet::new();
    let h = beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    let err = beams.prescribe(h, &world.bodies, |_| BaseMotion::default()).unwrap_err();
    assert_eq!(err, FlexBodyError::PrescribedOnDynamic(h));
    // 1e-300 and 1e200: dt^2 under- and overflows (found by the property test below).
    for dt in [0.0, -1.0, f64::NAN, f64::INFINITY, 1e-300, 1e200] {
        let err = beams.step(dt, world.gravity, &mut world.bodies).unwrap_err();
        assert!(matches!(err, FlexBodyError::InvalidParameter(ParamError { name: "dt", .. })), "{err:?}");
    }
    let err = beams.step(1.0 / 60.0, Vector::new(0.0, f32::NAN, 0.0), &mut world.bodies).unwrap_err();
    assert!(matches!(err, FlexBodyError::InvalidParameter(ParamError { name: "gravity", .. })), "{err:?}");
    // The host removed from rapier behind the set's back: named, with the
    // fix; after the beams are removed the set steps again.
    world.remove_body(hub);
    let err = beams.step(1.0 / 60.0, world.gravity, &mut world.bodies).unwrap_err();
    assert_eq!(err, FlexBodyError::HostRemoved { body: hub, beams: 1 });
    assert!(err.to_string().contains("FlexBodySet::remove"), "{err}");
    let attached = beams.beams_on(hub).to_vec();
    for b in attached {
        assert!(beams.remove(b, &mut world.bodies, &world.colliders).is_some());
    }
    assert!(beams.step(1.0 / 60.0, world.gravity, &mut world.bodies).is_ok());
}

/// Found by the property test: a NaN spin on a dynamic host made the
/// beam's momenta NaN; on a kinematic (position-based) host it is unused.
#[test]
fn non_finite_spin_of_a_dynamic_host_is_an_error() {
    let mut world = PhysicsWorld::new();
    let hub = world.insert_body(RigidBodyBuilder::dynamic().angvel(Vector::new(0.0, 0.0, f32::NAN)));
    world.insert_collider(ColliderBuilder::ball(0.3).density(1000.0), Some(hub));
    let driven = world.insert_body(RigidBodyBuilder::kinematic_position_based().angvel(Vector::new(
        0.0,
        f32::NAN,
        0.0,
    )));
    let mut beams = FlexBodySet::new();
    let err = beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap_err();
    assert!(
        matches!(err, FlexBodyError::InvalidParameter(ParamError { name: "host angular velocity", .. })),
        "{err:?}"
    );
    assert!(beams.is_empty() && beams.beams_on(hub).is_empty());
    let h = beams.insert(beam(), driven, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    assert!(beams[h].spin_momentum().is_finite() && beams[h].elastic_energy().is_finite());
}

#[test]
fn stale_handles_are_rejected_and_removal_restores_the_host() {
    let (mut world, hub) = world_with_hub();
    world.bodies[hub].recompute_mass_properties_from_colliders(&world.colliders);
    let own_mass = world.bodies[hub].mass();
    let mut beams = FlexBodySet::new();
    let h = beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    assert!((world.bodies[hub].mass() - own_mass - 2.0).abs() <= 1e-3 * own_mass, "beam mass folded in");
    assert!(beams.remove(h, &mut world.bodies, &world.colliders).is_some());
    assert!((world.bodies[hub].mass() - own_mass).abs() <= 1e-5 * own_mass, "host mass restored");
    assert!(beams.get(h).is_none());
    assert!(beams.remove(h, &mut world.bodies, &world.colliders).is_none());
    assert_eq!(
        beams.prescribe(h, &world.bodies, |_| BaseMotion::default()).unwrap_err(),
        FlexBodyError::MissingBeam(h)
    );
    let h2 = beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    assert_ne!(h, h2, "a reused slot gets a new generation");
    assert!(beams.get(h).is_none() && beams.get(h2).is_some());
}

/// Adversarial or ordinary `f32`.
fn any_f32(range: std::ops::Range<f32>) -> impl Strategy<Value = f32> {
    // Weighted so that most cases get past attaching (7 frame components).
    prop_oneof![
        1 => Just(f32::NAN),
        1 => Just(f32::INFINITY),
        1 => Just(f32::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(-1.0),
        1 => Just(1e30),
        1 => Just(-1e30),
        40 => range,
    ]
}

/// Adversarial or ordinary `f64`.
fn any_f64(range: std::ops::Range<f64>) -> impl Strategy<Value = f64> {
    // Weighted so that most cases get past attaching (7 frame components).
    prop_oneof![
        1 => Just(f64::NAN),
        1 => Just(f64::INFINITY),
        1 => Just(f64::NEG_INFINITY),
        1 => Just(0.0),
        1 => Just(-1.0),
        1 => Just(1e300),
        1 => Just(1e-300),
        40 => range,
    ]
}

fn finite_after_step(beams: &FlexBodySet, world: &PhysicsWorld, hub: RigidBodyHandle) -> bool {
    let beams_ok = beams.iter().all(|(_, b)| {
        let st = b.beam().state();
        st.q.iter().chain(st.v.iter()).chain(st.a.iter()).all(|x| x.is_finite())
            && b.spin_momentum().is_finite()
            && b.elastic_energy().is_finite()
    });
    // The hook writes the velocities of dynamic hosts only (a kinematic
    // host keeps whatever the user gave it).
    let rb = &world.bodies[hub];
    beams_ok && (!rb.is_dynamic() || rb.angvel().is_finite() && rb.linvel().is_finite())
}

proptest! {
    #![proptest_config(ProptestConfig {
        cases: 256,
        rng_seed: proptest::test_runner::RngSeed::Fixed(4),
        ..ProptestConfig::default()
    })]

    #[test]
    fn random_attach_and_step_parameters_give_typed_errors_or_finite_states(
        t in [any_f32(-10.0..10.0), any_f32(-10.0..10.0), any_f32(-10.0..10.0)],
        r in [any_f32(-1.0..1.0), any_f32(-1.0..1.0), any_f32(-1.0..1.0), any_f32(-1.0..1.0)],
        body_type in 0usize..3,
        density in any_f32(0.1..5000.0),
        spin in any_f32(-20.0..20.0),
        dt in any_f64(1e-4..0.1),
        gravity in [any_f32(-20.0..20.0), any_f32(-20.0..20.0), any_f32(-20.0..20.0)],
        steps in 1usize..4,
    ) {
        let mut world = PhysicsWorld::new();
        let builder = match body_type {
            0 => RigidBodyBuilder::dynamic(),
            1 => RigidBodyBuilder::kinematic_position_based(),
            _ => RigidBodyBuilder::kinematic_velocity_based(),
        };
        let hub = world.insert_body(builder.angvel(Vector::new(0.0, 0.0, spin)));
        world.insert_collider(ColliderBuilder::ball(0.3).density(density), Some(hub));
        let frame = Pose::from_parts(Vector::new(t[0], t[1], t[2]), Rotation::from_xyzw(r[0], r[1], r[2], r[3]));
        let mut beams = FlexBodySet::new();
        match beams.insert(beam(), hub, frame, &mut world.bodies, &world.colliders) {
            Ok(_) => {}
            Err(FlexBodyError::NonFiniteFrame { .. } | FlexBodyError::NonUnitRotation { .. }
                | FlexBodyError::ZeroMassHost { .. }
                | FlexBodyError::InvalidParameter(_) | FlexBodyError::Singular { .. }) => return Ok(()),
            Err(other) => prop_assert!(false, "unexpected insert error {other:?}"),
        }
        let g = Vector::new(gravity[0], gravity[1], gravity[2]);
        for _ in 0..steps {
            // The beams alone, on purpose (bad parameters are the point
            // here, not the lock-step with rapier of `hook_misuse.rs`).
            beams.forget_step_history();
            match beams.step(dt, g, &mut world.bodies) {
                Ok(()) => prop_assert!(
                    finite_after_step(&beams, &world, hub),
                    "a successful step left a non-finite state (dt {dt}, gravity {g:?}, spin {spin})"
                ),
                Err(FlexBodyError::InvalidParameter(_) | FlexBodyError::NoConvergence { .. }
                    | FlexBodyError::Beam(_) | FlexBodyError::Singular { .. }
                    | FlexBodyError::StepTooLong { .. } | FlexBodyError::InertiaNotPhysical { .. }
                    // (a spin about a skew frame's axis now drives the modes as tilt)
                    | FlexBodyError::LargeDeflection { .. }) => break,
                Err(other) => prop_assert!(false, "unexpected step error {other:?}"),
            }
        }
    }
}

/// A new user's pendulum hub: translations locked, one blade (its centre
/// of mass 1 m off the axis). rapier turns the body about its centre of
/// mass, which the locks hold still; the coupled step turns it about the
/// frame's `z`: it blew up in 6 steps with only the hard deflection limit
/// to say so. Now the first step is refused, naming the fix; the same hub
/// with two opposite blades (the README's balanced rotor, inserted one by
/// one) steps, and so does the one blade on a revolute joint.
#[test]
fn locked_translations_with_the_centre_off_the_axis_are_refused_before_the_step() {
    let blade = || FlexBeamBuilder::new(2.0, 5.0, 2000.0).build().unwrap();
    let hub = |world: &mut PhysicsWorld| {
        let b = world.insert_body(
            RigidBodyBuilder::dynamic().lock_translations().enabled_rotations(false, false, true),
        );
        world.insert_collider(ColliderBuilder::ball(0.2).density(1000.0), Some(b));
        b
    };
    let mut world = PhysicsWorld::new();
    let one = hub(&mut world);
    let mut beams = FlexBodySet::new();
    beams.insert(blade(), one, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    let err = beams.step_world(&mut world).unwrap_err();
    let FlexBodyError::LockedOffAxis { body, offset } = err else { panic!("{err:?}") };
    // centre: 10 kg at 1 m against the hub's 33.5 kg at 0
    let hub_mass = 1000.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.008;
    assert_eq!(body, one);
    assert!((offset - 10.0 / (10.0 + hub_mass)).abs() < 1e-5, "{offset}");
    assert!(err.to_string().contains("revolute joint"), "{err}");

    let mut world = PhysicsWorld::new();
    let two = hub(&mut world);
    let mut beams = FlexBodySet::new();
    for angle in [0.0, std::f32::consts::PI] {
        let frame = Pose::from_rotation(Rotation::from_rotation_z(angle));
        beams.insert(blade(), two, frame, &mut world.bodies, &world.colliders).unwrap();
    }
    for _ in 0..10 {
        beams.step_world(&mut world).unwrap();
    }

    let mut world = PhysicsWorld::new();
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let jointed = world.insert_body(RigidBodyBuilder::dynamic());
    world.insert_collider(ColliderBuilder::ball(0.2).density(1000.0), Some(jointed));
    world.insert_impulse_joint(ground, jointed, RevoluteJointBuilder::new(Vector::Z));
    let mut beams = FlexBodySet::new();
    beams.insert(blade(), jointed, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    for _ in 0..10 {
        beams.step_world(&mut world).unwrap();
    }
}
