//! Prescribed hub: a beam hooked to a position-based kinematic body that
//! follows the Kane spin-up `theta(t)` (`SpinProfile::angle`) and is
//! prescribed the same profile's `Omega(t)`: the body follows the angle in
//! f32 (rendering only), its pose checked to f32 round-off of the angle,
//! `4 eps_32 theta`, and the rendered centreline is the beam's deflection
//! rotated by that angle. (That the hooked spin-up reproduces the
//! standalone beam to round-off is checked with the experiment itself, in
//! comparisons' `tests/hook_prescribed.rs`.)
use flexhub_beam::Scene;
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;

fn scene() -> Scene {
    Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml")).unwrap()
}

#[test]
fn kinematic_body_follows_the_prescribed_angle_and_renders_the_deflection() {
    let scene = scene();
    let profile = scene.profile();
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let h = 1.0 / 60.0;
    world.integration_parameters.dt = h as f32;
    let hub = world.insert_body(RigidBodyBuilder::kinematic_position_based());
    let mut beams = FlexBodySet::new();
    let beam = scene.beam_builder().modes(4).build().unwrap();
    let handle = beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    let motion = profile.clone();
    beams.prescribe(handle, &world.bodies, move |t| motion.motion(t)).unwrap();
    let steps = 300;
    for k in 0..steps {
        let theta = profile.angle((k + 1) as f64 * h);
        world.bodies[hub]
            .set_next_kinematic_position(Pose::from_rotation(Rotation::from_rotation_z(theta as f32)));
        beams.step_world(&mut world).unwrap();
    }
    let theta = profile.angle(steps as f64 * h);
    let (axis, angle) = world.bodies[hub].rotation().to_axis_angle();
    let angle = f64::from(angle) * f64::from(axis.z).signum();
    let wrapped = (angle - theta).rem_euclid(std::f64::consts::TAU);
    let err = wrapped.min(std::f64::consts::TAU - wrapped);
    assert!(err <= 4.0 * f64::from(f32::EPSILON) * theta.max(1.0), "pose angle error {err:e}");
    // The rendered tip is the beam's tip deflection rotated by theta.
    let b = &beams[handle];
    let line = b.centreline_local(33).unwrap();
    let [axial, inplane, out] = b.beam().tip_deflection();
    let tip = line.last().unwrap();
    let l = scene.beam.length;
    assert!((tip.y - inplane).abs() <= 1e-12 * l && (tip.z - out).abs() <= 1e-12 * l);
    // The table's foreshortening is exact for the beam's shapes (8-point
    // Gauss per segment on smooth shapes): the tip's is the matrices', to
    // the shapes' own match tolerance (1e-9).
    assert!((tip.x - (l + axial)).abs() <= 1e-9 * axial.abs() + 1e-12 * l, "x {} vs {}", tip.x, l + axial);
    let world_tip = b.centreline(&world.bodies, 33).unwrap()[32];
    let expect = ::nalgebra::Rotation3::from_axis_angle(&::nalgebra::Vector3::z_axis(), theta) * tip.coords;
    let d = (::nalgebra::Vector3::new(world_tip.x as f64, world_tip.y as f64, world_tip.z as f64) - expect)
        .norm();
    assert!(d <= 8.0 * f64::from(f32::EPSILON) * l, "world tip off by {d:e}");
}
