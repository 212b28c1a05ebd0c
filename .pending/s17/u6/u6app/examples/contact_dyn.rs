//! U6: contact on a dynamic hub: a jointed hub (axis y, 2 rad/s, no motor, J_hub ~ 8 kg m^2)
//! sweeps a 4 m blade (capsule collider) through a 20 kg ball on a fixed floor; dt = 1/60.
//! Checks: the hub + blade lose the angular momentum about y the ball gains (the floor's friction
//! acts on the ball only along the floor, its torque about the y axis through the origin is what
//! is left).
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::contact::{FlexBodyShape, FlexContactSet, FlexContactSettings};
use flexhub_rapier::flex_body::{frame_about, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mut world = PhysicsWorld::new();
    let floor = world.insert_body(RigidBodyBuilder::fixed());
    world.insert_collider(ColliderBuilder::cuboid(20.0, 0.25, 20.0).translation(Vector::new(0.0, -0.25, 0.0)).friction(0.0), Some(floor));
    let hub = world.insert_body(RigidBodyBuilder::dynamic().translation(Vector::new(0.0, 0.3, 0.0)).angvel(Vector::new(0.0, 2.0, 0.0)).gyroscopic_forces_enabled(false));
    world.insert_collider(ColliderBuilder::ball(0.15).density(2000.0).sensor(true), Some(hub));
    world.insert_impulse_joint(floor, hub, RevoluteJointBuilder::new(Vector::Y).local_anchor1(Vector::new(0.0, 0.3, 0.0)).contacts_enabled(false));
    let ball = world.insert_body(RigidBodyBuilder::dynamic().translation(Vector::new(0.0, 0.3, 3.0)));
    world.insert_collider(ColliderBuilder::ball(0.3).mass(20.0).friction(0.0), Some(ball));
    let mut bodies = FlexBodySet::new();
    let frame = frame_about(Vector::Y, Vector::X, Vector::ZERO)?;
    let beam = FlexBeamBuilder::new(4.0, 8.0, 2.0e5).hub_radius(0.2).modes(4).build()?;
    let b = bodies.insert(beam, hub, frame, &mut world.bodies, &world.colliders)?;
    let mut contacts = FlexContactSet::new(FlexContactSettings::default())?;
    contacts.insert(&bodies, &world.bodies, b, FlexBodyShape::new(0.05))?;
    let lball = |w: &PhysicsWorld| {
        let r = &w.bodies[ball];
        let p = r.translation(); let v = r.linvel() * r.mass();
        (p.z * v.x - p.x * v.z) as f64 + (r.angvel().y as f64) * 0.4 * 20.0 * 0.09
    };
    let l0 = bodies.axial_momentum(hub, &world.bodies).unwrap() + lball(&world);
    let e0 = bodies.energy(hub, &world.bodies).unwrap();
    println!("# start: L_total {l0:.4}, E_rotor {e0:.3}");
    for k in 0..240 {
        if let Err(e) = contacts.step_world(&mut bodies, &mut world) { println!("# error at step {k}: {e}"); return Ok(()); }
        if k % 12 == 11 || (!contacts.contacts().is_empty() && k % 2 == 0) {
            let lh = bodies.axial_momentum(hub, &world.bodies).unwrap();
            let lb = lball(&world);
            let v = world.bodies[ball].linvel();
            let eb = 0.5 * 20.0 * v.length_squared() as f64;
            let [_, ip, _] = bodies[b].beam().tip_deflection();
            println!("t {:.3} L_rotor {lh:.4} L_ball {lb:.4} sum {:.4} E_rotor {:.3} E_ball {eb:.3} sumE {:.3} hub_wy {:.4} tip_ip {ip:.4e} contacts {} warn {}", (k + 1) as f64 / 60.0, lh + lb, bodies.energy(hub, &world.bodies).unwrap(), bodies.energy(hub, &world.bodies).unwrap() + eb, world.bodies[hub].angvel().y, contacts.contacts().len(), bodies.warnings().len());
        }
    }
    Ok(())
}
