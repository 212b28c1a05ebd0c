//! Invariant: the reference beam's Kane spin-up peak tip deflection
//! (`models/kane.toml`, the row of largest |tip_inplane| on the 0.01 s
//! grid, as the report takes it) converges in the time step at the
//! integrator's order 2 and in the elements at the observed order 4, so a
//! Richardson extrapolation with the measured order gives the converged
//! peak and its error estimate.
//!
//! The fast test measures the time-step order on a coarse mesh; the
//! `#[ignore]`d study (`cargo test --release -p flexhub-reference --test
//! kane_convergence -- --ignored --nocapture`, about 11 minutes on a shared
//! machine) measures
//! both orders at Omega_s = 4, 6 and 10 rad/s and prints the converged peaks.

use flexhub_beam::{peak_tip_inplane, Scene};
use flexhub_reference::ReferenceBeam;

const KANE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml");

fn kane(omega_s: f64) -> Scene {
    Scene::from_path(KANE).expect("scene").with_omega_s(omega_s)
}

fn run(omega_s: f64, elements: usize, dt: f64, k: f64) -> f64 {
    let scene = kane(omega_s);
    let beam = ReferenceBeam::new(scene.beam).elements(elements).ea_ratio(k);
    peak_tip_inplane(&beam.spinup(&scene.profile(), dt, scene.spinup.t_end).expect("spin-up"))
}

/// Observed order from three values at a refinement ratio of 2, and the
/// Richardson error estimate of the finest.
fn order(v: [f64; 3]) -> (f64, f64) {
    let p = ((v[0] - v[1]) / (v[1] - v[2])).abs().log2();
    (p, (v[1] - v[2]).abs() / (2f64.powf(p) - 1.0))
}

/// The theory's order (2, theory T7), asserted within the spread the
/// observed order shows when the third value's error is itself a quarter
/// of the second's: |p - 2| < 0.3.
#[test]
fn time_step_order_is_two() {
    let v = [0.01 / 2.0, 0.01 / 4.0, 0.01 / 8.0].map(|dt| run(6.0, 4, dt, 1e7));
    let (p, err) = order(v);
    println!("N = 4, dt = 5, 2.5, 1.25 ms: peaks {v:?}, order {p:.3}, error at 1.25 ms {err:.2e}");
    assert!((p - 2.0).abs() < 0.3, "observed order {p}");
}

#[test]
#[ignore = "convergence study, about 11 minutes"]
fn kane_peaks_converge_in_elements_and_time_step() {
    for omega_s in [4.0, 6.0, 10.0] {
        let n = [16, 32, 64].map(|n| run(omega_s, n, 1e-3, 1e7));
        let (pn, en) = order(n);
        let t = [2e-3, 1e-3, 5e-4].map(|dt| run(omega_s, 32, dt, 1e7));
        let (pt, et) = order(t);
        // The dt error at 1 ms, from the dt study (same mesh-independent order).
        let dt_corr = (t[1] - t[2]) * 2f64.powf(pt) / (2f64.powf(pt) - 1.0);
        let converged = n[2] + (n[2] - n[1]) / (2f64.powf(pn) - 1.0) - dt_corr;
        println!(
            "Omega_s = {omega_s}: N = 16, 32, 64 at 1 ms: {n:?}, order {pn:.2}, error at 64 {en:.1e}; \
             dt = 2, 1, 0.5 ms at N = 32: {t:?}, order {pt:.2}, error at 0.5 ms {et:.1e}; \
             converged (K = 1e7) {converged:.8} +- {:.1e}",
            en + et + dt_corr.abs() / 3.0
        );
        assert!(pn > 3.0, "element order {pn}");
        assert!((pt - 2.0).abs() < 0.3, "time-step order {pt}");
    }
    // The inextensible limit at N = 64: K = 1e7 against 1e8 and 1e9, within
    // a tenth of the 1e-4 agreement issue 16 asks of the second-order model.
    let k = [1e7, 1e8, 1e9].map(|k| run(6.0, 64, 1e-3, k));
    println!("Omega_s = 6, N = 64, K = 1e7, 1e8, 1e9: {k:?}");
    assert!((k[0] - k[2]).abs() < 1e-5 * k[2].abs());
}
