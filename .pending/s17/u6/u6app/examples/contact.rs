//! U6: a beam with contacts. A kinematic hub (Y-up, 2 rad/s about y) sweeps one 4 m blade with a
//! capsule collider through a 20 kg ball resting on a fixed floor; dt = 1/60, default gravity.
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::contact::{FlexBodyShape, FlexContactSet, FlexContactSettings};
use flexhub_rapier::flex_body::{frame_about, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let rate: f32 = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(2.0);
    let mut world = PhysicsWorld::new();
    let floor = world.insert_body(RigidBodyBuilder::fixed());
    world.insert_collider(ColliderBuilder::cuboid(20.0, 0.25, 20.0).translation(Vector::new(0.0, -0.25, 0.0)), Some(floor));
    let hub = world.insert_body(
        RigidBodyBuilder::kinematic_velocity_based()
            .translation(Vector::new(0.0, 0.3, 0.0))
            .angvel(Vector::new(0.0, rate, 0.0)),
    );
    // ball of radius 0.3 at radius 3 m on +z: the blade (along +x at t = 0, turning +y: x -> -z)
    // reaches it after 3/4 of a turn
    let ball = world.insert_body(RigidBodyBuilder::dynamic().translation(Vector::new(0.0, 0.3, 3.0)));
    world.insert_collider(ColliderBuilder::ball(0.3).mass(20.0), Some(ball));
    let mut bodies = FlexBodySet::new();
    let frame = frame_about(Vector::Y, Vector::X, Vector::ZERO)?;
    let beam = FlexBeamBuilder::new(4.0, 8.0, 2.0e5).hub_radius(0.2).modes(4).build()?;
    let b = bodies.insert(beam, hub, frame, &mut world.bodies, &world.colliders)?;
    let mut contacts = FlexContactSet::new(FlexContactSettings::default())?;
    contacts.insert(&bodies, &world.bodies, b, FlexBodyShape::new(0.05))?;
    println!("t,ball_x,ball_y,ball_z,ball_vx,ball_vz,tip_ip,tip_op,ncontacts,warnings");
    let mut vmax = 0.0_f32;
    for k in 0..360 {
        contacts.step_world(&mut bodies, &mut world)?;
        let v = world.bodies[ball].linvel();
        vmax = vmax.max(v.length());
        let p = world.bodies[ball].translation();
        let [_, ip, op] = bodies[b].beam().tip_deflection();
        if k % 3 == 2 || !contacts.contacts().is_empty() {
            let w: Vec<String> = bodies.warnings().iter().map(|w| w.to_string()).collect();
            println!("{:.4},{:.4},{:.4},{:.4},{:.4},{:.4},{:.5e},{:.5e},{},{}", (k + 1) as f64 / 60.0, p.x, p.y, p.z, v.x, v.z, ip, op, contacts.contacts().len(), w.join("; "));
        }
    }
    println!("# max ball speed {vmax} m/s; blade speed at r = 3 m: {} m/s", 3.0 * rate);
    Ok(())
}
