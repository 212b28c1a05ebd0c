//! Free hosts (no joint, no locked axis: `HostCoupling::Free`): the host's
//! whole motion and its beams' modes solved together on the balance of
//! the total linear and angular momentum (theory page, F1-F7).
//!
//! * A free-floating box tumbling near its intermediate principal axis
//!   with four beams at skew frames, no gravity (the scene is about zero
//!   gravity), 60 s at dt = 1/60: the momenta the step balances
//!   ([`FlexBodySet::momentum`]: rapier's rigid body at the step's
//!   midpoint configuration plus the beams' elastic momenta) are conserved
//!   to the Newton tolerance plus rapier's storage rounding. With the
//!   `f64` feature that is below the 1e-6; with `f32` (default)
//!   the bound is [`storage_drift_bound`] (its docs derive it: the
//!   position's rounding adds up linearly, the velocities' and the
//!   orientation's as a random walk) at the run's largest scales. The
//!   energy (rapier's kinetic energy plus the beams', each at its own step
//!   point) oscillates, boundedly, by the coupling terms evaluated at the
//!   node and at the midpoint of a step (`O(omega_i h)` of the coupling
//!   energy); it must not grow.
use ::nalgebra::Vector3;
use flexhub_beam::{BaseMotion, Integrator};
use flexhub_rapier::flex_body::{storage_drift_bound, FlexBodySet, MotionScales};
use flexhub_rapier::rapier::prelude::*;

mod support;
use support::{recorded_run, satellite, v64, Seen};

const DT: f64 = 1.0 / 60.0;

fn total_momenta(
    beams: &FlexBodySet,
    world: &PhysicsWorld,
    body: RigidBodyHandle,
) -> (Vector3<f64>, Vector3<f64>) {
    beams.momentum(body, &world.bodies).expect("the host carries beams")
}

#[test]
fn a_tumbling_satellite_conserves_momentum_and_gains_no_energy() {
    let steps = 3600;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = DT as Real;
    let rate = 1.0;
    let (mut beams, body) = satellite(&mut world, rate, Integrator::ImplicitMidpoint);
    beams.step_world(&mut world).unwrap();
    let (p0, l0) = total_momenta(&beams, &world, body);
    let e0 = beams.energy(body, &world.bodies).unwrap();
    let (mut dp, mut dl, mut tip) = (0.0_f64, 0.0_f64, 0.0_f64);
    // Energy gain over the first and the last third.
    let mut gain = [0.0_f64; 3];
    let local_rate = |world: &PhysicsWorld| {
        let rb = &world.bodies[body];
        v64(rb.rotation().inverse() * rb.angvel())
    };
    let w0 = local_rate(&world);
    let mut turned = 0.0_f64;
    let mut scales = MotionScales::of(&world.bodies[body]);
    for k in 1..steps {
        beams.step_world(&mut world).unwrap();
        let (p, l) = total_momenta(&beams, &world, body);
        dp = dp.max((p - p0).norm() / p0.norm());
        dl = dl.max((l - l0).norm() / l0.norm());
        let e = beams.energy(body, &world.bodies).unwrap();
        scales = scales.max(MotionScales::of(&world.bodies[body]));
        let third = 3 * k / steps;
        gain[third] = gain[third].max((e - e0) / e0);
        turned = turned.max(local_rate(&world).angle(&w0));
        for &b in beams.beams_on(body) {
            let [_, y, z] = beams[b].beam().tip_deflection();
            tip = tip.max(y.hypot(z));
        }
    }
    let f64_build = std::mem::size_of::<Real>() == 8;
    let substeps = world.integration_parameters.num_solver_iterations;
    let rounding = storage_drift_bound(steps as u64, substeps, &scales);
    let (bound_p, bound_l) =
        if f64_build { (1e-6, 1e-6) } else { (rounding.linear / p0.norm(), rounding.angular / l0.norm()) };
    println!(
        "free satellite, 60 s: |dP|/|P| = {dp:.2e} (bound {bound_p:.1e}), |dL|/|L| = {dl:.2e} (bound {bound_l:.1e}), \
         max energy gain over each third {:.2e} {:.2e} {:.2e}, max tip {tip:.3} m, \
         body-frame rate turned up to {turned:.2} rad",
        gain[0], gain[1], gain[2]
    );
    assert!(dp <= bound_p && dl <= bound_l, "momentum drift: linear {dp:.3e}, angular {dl:.3e}");
    // Not growing: the energy's excursion over the last third stays within
    // that of the first third (the bounded oscillation of the symmetric
    // scheme; 10 % for where in its period each window's maximum falls).
    assert!(gain[2] <= 1.1 * gain[0], "energy grows: {gain:?}");
    // It tumbles: the rate leaves the intermediate axis (by more than 1 rad).
    assert!(turned > 1.0, "the rate stayed within {turned} rad of its start");
    assert!(tip < 0.5, "tip {tip}");
}

/// The base motion the record implies at the midpoint of step `k`
/// (rates and accelerations by central differences of the midpoint values).
fn motion_at(seen: &[Seen], k: usize, dt: f64, g: Vector3<f64>) -> BaseMotion {
    let (a, b) = (k.saturating_sub(1), (k + 1).min(seen.len() - 1));
    let span = (b - a) as f64 * dt;
    let s = &seen[k];
    let inv = s.base.inverse();
    BaseMotion {
        angular_velocity: s.omega_b,
        angular_acceleration: (seen[b].omega_b - seen[a].omega_b) / span,
        linear_acceleration: inv * ((seen[b].origin_velocity - seen[a].origin_velocity) / span),
        gravity: inv * g,
    }
}

/// The beam stepped standalone ([`flexhub_beam::FlexBeam::step_with`],
/// implicit midpoint, sampling the motion at each step's midpoint) under
/// the recorded motion; largest `|q_hook - q_standalone|` over the run,
/// relative to the largest `|q|`.
fn standalone_gap(dt: f64, steps: usize, gravity: bool) -> f64 {
    let (mut beam, hooked, seen) = recorded_run(dt, steps, gravity, Integrator::ImplicitMidpoint);
    let g = if gravity { Vector3::new(0.0, -9.81, 0.0) } else { Vector3::zeros() };
    let (mut gap, mut size) = (0.0_f64, 0.0_f64);
    for (k, q_hook) in hooked.iter().enumerate() {
        let t_mid = (k as f64 + 0.5) * dt;
        let motion = motion_at(&seen, k, dt, g);
        beam.step_with(dt, |t| {
            if (t - t_mid).abs() < 0.25 * dt {
                motion
            } else {
                BaseMotion { gravity: motion.gravity, ..motion }
            }
        })
        .unwrap();
        gap = gap.max((q_hook - &beam.state().q).amax());
        size = size.max(q_hook.amax());
    }
    gap / size
}

/// The hooked beam's modes against the standalone beam under the motion
/// the host showed it: both are second-order discretisations of the same
/// equations (K4) for the same motion (the hook's variational midpoint
/// takes the rates' changes as impulses at the nodes, the standalone
/// implicit midpoint their central differences as loads at the
/// midpoints), so their gap is the integrators' `O(h^2)` error: halving
/// `dt` must divide it by about 4 (we require 3, order 1.6). Measured:
/// 1.31e-2 -> 4.34e-3 of the largest `|q|` tumbling without gravity,
/// 1.29e-2 -> 4.27e-3 with gravity (the box falls), and both gaps below
/// 5 % at `dt = 1/120`. Under gravity the gap converged at first order
/// only (2.5e-2 -> 1.1e-2) while the free step took the origin's velocity
/// change in the step's midpoint components instead of the node's
/// (theory page, F3).
#[test]
fn a_hooked_beam_follows_the_standalone_beam_under_the_recorded_motion() {
    let t_end = 4.0;
    for gravity in [false, true] {
        let coarse = standalone_gap(1.0 / 60.0, (t_end * 60.0) as usize, gravity);
        let fine = standalone_gap(1.0 / 120.0, (t_end * 120.0) as usize, gravity);
        println!(
            "hooked vs standalone over {t_end} s, gravity {gravity}: max |dq| / max |q| = {coarse:.2e} (dt 1/60), \
             {fine:.2e} (dt 1/120), ratio {:.2}",
            coarse / fine
        );
        assert!(coarse / fine >= 3.0, "gap {coarse:.3e} -> {fine:.3e}: converges too slowly");
        assert!(fine < 0.05, "gap {fine:.3e}");
    }
}
