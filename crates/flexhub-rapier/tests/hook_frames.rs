//! Attachment frames from an axis (`frame_about`, `rotor_frames`), the
//! kinematic host that keeps turning about its own origin once a beam is
//! attached, and a host whose body type changes under its beams.
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{frame_about, rotor_frames, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;
use flexhub_rapier::FlexBodyError;

/// f32 frames are exact to a few rounding errors of their unit vectors.
const TOL: f32 = 1e-6;

#[test]
fn frames_about_any_axis_are_orthonormal_and_point_the_beam_radially() {
    // Z-up: the identity; Y-up: z onto y with the beam along x; a skew axis.
    let z_up = frame_about(Vector::Z, Vector::X, Vector::ZERO).unwrap();
    assert!((z_up.rotation.dot(Rotation::IDENTITY).abs() - 1.0).abs() < TOL, "{z_up:?}");
    for (axis, radial) in [
        (Vector::Y, Vector::X),
        (Vector::Y, Vector::new(1.0, 5.0, 1.0)),
        (Vector::new(1.0, 2.0, -0.5), Vector::new(0.0, 0.3, 1.0)),
    ] {
        let origin = Vector::new(0.5, -1.0, 2.0);
        let f = frame_about(axis, radial, origin).unwrap();
        let (x, y, z) = (f.rotation * Vector::X, f.rotation * Vector::Y, f.rotation * Vector::Z);
        let normal = radial - axis.normalize() * radial.dot(axis.normalize());
        assert!((z - axis.normalize()).length() < TOL, "z {z:?} for axis {axis:?}");
        assert!((x - normal.normalize()).length() < TOL, "x {x:?} for radial {radial:?}");
        assert!((x.cross(y) - z).length() < TOL && x.dot(y).abs() < TOL, "right-handed");
        assert_eq!(f.translation, origin);
    }
    let blades = rotor_frames(Vector::Y, Vector::X, Vector::ZERO, 3).unwrap();
    for (k, f) in blades.iter().enumerate() {
        let angle = 2.0 * std::f32::consts::PI * k as f32 / 3.0;
        // A turn by `angle` about +y takes +x to (cos, 0, -sin).
        let expected = Vector::new(angle.cos(), 0.0, -angle.sin());
        assert!((f.rotation * Vector::X - expected).length() < 4.0 * TOL, "blade {k}");
        assert!((f.rotation * Vector::Z - Vector::Y).length() < TOL, "blade {k} axis");
    }
}

#[test]
fn degenerate_axes_are_typed_errors() {
    let bad = [
        (Vector::ZERO, Vector::X),
        (Vector::new(f32::NAN, 0.0, 1.0), Vector::X),
        (Vector::Z, Vector::ZERO),
        (Vector::Z, Vector::new(0.0, 0.0, -3.0)),
        (Vector::Z, Vector::new(0.0, f32::INFINITY, 1.0)),
    ];
    for (axis, radial) in bad {
        let err = frame_about(axis, radial, Vector::ZERO).unwrap_err();
        assert!(matches!(err, FlexBodyError::DegenerateFrame { .. }), "{axis:?} {radial:?}: {err:?}");
    }
    let err = frame_about(Vector::Z, Vector::X, Vector::new(0.0, f32::NAN, 0.0)).unwrap_err();
    assert!(matches!(err, FlexBodyError::NonFiniteFrame { name: "origin.y", .. }), "{err:?}");
    let err = rotor_frames(Vector::Z, Vector::X, Vector::ZERO, 0).unwrap_err();
    assert!(matches!(err, FlexBodyError::InvalidCount { name: "blades", .. }), "{err:?}");
}

/// A velocity-based kinematic hub (a ball at the origin) spinning at
/// 2 rad/s about y with one 5 m blade: rapier turns it about its centre
/// of mass, which must stay the hub's own (the origin), so the hub and
/// the blade's root stay on the axis. Folding the blade's 10 kg into the
/// hub would put the centre of mass about 1.3 m out along the blade and
/// the hub would circle it. Gravity on.
#[test]
fn a_beam_does_not_move_the_point_a_kinematic_hub_turns_about() {
    let mut world = PhysicsWorld::new();
    let hub =
        world.insert_body(RigidBodyBuilder::kinematic_velocity_based().angvel(Vector::new(0.0, 2.0, 0.0)));
    world.insert_collider(ColliderBuilder::ball(0.3).density(100.0), Some(hub));
    let com_before = world.bodies[hub].center_of_mass();
    let mut beams = FlexBodySet::new();
    let beam = FlexBeamBuilder::new(5.0, 2.0, 4.0e4).modes(3).build().unwrap();
    let frame = frame_about(Vector::Y, Vector::X, Vector::ZERO).unwrap();
    let blade = beams.insert(beam, hub, frame, &mut world.bodies, &world.colliders).unwrap();
    assert_eq!(world.bodies[hub].center_of_mass(), com_before);
    for _ in 0..120 {
        beams.step_world(&mut world).unwrap();
        let root = beams[blade].base_pose(&world.bodies).unwrap().translation.vector;
        assert!(root.norm() < 1e-5, "blade root left the axis: {root:?}");
        assert!(world.bodies[hub].translation().length() < 1e-5);
    }
    // It did turn: 2 rad/s for 2 s.
    let x = world.bodies[hub].rotation() * Vector::X;
    let angle = (-x.z).atan2(x.x);
    assert!((angle - (4.0 - 2.0 * std::f32::consts::PI)).abs() < 1e-3, "turned {angle} rad");
}

#[test]
fn changing_the_host_type_under_its_beams_is_refused() {
    let mut world = PhysicsWorld::new();
    let hub = world.insert_body(RigidBodyBuilder::dynamic().can_sleep(false));
    world.insert_collider(ColliderBuilder::ball(0.3).density(1000.0), Some(hub));
    let mut beams = FlexBodySet::new();
    let beam = FlexBeamBuilder::new(2.0, 1.0, 1.0e4).modes(2).build().unwrap();
    let handle = beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    beams.step_world(&mut world).unwrap();
    world.bodies[hub].set_body_type(RigidBodyType::KinematicVelocityBased, true);
    let err = beams.step_world(&mut world).unwrap_err();
    assert_eq!(
        err,
        FlexBodyError::HostTypeChanged {
            body: hub,
            was: RigidBodyType::Dynamic,
            now: RigidBodyType::KinematicVelocityBased
        }
    );
    // Re-attached after the change, the beam steps on its kinematic host.
    let beam = beams.remove(handle, &mut world.bodies, &world.colliders).unwrap();
    beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    beams.forget_step_history();
    beams.step_world(&mut world).unwrap();
}
