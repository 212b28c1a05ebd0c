//! Invariants of the beam with two bending stiffnesses in motion (theory
//! T3b: flap `EI` out of the plane of rotation, edge `EI` in it, a roll
//! angle per node held by `GJ`):
//!
//! - at constant spin and rotating-frame gravity the integrator conserves
//!   the Jacobi integral to the Newton residuals' work plus round-off
//!   (as `tests/energy.rs`: `8 eps (|H(Omega)| + |H(0)|)` per step) over a
//!   large free vibration in both planes;
//! - a spin-up under gravity out of the plane of rotation (so the motion
//!   is in both planes at once and the section frame turns) converges in
//!   the elements: on N = 4, 8, 16 (one time step, whose error is common
//!   to the three) the observed order of the tip's in-plane and
//!   out-of-plane deflection at the end is at least 3 (theory 4) and the
//!   Richardson estimate `|y_8 - y_16| / (2^q - 1)` is small against the
//!   deflection (asserted `< 1e-4` of it); and it converges in `GJ`: the
//!   change from `GJ / EI = 1e3` to `1e4` is about ten times the change
//!   from `1e4` to `1e5` (a `1/GJ` effect: asserted in `[5, 20]`), so the
//!   default [`DEFAULT_GJ_RATIO`] = 1e4 is within about that last change
//!   of the twist-free limit.

use flexhub_beam::{Scene, SpinProfile};
use flexhub_reference::statics::steady_state;
use flexhub_reference::{jacobi_integral, Drive, ReferenceBeam, ReferenceRun, DEFAULT_GJ_RATIO};

fn kane(flap_over_edge: f64) -> flexhub_beam::BeamParameters {
    let scene =
        Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml")).expect("scene");
    let mut p = scene.beam;
    p.ei_out = p.ei * flap_over_edge;
    p
}

#[test]
fn the_jacobi_integral_is_conserved_with_two_stiffnesses() {
    let p = kane(0.5);
    let omega = 6.0;
    let g = [0.0, 0.0, -2.0];
    let beam = ReferenceBeam::new(p).elements(4).gravity(g);
    let mut run = ReferenceRun::new(&beam).expect("beam");
    assert!(run.mesh().is_anisotropic());
    run.state.d = steady_state(run.mesh(), omega, g).expect("steady state");
    let l = p.length;
    for k in 1..=4 {
        let x = l * k as f64 / 4.0;
        for (c, a) in [(1, 2.0), (2, 1.5)] {
            run.state.v[6 * k + c] = a * (x / l).powi(2);
            run.state.v[6 * k + 3 + c] = a * 2.0 * x / (l * l);
        }
    }
    let drive = Drive { omega, omega_dot: 0.0, gravity: g };
    let h0 = jacobi_integral(run.mesh(), &run.state, omega, g);
    let (mut budget, mut worst, mut swing) = (0.0, 0.0_f64, 0.0_f64);
    let tip0 = run.tip();
    for _ in 0..2000 {
        let info = run.step(1e-3, &drive).expect("step");
        let h = jacobi_integral(run.mesh(), &run.state, omega, g);
        let still = jacobi_integral(run.mesh(), &run.state, 0.0, g);
        budget += info.energy_residual + 8.0 * f64::EPSILON * (h.abs() + still.abs());
        worst = worst.max((h - h0).abs());
        assert!((h - h0).abs() <= budget, "H drifted by {} past the budget {budget}", h - h0);
        swing = swing.max((run.tip().0 - tip0.0).abs()).max((run.tip().2 - tip0.2).abs());
    }
    println!("H0 = {h0}, worst |H - H0| = {worst:e}, budget {budget:e}, tip swing {swing} m");
    assert!(swing > 0.1, "tip swing {swing}");
}

/// Tip `(in-plane, out-of-plane)` at the end of a 2 s spin-up to 6 rad/s
/// under 2 m/s^2 along `-z`, from the static droop.
fn spinup(elements: usize, gj_ratio: f64, ratio: f64) -> (f64, f64) {
    let g = [0.0, 0.0, -2.0];
    let beam = ReferenceBeam::new(kane(ratio)).elements(elements).gravity(g).gj_ratio(gj_ratio);
    let mut run = ReferenceRun::new(&beam).expect("beam");
    run.state.d = steady_state(run.mesh(), 0.0, g).expect("droop");
    let profile = SpinProfile::KaneSpinUp { omega_s: 6.0, t_s: 4.0 };
    let rows = run.spinup(&profile, g, 5e-3, 4.0).expect("spin-up");
    let last = rows.last().expect("rows");
    (last.tip_inplane, last.tip_outofplane)
}

#[test]
fn a_spinup_under_gravity_converges_in_the_elements_and_in_gj() {
    let runs: Vec<(f64, f64)> = [8, 16, 32].iter().map(|&n| spinup(n, DEFAULT_GJ_RATIO, 0.5)).collect();
    for (name, pick) in [("in-plane", 0), ("out-of-plane", 1)] {
        let y: Vec<f64> = runs.iter().map(|r| if pick == 0 { r.0 } else { r.1 }).collect();
        let q = ((y[0] - y[1]) / (y[1] - y[2])).log2();
        let estimate = (y[1] - y[2]).abs() / (2f64.powf(q) - 1.0);
        println!(
            "{name} tip at N = 8, 16, 32: {y:?} m, order {q:.2}, Richardson error at 16 {estimate:.2e} m"
        );
        assert!(q >= 3.0, "{name}: order {q}");
        assert!(estimate < 1e-4 * y[2].abs(), "{name}: estimate {estimate} against {}", y[2]);
    }
    println!("isotropic (flap = edge) N = 16: {:?}", spinup(16, DEFAULT_GJ_RATIO, 1.0));
    let by_gj: Vec<(f64, f64)> = [1e3, 1e4, 1e5].iter().map(|&k| spinup(8, k, 0.5)).collect();
    for (name, pick) in [("in-plane", 0), ("out-of-plane", 1)] {
        let y: Vec<f64> = by_gj.iter().map(|r| if pick == 0 { r.0 } else { r.1 }).collect();
        let ratio = (y[0] - y[1]) / (y[1] - y[2]);
        println!(
            "{name} tip at GJ/EI = 1e3, 1e4, 1e5: {y:?} m, change ratio {ratio:.2}, last change {:.2e} m",
            y[1] - y[2]
        );
        assert!((5.0..20.0).contains(&ratio), "{name}: ratio {ratio}");
    }
}
