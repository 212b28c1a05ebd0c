//! A robot-arm-like scene: a link on a revolute joint whose position
//! motor swings it through +-60 degrees, with the Kane beam of
//! `models/kane.toml` (scaled to a 2 m, 4-mode arm tip) hooked to the
//! link's end, under gravity. Prints the joint angle, the beam's tip
//! deflection and the world tip position from the renderer's centreline.
//!
//! `cargo run -p flexhub-rapier --example hook_arm`
use flexhub_beam::Scene;
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml"))?;
    // The scene's beam scaled to 1/5 of its length (EI by 1/25: a stiff
    // arm tip), clamped at the end of the 1 m link: hub radius R = 1 m.
    let scale = 0.2;
    let b = scene.beam;
    let builder = flexhub_beam::FlexBeamBuilder::new(b.length * scale, b.rho_a, b.ei * scale.powi(2))
        .hub_radius(1.0)
        .modes(4);

    // A position servo (rapier's default, acceleration-based motor model:
    // stiffness in 1/s^2, damping in 1/s). Its joint goes to a fixed base,
    // so `step_world` folds it into the coupled step, implicitly: stiffer
    // servos (4e4, undamped) are bounded too (theory page of
    // `flexhub_rapier::flex_body`, "Joint motors", M4-M7).
    let stiff: Real = 2.0e3;
    let damp: Real = 4.0e2;
    let mut world = PhysicsWorld::new(); // gravity -9.81 y: the arm swings in the vertical x-y plane
    let motor = RevoluteJointBuilder::new(Vector::Z).motor_position(0.0, stiff, damp);
    // A 1 m link (a cuboid, 800 kg/m^3, centred 0.5 m out along x) on the
    // motor's revolute joint to a fixed base at the origin.
    let base = world.insert_body(RigidBodyBuilder::fixed());
    let link =
        world.insert_body(RigidBodyBuilder::dynamic().gyroscopic_forces_enabled(false).can_sleep(false));
    world.insert_collider(
        ColliderBuilder::cuboid(0.5, 0.08, 0.08).translation(Vector::new(0.5, 0.0, 0.0)).density(800.0),
        Some(link),
    );
    let joint = world.insert_impulse_joint(base, link, motor);

    let mut beams = FlexBodySet::new();
    // The base frame sits on the joint axis (base z = joint axis); the clamp
    // offset along the link is the beam's hub radius.
    let frame = Pose::IDENTITY;
    let arm = beams.insert(builder.build()?, link, frame, &mut world.bodies, &world.colliders)?;

    for k in 1..=600 {
        let t = k as Real / 60.0;
        let target = Real::to_radians(60.0) * (0.8 * t).sin();
        world.impulse_joints.get_mut(joint, true).unwrap().data.set_motor_position(
            JointAxis::AngX,
            target,
            stiff,
            damp,
        );
        beams.step_world(&mut world)?;
        if k % 60 == 0 {
            let angle = world.bodies[link].rotation().to_scaled_axis().z;
            let [_, v, _] = beams[arm].beam().tip_deflection();
            let tip = *beams[arm].centreline(&world.bodies, 16)?.last().unwrap();
            println!(
                "t = {t:4.1} s  target {:+6.1} deg  angle {:+6.1} deg  tip deflection {v:+.4} m  tip at ({:+.3}, {:+.3})",
                target.to_degrees(),
                angle.to_degrees(),
                tip.x,
                tip.y
            );
        }
    }
    Ok(())
}
