//! U6: a robot arm, Y-up, default gravity, dt = 1/60: shoulder (ground - link1, axis y, velocity
//! motor), elbow (link1 - link2, axis y, position motor), a flexible beam on link 2.
//! argv[1] = link-2 mass [kg] (default 40), argv[2] = seconds (default 5).
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{frame_about, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let m2: f32 = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(40.0);
    let secs: f64 = std::env::args().nth(2).map(|s| s.parse().unwrap()).unwrap_or(5.0);
    let mut world = PhysicsWorld::new();
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    // link 1: 1 m along x, centre at x = 0.5
    let l1 = world.insert_body(
        RigidBodyBuilder::dynamic().translation(Vector::new(0.5, 0.0, 0.0)).gyroscopic_forces_enabled(false),
    );
    world.insert_collider(ColliderBuilder::cuboid(0.5, 0.05, 0.05).mass(6.0), Some(l1));
    // link 2: 0.3 m, centre at x = 1.15
    let l2 = world.insert_body(
        RigidBodyBuilder::dynamic().translation(Vector::new(1.15, 0.0, 0.0)).gyroscopic_forces_enabled(false),
    );
    world.insert_collider(ColliderBuilder::cuboid(0.15, 0.1, 0.1).mass(m2), Some(l2));
    let shoulder = RevoluteJointBuilder::new(Vector::Y)
        .local_anchor1(Vector::ZERO)
        .local_anchor2(Vector::new(-0.5, 0.0, 0.0))
        .contacts_enabled(false)
        .motor_velocity(1.0, 20.0);
    world.insert_impulse_joint(ground, l1, shoulder);
    let elbow = RevoluteJointBuilder::new(Vector::Y)
        .local_anchor1(Vector::new(0.5, 0.0, 0.0))
        .local_anchor2(Vector::new(-0.15, 0.0, 0.0))
        .contacts_enabled(false)
        .motor_position(0.5, 100.0, 20.0);
    world.insert_impulse_joint(l1, l2, elbow);
    let mut bodies = FlexBodySet::new();
    // beam clamped 0.3 m from the elbow (hub_radius), frame origin on the elbow axis
    let frame = frame_about(Vector::Y, Vector::X, Vector::new(-0.15, 0.0, 0.0))?;
    let beam = FlexBeamBuilder::new(1.5, 2.0, 2000.0).hub_radius(0.3).modes(3).damping(0.02).build()?;
    let b = bodies.insert(beam, l2, frame, &mut world.bodies, &world.colliders)?;
    println!("t,l1_wy,l2_wy,tip_ip,tip_op,energy,warnings");
    let steps = (secs * 60.0).round() as usize;
    for k in 0..steps {
        if let Err(e) = bodies.step_world(&mut world) {
            println!("# step {k} (t = {:.4}): error: {e}", k as f64 / 60.0);
            println!("# debug: {e:?}");
            return Ok(());
        }
        let [_, ip, op] = bodies[b].beam().tip_deflection();
        if k % 6 == 5 || !bodies.warnings().is_empty() {
            let w: Vec<String> = bodies.warnings().iter().map(|w| w.to_string()).collect();
            println!(
                "{:.4},{:.5},{:.5},{:.5e},{:.5e},{:?},{}",
                (k + 1) as f64 / 60.0,
                world.bodies[l1].angvel().y,
                world.bodies[l2].angvel().y,
                ip,
                op,
                bodies.energy(l2, &world.bodies),
                w.join("; ")
            );
        }
    }
    Ok(())
}
