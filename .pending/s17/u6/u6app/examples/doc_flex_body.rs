use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut world = PhysicsWorld::new(); // gravity -9.81 along y, dt = 1/60
    let hub = world.insert_body(RigidBodyBuilder::kinematic_position_based());
    let mut bodies = FlexBodySet::new();
    let beam = FlexBeamBuilder::new(5.0, 2.0, 4.0e4).modes(3).build()?;
    // The beam's base z (its spin axis) along world y, its length along x.
    let frame = Pose::from_rotation(Rotation::from_rotation_x(-std::f32::consts::FRAC_PI_2));
    let blade = bodies.insert(beam, hub, frame, &mut world.bodies, &world.colliders)?;
    let mut angle = 0.0;
    for k in 1..=60 {
        angle += 2.0 * (k as f32 / 60.0) / 60.0; // rate up to 2 rad/s about y, times dt
        world.bodies[hub].set_next_kinematic_rotation(Rotation::from_rotation_y(angle));
        bodies.step_world(&mut world)?; // = bodies.step(dt, gravity, &mut world.bodies) + world.step()
    }
    let [_, lag, droop] = bodies[blade].beam().tip_deflection();
    assert!(lag < 0.0 && droop < 0.0); // behind the hub, and down under gravity
    println!("doc example OK");
    Ok(())
}
