//! A spinning two-blade rotor: a dynamic hub on a revolute joint, spun up
//! by a torque-limited velocity motor for 8 s, then released to spin freely; both blades
//! are the Kane beam of `models/kane.toml` hooked to the hub. Prints the
//! hub rate, the blade tip deflections, the rotor's angular momentum
//! about the axis (constant once the motor is off) and the hook's
//! warnings (a program should read them after every step: a beam outside
//! its small-deflection range, a motor the coupled step cannot fold in).
//!
//! `cargo run -p flexhub-rapier --example hook_rotor`
use flexhub_beam::Scene;
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml"))?;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub =
        world.insert_body(RigidBodyBuilder::dynamic().gyroscopic_forces_enabled(false).can_sleep(false));
    world.insert_collider(ColliderBuilder::cylinder(0.2, 0.5).density(500.0), Some(hub));
    // Torque-limited velocity motor, folded into the coupled step (its
    // joint goes to a fixed body): the bound sets the spin-up's pace. A
    // stronger bound (1.7e3 N m) whips the light hub ahead of its 10 m
    // blades, which then lag by 29 % of their length: past the model's
    // small-deflection range, as the warnings say.
    let axis = RevoluteJointBuilder::new(Vector::Z)
        .motor_velocity(scene.spinup.omega_s as f32, 1.0e4)
        .motor_max_force(4.0e2);
    let joint = world.insert_impulse_joint(ground, hub, axis);

    let mut beams = FlexBodySet::new();
    let mut blades = Vec::new();
    for angle in [0.0, std::f32::consts::PI] {
        let beam = scene.beam_builder().modes(4).build()?;
        let frame = Pose::from_rotation(Rotation::from_rotation_z(angle));
        blades.push(beams.insert(beam, hub, frame, &mut world.bodies, &world.colliders)?);
    }

    let steps_per_s = 60;
    let mut warned = 0;
    for k in 1..=12 * steps_per_s {
        if k == 8 * steps_per_s {
            // Motor off: the rotor spins freely from here on.
            world.impulse_joints.get_mut(joint, true).unwrap().data.set_motor_max_force(JointAxis::AngX, 0.0);
        }
        beams.step_world(&mut world)?;
        for w in beams.warnings() {
            warned += 1;
            if warned <= 3 {
                println!("t = {:4.2} s  warning: {w}", k as f32 / steps_per_s as f32);
            }
        }
        if k % 60 == 0 {
            let rate = world.bodies[hub].angvel().z;
            let tips: Vec<String> =
                blades.iter().map(|&b| format!("{:+.4}", beams[b].beam().tip_deflection()[1])).collect();
            let p = beams.axial_momentum(hub, &world.bodies).unwrap();
            let tip = beams[blades[0]].centreline(&world.bodies, 2)?[1];
            println!(
                "t = {:4.1} s  Omega = {rate:6.3} rad/s  tip v = {} m  P = {p:10.3} kg m^2/s  tip at ({:+.2}, {:+.2})",
                k as f32 / steps_per_s as f32,
                tips.join(", "),
                tip.x,
                tip.y
            );
        }
    }
    println!("{warned} warnings in all");
    Ok(())
}
