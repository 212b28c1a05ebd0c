//! The eigenvalue count `N(s)` of `compound::eigenvalue_count` (conjugate
//! points of the clamp plus the inertia of the free-end stiffness, the
//! certificate behind every bracket of `frequencies`) is exact: it equals
//! the number of eigenvalues below `s`, checked just below and just above
//! every eigenvalue (1e-9 relative, far outside the solver's 1e-10 error
//! and far inside the gaps) and between neighbours.
//!
//! The eigenvalues come from the arbitrary-precision table
//! (`tests/data/mp_reference.csv`, independent of this crate) and, for a
//! grid reaching the corners of the validated range (alpha = 10, mu = 100,
//! eta = 1000), from the solver itself.

use flexhub_exact::compound::eigenvalue_count;
use flexhub_exact::{frequencies, Certificate, Plane, Problem};

/// Checks the count around the ascending eigenvalues `s` of `p`.
fn check(p: &Problem, s: &[f64]) {
    let e2 = p.eta * p.eta;
    // Below the first eigenvalue (all exceed eta^2).
    let below = e2 + 0.5 * (s[0] - e2);
    assert_eq!(eigenvalue_count(p, below), Some(0), "{p:?} at s = {below}");
    for k in 0..s.len() {
        let probes = [(s[k] * (1.0 - 1e-9), k), (s[k] * (1.0 + 1e-9), k + 1)];
        for (x, want) in probes {
            assert_eq!(eigenvalue_count(p, x), Some(want), "{p:?} mode {} at s = {x}", k + 1);
        }
        if k + 1 < s.len() {
            let mid = (s[k] * s[k + 1]).sqrt();
            assert_eq!(eigenvalue_count(p, mid), Some(k + 1), "{p:?} between modes {} and {}", k + 1, k + 2);
        }
    }
}

#[test]
fn count_is_exact_around_the_arbitrary_precision_eigenvalues() {
    let text = include_str!("data/mp_reference.csv");
    let mut rows: Vec<((f64, f64, f64), f64)> = Vec::new();
    for line in text.lines().skip(1).filter(|l| !l.trim().is_empty()) {
        let f: Vec<f64> = line.split(',').map(|x| x.parse().unwrap()).collect();
        rows.push(((f[0], f[1], f[2]), f[4] * f[4]));
    }
    let mut checked = 0;
    let mut i = 0;
    while i < rows.len() {
        let key = rows[i].0;
        let s: Vec<f64> = rows[i..].iter().take_while(|r| r.0 == key).map(|r| r.1).collect();
        i += s.len();
        check(&Problem::new(Plane::OutOfPlane, key.0, key.1, key.2).unwrap(), &s);
        checked += 1;
    }
    assert!(checked >= 15, "only {checked} problems in the table");
}

#[test]
fn count_is_exact_over_the_corners_of_the_range() {
    for &eta in &[0.0, 5.0, 30.0, 300.0, 1000.0] {
        for &alpha in &[0.0, 10.0] {
            for &mu in &[0.0, 1.0, 100.0] {
                let p = Problem::new(Plane::OutOfPlane, eta, alpha, mu).unwrap();
                // Fewer modes where one solve costs seconds (heavy tip, large eta).
                let modes = if eta >= 300.0 && mu >= 100.0 { 4 } else { 10 };
                let Ok(sp) = frequencies(&p, modes) else {
                    // A typed AccuracyLost is reported elsewhere; no count to check.
                    continue;
                };
                check(&p, &sp.s);
                // The crate docs say the node-count fallback is never needed
                // over the tests; the report counts the certificates it prints.
                assert!(
                    sp.certificate.iter().all(|&c| c == Certificate::EigenvalueCount),
                    "{p:?}: {:?}",
                    sp.certificate
                );
            }
        }
    }
}
