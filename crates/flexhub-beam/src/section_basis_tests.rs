//! The table's rotating basis at its design speed up to `eta = 1000`
//! (issue 17): its frequencies are the exact solver's
//! ([`flexhub_exact::nonuniform::frequencies`]) to a bound made of the
//! exact solver's own error estimate and the rounding of the model's
//! matrices and eigen-solves, derived below; no other basis falls below
//! the exact frequencies by more than that bound.
//!
//! Why nothing else enters the bound: the model's integrals are exact
//! (`B + 4` Gauss points on every piece, module docs), so a Ritz value of
//! the model is at or above the exact eigenvalue, and the shapes' own
//! error (the model's discretisation, the eigenvectors' rounding) lifts it
//! only; what can take a frequency *below* exact is the rounding of the
//! numbers the last eigen-solve sees. The rotating basis at its design
//! speed holds the model's own first modes, so above exact it is the
//! model's discretisation error, which the graded end pieces
//! ([`super::graded_ends`]) bring below the same rounding (the claim this
//! test checks; on the session 13 code it was `+1e-4` of `s` at
//! `eta = 1000`).
//!
//! The rounding, per shape `c` (a column of the coefficients on the
//! model's `N` functions) and matrix `X` (the plane's `K + Omega^2 G_W`,
//! and `M`): an entry `X_ij` is a sum of at most `2 (B + 4)` Gauss terms
//! (a function spans two pieces), each a product of four or five numbers,
//! so its error is at most `gamma_(2B + 13)` times the sum of the terms'
//! magnitudes, which is `<= sqrt(X_ii X_jj)` by Cauchy-Schwarz (each
//! matrix is a positive-weighted sum of products `f_i f_j`); the
//! projection `c^T (X c)` adds `gamma_(2N) |c|^T |X| |c|`, with `|X_ij| <=
//! sqrt(X_ii X_jj)` too. Both are at most `gamma (sum_i |c_i|
//! sqrt(X_ii))^2`, so relative to `c^T X c` the rounding of the Rayleigh
//! quotient `s = c^T K c / c^T M c` is at most `(2B + 13 + 2N) EPSILON
//! (R_K + R_M)` with the cancellation ratio `R_X = (sum_i |c_i|
//! sqrt(X_ii))^2 / c^T X c` (first order in `EPSILON`). The final `n x n`
//! eigen-solve is backward stable (`crate::linalg`: Cholesky and a
//! residual of at most `16 n EPSILON ||A||_F`): `32 n EPSILON ||s||_2 /
//! s_k` of mode `k`. The exact solver's estimate counts twice (an
//! estimate, as in `tests/high_eta.rs`); in plane the relative error of
//! the frequency is `s / (2 omega^2)` times that of `s`.
//!
//! The residual *below* exact that session 13 saw (`-1e-11` of `s` at
//! `eta = 1000`) is this rounding: the exact solver's estimate there is
//! `1e-15` (and its section and uniform solvers agree to `1e-14`), the
//! quadrature is exact, and the measured `R_K` of the graded model's first
//! mode makes the bound above it (the worst ratio is printed).

use super::TableModel;
use crate::{BaseMotion, Basis, FlexBeam, SectionBuilder};
use flexhub_exact::{nonuniform, Plane, Section, SectionBeam, SectionSpectrum};
use nalgebra::{DMatrix, DVectorView};

/// An isotropic uniform two-station table and an isotropic tapered one
/// (the `tapered_link` model's mass and edge columns, a hub and a tip
/// mass): isotropic so that the rotating basis, the in-plane modes at the
/// design spin, holds the modes of both planes.
fn tables() -> Vec<(&'static str, SectionBeam)> {
    let uniform = Section::uniform(3.0, 5.0e3, 5.0e3).unwrap();
    let ei = vec![4.0e4, 1.8e4, 6.0e3];
    let tapered = Section::new(vec![0.0, 0.5, 1.0], vec![3.0, 2.1, 1.2], ei.clone(), ei).unwrap();
    vec![
        ("uniform", SectionBeam::new(uniform, 2.0, 0.0, 0.0).unwrap()),
        ("tapered", SectionBeam::new(tapered, 1.2, 0.1, 0.5).unwrap()),
    ]
}

/// `R_X = (sum_i |c_i| sqrt(X_ii))^2 / c^T X c` (module docs).
fn cancellation(x: &DMatrix<f64>, c: DVectorView<f64>) -> f64 {
    let scale: f64 = c.iter().enumerate().map(|(i, ci)| ci.abs() * x[(i, i)].sqrt()).sum();
    scale * scale / c.dot(&(x * c))
}

/// The beam of `basis` with `n` shapes, and its spin per unit design `eta`.
fn beam(table: &SectionBeam, n: usize, basis: Basis) -> (FlexBeam, f64) {
    let builder = SectionBuilder::new(table).modes(n).basis(basis);
    let p = builder.parameters();
    (builder.build().unwrap(), (p.ei / (p.rho_a * p.length.powi(4))).sqrt())
}

/// The relative errors of `s` of the first `k` modes of `beam` in `plane`
/// at the spin `spin` against the exact `spectrum` (with `scale`, the
/// table's frequency scale).
fn s_errors(
    beam: &FlexBeam,
    plane: Plane,
    spin: f64,
    exact: &SectionSpectrum,
    scale: f64,
    k: usize,
) -> Vec<f64> {
    let omega2 = beam.plane_eigenvalues(plane, &BaseMotion::spin_z(spin, 0.0)).unwrap();
    (0..k).map(|j| (omega2[j] / (scale * scale) - exact.omega[j] * exact.omega[j]) / exact.s[j]).collect()
}

/// The rounding bound on each mode's relative error of `s` (module docs)
/// for the `n` shapes of `basis` on `table` evaluated at the spin `spin`,
/// without the exact solver's part.
fn rounding_bound(table: &SectionBeam, plane: Plane, n: usize, basis: Basis, spin: f64) -> Vec<f64> {
    let per_eta = beam(table, 1, Basis::Static).1;
    let model = TableModel::new(table, n, basis.design_eta() * per_eta);
    let shapes = model.shapes(basis, n, per_eta, true).unwrap();
    let m = &model.matrices;
    let k = match plane {
        Plane::InPlane => &m.stiffness_y,
        Plane::OutOfPlane => &m.stiffness_z,
    } + &m.geometric_spin * (spin * spin);
    let c = &shapes.coefficients;
    let terms = (2 * shapes.bubbles + 13 + 2 * c.nrows()) as f64 * f64::EPSILON;
    let s: Vec<f64> = (0..n)
        .map(|j| c.column(j).dot(&(&k * c.column(j))) / c.column(j).dot(&(&m.mass * c.column(j))))
        .collect();
    let norm = s.iter().map(|s| s * s).sum::<f64>().sqrt();
    (0..n)
        .map(|j| {
            let r = cancellation(&k, c.column(j)) + cancellation(&m.mass, c.column(j));
            terms * r + 32.0 * n as f64 * f64::EPSILON * norm / s[j]
        })
        .collect()
}

/// The whole bound on mode `j`'s relative error of `s`: the exact
/// solver's estimate (of `omega`, counted twice) and the rounding.
fn bound(exact: &SectionSpectrum, rounding: &[f64], j: usize) -> f64 {
    4.0 * exact.error_estimate[j] * exact.omega[j].powi(2) / exact.s[j] + rounding[j]
}

const ETAS: [f64; 5] = [30.0, 100.0, 300.0, 600.0, 1000.0];

#[test]
fn the_tables_rotating_basis_reproduces_the_exact_frequencies_up_to_eta_1000() {
    let mut worst = 0.0_f64;
    for (name, table) in tables() {
        for eta in ETAS {
            // `eta` of the exact problem (the root's values); the spin it is.
            let spin = eta * table.frequency_scale(Plane::InPlane);
            for plane in [Plane::OutOfPlane, Plane::InPlane] {
                let exact = nonuniform::frequencies(&table.problem_at_eta(plane, eta).unwrap(), 4).unwrap();
                let scale = table.frequency_scale(plane);
                for n in [1, 4, 10] {
                    let per_eta = beam(&table, 1, Basis::Static).1;
                    let basis = Basis::Rotating { design_eta: spin / per_eta };
                    let got = s_errors(&beam(&table, n, basis).0, plane, spin, &exact, scale, n.min(4));
                    let rounding = rounding_bound(&table, plane, n, basis, spin);
                    for (j, e) in got.iter().enumerate() {
                        let tol = bound(&exact, &rounding, j);
                        println!(
                            "{name} eta {eta} {plane:?} n {n} mode {}: s {e:+.2e}, bound {tol:.1e} ({:.2})",
                            j + 1,
                            e.abs() / tol
                        );
                        worst = worst.max(e.abs() / tol);
                        assert!(
                            e.abs() <= tol,
                            "{name} eta {eta} {plane:?} n {n} mode {}: {e:e} > {tol:e}",
                            j + 1
                        );
                    }
                }
            }
        }
    }
    println!("worst |error| / bound: {worst:.2}");
}

/// Off their design speed (a rotating basis at half the spin or at
/// `eta = 1000`, the static and the enriched basis) the table's bases are
/// Ritz approximations: never below the exact frequencies by more than
/// the rounding bound.
#[test]
fn the_tables_bases_never_fall_below_exact_at_high_eta() {
    for (name, table) in tables() {
        let per_eta = beam(&table, 1, Basis::Static).1;
        for eta in [300.0, 1000.0] {
            let spin = eta * table.frequency_scale(Plane::InPlane);
            for plane in [Plane::OutOfPlane, Plane::InPlane] {
                let exact = nonuniform::frequencies(&table.problem_at_eta(plane, eta).unwrap(), 4).unwrap();
                let scale = table.frequency_scale(plane);
                let bases = [
                    Basis::Rotating { design_eta: 0.5 * spin / per_eta },
                    Basis::Rotating { design_eta: 1000.0 * table.frequency_scale(Plane::InPlane) / per_eta },
                    Basis::Static,
                    Basis::Enriched,
                ];
                for basis in bases {
                    let got = s_errors(&beam(&table, 6, basis).0, plane, spin, &exact, scale, 4);
                    let rounding = rounding_bound(&table, plane, 6, basis, spin);
                    for (j, e) in got.iter().enumerate() {
                        let tol = bound(&exact, &rounding, j);
                        println!(
                            "{name} eta {eta} {plane:?} {basis:?} mode {}: s {e:+.2e} (bound {tol:.1e})",
                            j + 1
                        );
                        assert!(
                            *e >= -tol,
                            "below exact: {name} eta {eta} {plane:?} {basis:?} mode {}: {e:e}",
                            j + 1
                        );
                    }
                }
            }
        }
    }
}
