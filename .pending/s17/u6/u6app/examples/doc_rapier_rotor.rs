use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::rapier::prelude::*;
use flexhub_rapier::FlexBodySet;
fn main() -> Result<(), Box<dyn std::error::Error>> {
    
    let mut world = PhysicsWorld::new(); // gravity (0, -9.81, 0), dt = 1/60
    // The hub: a 0.3 m ball of steel-like density, free to spin about y only.
    let hub = world.insert_body(
        RigidBodyBuilder::dynamic()
            .lock_translations()
            .enabled_rotations(false, true, false)
            .angvel(Vector::new(0.0, 2.0, 0.0)) // rad/s
            .gyroscopic_forces_enabled(false), // see the theory page, "Limits"
    );
    world.insert_collider(ColliderBuilder::ball(0.3).density(2000.0), Some(hub));
    // Each blade's base frame: beam along its x, the spin axis its z (here
    // world y, hence the rotation), clamped at the hub radius 0.3 m.
    let up = Rotation::from_rotation_x(-std::f32::consts::FRAC_PI_2);
    let mut bodies = FlexBodySet::new();
    let mut blades = Vec::new();
    for angle in [0.0, std::f32::consts::PI] {
        // 5 m, 10 kg/m, EI = 1e6 N m^2: first frequency 44 rad/s.
        let beam = FlexBeamBuilder::new(5.0, 10.0, 1.0e6).hub_radius(0.3).modes(4).build()?;
        let frame = Pose::from_rotation(up * Rotation::from_rotation_z(angle));
        blades.push(bodies.insert(beam, hub, frame, &mut world.bodies, &world.colliders)?);
    }
    let p0 = bodies.axial_momentum(hub, &world.bodies).unwrap(); // kg m^2/s
    let mut droop = 0.0_f64;
    for _ in 0..600 {
        bodies.step_world(&mut world)?; // the beams' step, then rapier's
        for &blade in &blades {
            let [_, _, out_of_plane] = bodies[blade].beam().tip_deflection(); // m
            assert!(out_of_plane.is_finite());
            droop = droop.max(-out_of_plane);
        }
    }
    // Static droop of the tip, g rhoA l^4 / (8 EI) = 7.7 mm; released from
    // straight, a blade swings to about twice that (the higher modes add a
    // little): bounded well inside 2.5x.
    assert!(droop > 7.7e-3 && droop < 2.5 * 7.7e-3, "tip droop {droop} m");
    // Gravity along the axis has no torque about it: the angular momentum
    // about the axis stays put up to rapier's f32 velocities (sqrt(N) eps_32).
    let p = bodies.axial_momentum(hub, &world.bodies).unwrap();
    assert!(((p - p0) / p0).abs() < 1e-5, "momentum {p0} -> {p}");
    println!("doc example OK");
    Ok(())
}
