//! Chain frequencies converge to the exact continuum frequencies of the
//! seed model (flexhub-exact) at the documented order O(1/N^2) of the
//! root-spring scheme (`Discretisation::RootSpring`), for eta in {0, 5, 10}, both planes, with and
//! without hub radius and tip mass; the naive uniform-spring scheme
//! converges only as O(1/N). Centrifugal stiffening is visible in the chain.
//!
//! Tolerance, derived from the order: if e(N) = C / N^2 (1 + O(1/N)), the
//! Richardson value w_R = (4 w(2N) - w(N)) / 3 removes the leading term,
//! so |w_R - exact| is a small fraction of |e(2N)|. For an observed order p
//! the remaining fraction is (4 - 2^p) / 3: 0.07 at p = 1.92 (our worst
//! measured), 0.32 at p = 1.6, 0.67 at p = 1. Requiring <= 0.25 therefore
//! accepts order 2 and rejects anything below 1.7.

use flexhub_exact::{Plane, Problem};
use flexhub_mujoco::{chain_frequencies, ChainModel, ChainSpec, Discretisation, Method};

const MODES: usize = 3;

fn chain(plane: Plane, n: usize, alpha: f64, mu: f64, eta: f64, scheme: Discretisation) -> Vec<f64> {
    let spec = ChainModel::new(ChainSpec::nondimensional(plane, n, alpha, mu).unwrap())
        .unwrap()
        .with_discretisation(scheme);
    chain_frequencies(&spec, eta, MODES, Method::Linearise).unwrap()
}

fn exact(plane: Plane, alpha: f64, mu: f64, eta: f64) -> Vec<f64> {
    flexhub_exact::frequencies(&Problem::new(plane, eta, alpha, mu).unwrap(), MODES).unwrap().omega
}

#[test]
fn root_spring_scheme_is_second_order() {
    for (alpha, mu) in [(0.0, 0.0), (1.0, 0.0), (0.0, 1.0), (0.5, 0.5)] {
        for plane in [Plane::InPlane, Plane::OutOfPlane] {
            for eta in [0.0, 5.0, 10.0] {
                let ex = exact(plane, alpha, mu, eta);
                let w40 = chain(plane, 40, alpha, mu, eta, Discretisation::RootSpring);
                let w80 = chain(plane, 80, alpha, mu, eta, Discretisation::RootSpring);
                for k in 0..MODES {
                    let e80 = w80[k] - ex[k];
                    let richardson = (4.0 * w80[k] - w40[k]) / 3.0 - ex[k];
                    let p = ((w40[k] - ex[k]) / e80).log2();
                    assert!(
                        richardson.abs() <= 0.25 * e80.abs(),
                        "{plane:?} alpha {alpha} mu {mu} eta {eta} mode {}: e80 {e80:e}, order {p:.3}",
                        k + 1
                    );
                    // Rigid links under-represent the beam: always from below.
                    assert!(e80 < 0.0);
                }
            }
        }
    }
}

#[test]
fn uniform_end_springs_are_first_order() {
    // The observed order log2(e(40)/e(80)) must be 1, not 2: a window of
    // +-0.2 separates the two (measured 0.88..0.98).
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        for eta in [0.0, 10.0] {
            let ex = exact(plane, 0.0, 0.0, eta);
            let w40 = chain(plane, 40, 0.0, 0.0, eta, Discretisation::UniformSprings);
            let w80 = chain(plane, 80, 0.0, 0.0, eta, Discretisation::UniformSprings);
            for k in 0..MODES {
                let p = ((w40[k] - ex[k]) / (w80[k] - ex[k])).log2();
                assert!((0.8..1.2).contains(&p), "{plane:?} eta {eta} mode {}: order {p}", k + 1);
            }
        }
    }
}

#[test]
fn stiffening_and_plane_relation() {
    // Seed: omega rises with eta, and omega_in^2 = omega_out^2 - eta^2 holds
    // for the chain too (the in-plane softening is the same rigid-body
    // centrifugal term), to the O(1/N^2) accuracy of the chain.
    let n = 40;
    let mut last = [0.0; MODES];
    for eta in [0.0, 5.0, 10.0] {
        let out = chain(Plane::OutOfPlane, n, 0.0, 0.0, eta, Discretisation::RootSpring);
        let inp = chain(Plane::InPlane, n, 0.0, 0.0, eta, Discretisation::RootSpring);
        for k in 0..MODES {
            assert!(out[k] > last[k]);
            last[k] = out[k];
            let rel = (inp[k] * inp[k] + eta * eta) / (out[k] * out[k]) - 1.0;
            // Both sides carry O(1/N^2) errors of a few 1e-3 at N = 40.
            assert!(rel.abs() < 1e-2, "eta {eta} mode {}: {rel:e}", k + 1);
        }
    }
}
