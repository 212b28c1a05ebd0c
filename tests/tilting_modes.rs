//! What drives a jointed dynamic host's beams today (issue 14, item 1):
//! `models/scenes/tilting_rotor.toml` (a rotor spinning at 4 rad/s on a
//! nacelle whose joint motor tilts the shaft by 0.3 rad, gravity on). The
//! hub is a spin-axis host, whose step passes the beams the rate about the
//! frame's `z`, gravity and the frame origin's acceleration of the last
//! step (the current one is rapier's, after the hook's step).
//!
//! We record the hub's motion at every step and step `blade_a` standalone
//! (`FlexBeam::step_with`, implicit midpoint, the motion at each step's
//! midpoint from the recorded nodes) three ways: under the whole recorded
//! motion; with only the `z` rate and acceleration; and with only those
//! and the origin's acceleration one step late, as the hook has it. The
//! schemes discretise the same equations, so the hooked beam's gap to the
//! standalone beam that models what the hook models must shrink with
//! `dt` (measured: first order, ratio 2.0 as `dt` halves, from 3.2e-3 of
//! the largest `|q|` at 5 ms), while its gap to the whole motion stays
//! (2.4 times the largest `|q|`, not shrinking): that part is the tilt
//! rates' effect the spin-axis step leaves out (the open part of item 1).
//! The late origin acceleration alone is a 0.21 -> 0.10 gap (first order).

use flexhub_beam::BaseMotion;
use flexhub_rapier::convert::{iso, vec_in};
use flexhub_scene::Simulation;
use nalgebra::{UnitQuaternion, Vector3};

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/scenes/tilting_rotor.toml");

/// The base frame's state at a node: rotation, angular velocity (world),
/// the frame origin's velocity (world).
struct Node {
    r: UnitQuaternion<f64>,
    w: Vector3<f64>,
    v_o: Vector3<f64>,
}

/// Largest `|q_hook - q|` over `t_end` against the standalone beam under
/// the whole motion, the spin rate only, the spin rate with the late
/// origin acceleration; and the largest `|q_hook|`.
fn gaps(dt: f64, t_end: f64) -> ([f64; 3], f64) {
    let mut sim = Simulation::from_path(SCENE).expect("the scene loads");
    sim.set_dt(dt).expect("dt divides the output interval");
    let handle = sim.beam_names.iter().find(|(n, _)| n == "blade_a").expect("blade_a").1;
    let g = vec_in(sim.world.gravity);
    let node = |sim: &Simulation| {
        let b = &sim.beams[handle];
        let rb = &sim.world.bodies[b.body()];
        let base = iso(rb.position()) * iso(b.frame());
        let (c, v, w) = (vec_in(rb.center_of_mass()), vec_in(rb.linvel()), vec_in(rb.angvel()));
        Node { r: base.rotation, w, v_o: v + w.cross(&(base.translation.vector - c)) }
    };
    let mut beams = [(); 3].map(|()| sim.beams[handle].beam().clone());
    let mut last = node(&sim);
    let mut a_late = Vector3::zeros();
    let (mut gap, mut size) = ([0.0_f64; 3], 0.0_f64);
    for _ in 0..(t_end / dt).round() as usize {
        sim.step().expect("the scene steps");
        let now = node(&sim);
        let inv = last.r.slerp(&now.r, 0.5).inverse();
        let (w0, w1) = (last.r.inverse() * last.w, now.r.inverse() * now.w);
        let a_o = (now.v_o - last.v_o) / dt;
        let whole = BaseMotion {
            angular_velocity: (w0 + w1) * 0.5,
            angular_acceleration: (w1 - w0) / dt,
            linear_acceleration: inv * a_o,
            gravity: inv * g,
        };
        let z = Vector3::z();
        let spin = BaseMotion {
            angular_velocity: z * whole.angular_velocity.z,
            angular_acceleration: z * whole.angular_acceleration.z,
            ..whole
        };
        let late = BaseMotion { linear_acceleration: inv * a_late, ..spin };
        a_late = a_o;
        let q = &sim.beams[handle].beam().state().q;
        for ((beam, motion), gap) in beams.iter_mut().zip([whole, spin, late]).zip(&mut gap) {
            beam.step_with(dt, |_| motion).expect("the standalone beam steps");
            *gap = gap.max((q - &beam.state().q).amax());
        }
        size = size.max(q.amax());
        last = now;
    }
    (gap.map(|x| x / size), size)
}

#[test]
fn a_jointed_hosts_beam_follows_its_spin_rate_but_not_its_tilt() {
    let t_end = 2.0;
    let ([whole_c, spin_c, late_c], _) = gaps(0.005, t_end);
    let ([whole_f, spin_f, late_f], _) = gaps(0.0025, t_end);
    println!(
        "tilting rotor, blade_a, {t_end} s, max |q_hook - q| / max |q| at dt 5 ms, 2.5 ms: whole motion \
         {whole_c:.3e}, {whole_f:.3e}; spin rate only {spin_c:.3e}, {spin_f:.3e}; spin rate and the late origin \
         acceleration {late_c:.3e}, {late_f:.3e}"
    );
    // What the hook models: its gap converges, at least at first order
    // (ratio 2 as dt halves; 1.6 allowed), and so does the late
    // acceleration's own effect.
    assert!(late_c / late_f >= 1.6, "{late_c:.3e} -> {late_f:.3e}");
    assert!(spin_c / spin_f >= 1.6, "{spin_c:.3e} -> {spin_f:.3e}");
    // What it leaves out: the tilt rates' effect does not shrink with dt
    // and is larger than the deflection itself.
    assert!(whole_c / whole_f < 1.2 && whole_f > 1.0, "{whole_c:.3e} -> {whole_f:.3e}");
}
