//! Theory T3: the bending energy in the true curvature,
//! `U_b = EI/2 int |t'|^2 dx` with `t = r' / |r'|` the unit tangent and
//! `x` the reference arc length, so that
//!
//! ```text
//! f = |t'|^2 = |r' x r''|^2 / |r'|^4 = (a c - b^2) / a^2,   a = |r'|^2, b = r'.r'', c = |r''|^2
//! ```
//!
//! at each quadrature point, with its gradient and Hessian in `(r', r'')`
//! in closed form (checked against differences of the energy in the
//! tests). A stretch along the tangent (`r''` parallel to `r'`) costs no
//! bending energy, and for `|r'| = 1` `f` is the curvature squared.

use crate::element::{shape_dx, shape_dxx};
use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::{Plane, Section};

/// Gauss points per element for the bending energy of a uniform element:
/// 3, exact for the straight beam's quadratic form (degree 2) and with a
/// relative error `O(h^6)` on the rational density of a bent one.
pub const BENDING_GAUSS_POINTS: usize = 3;

/// One element's bending quadrature: per point the weight `EI w_g le`
/// \[N m^2 m\] and the shape functions' first and second derivatives.
#[derive(Debug, Clone)]
pub struct BendingQuadrature {
    /// `(EI w_g le, [N_a'], [N_a''])` per point.
    pub points: Vec<(f64, [f64; 4], [f64; 4])>,
}

impl BendingQuadrature {
    /// The rule of a uniform element of length `le` \[m\] and stiffness `ei` \[N m^2\].
    #[must_use]
    pub fn new(le: f64, ei: f64) -> Self {
        let rule = GaussLegendre::new(BENDING_GAUSS_POINTS);
        let points = rule
            .nodes
            .iter()
            .zip(&rule.weights)
            .map(|(&t, &w)| (ei * w * le, shape_dx(t, le), shape_dxx(t, le)))
            .collect();
        Self { points }
    }

    /// The rule of the element `[x0, x0 + le]` of a beam of length
    /// `length` \[m\] whose `EI` is the column of `plane` of `table`: the
    /// 4-point Gauss rule on every piece of the element between stations
    /// ([`Section::integrate`], as [`crate::element::tabled`]), exact for
    /// the straight beam's quadratic form.
    #[must_use]
    pub fn tabled(x0: f64, le: f64, length: f64, table: &Section, plane: Plane) -> Self {
        let mut points = Vec::new();
        table.integrate(x0 / length, (x0 + le) / length, &GaussLegendre::new(4), |xi, w| {
            let t = (xi * length - x0) / le;
            points.push((table.stiffness_at(plane, xi) * w * length, shape_dx(t, le), shape_dxx(t, le)));
        });
        Self { points }
    }
}

fn dot(u: &[f64; 3], v: &[f64; 3]) -> f64 {
    u[0] * v[0] + u[1] * v[1] + u[2] * v[2]
}

/// The density `f = |t'|^2` (module docs) at slope `p = r'` and
/// curvature vector `c = r''`, with `df/dp` and `df/dc`.
#[must_use]
pub fn density(p: &[f64; 3], c: &[f64; 3]) -> (f64, [f64; 3], [f64; 3]) {
    let (a, b, cc) = (dot(p, p), dot(p, c), dot(c, c));
    let x = a * cc - b * b;
    let (a2, a3) = (a * a, a * a * a);
    let fp = std::array::from_fn(|i| 2.0 * (cc * p[i] - b * c[i]) / a2 - 4.0 * x * p[i] / a3);
    let fc = std::array::from_fn(|i| 2.0 * (a * c[i] - b * p[i]) / a2);
    (x / a2, fp, fc)
}

/// The second derivatives of [`density`]: `(d2f/dp dp, d2f/dp dc, d2f/dc dc)`,
/// the middle one indexed `[i][j] = d2f / dp_i dc_j`.
#[must_use]
pub fn density_hessian(p: &[f64; 3], c: &[f64; 3]) -> [[[f64; 3]; 3]; 3] {
    let (a, b, cc) = (dot(p, p), dot(p, c), dot(c, c));
    let x = a * cc - b * b;
    let (a2, a3, a4) = (a * a, a * a * a, a * a * a * a);
    let g: [f64; 3] = std::array::from_fn(|i| cc * p[i] - b * c[i]);
    let mut h = [[[0.0; 3]; 3]; 3];
    for i in 0..3 {
        for j in 0..3 {
            let delta = if i == j { 1.0 } else { 0.0 };
            h[0][i][j] = 2.0 * (cc * delta - c[i] * c[j]) / a2
                - 8.0 * (g[i] * p[j] + p[i] * g[j]) / a3
                - 4.0 * x * delta / a3
                + 24.0 * x * p[i] * p[j] / a4;
            h[1][i][j] =
                (-4.0 * p[i] * c[j] - 2.0 * c[i] * p[j] - 2.0 * b * delta) / a2 + 8.0 * b * p[i] * p[j] / a3;
            h[2][i][j] = 2.0 * (a * delta - p[i] * p[j]) / a2;
        }
    }
    h
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // index loops mirror the derivatives
mod tests {
    use super::*;

    /// The gradient and Hessian are the derivatives of the density:
    /// central differences agree to their `O(h^2)` truncation; a pure
    /// stretch has no bending energy; a unit-speed circle of radius `rho`
    /// has `f = 1 / rho^2`.
    #[test]
    fn density_derivatives_and_values() {
        let (p, c) = ([1.1, -0.3, 0.2], [0.4, 0.7, -0.5]);
        let (f, fp, fc) = density(&p, &c);
        let h = density_hessian(&p, &c);
        let step = 1e-6;
        for k in 0..6 {
            let shift = |s: f64| {
                let (mut p2, mut c2) = (p, c);
                if k < 3 {
                    p2[k] += s;
                } else {
                    c2[k - 3] += s;
                }
                density(&p2, &c2)
            };
            let (plus, minus) = (shift(step), shift(-step));
            let fd = (plus.0 - minus.0) / (2.0 * step);
            let exact = if k < 3 { fp[k] } else { fc[k - 3] };
            assert!((fd - exact).abs() < 1e-8, "gradient {k}: {fd} vs {exact}");
            for j in 0..3 {
                let fd_p = (plus.1[j] - minus.1[j]) / (2.0 * step);
                let fd_c = (plus.2[j] - minus.2[j]) / (2.0 * step);
                let (hp, hc) =
                    if k < 3 { (h[0][k][j], h[1][k][j]) } else { (h[1][j][k - 3], h[2][k - 3][j]) };
                assert!((fd_p - hp).abs() < 1e-7 && (fd_c - hc).abs() < 1e-7, "hessian {k},{j}");
            }
        }
        assert!(f > 0.0);
        assert!(density(&[1.2, 0.0, 0.0], &[0.3, 0.0, 0.0]).0.abs() < 1e-16);
        let rho = 2.5_f64;
        let (s, co) = 0.7_f64.sin_cos();
        let circle = density(&[-s, co, 0.0], &[-co / rho, -s / rho, 0.0]).0;
        assert!((circle - 1.0 / (rho * rho)).abs() < 1e-15);
    }
}
