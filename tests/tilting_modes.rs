//! Invariant: a jointed dynamic host's beams are driven by the host's
//! whole motion (issue 14, item 1). `models/scenes/tilting_rotor.toml`: a
//! rotor spinning at 4 rad/s on a nacelle whose joint motor tilts the
//! shaft by 0.3 rad, gravity on. The hub is a spin-axis host; its step
//! gives the beams the solved rate about the axis plus the tilt rates,
//! gravity and the frame origin's velocity change, extrapolated from
//! rapier's last two states to the step to come (theory page, H8-H10).
//!
//! We record the hub's motion at every step and step `blade_a` standalone
//! (`FlexBeam::step_with`, implicit midpoint) under it: rapier's velocity
//! after a step is the one its positions advanced with over that step
//! (symplectic Euler), so the step's midpoint angular velocity is that
//! velocity, its rate of change the central difference of its neighbours,
//! and likewise the frame origin's velocity (lever at the step's
//! midpoint). Both schemes discretise the same equations (K4 of
//! `flexhub_beam`) at second order and the hook's extrapolation is second
//! order for a smooth motion, but the gap converges at first order
//! (measured 3.3e-2 -> 1.5e-2 of the largest `|q|` from 5 ms to 2.5 ms,
//! ratio 2.20; the hub on its ground-jointed nacelle is a grounded
//! composite, flex_body theory H11'): about half of it is the start-up
//! (the motor's acceleration jumps at `t = 0`, which the hook's first
//! step cannot read), the rest a
//! first-order term not yet found (theory page, H8-H10, "Measured"). We
//! assert first order, a ratio of at least `2^0.75` as `dt` halves.
//! Without the tilt terms (the standalone beam given only the rate and
//! acceleration about the axis, as the hook was before) the gap is the
//! size of the deflection itself (0.72) and does not shrink: the
//! whole-motion gap must be below a tenth of it.

use flexhub_beam::BaseMotion;
use flexhub_rapier::convert::{iso, vec_in};
use flexhub_scene::Simulation;
use nalgebra::{UnitQuaternion, Vector3};

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/scenes/tilting_rotor.toml");

/// The base frame after a step: rotation, rapier's angular velocity
/// (world), the lever from the centre of mass to the frame origin, the
/// centre of mass' velocity (world), the hooked beam's coordinates.
struct Node {
    r: UnitQuaternion<f64>,
    w: Vector3<f64>,
    lever: Vector3<f64>,
    v: Vector3<f64>,
    q: nalgebra::DVector<f64>,
}

/// Largest `|q_hook - q|` over `t_end`, relative to the largest
/// `|q_hook|`, against the standalone beam under the whole recorded
/// motion and under its spin rate only.
fn gaps(dt: f64, t_end: f64) -> [f64; 2] {
    let mut sim = Simulation::from_path(SCENE).expect("the scene loads");
    sim.set_dt(dt).expect("a positive dt");
    let handle = sim.beam_names.iter().find(|(n, _)| n == "blade_a").expect("blade_a").1;
    let g = vec_in(sim.world.gravity);
    let node = |sim: &Simulation| {
        let b = &sim.beams[handle];
        let rb = &sim.world.bodies[b.body()];
        let base = iso(rb.position()) * iso(b.frame());
        let c = vec_in(rb.center_of_mass());
        let (v, w) = (vec_in(rb.linvel()), vec_in(rb.angvel()));
        Node { r: base.rotation, w, lever: base.translation.vector - c, v, q: b.beam().state().q.clone() }
    };
    let mut beams = [(); 2].map(|()| sim.beams[handle].beam().clone());
    let mut nodes = vec![node(&sim)];
    for _ in 0..(t_end / dt).round() as usize {
        sim.step().expect("the scene steps");
        nodes.push(node(&sim));
    }
    // Step k (from node k-1 to node k) moved with node k's velocities.
    let mid = |k: usize| nodes[k - 1].r.slerp(&nodes[k].r, 0.5);
    let base_rate = |k: usize| nodes[k].r.inverse() * nodes[k].w;
    let origin_velocity = |k: usize| {
        let lever = if k == 0 { nodes[0].lever } else { mid(k) * (nodes[k].r.inverse() * nodes[k].lever) };
        nodes[k].v + nodes[k].w.cross(&lever)
    };
    let (mut gap, mut size) = ([0.0_f64; 2], 0.0_f64);
    for (k, node) in nodes.iter().enumerate().take(nodes.len() - 1).skip(1) {
        let inv = mid(k).inverse();
        let whole = BaseMotion {
            angular_velocity: base_rate(k),
            angular_acceleration: (base_rate(k + 1) - base_rate(k - 1)) / (2.0 * dt),
            linear_acceleration: inv * (origin_velocity(k + 1) - origin_velocity(k - 1)) / (2.0 * dt),
            gravity: inv * g,
        };
        let z = Vector3::z();
        let spin = BaseMotion {
            angular_velocity: z * whole.angular_velocity.z,
            angular_acceleration: z * whole.angular_acceleration.z,
            ..whole
        };
        let q = &node.q;
        for ((beam, motion), gap) in beams.iter_mut().zip([whole, spin]).zip(&mut gap) {
            beam.step_with(dt, |_| motion).expect("the standalone beam steps");
            *gap = gap.max((q - &beam.state().q).amax());
        }
        size = size.max(q.amax());
    }
    gap.map(|x| x / size)
}

#[test]
fn a_jointed_hosts_beam_follows_its_whole_motion() {
    let t_end = 2.0;
    let [whole_c, spin_c] = gaps(0.005, t_end);
    let [whole_f, spin_f] = gaps(0.0025, t_end);
    println!(
        "tilting rotor, blade_a, {t_end} s, max |q_hook - q| / max |q| at dt 5 ms, 2.5 ms: whole motion \
         {whole_c:.3e}, {whole_f:.3e} (ratio {:.2}); spin rate only {spin_c:.3e}, {spin_f:.3e}",
        whole_c / whole_f
    );
    // At least first order (the measured order falls from 1.7 to 1.1 over
    // dt = 10 ms .. 0.6 ms: the lowest term is first order): a ratio of
    // 2 as dt halves, 2^0.75 allowed.
    assert!(whole_c / whole_f >= 2.0_f64.powf(0.75), "{whole_c:.3e} -> {whole_f:.3e}");
    // The tilt terms are most of the motion's effect on the modes.
    assert!(whole_c < 0.1 * spin_c && whole_f < 0.1 * spin_f, "{whole_c:.3e} vs {spin_c:.3e}");
}
