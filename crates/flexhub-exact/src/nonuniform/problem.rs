//! The nondimensional problem of a beam with a section table.

use crate::problem::{check, MAX_ALPHA, MAX_ETA, MAX_MU};
use crate::{ExactError, Plane, Section};

/// A validated nondimensional beam with a section table, in one plane.
///
/// Scaled by the **root** values `rhoA_0 = rhoA(0)`, `EI_0 = EI(0)` (of the
/// plane's stiffness column): `xi = x / l`, `m(xi) = rhoA / rhoA_0`,
/// `e(xi) = EI / EI_0`, `eta = Omega sqrt(rhoA_0 l^4 / EI_0)`,
/// `alpha = R / l`, `mu = M / (rhoA_0 l)`; frequencies in units of
/// `sqrt(EI_0 / (rhoA_0 l^4))`. A uniform table gives `m = e = 1` and
/// exactly the groups of [`crate::Problem`].
#[derive(Debug, Clone, PartialEq)]
pub struct SectionProblem {
    plane: Plane,
    eta: f64,
    alpha: f64,
    mu: f64,
    /// Stations, `0 = x_0 < ... < x_n = 1`.
    pub(crate) x: Vec<f64>,
    /// `m(x_j)`.
    pub(crate) m: Vec<f64>,
    /// `e(x_j)`.
    pub(crate) e: Vec<f64>,
    /// `g(x_j)`.
    pub(crate) g: Vec<f64>,
    /// Slopes `dm/dxi` and `de/dxi` of each segment `[x_j, x_{j+1}]`.
    slopes: Vec<(f64, f64)>,
    /// What the compound sweeps need of each segment whatever `s`.
    pub(crate) segments: Vec<super::compound::Segment>,
}

/// `int_0^len m(x0 + u) (alpha + x0 + u) du` for `m(x0 + u) = m0 + dm u`.
fn tension_integral(m0: f64, dm: f64, c: f64, len: f64) -> f64 {
    len * (m0 * c + len * ((m0 + dm * c) / 2.0 + len * dm / 3.0))
}

impl SectionProblem {
    /// The problem of `section` bending in `plane` (its `edge` column
    /// in-plane, `flap` out-of-plane), with the groups of the type docs.
    ///
    /// # Errors
    /// [`ExactError::InvalidParameter`] for `eta` outside `[0, 1000]`,
    /// `alpha` outside `[0, 10]` or `mu` outside `[0, 100]`.
    pub fn new(plane: Plane, eta: f64, alpha: f64, mu: f64, section: &Section) -> Result<Self, ExactError> {
        check("eta", eta, MAX_ETA)?;
        check("alpha", alpha, MAX_ALPHA)?;
        check("mu", mu, MAX_MU)?;
        let x = section.stations().to_vec();
        let (m, e) = section.root_scaled(plane);
        let n = x.len();
        let mut g = vec![mu * (1.0 + alpha); n];
        for j in (0..n - 1).rev() {
            let len = x[j + 1] - x[j];
            g[j] = g[j + 1] + tension_integral(m[j], (m[j + 1] - m[j]) / len, alpha + x[j], len);
        }
        let slopes = (0..n - 1)
            .map(|j| {
                let len = x[j + 1] - x[j];
                ((m[j + 1] - m[j]) / len, (e[j + 1] - e[j]) / len)
            })
            .collect();
        let mut p = Self { plane, eta, alpha, mu, x, m, e, g, slopes, segments: Vec::new() };
        p.segments = super::compound::segments(&p);
        Ok(p)
    }

    /// Bending plane.
    #[must_use]
    pub fn plane(&self) -> Plane {
        self.plane
    }

    /// Rotation parameter `eta` (root values).
    #[must_use]
    pub fn eta(&self) -> f64 {
        self.eta
    }

    /// Hub radius over length.
    #[must_use]
    pub fn alpha(&self) -> f64 {
        self.alpha
    }

    /// Tip mass over `rhoA_0 l`.
    #[must_use]
    pub fn mu(&self) -> f64 {
        self.mu
    }

    /// Stations `0 = xi_0 < ... < xi_n = 1`.
    #[must_use]
    pub fn stations(&self) -> &[f64] {
        &self.x
    }

    /// Mass per length over its root value, `m(xi_j)`, at the stations.
    #[must_use]
    pub fn mass(&self) -> &[f64] {
        &self.m
    }

    /// Bending stiffness in the problem's plane over its root value,
    /// `e(xi_j)`, at the stations.
    #[must_use]
    pub fn stiffness(&self) -> &[f64] {
        &self.e
    }

    /// Segment holding `xi` (the last for `xi = 1`).
    pub(crate) fn segment(&self, xi: f64) -> usize {
        self.x.partition_point(|&s| s <= xi).clamp(1, self.x.len() - 1) - 1
    }

    /// `(m, dm/dxi)` at `xi` within segment `j`.
    pub(crate) fn mass_in(&self, j: usize, xi: f64) -> (f64, f64) {
        let dm = self.slopes[j].0;
        (self.m[j] + dm * (xi - self.x[j]), dm)
    }

    /// `(e, de/dxi)` at `xi` within segment `j`.
    pub(crate) fn stiffness_in(&self, j: usize, xi: f64) -> (f64, f64) {
        let de = self.slopes[j].1;
        (self.e[j] + de * (xi - self.x[j]), de)
    }

    /// Centrifugal tension `g(xi) = int_xi^1 m(s) (alpha + s) ds +
    /// mu (1 + alpha)` (seed eq. 6 with a variable mass) at `xi` within
    /// segment `j`.
    pub(crate) fn tension_in(&self, j: usize, xi: f64) -> f64 {
        let (m, dm) = self.mass_in(j, xi);
        self.g[j + 1] + tension_integral(m, dm, self.alpha + xi, self.x[j + 1] - xi)
    }

    /// Frequency in this plane for an eigenvalue `s` (as [`Plane::omega_from_s`]).
    #[must_use]
    pub fn omega_from_s(&self, s: f64) -> f64 {
        self.plane.omega_from_s(s, self.eta)
    }
}
