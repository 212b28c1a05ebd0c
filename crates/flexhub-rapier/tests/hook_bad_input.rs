//! Bad input to the hook is a typed error, never a panic or a silently
//! wrong scene: attaching to a missing body, non-finite or degenerate
//! frames, a dynamic host without mass, mass-only additional mass, beams
//! with different spin axes on one dynamic host, prescribing the motion
//! of a dynamic host, bad step sizes, hosts removed behind the set's back,
//! and stale beam handles.
use flexhub_beam::{BaseMotion, FlexBeam, FlexBeamBuilder};
use flexhub_rapier::hook::{FlexBeamSet, HookError};
use flexhub_rapier::rapier::prelude::*;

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
    let mut beams = FlexBeamSet::new();
    let err = beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap_err();
    assert_eq!(err, HookError::MissingBody { body: hub });
    assert!(beams.is_empty());
}

#[test]
fn non_finite_or_degenerate_frames_are_errors() {
    let (mut world, hub) = world_with_hub();
    let mut beams = FlexBeamSet::new();
    let bad = [
        (Pose::from_translation(Vector::new(f32::NAN, 0.0, 0.0)), "translation.x"),
        (Pose::from_translation(Vector::new(0.0, 0.0, f32::INFINITY)), "translation.z"),
        (Pose::from_parts(Vector::ZERO, Rotation::from_xyzw(0.0, f32::NAN, 0.0, 1.0)), "rotation.y"),
        (Pose::from_parts(Vector::ZERO, Rotation::from_xyzw(0.0, 0.0, 0.0, 0.0)), "rotation.norm"),
    ];
    for (frame, field) in bad {
        match beams.insert(beam(), hub, frame, &mut world.bodies, &world.colliders) {
            Err(HookError::NonFiniteFrame { name, .. }) => assert_eq!(name, field),
            other => panic!("{field}: expected NonFiniteFrame, got {other:?}"),
        }
    }
    assert!(beams.is_empty());
}

#[test]
fn zero_mass_dynamic_host_is_an_error_but_a_massless_kinematic_host_is_fine() {
    let mut world = PhysicsWorld::new();
    let free = world.insert_body(RigidBodyBuilder::dynamic());
    let driven = world.insert_body(RigidBodyBuilder::kinematic_position_based());
    let mut beams = FlexBeamSet::new();
    let err = beams.insert(beam(), free, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap_err();
    assert!(matches!(err, HookError::ZeroMassHost { body, mass } if body == free && mass == 0.0), "{err:?}");
    assert!(beams.insert(beam(), driven, Pose::IDENTITY, &mut world.bodies, &world.colliders).is_ok());
    // Mass-only additional mass cannot be combined with the folded beam.
    let heavy = world.insert_body(RigidBodyBuilder::dynamic().additional_mass(5.0));
    let err = beams.insert(beam(), heavy, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap_err();
    assert_eq!(err, HookError::AdditionalMassOnly { body: heavy });
}

#[test]
fn beams_on_a_dynamic_host_must_share_the_spin_axis() {
    let (mut world, hub) = world_with_hub();
    let mut beams = FlexBeamSet::new();
    beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    // Anti-parallel z is fine (the sign is tracked), a tilted one is not.
    let flipped = Pose::from_rotation(Rotation::from_rotation_x(std::f32::consts::PI));
    beams.insert(beam(), hub, flipped, &mut world.bodies, &world.colliders).unwrap();
    let tilted = Pose::from_rotation(Rotation::from_rotation_x(0.3));
    let err = beams.insert(beam(), hub, tilted, &mut world.bodies, &world.colliders).unwrap_err();
    assert!(matches!(err, HookError::NonParallelAxes { body, .. } if body == hub), "{err:?}");
    assert_eq!(beams.len(), 2);
}

#[test]
fn prescribing_a_dynamic_host_and_bad_steps_are_errors() {
    let (mut world, hub) = world_with_hub();
    let mut beams = FlexBeamSet::new();
    let h = beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    let err = beams.prescribe(h, &world.bodies, |_| BaseMotion::default()).unwrap_err();
    assert_eq!(err, HookError::PrescribedOnDynamic(h));
    for dt in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let err = beams.step(dt, world.gravity, &mut world.bodies).unwrap_err();
        assert!(matches!(err, HookError::InvalidParameter { name: "dt", .. }), "{err:?}");
    }
    let err = beams.step(1.0 / 60.0, Vector::new(0.0, f32::NAN, 0.0), &mut world.bodies).unwrap_err();
    assert!(matches!(err, HookError::InvalidParameter { name: "gravity", .. }), "{err:?}");
    // The host removed from rapier behind the set's back.
    world.remove_body(hub);
    let err = beams.step(1.0 / 60.0, world.gravity, &mut world.bodies).unwrap_err();
    assert_eq!(err, HookError::MissingBody { body: hub });
}

#[test]
fn stale_handles_are_rejected_and_removal_restores_the_host() {
    let (mut world, hub) = world_with_hub();
    world.bodies[hub].recompute_mass_properties_from_colliders(&world.colliders);
    let own_mass = world.bodies[hub].mass();
    let mut beams = FlexBeamSet::new();
    let h = beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    assert!((world.bodies[hub].mass() - own_mass - 2.0).abs() <= 1e-3 * own_mass, "beam mass folded in");
    assert!(beams.remove(h, &mut world.bodies, &world.colliders).is_some());
    assert!((world.bodies[hub].mass() - own_mass).abs() <= 1e-5 * own_mass, "host mass restored");
    assert!(beams.get(h).is_none());
    assert!(beams.remove(h, &mut world.bodies, &world.colliders).is_none());
    assert_eq!(
        beams.prescribe(h, &world.bodies, |_| BaseMotion::default()).unwrap_err(),
        HookError::MissingBeam(h)
    );
    let h2 = beams.insert(beam(), hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    assert_ne!(h, h2, "a reused slot gets a new generation");
    assert!(beams.get(h).is_none() && beams.get(h2).is_some());
}
