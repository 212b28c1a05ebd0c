//! Free hub: a dynamic rotor (hub + hooked beams) spinning with no
//! external torque conserves its angular momentum about the spin axis and
//! does not gain energy, for hub/beam inertia ratios 100, 1 and 0.01.
//!
//! The hook's step conserves the discrete momentum `P = J Omega + sum g`
//! exactly (discrete Noether theorem of the variational midpoint rule, module
//! docs of `flexhub_rapier::flex_body`) up to the Newton tolerance (16 eps_64)
//! and rapier's `f32` storage of the angular velocity: one rounding of
//! `Omega` per step, i.e. a random walk of about `sqrt(N) eps_32 / 2`
//! relative (`N = 600` steps: 1.5e-6), bounded here by the 1e-5.
//! The energy (H6) of an autonomous system under a symplectic symmetric
//! scheme has no drift; its bounded oscillation comes from the weakly
//! nonlinear coupling terms and is `O((Omega h)^2 (q / l)^2)` relative:
//! with `Omega h = 1/30` and `q / l = 0.05` about 3e-6; we allow no gain
//! above 1e-5 (plus the same f32 velocity rounding, 2 eps_32 relative).
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;

mod support;

const DT: Real = 1.0 / 60.0;
const STEPS: usize = 600; // 10 s

struct Run {
    momentum_drift: f64,
    energy_gain: f64,
    energy_loss: f64,
}

/// Two-blade rotor on a hub whose translations and tilts are locked, so
/// it spins about z through its centre; hub inertia `ratio` times the blades'.
fn rotor(ratio: f64, modes: usize, spin: f64) -> Run {
    let mut world = support::world(DT);
    let j_beams = 2.0 * 1.2 * 1000.0 / 3.0; // 2 x rhoA l^3 / 3 [kg m^2]
    let (r, j_hub) = (0.5_f64, ratio * j_beams);
    let density = support::ball_density(j_hub, r);
    let hub = support::locked_hub(&mut world, spin as Real);
    world.insert_collider(ColliderBuilder::ball(r as Real).density(density as Real), Some(hub));
    let mut beams = FlexBodySet::new();
    let frames =
        [Pose::IDENTITY, Pose::from_rotation(Rotation::from_rotation_z(std::f64::consts::PI as Real))];
    let tips = [(0.5, 0.3), (-0.2, 0.0)];
    for (frame, (ty, tz)) in frames.into_iter().zip(tips) {
        beams
            .insert(support::kane_beam(modes, ty, tz, spin), hub, frame, &mut world.bodies, &world.colliders)
            .unwrap();
    }
    let p0 = beams.axial_momentum(hub, &world.bodies).unwrap();
    beams.step_world(&mut world).unwrap();
    let e0 = beams.energy(hub, &world.bodies).unwrap();
    let (mut dp, mut gain, mut loss) = (0.0_f64, 0.0_f64, 0.0_f64);
    for _ in 1..STEPS {
        beams.step_world(&mut world).unwrap();
        let p = beams.axial_momentum(hub, &world.bodies).unwrap();
        let e = beams.energy(hub, &world.bodies).unwrap();
        dp = dp.max(((p - p0) / p0).abs());
        gain = gain.max((e - e0) / e0);
        loss = loss.max((e0 - e) / e0);
    }
    Run { momentum_drift: dp, energy_gain: gain, energy_loss: loss }
}

#[test]
fn free_rotor_conserves_momentum_and_energy_across_inertia_ratios() {
    for ratio in [100.0, 1.0, 0.01] {
        for modes in [1, 4] {
            let run = rotor(ratio, modes, 2.0);
            println!(
                "ratio {ratio:>6}: modes {modes}: |dP|/P = {:.2e}, max gain dE/E = {:.2e}, max loss = {:.2e}",
                run.momentum_drift, run.energy_gain, run.energy_loss
            );
            assert!(run.momentum_drift <= 1e-5, "ratio {ratio}: momentum drift {:.3e}", run.momentum_drift);
            assert!(run.energy_gain <= 1e-5, "ratio {ratio}: energy gain {:.3e}", run.energy_gain);
        }
    }
}
