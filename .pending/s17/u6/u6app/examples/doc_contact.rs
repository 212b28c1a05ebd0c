use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::contact::{FlexBodyShape, FlexContactSet, FlexContactSettings};
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;
fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut world = PhysicsWorld::new(); // gravity -9.81 along y, the beam's in-plane axis
    let wall = world.insert_body(RigidBodyBuilder::fixed());
    let cube = world.insert_body(RigidBodyBuilder::dynamic().translation(Vector::new(4.0, 0.6, 0.0)));
    world.insert_collider(ColliderBuilder::cuboid(0.25, 0.25, 0.25).density(100.0), Some(cube));
    let mut bodies = FlexBodySet::new();
    let beam = FlexBeamBuilder::new(5.0, 10.0, 5.0e4).modes(3).build()?; // 5 m along x
    let beam = bodies.insert(beam, wall, Pose::IDENTITY, &mut world.bodies, &world.colliders)?;
    let mut contacts = FlexContactSet::new(FlexContactSettings::default())?;
    contacts.insert(&bodies, &world.bodies, beam, FlexBodyShape::new(0.05))?;
    let mut touched = false;
    for _ in 0..120 {
        contacts.step_world(&mut bodies, &mut world)?; // contact loads, then the beams, then rapier
        touched |= !contacts.contacts().is_empty();
    }
    assert!(touched && world.bodies[cube].translation().y > -1.0); // (free fall: -19 m)
    let ray = Ray::new(Vector::new(4.8, 2.0, 0.0), Vector::new(0.0, -1.0, 0.0));
    let hit = contacts.cast_ray(&ray, 10.0, true).expect("the beam is under the ray");
    assert!(hit.location.xi > 0.9 && hit.location.point.y < 0.05); // near the tip, below the straight beam's top
    println!("doc example OK");
    Ok(())
}
