//! Invariant: the rapier link chain is a consistent discretisation of the
//! rotating Euler-Bernoulli cantilever. Its frequencies at constant spin
//! (linearised step map, modes identified by shape) converge to the exact ones (flexhub-exact, seed eq. 29) as
//! `N` grows, at second order (`e_N ~ C / N^2`, derived in flexhub-chain's crate docs),
//! in-plane and out-of-plane for `eta` in {0, 5, 10}; and the stiffening is
//! visible: `omega_1(eta = 10) > omega_1(eta = 0)` in both planes.
//!
//! Tolerances: with `e_N = omega_N / omega_exact - 1` and two chains `N`,
//! `2N`, the observed order `log2(e_N / e_2N)` must lie in `2 +- 0.35`: the
//! next term of the error expansion is `O(N^-4)` (the scheme is symmetric),
//! i.e. a relative perturbation `~ (pi k / N)^2 / 12 < 0.1` of the ratio
//! at `N = 8`, mode `k <= 2`, plus the integrator's `5 (omega dt)^2 / 24 < 1e-4`
//! and the linearisation's `< 2e-5` (see `linearise`), giving `|d p| < 0.2`;
//! 0.35 leaves margin for the in-plane cases, whose `omega^2 = omega_out^2 - eta^2`
//! amplifies the error. The Richardson value `(4 omega_2N - omega_N) / 3` must
//! then be at least 4x closer to the exact value than `omega_2N`.

use flexhub_chain::{ChainSpec, Plane, Section};
use flexhub_rapier_chain::{chain_frequencies, LinearSettings};

fn spec(links: usize, plane: Plane) -> ChainSpec {
    ChainSpec::nondimensional(plane, links, 0.0, 0.0).unwrap().with_section(Section::Line)
}

fn exact(plane: Plane, eta: f64, modes: usize) -> Vec<f64> {
    flexhub_exact::frequencies(&flexhub_exact::Problem::new(plane, eta, 0.0, 0.0).unwrap(), modes)
        .unwrap()
        .omega
}

fn check(plane: Plane, eta: f64) -> f64 {
    let modes = 2;
    let ex = exact(plane, eta, modes);
    let s = LinearSettings::default();
    let w8 = chain_frequencies(&spec(8, plane), eta, modes, &s).unwrap();
    let w16 = chain_frequencies(&spec(16, plane), eta, modes, &s).unwrap();
    for k in 0..modes {
        let e8 = w8[k] / ex[k] - 1.0;
        let e16 = w16[k] / ex[k] - 1.0;
        let p = (e8 / e16).log2();
        let rich = (4.0 * w16[k] - w8[k]) / 3.0 / ex[k] - 1.0;
        eprintln!(
            "{plane:?} eta={eta} mode {}: exact {:.6} N=8 {:.6} ({e8:+.3e}) N=16 {:.6} ({e16:+.3e}) order {p:.3} richardson {rich:+.2e}",
            k + 1,
            ex[k],
            w8[k],
            w16[k]
        );
        assert!((p - 2.0).abs() < 0.35, "order {p} for {plane:?} eta={eta} mode {}", k + 1);
        assert!(rich.abs() < e16.abs() / 4.0, "Richardson {rich} vs e16 {e16}");
    }
    w16[0]
}

#[test]
fn out_of_plane_converges_and_stiffens() {
    let w0 = check(Plane::OutOfPlane, 0.0);
    check(Plane::OutOfPlane, 5.0);
    let w10 = check(Plane::OutOfPlane, 10.0);
    assert!(w10 > w0 * 3.0, "stiffening: {w10} vs {w0}");
}

#[test]
fn in_plane_converges_and_stiffens() {
    let w0 = check(Plane::InPlane, 0.0);
    check(Plane::InPlane, 5.0);
    let w10 = check(Plane::InPlane, 10.0);
    assert!(w10 > w0, "stiffening: {w10} vs {w0}");
}
