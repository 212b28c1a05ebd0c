//! One ANCF cable element: cubic Hermite interpolation of the centreline
//! between two nodes, each carrying its position `r` and slope `r' = dr/dx`
//! (theory T1), its constant mass and bending matrices (T2, T3), its
//! gravity load (T5), and the axial strain energy at its Gauss points (T4).
//!
//! Everything here is *scalar*: the element's four scalar shape
//! functions `N_a(x)` act on each Cartesian component alike
//! (`r(x) = sum_a N_a(x) e_a` with `e_a` the nodal 3-vectors
//! `r_i, r'_i, r_j, r'_j`), so a 12 x 12 element matrix is the 4 x 4
//! scalar one here times the 3 x 3 identity.

use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::{Plane, Section};

/// Gauss points per element for the axial energy: 2, reduced
/// integration (theory T4). Exact integration of `eps^2` (5 points)
/// locks: near the inextensible limit a cubic field cannot keep
/// `|r'| = 1` at 5 points of a bent element, and the penalty `EA`
/// stiffens the bending (measured: the Kane peak at 8 elements moves by
/// 5e-3 relative from `K = 1e5` to `1e9`). Two points are as many
/// constraints per element as the element has axial unknowns; the one
/// axial mode they do not see (`u'` vanishing at both points of every
/// element, equal at every node) has no bending energy either (a stretch
/// along the tangent does not bend, `crate::curvature`), which the
/// root's free stretch would otherwise leave without energy: the
/// [`RootStrain`] condition holds it.
pub const AXIAL_GAUSS_POINTS: usize = 2;

/// Theory T1: the cubic Hermite shape functions on an element of length
/// `le` at `xi = x / le` in `[0, 1]`, ordered `[r_i, r'_i, r_j, r'_j]`.
#[must_use]
pub fn shape(xi: f64, le: f64) -> [f64; 4] {
    let (x2, x3) = (xi * xi, xi * xi * xi);
    [1.0 - 3.0 * x2 + 2.0 * x3, le * (xi - 2.0 * x2 + x3), 3.0 * x2 - 2.0 * x3, le * (x3 - x2)]
}

/// Theory T1: the shape functions' derivatives `dN_a/dx` \[1/m\] (slopes
/// `r' = sum_a N_a' e_a`).
#[must_use]
pub fn shape_dx(xi: f64, le: f64) -> [f64; 4] {
    let x2 = xi * xi;
    [6.0 * (x2 - xi) / le, 1.0 - 4.0 * xi + 3.0 * x2, 6.0 * (xi - x2) / le, 3.0 * x2 - 2.0 * xi]
}

/// Theory T1: the shape functions' second derivatives `d^2N_a/dx^2`
/// \[1/m^2, 1/m\] (curvatures `r'' = sum_a N_a'' e_a`).
#[must_use]
pub fn shape_dxx(xi: f64, le: f64) -> [f64; 4] {
    [
        (12.0 * xi - 6.0) / (le * le),
        (6.0 * xi - 4.0) / le,
        (6.0 - 12.0 * xi) / (le * le),
        (6.0 * xi - 2.0) / le,
    ]
}

/// One element's matrices for a section table (T2, T3, T5 with variable
/// coefficients): `int rhoA(x) N_a N_b dx`, `int EI(x) N_a'' N_b'' dx` and
/// `int rhoA(x) N_a dx` over the element `[x0, x0 + le]` of a beam of
/// length `length` \[m\], with `rhoA`, `EI` (the column of `plane`) the
/// table linear between its stations; exact (4-point Gauss-Legendre on
/// every piece of the element between stations,
/// [`flexhub_exact::Section::integrate`]: the integrands are polynomials
/// of degree <= 7 there). For a uniform table they are [`mass`],
/// [`bending`] and [`unit_load`] to rounding.
#[must_use]
pub fn tabled(x0: f64, le: f64, length: f64, table: &Section, plane: Plane) -> ElementMatrices {
    let mut out = ElementMatrices { mass: [[0.0; 4]; 4], bending: [[0.0; 4]; 4], load: [0.0; 4] };
    let rule = GaussLegendre::new(4);
    table.integrate(x0 / length, (x0 + le) / length, &rule, |xi, w| {
        let t = (xi * length - x0) / le;
        let dx = w * length;
        let (m, e) = (table.mass_at(xi) * dx, table.stiffness_at(plane, xi) * dx);
        let (n, b) = (shape(t, le), shape_dxx(t, le));
        for a in 0..4 {
            out.load[a] += m * n[a];
            for c in 0..4 {
                out.mass[a][c] += m * n[a] * n[c];
                out.bending[a][c] += e * b[a] * b[c];
            }
        }
    });
    out
}

/// An element's scalar matrices (4 x 4, ordered `[r_i, r'_i, r_j, r'_j]`).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ElementMatrices {
    /// Mass matrix (T2) \[kg, kg m, kg m^2\].
    pub mass: [[f64; 4]; 4],
    /// Bending matrix (T3) \[N/m, N, N m\].
    pub bending: [[f64; 4]; 4],
    /// Unit body-force load (T5) \[kg, kg m\].
    pub load: [f64; 4],
}

/// Theory T2: the consistent mass matrix `rhoA int N_a N_b dx` of one
/// element of length `le` \[m\] and mass per length `rho_a` \[kg/m\]
/// (4 x 4 scalar, in kg, kg m and kg m^2).
#[must_use]
pub fn mass(le: f64, rho_a: f64) -> [[f64; 4]; 4] {
    let (l, c) = (le, rho_a * le / 420.0);
    let m = [
        [156.0, 22.0 * l, 54.0, -13.0 * l],
        [22.0 * l, 4.0 * l * l, 13.0 * l, -3.0 * l * l],
        [54.0, 13.0 * l, 156.0, -22.0 * l],
        [-13.0 * l, -3.0 * l * l, -22.0 * l, 4.0 * l * l],
    ];
    m.map(|row| row.map(|v| c * v))
}

/// Theory T3: the bending matrix `EI int N_a'' N_b'' dx` of one element
/// (4 x 4 scalar, in N/m, N and N m): the tangent of the bending energy
/// at the straight beam in each transverse component (T3, `crate::curvature`).
#[must_use]
pub fn bending(le: f64, ei: f64) -> [[f64; 4]; 4] {
    let (l, c) = (le, ei / (le * le * le));
    let k = [
        [12.0, 6.0 * l, -12.0, 6.0 * l],
        [6.0 * l, 4.0 * l * l, -6.0 * l, 2.0 * l * l],
        [-12.0, -6.0 * l, 12.0, -6.0 * l],
        [6.0 * l, 2.0 * l * l, -6.0 * l, 4.0 * l * l],
    ];
    k.map(|row| row.map(|v| c * v))
}

/// Theory T5: `rhoA int N_a dx`, the scalar load of a unit uniform body
/// force per mass (multiply by the acceleration of gravity) \[kg, kg m\].
#[must_use]
pub fn unit_load(le: f64, rho_a: f64) -> [f64; 4] {
    let c = rho_a * le;
    [c / 2.0, c * le / 12.0, c / 2.0, -c * le / 12.0]
}

/// The element's axial quadrature: at each Gauss point the weight
/// `EA w_g le` \[N m\] and the slope shape functions `N_a'(x_g)`.
#[derive(Debug, Clone)]
pub struct AxialQuadrature {
    /// `(EA w_g le, [N_a'(x_g)])` per Gauss point.
    pub points: Vec<(f64, [f64; 4])>,
}

impl AxialQuadrature {
    /// The rule for an element of length `le` \[m\] and axial stiffness `ea` \[N\].
    #[must_use]
    pub fn new(le: f64, ea: f64) -> Self {
        Self::varying(le, |_| ea)
    }

    /// The rule for an element of length `le` \[m\] whose axial stiffness
    /// at `t = x / le` in `[0, 1]` is `ea(t)` \[N\], sampled at the Gauss
    /// points.
    #[must_use]
    pub fn varying(le: f64, ea: impl Fn(f64) -> f64) -> Self {
        let rule = GaussLegendre::new(AXIAL_GAUSS_POINTS);
        let points =
            rule.nodes.iter().zip(&rule.weights).map(|(&x, &w)| (ea(x) * w * le, shape_dx(x, le))).collect();
        Self { points }
    }
}

/// Theory T4: the root strain's extrapolation condition. The root's
/// stretch (the axial component of `r'(0)`) is free, one axial unknown
/// more than the `2` Gauss points per element constrain; the axial mode
/// they leave (`u'` vanishing at both points of every element, equal at
/// every node) is held by the energy `W/2 e^2` of the defect
/// `e = eps(0) - eps_lin(0)` between the root strain and its linear
/// extrapolation from the root element's two Gauss points,
/// `eps_lin(0) = (1 + sqrt 3)/2 eps(x_1) - (sqrt 3 - 1)/2 eps(x_2)`, with
/// `W = EA l_e` \[N m\]. `e` vanishes for every strain linear over the
/// element, so on a smooth solution it is `O(l_e^2 eps'')` and the term
/// `O(l_e^5)`; as `K -> infinity` it holds `eps(0) = 0`, the unstretched
/// root of the inextensible beam.
#[derive(Debug, Clone)]
pub struct RootStrain {
    /// `W = EA l_e` \[N m\].
    pub weight: f64,
    /// `(c_k, [N_a'(x_k)])` at `x = 0, x_1, x_2` of the root element: `e = sum_k c_k eps(x_k)`.
    pub points: [(f64, [f64; 4]); 3],
}

impl RootStrain {
    /// The condition of a root element of length `le` \[m\] with the
    /// root's axial stiffness `ea` \[N\].
    #[must_use]
    pub fn new(le: f64, ea: f64) -> Self {
        let r3 = 3f64.sqrt();
        let (x1, x2) = ((1.0 - 1.0 / r3) / 2.0, (1.0 + 1.0 / r3) / 2.0);
        let points = [
            (1.0, shape_dx(0.0, le)),
            (-(1.0 + r3) / 2.0, shape_dx(x1, le)),
            ((r3 - 1.0) / 2.0, shape_dx(x2, le)),
        ];
        Self { weight: ea * le, points }
    }
}

/// Theory T4 at one Gauss point: the slope displacement
/// `d' = sum_a N_a' d_a` (so `r' = e_x + d'`) and the Green strain
/// `eps = (|r'|^2 - 1)/2 = d'_x + |d'|^2 / 2`, computed from the
/// displacement so that no digits cancel when `|r'|` is near 1.
#[must_use]
pub fn strain(g: &[f64; 4], d: &[[f64; 3]; 4]) -> ([f64; 3], f64) {
    let mut dp = [0.0; 3];
    for (ga, da) in g.iter().zip(d) {
        for c in 0..3 {
            dp[c] += ga * da[c];
        }
    }
    let eps = dp[0] + 0.5 * (dp[0] * dp[0] + dp[1] * dp[1] + dp[2] * dp[2]);
    (dp, eps)
}

#[cfg(test)]
#[allow(clippy::needless_range_loop)] // index loops mirror the matrices
mod tests {
    use super::*;

    /// Shapes interpolate a cubic exactly, so they sum to one and
    /// reproduce `x` (with unit slopes); masses and stiffnesses agree with
    /// the quadrature of the shapes.
    #[test]
    fn hermite_interpolation_and_matrices() {
        let le = 0.7;
        for &xi in &[0.0, 0.3, 0.5, 1.0] {
            let n = shape(xi, le);
            assert!((n[0] + n[2] - 1.0).abs() < 1e-15);
            assert!((n[1] + n[2] * le + n[3] - xi * le).abs() < 1e-15);
            let g = shape_dx(xi, le);
            assert!((g[0] + g[2]).abs() < 1e-14);
            assert!((g[1] + g[2] * le + g[3] - 1.0).abs() < 1e-14);
        }
        let rule = GaussLegendre::new(6);
        let m = mass(le, 2.0);
        for a in 0..4 {
            for b in 0..4 {
                let q: f64 = rule
                    .nodes
                    .iter()
                    .zip(&rule.weights)
                    .map(|(&x, &w)| w * le * 2.0 * shape(x, le)[a] * shape(x, le)[b])
                    .sum();
                assert!((q - m[a][b]).abs() < 1e-14, "m[{a}][{b}]");
            }
        }
        let total: f64 = unit_load(le, 2.0).iter().step_by(2).sum();
        assert!((total - 2.0 * le).abs() < 1e-15);
    }
}
