//! U6: what a game developer gets wrong with flexhub-rapier.
use flexhub_beam::{FlexBeamBuilder, Integrator};
use flexhub_rapier::flex_body::{frame_about, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

fn rotor(world: &mut PhysicsWorld, jointed: bool) -> RigidBodyHandle {
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub = world.insert_body(RigidBodyBuilder::dynamic().angvel(Vector::new(0.0, 0.0, 3.0)).gyroscopic_forces_enabled(false));
    world.insert_collider(ColliderBuilder::ball(0.3).density(2000.0), Some(hub));
    if jointed {
        world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Z));
    }
    hub
}
fn beam() -> FlexBeamBuilder {
    FlexBeamBuilder::new(3.0, 3.0, 2.0e4).hub_radius(0.3).modes(4)
}
fn report(what: &str, r: Result<(), Box<dyn std::error::Error>>) {
    match r {
        Ok(()) => println!("{what}: OK (no error)"),
        Err(e) => println!("{what}: ERROR {e}"),
    }
}
fn main() {
    // 1. the game integrator on a jointed dynamic hub
    report("game integrator on jointed hub", (|| {
        let mut w = PhysicsWorld::new();
        let hub = rotor(&mut w, true);
        let mut s = FlexBodySet::new();
        let b = beam().integrator(Integrator::game()).build()?;
        s.insert(b, hub, frame_about(Vector::Z, Vector::X, Vector::ZERO)?, &mut w.bodies, &w.colliders)?;
        for _ in 0..3 { s.step_world(&mut w)?; }
        Ok(())
    })());
    // 2. the game integrator on a free dynamic hub (no joint): docs say accepted
    report("game integrator on free hub", (|| {
        let mut w = PhysicsWorld::new();
        let hub = rotor(&mut w, false);
        let mut s = FlexBodySet::new();
        let b = beam().integrator(Integrator::game()).build()?;
        s.insert(b, hub, frame_about(Vector::Z, Vector::X, Vector::ZERO)?, &mut w.bodies, &w.colliders)?;
        for _ in 0..600 { s.step_world(&mut w)?; }
        let [_, ip, op] = s.iter().next().unwrap().1.beam().tip_deflection();
        println!("   free hub after 10 s: tip ip {ip:.4e} op {op:.4e}, hub at y = {}", w.bodies[hub].translation().y);
        Ok(())
    })());
    // 3. frame z off the joint axis (beam axis y, joint z)
    report("frame off joint axis", (|| {
        let mut w = PhysicsWorld::new();
        let hub = rotor(&mut w, true);
        let mut s = FlexBodySet::new();
        s.insert(beam().build()?, hub, frame_about(Vector::Y, Vector::X, Vector::ZERO)?, &mut w.bodies, &w.colliders)?;
        s.step_world(&mut w)?;
        Ok(())
    })());
    // 4. step twice per frame
    report("beams stepped twice", (|| {
        let mut w = PhysicsWorld::new();
        let hub = rotor(&mut w, true);
        let mut s = FlexBodySet::new();
        s.insert(beam().build()?, hub, frame_about(Vector::Z, Vector::X, Vector::ZERO)?, &mut w.bodies, &w.colliders)?;
        let g = w.gravity;
        s.step(1.0 / 60.0, g, &mut w.bodies)?;
        s.step(1.0 / 60.0, g, &mut w.bodies)?;
        Ok(())
    })());
    // 5. rapier stepped without the beams
    report("rapier stepped alone", (|| {
        let mut w = PhysicsWorld::new();
        let hub = rotor(&mut w, true);
        let mut s = FlexBodySet::new();
        s.insert(beam().build()?, hub, frame_about(Vector::Z, Vector::X, Vector::ZERO)?, &mut w.bodies, &w.colliders)?;
        s.step_world(&mut w)?;
        w.step();
        s.step_world(&mut w)?;
        Ok(())
    })());
    // 6. a beam on a hub without a collider (no mass)
    report("massless dynamic hub", (|| {
        let mut w = PhysicsWorld::new();
        let hub = w.insert_body(RigidBodyBuilder::dynamic());
        let mut s = FlexBodySet::new();
        s.insert(beam().build()?, hub, frame_about(Vector::Z, Vector::X, Vector::ZERO)?, &mut w.bodies, &w.colliders)?;
        s.step_world(&mut w)?;
        Ok(())
    })());
    // 7. energy / momentum accessors on a kinematic host
    report("kinematic host energy", (|| {
        let mut w = PhysicsWorld::new();
        let hub = w.insert_body(RigidBodyBuilder::kinematic_velocity_based().angvel(Vector::new(0.0, 0.0, 3.0)));
        let mut s = FlexBodySet::new();
        s.insert(beam().build()?, hub, frame_about(Vector::Z, Vector::X, Vector::ZERO)?, &mut w.bodies, &w.colliders)?;
        for _ in 0..60 { s.step_world(&mut w)?; }
        println!("   energy {:?} axial_momentum {:?} momentum {:?}", s.energy(hub, &w.bodies), s.axial_momentum(hub, &w.bodies), s.momentum(hub, &w.bodies));
        Ok(())
    })());
    // 8. rapier's 1/60 with a stiff blade (first mode 300 rad/s) on a dynamic hub
    report("stiff blade at 1/60", (|| {
        let mut w = PhysicsWorld::new();
        let hub = rotor(&mut w, true);
        let mut s = FlexBodySet::new();
        let b = FlexBeamBuilder::new(3.0, 3.0, 2.0e6).hub_radius(0.3).modes(4).build()?;
        s.insert(b, hub, frame_about(Vector::Z, Vector::X, Vector::ZERO)?, &mut w.bodies, &w.colliders)?;
        s.step_world(&mut w)?;
        Ok(())
    })());
    // 9. the same stiff blade on a kinematic hub at 1/60: higher modes badly resolved, any warning?
    report("stiff blade on kinematic hub at 1/60", (|| {
        let mut w = PhysicsWorld::new();
        let hub = w.insert_body(RigidBodyBuilder::kinematic_velocity_based().angvel(Vector::new(0.0, 0.0, 3.0)));
        let mut s = FlexBodySet::new();
        let b = FlexBeamBuilder::new(3.0, 3.0, 2.0e6).hub_radius(0.3).modes(4).build()?;
        let h = s.insert(b, hub, frame_about(Vector::Z, Vector::X, Vector::ZERO)?, &mut w.bodies, &w.colliders)?;
        for _ in 0..600 { s.step_world(&mut w)?; }
        let [_, ip, op] = s[h].beam().tip_deflection();
        println!("   after 10 s: tip ip {ip:.4e} op {op:.4e} (static in-plane gravity tip g rhoA l^4/(8 EI) = {:.4e})", 9.81 * 3.0 * 81.0 / (8.0 * 2.0e6));
        Ok(())
    })());
    // 10. set_deflection_limit(0) / NaN
    let mut s = FlexBodySet::new();
    println!("set_deflection_limit(0.0): {:?}; (NaN): {:?}", s.set_deflection_limit(0.0).err().map(|e| e.to_string()), s.set_deflection_limit(f64::NAN).err().map(|e| e.to_string()));
}
