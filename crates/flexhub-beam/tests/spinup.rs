//! Invariant: in the Kane-Ryan-Banerjee spin-up (models/kane.toml) the
//! conventional Linear model diverges once the spin exceeds the first
//! non-rotating frequency (3.80 rad/s), so at `Omega_s = 6 rad/s` the tip
//! deflection grows without bound (exponentially, at the rate predicted by
//! the eigen-analysis), while at a slow `Omega_s = 2 rad/s` it stays
//! bounded; the Stiffened model stays bounded at 6 rad/s and its peak tip
//! deflection converges in the number of modes and in the time step
//! (second order for the implicit midpoint rule).

#![allow(clippy::needless_range_loop)] // index loops mirror the modal equations

use flexhub_beam::{spinup, Model, Scene, SpinUpRow};

fn scene(omega_s: f64) -> Scene {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml");
    Scene::from_path(path).expect("models/kane.toml").with_omega_s(omega_s)
}

fn peak(rows: &[SpinUpRow]) -> f64 {
    rows.iter().map(|r| r.tip_inplane.abs()).fold(0.0, f64::max)
}

#[test]
fn linear_diverges_at_six_and_is_bounded_at_two() {
    let fast = spinup(&scene(6.0), Model::Linear, 0.005, 20.0, 4).unwrap();
    let slow = spinup(&scene(2.0), Model::Linear, 0.005, 20.0, 4).unwrap();
    let (pf, ps) = (peak(&fast), peak(&slow));
    println!("Linear peak tip: Omega_s = 6: {pf:.3e} m, Omega_s = 2: {ps:.3e} m");
    // Past any physical bound: far more than the beam's length.
    assert!(pf > 1e6, "{pf}");
    // After T_s the spin is constant at 6 rad/s: the growth rate must be
    // sqrt(Omega^2 - omega_1^2) of the discrete in-plane block (eta > omega_1).
    let tail: Vec<&SpinUpRow> = fast.iter().filter(|r| r.t >= 17.0).collect();
    let (a, b) = (tail[0], tail[tail.len() - 1]);
    let rate = (b.tip_inplane.abs().ln() - a.tip_inplane.abs().ln()) / (b.t - a.t);
    let w1 = 3.516_015_268_5 * (14000.0_f64 / (1.2 * 1e4)).sqrt();
    let want = (36.0 - w1 * w1).sqrt();
    println!("Linear growth rate after T_s: {rate:.5} 1/s, eigen-analysis {want:.5} 1/s");
    assert!((rate - want).abs() < 1e-3 * want);
    assert!(ps < 1.0, "{ps}");
    // The tip is negative during spin-up (lags the hub) and ends small.
    assert!(slow.iter().all(|r| r.tip_inplane.is_finite()));
}

#[test]
fn stiffened_is_bounded_and_converged_in_modes_and_step() {
    let s = scene(6.0);
    let rows = spinup(&s, Model::Stiffened, 0.001, 20.0, 8).unwrap();
    let reference = peak(&rows);
    // The peak is a lag (negative, against the direction of rotation).
    let lowest = rows.iter().map(|r| r.tip_inplane).fold(f64::INFINITY, f64::min);
    assert_eq!(lowest, -reference);
    assert!(rows.iter().all(|r| r.tip_axial <= 0.0));
    println!("Stiffened peak tip deflection (n = 8, dt = 1 ms): {reference:.6} m");
    assert!(reference > 0.1 && reference < 1.0);
    let mut errs_n = Vec::new();
    for n in [1usize, 2, 4] {
        let p = peak(&spinup(&s, Model::Stiffened, 0.001, 20.0, n).unwrap());
        println!("  n = {n}: {p:.6} m (diff to n = 8: {:.2e})", p - reference);
        errs_n.push((p - reference).abs());
    }
    // Convergence in n: monotone and below 1e-3 relative at n = 4.
    assert!(errs_n[0] > errs_n[1] && errs_n[1] > errs_n[2]);
    assert!(errs_n[2] < 1e-3 * reference);
    let mut peaks_dt = Vec::new();
    for dt in [0.01, 0.005, 0.0025] {
        let p = peak(&spinup(&s, Model::Stiffened, dt, 20.0, 4).unwrap());
        println!("  dt = {dt}: {p:.8} m (n = 4)");
        peaks_dt.push(p);
    }
    // Second order: successive differences shrink by ~4 (Richardson).
    let d1 = (peaks_dt[0] - peaks_dt[1]).abs();
    let d2 = (peaks_dt[1] - peaks_dt[2]).abs();
    println!("  dt differences {d1:.2e}, {d2:.2e}, ratio {:.2}", d1 / d2);
    assert!(d1 / d2 > 3.0 && d1 / d2 < 5.0, "observed ratio {}", d1 / d2);
    assert!(d1 < 1e-3 * reference);
}
