//! U6: a Y-up windmill (rotor axis world z, horizontal; gravity -y in the rotor plane),
//! three blades, dt = 1/60, rapier defaults. Mode from argv: "kin" (velocity-based kinematic hub),
//! "dyn" (dynamic hub on a revolute joint to the ground, velocity motor), "free" (dynamic, no motor,
//! starting at the rate), "game" (dyn + game damping).
use flexhub_beam::{FlexBeamBuilder, GAME_DAMPING_RATIO};
use flexhub_rapier::flex_body::{rotor_frames, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let mode = std::env::args().nth(1).unwrap_or_else(|| "kin".into());
    let secs: f64 = std::env::args().nth(2).map(|s| s.parse().unwrap()).unwrap_or(20.0);
    let rate = 3.0_f32; // rad/s about +z
    let mut world = PhysicsWorld::new();
    println!("# mode {mode}: gravity {:?}, dt {}", world.gravity, world.integration_parameters.dt);
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub = match mode.as_str() {
        "kin" => world.insert_body(
            RigidBodyBuilder::kinematic_velocity_based().angvel(Vector::new(0.0, 0.0, rate)),
        ),
        _ => {
            let h = world.insert_body(
                RigidBodyBuilder::dynamic()
                    .angvel(Vector::new(0.0, 0.0, if mode == "free" { rate } else { 0.0 }))
                    .gyroscopic_forces_enabled(false),
            );
            world.insert_collider(ColliderBuilder::ball(0.3).density(2000.0), Some(h));
            let mut j = RevoluteJointBuilder::new(Vector::Z);
            if mode != "free" {
                j = j.motor_velocity(rate, 5.0);
            }
            world.insert_impulse_joint(ground, h, j);
            h
        }
    };
    let mut bodies = FlexBodySet::new();
    let mut blades = Vec::new();
    for frame in rotor_frames(Vector::Z, Vector::Y, Vector::ZERO, 3)? {
        // 3 m, 3 kg/m, EI = 2e4 N m^2: omega_1 = 3.516 sqrt(EI / (rhoA l^4)) = 31.9 rad/s
        let mut b = FlexBeamBuilder::new(3.0, 3.0, 2.0e4).hub_radius(0.3).modes(4);
        if mode == "game" {
            b = b.damping(GAME_DAMPING_RATIO);
        }
        blades.push(bodies.insert(b.build()?, hub, frame, &mut world.bodies, &world.colliders)?);
    }
    let steps = (secs * 60.0).round() as usize;
    let (mut max_ip, mut max_op, mut max_ax) = (0.0_f64, 0.0_f64, 0.0_f64);
    let e0 = bodies.energy(hub, &world.bodies);
    let l0 = bodies.axial_momentum(hub, &world.bodies);
    println!("t,hub_wz,tip0_ip,tip0_op,tip0_ax,axial_momentum,energy,warnings");
    for k in 0..steps {
        bodies.step_world(&mut world)?;
        for &b in &blades {
            let [ax, ip, op] = bodies[b].beam().tip_deflection();
            assert!(ax.is_finite() && ip.is_finite() && op.is_finite());
            max_ip = max_ip.max(ip.abs());
            max_op = max_op.max(op.abs());
            max_ax = max_ax.max(ax.abs());
        }
        if k % 6 == 5 {
            let [ax, ip, op] = bodies[blades[0]].beam().tip_deflection();
            let w: Vec<String> = bodies.warnings().iter().map(|w| w.to_string()).collect();
            println!(
                "{:.4},{:.6},{:.6e},{:.6e},{:.6e},{:?},{:?},{}",
                (k + 1) as f64 / 60.0,
                world.bodies[hub].angvel().z,
                ip,
                op,
                ax,
                bodies.axial_momentum(hub, &world.bodies),
                bodies.energy(hub, &world.bodies),
                w.join("; ")
            );
        }
    }
    println!("# max |tip| inplane {max_ip:.5e} outofplane {max_op:.5e} axial {max_ax:.5e}; E0 {e0:?} L0 {l0:?}");
    Ok(())
}
