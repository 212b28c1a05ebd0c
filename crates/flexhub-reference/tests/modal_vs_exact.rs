//! Invariant: the reference beam's small vibrations about the steady spin
//! converge to the exact frequencies of the seed model (flexhub-exact,
//! accurate to 1e-10) in both planes, for several eta, alpha and mu, as
//! the mesh is refined and as EA grows:
//! - in the elements N, at the cubic-Hermite eigenvalue order h^4 (theory:
//!   the error of omega^2 is O(h^(2(p+1-m))) = O(h^4) for p = 3, m = 2),
//!   measured from N = 4, 8, 16; and the Richardson estimate
//!   |omega_8 - omega_16| / (2^4 - 1) bounds the true error at N = 16
//!   within a factor 3;
//! - in K = EA l^2 / EI, like 1/K (the extensible beam's stretch).

use flexhub_exact::{frequencies, Plane, Problem};
use flexhub_reference::modal;

/// K far enough in the inextensible limit that its 1/K effect (measured
/// below: at most 1e-3 relative at K = 1e5, so 1e-8 at 1e10) is far
/// below the N = 16 discretisation error.
const STIFF: f64 = 1e10;

const CASES: [(f64, f64, f64); 6] =
    [(0.0, 0.0, 0.0), (2.0, 0.0, 0.0), (5.0, 0.5, 0.2), (10.0, 0.0, 0.0), (10.0, 1.0, 1.0), (4.0, 0.0, 5.0)];

fn omegas(problem: &Problem, n: usize, k: f64) -> Vec<f64> {
    modal(problem, n, k, 2).expect("modal").iter().map(|m| m.omega).collect()
}

#[test]
fn frequencies_converge_at_order_four_in_the_elements() {
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        for &(eta, alpha, mu) in &CASES {
            let p = Problem::new(plane, eta, alpha, mu).expect("problem");
            let exact = frequencies(&p, 2).expect("exact").omega;
            let w: Vec<Vec<f64>> = [4, 8, 16].iter().map(|&n| omegas(&p, n, STIFF)).collect();
            for k in 0..2 {
                let err: Vec<f64> = w.iter().map(|w| (w[k] / exact[k] - 1.0).abs()).collect();
                let order = (err[1] / err[2]).log2();
                let richardson = (w[1][k] - w[2][k]).abs() / exact[k] / 15.0;
                println!(
                    "{plane:?} eta={eta} alpha={alpha} mu={mu} mode {}: errors {err:?}, order {order:.2}, richardson {richardson:.2e}",
                    k + 1
                );
                assert!(order > 3.5, "order {order} below the cubic-Hermite 4");
                assert!(err[2] <= 3.0 * richardson, "error {} vs estimate {richardson}", err[2]);
            }
        }
    }
}

/// In-plane, the extensible beam's shift is dominated by the Coriolis
/// coupling of bending to the axial modes (frequencies ~ sqrt(K)), a
/// `1/K` effect that lowers omega: the shift falls tenfold per decade of K.
/// Out of plane the only coupling is the tension's, and the shift is much
/// smaller and falls more slowly at a fixed mesh (measured: about
/// `K^-0.6` at N = 32, the two-point axial quadrature's tension at
/// finite `K h^2`); it is asserted to fall monotonically.
#[test]
fn frequencies_converge_as_k_grows() {
    // N = 32: its discretisation error (5e-7 in-plane at eta = 10, from the
    // order test's h^4) is 100 times below the K = 1e6 shift.
    let n = 32;
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        for &(eta, alpha, mu) in &[(10.0, 0.0, 0.0), (5.0, 0.5, 0.2)] {
            let p = Problem::new(plane, eta, alpha, mu).expect("problem");
            let limit = omegas(&p, n, 1e9);
            let shift = |k: f64| omegas(&p, n, k)[0] / limit[0] - 1.0;
            let s: Vec<f64> = [1e4, 1e5, 1e6, 1e7, 1e8].iter().map(|&k| shift(k)).collect();
            println!("{plane:?} eta={eta} alpha={alpha} mu={mu}: shift K=1e4..1e8 {s:?}");
            match plane {
                Plane::InPlane => {
                    let ratio = s[1] / s[2];
                    assert!(s[1] < 0.0 && s[2] < 0.0, "Coriolis coupling lowers omega");
                    assert!((8.0..12.5).contains(&ratio), "shift ratio {ratio} for a factor 10 in K");
                }
                Plane::OutOfPlane => {
                    for w in s.windows(2) {
                        assert!(w[1].abs() < w[0].abs(), "out-of-plane shifts {s:?}");
                    }
                }
            }
        }
    }
}
