//! Game time steps: at dt = 1/60 s a hooked beam with 1, 4 or 16 modes per
//! plane stays bounded, although its highest modes (omega h up to ~10^3
//! for 16 modes) are far above what the step resolves.
//!
//! Free hub: the coupled step is the implicit midpoint rule for the modes
//! (A-stable, no amplification of any mode) and symplectic for the
//! hub-beam exchange, so after an initial tip impulse that excites every
//! mode the total energy error stays bounded by the second-order scheme's
//! error on the coupled part, `(Omega h)^2 max E_elastic` (order 2, error
//! constant 1), with no drift over 10 s.
//! Prescribed hub: the beam's generalized-alpha game integrator
//! (rho_inf = 0.6) damps the unresolved modes; after a fast spin-up
//! (0 -> 6 rad/s in 2 s) at constant spin the response must not grow
//! (an unstable mode grows exponentially): the peak tip deflection over
//! the last third of the run is at most the peak over the first two
//! thirds, and every state is finite. A hub on a revolute joint driven by
//! a velocity motor (robot-arm-like, gravity on) likewise.
use ::nalgebra::DVector;
use flexhub_beam::{BaseMotion, FlexBeamBuilder, Integrator, SpinProfile};
use flexhub_rapier::flex_body::{FlexBodySet, FlexBodyWarning};
use flexhub_rapier::rapier::prelude::*;

mod support;

const DT: f32 = 1.0 / 60.0;

fn all_finite(beams: &FlexBodySet) -> bool {
    beams
        .iter()
        .all(|(_, b)| b.beam().state().q.iter().chain(b.beam().state().v.iter()).all(|x| x.is_finite()))
}

#[test]
fn free_hub_with_unresolved_modes_keeps_its_energy() {
    for modes in [1, 4, 16] {
        let mut world = support::world(DT);
        let hub = support::locked_hub(&mut world, 3.0);
        world.insert_collider(ColliderBuilder::ball(0.5).density(2000.0), Some(hub));
        let mut beams = FlexBodySet::new();
        for angle in [0.0, std::f32::consts::PI] {
            let mut b = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(modes).build().unwrap();
            let n = b.modes();
            // Tip impulse of 5 N s in y and z: v = M^-1 phi(1) J excites every mode.
            let minv = b.matrices().mass.clone().cholesky().unwrap().inverse();
            let vt = &minv * &b.matrices().tip * 5.0;
            let mut v = DVector::zeros(2 * n);
            v.rows_mut(0, n).copy_from(&vt);
            v.rows_mut(n, n).copy_from(&vt);
            b.set_state(0.0, DVector::zeros(2 * n), v, &BaseMotion::spin_z(3.0, 0.0)).unwrap();
            let frame = Pose::from_rotation(Rotation::from_rotation_z(angle));
            beams.insert(b, hub, frame, &mut world.bodies, &world.colliders).unwrap();
        }
        beams.step_world(&mut world).unwrap();
        let e0 = beams.energy(hub, &world.bodies).unwrap();
        let (mut worst, mut elastic, mut spin) = (0.0_f64, 0.0_f64, 0.0_f64);
        for _ in 0..600 {
            beams.step_world(&mut world).unwrap();
            worst = worst.max((beams.energy(hub, &world.bodies).unwrap() - e0).abs());
            elastic = elastic.max(beams.iter().map(|(_, b)| b.elastic_energy()).sum::<f64>().abs());
            spin = spin.max(f64::from(world.bodies[hub].angvel().z).abs());
        }
        let bound = (spin * f64::from(DT)).powi(2) * elastic;
        println!(
            "free hub, {modes:>2} modes: max |dE|/E over 10 s = {:.2e} (bound {:.2e}, elastic share {:.2e})",
            worst / e0,
            bound / e0,
            elastic / e0
        );
        assert!(all_finite(&beams));
        assert!(worst <= bound, "{modes} modes: energy error {worst:e} > {bound:e}");
    }
}

#[test]
fn prescribed_fast_spinup_with_game_integrator_stays_bounded() {
    let profile = SpinProfile::KaneSpinUp { omega_s: 6.0, t_s: 2.0 };
    for modes in [1, 4, 16] {
        let mut world = support::world(DT);
        let hub = world.insert_body(RigidBodyBuilder::kinematic_position_based());
        let mut beams = FlexBodySet::new();
        let b = FlexBeamBuilder::new(10.0, 1.2, 14000.0)
            .modes(modes)
            .integrator(Integrator::game())
            .build()
            .unwrap();
        let handle = beams.insert(b, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
        let (mut early, mut late) = (0.0_f64, 0.0_f64);
        for k in 0..600 {
            let theta = profile.angle((k + 1) as f64 * f64::from(DT));
            world.bodies[hub]
                .set_next_kinematic_position(Pose::from_rotation(Rotation::from_rotation_z(theta as f32)));
            beams.step_world(&mut world).unwrap(); // motion read from the kinematic poses
            let [_, y, z] = beams[handle].beam().tip_deflection();
            let peak = if k < 400 { &mut early } else { &mut late };
            *peak = peak.max(y.abs()).max(z.abs());
        }
        println!(
            "kinematic spin-up, {modes:>2} modes: peak tip {early:.3e} m (0-6.7 s), {late:.3e} m (6.7-10 s)"
        );
        assert!(all_finite(&beams) && late <= early, "{modes} modes: response grows: {early} -> {late}");
    }
}

#[test]
fn motor_driven_arm_with_unresolved_modes_stays_bounded() {
    for modes in [1, 4, 16] {
        let mut world = PhysicsWorld::new();
        world.integration_parameters.dt = DT;
        let ground = world.insert_body(RigidBodyBuilder::fixed());
        let link =
            world.insert_body(RigidBodyBuilder::dynamic().gyroscopic_forces_enabled(false).can_sleep(false));
        // (density 2000: with the clamp on the joint's axis the stiff motor's
        // gain per step is within the limit 2, theory page "Joint motors";
        // at 500 it is 2.76 and the rate alternates)
        world.insert_collider(ColliderBuilder::cuboid(0.5, 0.1, 0.1).density(2000.0), Some(link));
        let joint = RevoluteJointBuilder::new(Vector::Z).motor_velocity(1.5, 5000.0).motor_max_force(4000.0);
        world.insert_impulse_joint(ground, link, joint);
        let mut beams = FlexBodySet::new();
        // The clamp at the link's end, 0.5 m out: the frame's origin stays
        // on the joint's axis (an origin off it is refused,
        // `OriginOffJointAxis`), the offset is the beam's hub radius.
        let b = FlexBeamBuilder::new(2.0, 0.8, 400.0).hub_radius(0.5).modes(modes).build().unwrap();
        let handle = beams.insert(b, link, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
        let (mut early, mut late) = (0.0_f64, 0.0_f64);
        for k in 0..600 {
            beams.step_world(&mut world).unwrap();
            let gain = |w: &FlexBodyWarning| matches!(w, FlexBodyWarning::MotorGainTooHigh { .. });
            assert!(!beams.warnings().iter().any(gain), "{:?}", beams.warnings());
            let [_, y, z] = beams[handle].beam().tip_deflection();
            let peak = if k < 400 { &mut early } else { &mut late };
            *peak = peak.max(y.abs()).max(z.abs());
        }
        let w = world.bodies[link].angvel().z;
        println!("motor arm, {modes:>2} modes: peak tip {early:.3e} m (0-6.7 s), {late:.3e} m (6.7-10 s), final rate {w:.4} rad/s");
        assert!(all_finite(&beams) && late <= early, "{modes} modes: response grows: {early} -> {late}");
        assert!((w - 1.5).abs() < 0.05, "motor did not reach its target: {w}");
    }
}
