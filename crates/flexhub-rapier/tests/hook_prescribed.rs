//! Prescribed hub: a beam hooked to a position-based kinematic body that
//! follows the Kane spin-up `theta(t)` reproduces the standalone beam model
//! (`flexhub_beam::spinup`, same `Omega(t)`) to round-off.
//!
//! With a prescribed motion function the hook feeds the beam exactly the
//! `Omega(t)` samples the standalone driver uses, so both runs perform the
//! same f64 operations: the tolerance is a few ulps of the largest tip
//! deflection, `4 eps_64 max|tip|` per row. The rapier body follows the
//! same angle in f32 (rendering only); its pose is checked to f32
//! round-off of the angle, `4 eps_32 theta`.
use flexhub_beam::{spinup, Model, Scene};
use flexhub_rapier::flex_body::{hook_spinup, spinup_angle, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

fn scene() -> Scene {
    Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml")).unwrap()
}

#[test]
fn hooked_spinup_matches_standalone_beam() {
    let scene = scene();
    for (model, modes) in [(Model::Stiffened, 4), (Model::Linear, 2)] {
        let t_end = 3.0;
        let reference = spinup(&scene, model, 0.005, t_end, modes).unwrap();
        let hooked = hook_spinup(&scene, model, 0.005, t_end, modes).unwrap();
        assert_eq!(reference.len(), hooked.len());
        let peak = reference.iter().fold(0.0_f64, |m, r| m.max(r.tip_inplane.abs()));
        let tol = 4.0 * f64::EPSILON * peak;
        let mut worst = 0.0_f64;
        for (a, b) in reference.iter().zip(&hooked) {
            assert_eq!(a.t, b.t);
            worst = worst.max((a.tip_inplane - b.tip_inplane).abs()).max((a.tip_axial - b.tip_axial).abs());
        }
        println!("{model:?}: max |hook - standalone| = {worst:.2e} (tol {tol:.2e}, peak tip {peak:.3e} m)");
        assert!(worst <= tol, "{model:?}: {worst:e} > {tol:e}");
    }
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
    beams.prescribe(handle, &world.bodies, move |t| profile.motion(t)).unwrap();
    let steps = 300;
    for k in 0..steps {
        let theta = spinup_angle(&profile, (k + 1) as f64 * h);
        world.bodies[hub]
            .set_next_kinematic_position(Pose::from_rotation(Rotation::from_rotation_z(theta as f32)));
        beams.step_world(&mut world).unwrap();
    }
    let theta = spinup_angle(&profile, steps as f64 * h);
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
