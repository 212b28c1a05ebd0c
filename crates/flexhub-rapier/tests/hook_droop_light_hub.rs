//! A light grounded hub under a heavy drooping blade (issue 14, U6 M2(a)):
//! `rotor_y_up` with blade a's rhoA 10000 kg/m (50 t) instead of 10,
//! blade b's 10, no motor, at rest, gravity along the spin axis (-y).
//!
//! Physically nothing turns the rotor (gravity is along the axis, the
//! joint takes no moment about it): the hub stays at rest and the heavy
//! blade droops (static droop 153 % of its length, far outside the
//! model). The second-order model's effective inertia about the axis,
//! `J_host + sum_b (int X^2 dm - p1^T M^-1 p1 + q^T A q)` (theory page,
//! "Large deflection"), starts at the host's 8.1 kg m^2 plus the part of
//! the blade's inertia its 4 modes cannot carry (about 1.3e3 kg m^2), and
//! the droop's foreshortening `-q_z^T G_W q_z` takes it below zero at a
//! tip droop of 2.6 % (0.17 s), where real beams cannot take it (their
//! share is `>= 0`, Bessel). Before, the coupled step went on until its
//! Newton slope (the discrete effective inertia) turned negative and
//! ended in `NoConvergence` (0.21 s at dt 5 ms, 0.179 s at 1 ms), whose
//! message blamed a large deflection or too long a step. Now the step
//! refuses with `EffectiveInertiaNotPhysical` at the onset, which is the
//! model's (the same time at dt 5 ms and 1 ms), not the step's.
//!
//! With the hub 1000 times denser (J 8.1e3 kg m^2) the onset is later
//! (the share must reach -J_host): refused at 0.31 s, at 10 % droop; it
//! ended in `NoConvergence` at 0.355 s before.

use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{frame_about, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;
use flexhub_rapier::FlexBodyError;

/// The scene at `dt`, the hub's density `density` \[kg/m^3\].
fn scene(dt: f32, density: f32) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    world.integration_parameters.dt = dt;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub =
        world.insert_body(RigidBodyBuilder::dynamic().gyroscopic_forces_enabled(false).can_sleep(false));
    world.insert_collider(ColliderBuilder::ball(0.3).density(density), Some(hub));
    world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Y));
    let mut beams = FlexBodySet::new();
    for (rho_a, direction) in [(10000.0, Vector::X), (10.0, -Vector::X)] {
        let beam = FlexBeamBuilder::new(5.0, rho_a, 1.0e6).hub_radius(0.3).modes(4).build().expect("beam");
        let frame = frame_about(Vector::Y, direction, Vector::ZERO).expect("frame");
        beams.insert(beam, hub, frame, &mut world.bodies, &world.colliders).expect("insert");
    }
    (world, beams, hub)
}

/// Steps to `t_end` or the first error: the time reached, the error, the
/// largest hub rate about the axis on the way \[s, -, rad/s\].
fn run(dt: f32, density: f32, t_end: f64) -> (f64, Result<(), FlexBodyError>, f64) {
    let (mut world, mut beams, hub) = scene(dt, density);
    let (mut t, mut rate) = (0.0, 0.0_f64);
    while t < t_end {
        if let Err(e) = beams.step_world(&mut world) {
            return (t, Err(e), rate);
        }
        t += f64::from(dt);
        rate = rate.max(f64::from(world.bodies[hub].angvel().y.abs()));
    }
    (t, Ok(()), rate)
}

#[test]
fn a_drooping_blade_heavy_against_its_hub_is_refused_at_the_models_onset() {
    for (density, onset) in [(2000.0, 0.17), (2.0e6, 0.31)] {
        let mut times = Vec::new();
        for dt in [5e-3, 1e-3] {
            let (t, end, rate) = run(dt, density, 1.0);
            println!(
                "hub density {density}, dt {dt}: refused at {t:.3} s, max |w_y| {rate:.2e} rad/s: {end:?}"
            );
            assert!(
                matches!(end, Err(FlexBodyError::EffectiveInertiaNotPhysical { inertia, share, .. })
                    if inertia <= 0.0 && share < 0.0),
                "{end:?}"
            );
            // No run-away before the refusal: the hub stays at rest about
            // the axis (exactly, physically) to far below the rate a
            // negative inertia would reach within a step (`NoConvergence`
            // stopped at corrections of 3 rad/s).
            assert!(rate < 1e-4, "{rate}");
            times.push(t);
        }
        // The onset is the model's: the same at both steps (within one
        // row of the coarse one), near the measured time.
        assert!((times[0] - times[1]).abs() <= 5e-3 + 1e-9, "{times:?}");
        assert!((times[0] - onset).abs() <= 0.02, "{times:?} vs {onset}");
    }
}
