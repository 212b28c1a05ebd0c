//! Assumed-mode bases: the shape functions `phi_k(xi)` of the expansion
//! `u(x, t) = sum_k phi_k(x / l) q_k(t)`.
//!
//! The choices, all clamped at the root (`phi(0) = phi'(0) = 0`) and
//! normalised to `max |phi| = 1` with `phi(1) > 0`:
//!
//! * [`Basis::Static`]: the non-rotating cantilever modes *with the tip
//!   mass* (the seed problem at `eta = 0`; `alpha` plays no role there).
//! * [`Basis::Rotating`]: the exact modes of the seed problem at a design
//!   `eta` (seed eq. 20 with eq. 9's free-end condition), for the beam's
//!   own `alpha` and `mu` -- the seed's point that modes change with speed.
//!
//! * [`Basis::Enriched`]: spin-agnostic like the static basis, but each
//!   of its first `ceil(n/2)` static modes `phi_j` brings its *centrifugal
//!   static correction* `K^-1 G phi_j`, the static response of the beam to
//!   the load that the centrifugal tension (seed eq. 6) puts on `phi_j`,
//!   for `j = 1..=floor(n/2)`. The space they span holds the first-order
//!   change of each mode with `eta^2` in quasi-static form, for any spin,
//!   hub radius and tip mass (`G` has both). The `n` functions are that
//!   space's own non-rotating modes (its Ritz eigenvectors of `K` and the
//!   mass), so the mass and stiffness stay diagonal. Measured
//!   (`tests/convergence.rs`): at `n = 8`, `eta <= 10`, `alpha, mu <= 1`
//!   every `omega_1`, `omega_2` in both planes is within 1e-5 of exact
//!   (the static basis: 1.8e-3), 7e-7 at `n = 10`.
//!
//! * [`Basis::Polynomial`]: the clamped polynomials of degree `<= n + 1`
//!   (`n` integrated Legendre functions), as their space's own
//!   non-rotating modes: no free-end condition is built in. Measured
//!   (`tests/extensible.rs`): the extensible SecondOrder in-plane shift at
//!   eta = 10, `K = 1e3` is within `1e-9` of the independent beam at
//!   `n = 10` here; on the static basis it is `3.0e-5` off at `n = 12` and
//!   still `2.2e-5` at `n = 16` (the law's free end `v'' = v' lambda' /
//!   lambda`, which the modes' `v''(1) = 0` reach only algebraically).
//!
//! Both planes use the same functions: the in-plane and out-of-plane
//! eigenproblems share their eigenfunctions (`MODEL.md`: they differ only
//! by the shift `s = omega^2 + eta^2`).
//!
//! These are the uniform beam's shapes. A beam built from a section table
//! ([`crate::SectionBuilder`]) has the table's own static, rotating and
//! enriched shapes instead, computed for the table itself
//! ([`crate::section`], "Basis").
//!
//! ## Where the shapes come from
//!
//! For `n <= 10` and parameters inside the exact solver's validated range
//! (`eta <= 1000`, `alpha <= 10`, `mu <= 100`) they are
//! [`flexhub_exact::mode_shape`]. Otherwise ([`ShapeSource::Ritz`]) they
//! are computed here (and always for [`Basis::Enriched`]): the first `n` eigenvectors of a large polynomial
//! Rayleigh-Ritz model of the same eigenproblem (`n + 24` integrated
//! Legendre functions `psi_j'' = P_j(2 xi - 1)`, `psi_j(0) = psi_j'(0) = 0`,
//! whose stiffness matrix is diagonal). Its low modes agree with the exact
//! ones to about 1e-10 (tested) up to `eta ~ 100`, so the two sources are
//! interchangeable there. Above, its polynomials of degree `<= n + 25`
//! cannot hold the modes' boundary layer at the clamp (width `1 / (eta
//! sqrt(g(0)))`, [`Problem::layer_width`]): a rotating basis of `n = 12`
//! (this source) at its design `eta` has `omega_1` out of plane 2e-8 above
//! exact at `eta = 300` and 4.4e-5 at `eta = 1000` (`n = 10`, the exact
//! source: round-off; measured with `flexhub modal`, session 13). If the
//! exact solver reports an error, the Ritz source is used instead.
//!
//! The exact shapes' layers are why [`crate::matrices`] grades its
//! quadrature's end panels by the shapes' layer width.

use crate::matrices::ModalIntegrals;
use crate::{linalg, BeamError};
use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::{Plane, Problem};
use nalgebra::{DMatrix, DVector};

/// Which assumed modes to expand the deflection in.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub enum Basis {
    /// Non-rotating clamped-free modes with the tip mass (`eta = 0`).
    #[default]
    Static,
    /// Exact modes of the spinning beam at the nondimensional rotation
    /// parameter `design_eta = Omega_d sqrt(rhoA l^4 / EI)` (in-plane `EI`).
    /// On a uniform beam these are the in-plane modes, so with `ei_out !=
    /// ei` the out-of-plane frequencies are not exact at `Omega_d` (its flap
    /// modes are the in-plane ones at `Omega_d sqrt(ei / ei_out)`); a
    /// section table's rotating basis splits between the planes instead and
    /// holds the first `n/2` modes of each exactly ([`crate::section`]).
    Rotating {
        /// Design rotation parameter `eta_d >= 0` \[-\].
        design_eta: f64,
    },
    /// The first `ceil(n/2)` static modes with the centrifugal static
    /// corrections `K^-1 G phi_j` of the first `floor(n/2)` (module docs):
    /// independent of the spin, converging fast at high `eta` and with
    /// heavy tip masses.
    Enriched,
    /// The polynomials of degree `<= n + 1` clamped at the root (the span
    /// of `n` integrated Legendre functions, rotated onto their own
    /// non-rotating modes): no free-end condition is built in, so it also
    /// converges fast where the natural conditions are not the
    /// inextensible beam's, as for the stretch-scaled bending law of an
    /// extensible [`crate::Model::SecondOrder`] beam (`(v'/lambda)' = 0`
    /// at the tip, [`crate::axial`]), on which the modal bases converge
    /// only algebraically.
    Polynomial,
}

impl Basis {
    /// The `eta` at which the basis functions are modes (0 for [`Basis::Static`]
    /// and for [`Basis::Enriched`] and [`Basis::Polynomial`], whose
    /// functions are their spaces' non-rotating modes).
    #[must_use]
    pub fn design_eta(&self) -> f64 {
        match *self {
            Basis::Static | Basis::Enriched | Basis::Polynomial => 0.0,
            Basis::Rotating { design_eta } => design_eta,
        }
    }
}

/// Where a basis' shape functions were computed.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ShapeSource {
    /// [`flexhub_exact::mode_shape`].
    Exact,
    /// This crate's polynomial Rayleigh-Ritz eigenvectors.
    Ritz,
}

/// Extra Ritz functions beyond the number of modes wanted.
const RITZ_EXTRA: usize = 24;

/// A set of `n` shape functions, evaluable on `\[0, 1\]`.
pub(crate) enum Shapes {
    Exact(Vec<flexhub_exact::ModeShape>),
    /// Coefficients (Ritz functions x modes) on the integrated Legendre functions.
    Ritz(DMatrix<f64>),
    /// A section table's own shapes on its piecewise functions ([`crate::section_basis`]).
    Table(Box<crate::section_basis::TableShapes>),
}

/// `(psi_j, psi_j', psi_j'')` for `j < m` at `xi` (derivatives in `xi`).
pub(crate) fn legendre_functions(m: usize, xi: f64, out: &mut Vec<[f64; 3]>) {
    let y = 2.0 * xi - 1.0;
    let mut p = vec![0.0; m + 2];
    p[0] = 1.0;
    if m + 2 > 1 {
        p[1] = y;
    }
    for k in 2..m + 2 {
        let kf = k as f64;
        p[k] = ((2.0 * kf - 1.0) * y * p[k - 1] - (kf - 1.0) * p[k - 2]) / kf;
    }
    // Q_k = int_{-1}^y P_k, R_k = int_{-1}^y Q_k.
    let mut q = vec![0.0; m + 1];
    q[0] = y + 1.0;
    for k in 1..=m {
        q[k] = (p[k + 1] - p[k - 1]) / (2.0 * k as f64 + 1.0);
    }
    out.clear();
    for k in 0..m {
        let r =
            if k == 0 { 0.5 * (y + 1.0) * (y + 1.0) } else { (q[k + 1] - q[k - 1]) / (2.0 * k as f64 + 1.0) };
        out.push([0.25 * r, 0.5 * q[k], p[k]]);
    }
}

impl Shapes {
    /// Builds `n` shapes of `basis` for tip-mass ratio `mu` and hub ratio `alpha`.
    pub(crate) fn new(basis: Basis, n: usize, alpha: f64, mu: f64) -> Result<(Self, ShapeSource), BeamError> {
        let eta = basis.design_eta();
        if basis == Basis::Enriched {
            return Ok((Shapes::Ritz(enriched_modes(n, alpha, mu)?), ShapeSource::Ritz));
        }
        if basis == Basis::Polynomial {
            let gal = Galerkin::new(n, alpha, mu);
            let (_, vecs) = linalg::sym_generalized(&gal.k, &gal.a)?;
            return Ok((Shapes::Ritz(normalised(vecs)?), ShapeSource::Ritz));
        }
        if n <= flexhub_exact::MAX_MODES {
            if let Ok(problem) = Problem::new(Plane::OutOfPlane, eta, alpha, mu) {
                let shapes: Result<Vec<_>, _> =
                    (1..=n).map(|k| flexhub_exact::mode_shape(&problem, k)).collect();
                if let Ok(shapes) = shapes {
                    return Ok((Shapes::Exact(shapes), ShapeSource::Exact));
                }
            }
        }
        Ok((Shapes::Ritz(ritz_modes(n, eta, alpha, mu)?), ShapeSource::Ritz))
    }

    /// Number of shapes.
    pub(crate) fn len(&self) -> usize {
        match self {
            Shapes::Exact(s) => s.len(),
            Shapes::Ritz(c) => c.ncols(),
            Shapes::Table(t) => t.coefficients.ncols(),
        }
    }

    /// Width of the boundary layers the shapes have at the clamp and the
    /// tip ([`Problem::layer_width`]): the exact rotating modes' at their
    /// design `eta`; infinite for shapes without (the static modes, and
    /// the polynomials of bounded degree of the other sources).
    pub(crate) fn layer_width(&self) -> f64 {
        match self {
            Shapes::Exact(s) => s.iter().map(|m| m.problem.layer_width()).fold(f64::INFINITY, f64::min),
            Shapes::Ritz(_) | Shapes::Table(_) => f64::INFINITY,
        }
    }

    /// `[phi_k, phi_k', phi_k'']` for every shape `k` at `xi`.
    pub(crate) fn eval(&self, xi: f64, out: &mut Vec<[f64; 3]>, scratch: &mut Vec<[f64; 3]>) {
        out.clear();
        match self {
            Shapes::Exact(s) => out.extend(s.iter().map(|m| {
                let y = m.eval(xi);
                [y[0], y[1], y[2]]
            })),
            Shapes::Ritz(c) => {
                legendre_functions(c.nrows(), xi, scratch);
                for k in 0..c.ncols() {
                    let mut v = [0.0; 3];
                    for (j, f) in scratch.iter().enumerate() {
                        for d in 0..3 {
                            v[d] += c[(j, k)] * f[d];
                        }
                    }
                    out.push(v);
                }
            }
            Shapes::Table(t) => t.eval(xi, out, scratch),
        }
    }
}

/// The Galerkin form of seed eq. (20) (out-of-plane; the in-plane modes
/// are the same) on `m` integrated Legendre functions: `(K + eta^2 G) c =
/// s A c`, `A` with the tip mass.
pub(crate) struct Galerkin {
    pub(crate) k: DMatrix<f64>,
    pub(crate) g: DMatrix<f64>,
    pub(crate) a: DMatrix<f64>,
}

impl Galerkin {
    fn new(m: usize, alpha: f64, mu: f64) -> Self {
        // psi products have degree <= 2 (m + 1): m + 3 Gauss points are exact.
        let rule = GaussLegendre::new(m + 3);
        let mut f = Vec::new();
        let (mut a, mut k, mut g) = (DMatrix::zeros(m, m), DMatrix::zeros(m, m), DMatrix::zeros(m, m));
        for (&x, &w) in rule.nodes.iter().zip(&rule.weights) {
            legendre_functions(m, x, &mut f);
            let gx = alpha * (1.0 - x) + 0.5 * (1.0 - x * x) + mu * (1.0 + alpha);
            for i in 0..m {
                for j in 0..m {
                    a[(i, j)] += w * f[i][0] * f[j][0];
                    k[(i, j)] += w * f[i][2] * f[j][2];
                    g[(i, j)] += w * gx * f[i][1] * f[j][1];
                }
            }
        }
        legendre_functions(m, 1.0, &mut f);
        for i in 0..m {
            for j in 0..m {
                a[(i, j)] += mu * f[i][0] * f[j][0];
            }
        }
        Self { k, g, a }
    }
}

/// First `n` modes of the seed eigenproblem at `eta` by Rayleigh-Ritz on
/// `n + RITZ_EXTRA` integrated Legendre functions ([`Galerkin`]).
fn ritz_modes(n: usize, eta: f64, alpha: f64, mu: f64) -> Result<DMatrix<f64>, BeamError> {
    let gal = Galerkin::new(n + RITZ_EXTRA, alpha, mu);
    let stiff = &gal.k + &gal.g * (eta * eta);
    let (_, vecs) = linalg::sym_generalized(&stiff, &gal.a)?;
    normalised(vecs.columns(0, n).into_owned())
}

/// [`Basis::Enriched`]: the static modes `phi_1..phi_p`, `p = ceil(n/2)`,
/// and `K^-1 G phi_j` for `j <= n - p`, on `n + RITZ_EXTRA` integrated
/// Legendre functions ([`enriched_from`]).
fn enriched_modes(n: usize, alpha: f64, mu: f64) -> Result<DMatrix<f64>, BeamError> {
    enriched_from(&Galerkin::new(n + RITZ_EXTRA, alpha, mu), n)
}

/// The enriched space of `n` functions of a Galerkin model (`K`, `G`,
/// `A` on its Legendre functions: the uniform seed problem's or a section
/// table's): its first `ceil(n/2)` modes of `K c = s A c` and `K^-1 G`
/// of the first `floor(n/2)`, as the space's own modes ([`own_modes`]).
pub(crate) fn enriched_from(gal: &Galerkin, n: usize) -> Result<DMatrix<f64>, BeamError> {
    normalised(own_modes(enriched_space(gal, n)?, &gal.k, &gal.a)?)
}

/// The `n` vectors of the enriched space ([`enriched_from`]), not yet orthonormal.
pub(crate) fn enriched_space(gal: &Galerkin, n: usize) -> Result<Vec<DVector<f64>>, BeamError> {
    let (_, modes) = linalg::sym_generalized(&gal.k, &gal.a)?;
    let stiffness = gal.k.clone().cholesky().ok_or(BeamError::Singular { what: "Ritz stiffness matrix" })?;
    let p = n.div_ceil(2);
    let mut space: Vec<DVector<f64>> = (0..p).map(|j| modes.column(j).into_owned()).collect();
    space.extend((0..n - p).map(|j| stiffness.solve(&(&gal.g * modes.column(j)))));
    Ok(space)
}

/// The space of the Legendre coefficient vectors `space`, made
/// `A`-orthonormal (modified Gram-Schmidt, twice) and rotated onto its own
/// modes of `K c = s A c` (unnormalised).
pub(crate) fn own_modes(
    space: Vec<DVector<f64>>,
    k: &DMatrix<f64>,
    a: &DMatrix<f64>,
) -> Result<DMatrix<f64>, BeamError> {
    let mut basis: Vec<DVector<f64>> = Vec::with_capacity(space.len());
    for mut v in space {
        for _ in 0..2 {
            for u in &basis {
                let c = u.dot(&(a * &v));
                v.axpy(-c, u, 1.0);
            }
        }
        let norm = v.dot(&(a * &v)).sqrt();
        if !(norm > 0.0 && norm.is_finite()) {
            return Err(BeamError::Singular { what: "enriched basis (dependent corrections)" });
        }
        basis.push(v / norm);
    }
    let v = DMatrix::from_columns(&basis);
    let (_, y) = linalg::sym_generalized(&(v.transpose() * k * &v), &(v.transpose() * a * &v))?;
    Ok(v * y)
}

/// Scales each column of Legendre coefficients to `max |phi| = 1` on a
/// fine grid with `phi(1) > 0`.
pub(crate) fn normalised(mut c: DMatrix<f64>) -> Result<DMatrix<f64>, BeamError> {
    let m = c.nrows();
    let mut f = Vec::new();
    let samples = 2001;
    let (mut peaks, mut tips) = (vec![0.0_f64; c.ncols()], vec![0.0; c.ncols()]);
    for s in 0..samples {
        let x = s as f64 / (samples - 1) as f64;
        legendre_functions(m, x, &mut f);
        for col in 0..c.ncols() {
            let v: f64 = (0..m).map(|j| c[(j, col)] * f[j][0]).sum();
            peaks[col] = peaks[col].max(v.abs());
            if s == samples - 1 {
                tips[col] = v;
            }
        }
    }
    for col in 0..c.ncols() {
        let (peak, tip) = (peaks[col], tips[col]);
        let scale = if tip < 0.0 { -1.0 / peak } else { 1.0 / peak };
        if !scale.is_finite() {
            return Err(BeamError::Singular { what: "Ritz mode normalisation" });
        }
        c.column_mut(col).scale_mut(scale);
    }
    Ok(c)
}

/// The shape functions of a basis, evaluable anywhere on `[0, 1]`
/// ([`crate::FlexBeam::shape_functions`]).
pub struct ShapeFunctions {
    shapes: Shapes,
    scratch: Vec<[f64; 3]>,
}

impl std::fmt::Debug for ShapeFunctions {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("ShapeFunctions").field("modes", &self.shapes.len()).finish_non_exhaustive()
    }
}

impl ShapeFunctions {
    /// `n` shapes of `basis` for the ratios `alpha`, `mu` (as [`ModalBasis::new`]).
    ///
    /// # Errors
    /// As [`ModalBasis::new`].
    pub fn new(basis: Basis, n: usize, alpha: f64, mu: f64) -> Result<Self, BeamError> {
        if n == 0 || n > crate::MAX_BASIS {
            return Err(BeamError::InvalidCount { name: "modes", value: n, reason: "must be in 1..=64" });
        }
        flexhub_check::non_negative("alpha", alpha)?;
        flexhub_check::non_negative("mu", mu)?;
        flexhub_check::non_negative("design_eta", basis.design_eta())?;
        let (shapes, _) = Shapes::new(basis, n, alpha, mu)?;
        Ok(Self { shapes, scratch: Vec::new() })
    }

    /// The functions of built shapes.
    pub(crate) fn from_shapes(shapes: Shapes) -> Self {
        Self { shapes, scratch: Vec::new() }
    }

    /// Number of shapes `n`.
    #[must_use]
    pub fn len(&self) -> usize {
        self.shapes.len()
    }

    /// Always false: there is at least one shape.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// `[phi_k, dphi_k/dxi, d2phi_k/dxi2]` of every shape `k` at `xi` (into `out`, cleared first).
    pub fn eval(&mut self, xi: f64, out: &mut Vec<[f64; 3]>) {
        self.shapes.eval(xi, out, &mut self.scratch);
    }
}

/// A basis with its precomputed nondimensional integrals.
#[derive(Debug, Clone)]
pub struct ModalBasis {
    /// Which modes.
    pub basis: Basis,
    /// Hub radius ratio `alpha = R / l` the shapes were computed for \[-\].
    pub alpha: f64,
    /// Tip mass ratio `mu = M / (rhoA l)` the shapes were computed for \[-\].
    pub mu: f64,
    /// Where the shapes came from.
    pub source: ShapeSource,
    /// The nondimensional integrals of the shapes.
    pub integrals: ModalIntegrals,
}

impl ModalBasis {
    /// Builds `n` shape functions and their integrals.
    ///
    /// # Errors
    /// [`BeamError::InvalidCount`] for `n = 0`; [`BeamError::InvalidParameter`]
    /// for a non-finite or negative `alpha`, `mu` or design `eta`.
    pub fn new(basis: Basis, n: usize, alpha: f64, mu: f64) -> Result<Self, BeamError> {
        if n == 0 {
            return Err(BeamError::InvalidCount {
                name: "modes",
                value: n,
                reason: "need at least one mode",
            });
        }
        if n > crate::MAX_BASIS {
            return Err(BeamError::InvalidCount {
                name: "modes",
                value: n,
                reason: "more than the supported 64 modes",
            });
        }
        flexhub_check::non_negative("alpha", alpha)?;
        flexhub_check::non_negative("mu", mu)?;
        flexhub_check::non_negative("design_eta", basis.design_eta())?;
        let (shapes, source) = Shapes::new(basis, n, alpha, mu)?;
        let integrals = ModalIntegrals::from_shapes(&shapes);
        Ok(Self { basis, alpha, mu, source, integrals })
    }

    /// Number of modes `n`.
    #[must_use]
    pub fn len(&self) -> usize {
        self.integrals.tip.len()
    }

    /// Always false: a basis has at least one mode.
    #[must_use]
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn integrated_legendre_functions_are_clamped_and_consistent() {
        let mut f = Vec::new();
        legendre_functions(6, 0.0, &mut f);
        for v in &f {
            assert!(v[0].abs() < 1e-15 && v[1].abs() < 1e-15);
        }
        // Finite-difference check of psi' and psi''.
        let (x, h) = (0.37, 1e-5);
        let (mut a, mut b, mut c) = (Vec::new(), Vec::new(), Vec::new());
        legendre_functions(6, x - h, &mut a);
        legendre_functions(6, x, &mut b);
        legendre_functions(6, x + h, &mut c);
        for j in 0..6 {
            assert!(((c[j][0] - a[j][0]) / (2.0 * h) - b[j][1]).abs() < 1e-8);
            assert!(((c[j][1] - a[j][1]) / (2.0 * h) - b[j][2]).abs() < 1e-8);
        }
    }
}
