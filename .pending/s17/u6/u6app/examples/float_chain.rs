//! U6: a free-floating two-link chain (no joint to the ground), zero gravity, spinning rigidly at
//! 1 rad/s about y; elbow revolute (axis y), no motors; beam on link 2 (1.5 m, 2 kg/m, EI 2000).
//! argv[1] = link-2 mass (default 40), argv[2] = dt (default 1/60). Nothing external acts: the
//! linear momentum must stay (0, 0, pz0).
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{frame_about, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let m2: f32 = std::env::args().nth(1).map(|s| s.parse().unwrap()).unwrap_or(40.0);
    let dt: f32 = std::env::args().nth(2).map(|s| s.parse().unwrap()).unwrap_or(1.0 / 60.0);
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = dt;
    let w = Vector::new(0.0, 1.0, 0.0);
    let l1 = world.insert_body(RigidBodyBuilder::dynamic().translation(Vector::new(0.5, 0.0, 0.0)).angvel(w).linvel(Vector::new(0.0, 0.0, -0.5)).gyroscopic_forces_enabled(false));
    world.insert_collider(ColliderBuilder::cuboid(0.5, 0.05, 0.05).mass(6.0), Some(l1));
    let l2 = world.insert_body(RigidBodyBuilder::dynamic().translation(Vector::new(1.15, 0.0, 0.0)).angvel(w).linvel(Vector::new(0.0, 0.0, -1.15)).gyroscopic_forces_enabled(false));
    world.insert_collider(ColliderBuilder::cuboid(0.15, 0.1, 0.1).mass(m2), Some(l2));
    let elbow = RevoluteJointBuilder::new(Vector::Y)
        .local_anchor1(Vector::new(0.5, 0.0, 0.0))
        .local_anchor2(Vector::new(-0.15, 0.0, 0.0))
        .contacts_enabled(false);
    world.insert_impulse_joint(l1, l2, elbow);
    let mut bodies = FlexBodySet::new();
    let frame = frame_about(Vector::Y, Vector::X, Vector::new(-0.15, 0.0, 0.0))?;
    let beam = FlexBeamBuilder::new(1.5, 2.0, 2000.0).hub_radius(0.3).modes(3).build()?;
    let b = bodies.insert(beam, l2, frame, &mut world.bodies, &world.colliders)?;
    let p = |world: &PhysicsWorld, bodies: &FlexBodySet| {
        let (p2, _) = bodies.momentum(l2, &world.bodies).unwrap();
        let r1 = &world.bodies[l1];
        let p1 = r1.linvel() * r1.mass();
        (p2[0] + p1.x as f64, p2[2] + p1.z as f64)
    };
    println!("# m2 = {m2} kg, dt = {dt}: start P = {:?}", p(&world, &bodies));
    let steps = (10.0 / dt).round() as usize;
    for k in 0..steps {
        if let Err(e) = bodies.step_world(&mut world) {
            println!("# t = {:.3}: error: {e}", k as f32 * dt);
            return Ok(());
        }
        if (k + 1) % ((0.5 / dt).round() as usize) == 0 {
            let [_, ip, op] = bodies[b].beam().tip_deflection();
            println!("t {:.2} P(x,z) {:?} l2.wy {:.5} tip_ip {ip:.3e} tip_op {op:.3e} warnings {}", (k + 1) as f32 * dt, p(&world, &bodies), world.bodies[l2].angvel().y, bodies.warnings().len());
        }
    }
    Ok(())
}
