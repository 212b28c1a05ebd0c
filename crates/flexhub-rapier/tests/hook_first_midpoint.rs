//! The elastic energy a dynamic host's beam reports
//! ([`FlexBody::elastic_energy`](flexhub_rapier::flex_body::FlexBody::elastic_energy))
//! is its node energy when inserted and each step's *midpoint* energy (H6)
//! after it (issue 14, U4's L7: a one-time -0.0785 J in the first row of a
//! light-hub rotor at rest with gravity along its axis at `dt = 0.01`,
//! then constant to 1e-8). For modes at rest and undeformed under a
//! constant load `f` the implicit midpoint rule's first step has
//! `M (v_1 - v_0) / h = f - K q_bar`, `q_bar = (h / 2) v_bar`, so
//! `v_bar = (h / 2) A^-1 f` with `A = M + (h^2 / 4) K`, and the energy
//! `v_bar^T M v_bar / 2 + q_bar^T K q_bar / 2 - f^T q_bar` of that midpoint
//! is `-(h^2 / 8) f^T A^-1 f`. The linear midpoint map turns each mode's
//! deviation from its static deflection by the same angle every step, so
//! every later midpoint has that energy too: the step is the measure's
//! (node, then midpoint), not a loss.
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{rotor_frames, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

/// U4's `s01d_rotor_lighthub_nomotor.toml`: a ball hub (r = 0.3 m,
/// 100 kg/m^3) on a revolute joint about world `y` to the ground, no
/// motor, two 5 m blades (10 kg/m, EI 1e6 N m^2, 4 modes), at rest,
/// gravity -9.81 m/s^2 along `y`: the elastic energies after each of
/// `steps` steps of `dt`.
fn energies(dt: f32, steps: usize) -> (FlexBodySet, Vec<f64>) {
    let mut world = PhysicsWorld::new();
    world.integration_parameters.dt = dt;
    world.gravity = Vector::new(0.0, -9.81, 0.0);
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub =
        world.insert_body(RigidBodyBuilder::dynamic().gyroscopic_forces_enabled(false).can_sleep(false));
    world.insert_collider(ColliderBuilder::ball(0.3).density(100.0), Some(hub));
    world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Y));
    let mut bodies = FlexBodySet::new();
    for frame in rotor_frames(Vector::Y, Vector::X, Vector::ZERO, 2).expect("frames") {
        let beam = FlexBeamBuilder::new(5.0, 10.0, 1.0e6).hub_radius(0.3).modes(4).build().expect("beam");
        bodies.insert(beam, hub, frame, &mut world.bodies, &world.colliders).expect("insert");
    }
    let total = |b: &FlexBodySet| b.iter().map(|(_, b)| b.elastic_energy()).sum::<f64>();
    let mut out = vec![total(&bodies)];
    for _ in 0..steps {
        bodies.step_world(&mut world).expect("step");
        out.push(total(&bodies));
    }
    (bodies, out)
}

#[test]
fn the_first_step_of_a_beam_at_rest_under_gravity_reports_its_first_midpoints_energy() {
    for dt in [0.01f32, 0.005] {
        let (bodies, e) = energies(dt, 3);
        let h = f64::from(dt);
        // -(h^2 / 8) f^T (M + h^2 K / 4)^-1 f per beam, f = g p0 (gravity
        // along the base z: the out-of-plane deflection)
        let predicted: f64 = bodies
            .iter()
            .map(|(_, b)| {
                let m = b.beam().matrices();
                let a = &m.mass + &m.stiffness_z * (0.25 * h * h);
                let f = &m.load_uniform * 9.81;
                let x = a.cholesky().expect("positive definite").solve(&f);
                -0.125 * h * h * f.dot(&x)
            })
            .sum();
        println!("dt = {dt}: energies {e:?}, predicted first midpoint {predicted:.6e} J");
        // At rest, undeformed: the node energy is zero.
        assert_eq!(e[0], 0.0);
        // The bound: the solve's round-off (cond(A) ~ 60 for 4 modes at
        // 10 ms, times f64's eps) and rapier's f32 gravity and frames,
        // which are exact here (-9.81 in f32 is the value used for both).
        let g32 = f64::from(-9.81f32) / -9.81;
        let predicted = predicted * g32 * g32;
        for (k, &ek) in e.iter().enumerate().skip(1) {
            assert!(
                (ek - predicted).abs() <= 1e-9 * predicted.abs(),
                "dt = {dt}, step {k}: {ek} against {predicted}"
            );
        }
    }
}
