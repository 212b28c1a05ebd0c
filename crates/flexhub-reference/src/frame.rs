//! Theory T3b: bending with two stiffnesses, flap (out of the plane of
//! rotation) and edge (in it), on a section frame carried along the
//! deformed centreline.
//!
//! At a quadrature point with slope `p = r'`, curvature vector `c = r''`,
//! roll angle `phi` and its rate `phi'` (a linear field per element, one
//! more unknown per node, zero at the clamped root):
//!
//! ```text
//! t = p/|p|,   kappa = t x t' = p x c / |p|^2                (the curvature vector, |kappa|^2 = |t'|^2)
//! d2 = R(t) e_y,  d3 = R(t) e_z,  R(t) the smallest rotation taking e_x to t
//! D2 = cos(phi) d2 + sin(phi) d3,  D3 = -sin(phi) d2 + cos(phi) d3   (the section's principal axes)
//! tau = phi' - kappa_x / (1 + t_x)                           (the twist: phi' plus the frame's own twist rate)
//! f = 1/2 (EI_flap (kappa.D2)^2 + EI_edge (kappa.D3)^2 + GJ tau^2)
//! ```
//!
//! With `EI_flap = EI_edge` the bending part is `EI/2 |t'|^2`, T3's
//! isotropic law (the roll then only carries the twist energy, which
//! it zeroes: the isotropic beam has no roll unknowns and uses T3). The
//! derivatives in `(p, c, phi, phi')` come from [`crate::jet`] (one
//! generic function, [`density`]).

use crate::element::{shape_dx, shape_dxx};
use crate::jet::{Dual, Hyper, Real};
use crate::mesh::{Mesh, TangentSink};
use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::{Plane, Section};

/// Inputs of the density: `p` (3), `c` (3), `phi`, `phi'`.
const INPUTS: usize = 8;

/// One quadrature point of an anisotropic element.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FramePoint {
    /// Quadrature weight `w_g le` \[m\].
    pub weight: f64,
    /// `EI_flap`, `EI_edge`, `GJ` there \[N m^2\].
    pub stiffness: [f64; 3],
    /// Position in the element, `x / le` in `[0, 1]`.
    pub t: f64,
    /// `N_a'` \[1/m, -\].
    pub dx: [f64; 4],
    /// `N_a''` \[1/m^2, 1/m\].
    pub dxx: [f64; 4],
}

/// The bending quadrature of an anisotropic beam: per element its points
/// and length; the roll unknowns of nodes `1..=elements` sit at the end
/// of the full vector, from `6 (elements + 1)` on.
#[derive(Debug, Clone)]
pub struct FrameBending {
    /// Points per element.
    pub points: Vec<Vec<FramePoint>>,
    /// Element length \[m\].
    pub le: f64,
}

impl FrameBending {
    /// A uniform beam of `elements` elements of length `le` \[m\] with
    /// `EI_flap`, `EI_edge` and `GJ = gj_ratio max(EI_flap, EI_edge)`:
    /// 3 Gauss points per element, as T3.
    #[must_use]
    pub fn uniform(elements: usize, le: f64, ei_flap: f64, ei_edge: f64, gj_ratio: f64) -> Self {
        let rule = GaussLegendre::new(crate::curvature::BENDING_GAUSS_POINTS);
        let stiffness = [ei_flap, ei_edge, 0.0];
        let mut one: Vec<FramePoint> = rule
            .nodes
            .iter()
            .zip(&rule.weights)
            .map(|(&t, &w)| FramePoint {
                weight: w * le,
                stiffness,
                t,
                dx: shape_dx(t, le),
                dxx: shape_dxx(t, le),
            })
            .collect();
        one.push(twist_point(le, gj_ratio * ei_flap.max(ei_edge)));
        Self { points: vec![one; elements], le }
    }

    /// A beam of length `length` \[m\] with `elements` equal elements whose
    /// section varies as `table`: the 4-point rule on every piece between
    /// stations (as [`crate::curvature::BendingQuadrature::tabled`]).
    #[must_use]
    pub fn tabled(elements: usize, length: f64, table: &Section, gj_ratio: f64) -> Self {
        let le = length / elements as f64;
        let rule = GaussLegendre::new(4);
        let points = (0..elements)
            .map(|e| {
                let x0 = e as f64 * le;
                let mut pts = Vec::new();
                table.integrate(x0 / length, (x0 + le) / length, &rule, |xi, w| {
                    let t = (xi * length - x0) / le;
                    let (f, g) =
                        (table.stiffness_at(Plane::OutOfPlane, xi), table.stiffness_at(Plane::InPlane, xi));
                    pts.push(FramePoint {
                        weight: w * length,
                        stiffness: [f, g, 0.0],
                        t,
                        dx: shape_dx(t, le),
                        dxx: shape_dxx(t, le),
                    });
                });
                let mid = (x0 + 0.5 * le) / length;
                let (f, g) =
                    (table.stiffness_at(Plane::OutOfPlane, mid), table.stiffness_at(Plane::InPlane, mid));
                pts.push(twist_point(le, gj_ratio * f.max(g)));
                pts
            })
            .collect();
        Self { points, le }
    }
}

/// The twist's one point per element: the midpoint, weight `le`, only
/// `GJ` (reduced integration: one constraint `tau = 0` per element for
/// its one roll rate `phi'`, so a large `GJ` does not lock the
/// centreline, as T4's two axial points).
fn twist_point(le: f64, gj: f64) -> FramePoint {
    FramePoint {
        weight: le,
        stiffness: [0.0, 0.0, gj],
        t: 0.5,
        dx: shape_dx(0.5, le),
        dxx: shape_dxx(0.5, le),
    }
}

/// The density `f` of the module docs at `x = (p, c, phi, phi')` with
/// `[EI_flap, EI_edge, GJ]` \[N m^2 / m^2 = N\].
pub fn density<T: Real>(x: &[T; INPUTS], k: [f64; 3]) -> T {
    let (p, c) = ([x[0], x[1], x[2]], [x[3], x[4], x[5]]);
    let a2 = p[0] * p[0] + p[1] * p[1] + p[2] * p[2];
    let inv = a2.sqrt().recip();
    let t = p.map(|v| v * inv);
    let inv2 = a2.recip();
    let kappa = [
        (p[1] * c[2] - p[2] * c[1]) * inv2,
        (p[2] * c[0] - p[0] * c[2]) * inv2,
        (p[0] * c[1] - p[1] * c[0]) * inv2,
    ];
    let (d2, d3, s) = axes(&t);
    let k2 = kappa[0] * d2[0] + kappa[1] * d2[1] + kappa[2] * d2[2];
    let k3 = kappa[0] * d3[0] + kappa[1] * d3[1] + kappa[2] * d3[2];
    let (cs, sn) = (x[6].cos(), x[6].sin());
    let flap = cs * k2 + sn * k3;
    let edge = cs * k3 - sn * k2;
    let tau = x[7] - kappa[0] * s;
    (flap * flap).scale(0.5 * k[0]) + (edge * edge).scale(0.5 * k[1]) + (tau * tau).scale(0.5 * k[2])
}

/// The section frame before its roll: `d2 = R(t) e_y`, `d3 = R(t) e_z`
/// for the unit tangent `t`, `R(t)` the smallest rotation taking `e_x`
/// to `t` (about `e_x x t`), with `1 / (1 + t_x)`.
pub fn axes<T: Real>(t: &[T; 3]) -> ([T; 3], [T; 3], T) {
    let s = (T::cst(1.0) + t[0]).recip();
    let d2 = [-t[1], t[0] + t[2] * t[2] * s, -t[1] * t[2] * s];
    let d3 = [-t[2], -t[1] * t[2] * s, t[0] + t[1] * t[1] * s];
    (d2, d3, s)
}

/// Full index of the roll unknown of node `node` (`1..=elements`; the
/// root's is clamped to zero).
#[must_use]
pub fn roll_index(elements: usize, node: usize) -> usize {
    6 * (elements + 1) + node - 1
}

/// The element's local unknowns: 12 centreline values, then the two rolls
/// (`None` for the root's), as full indices.
fn local_indices(elements: usize, e: usize) -> [Option<usize>; 14] {
    let mut out = [None; 14];
    for (l, o) in out.iter_mut().take(12).enumerate() {
        *o = Some(6 * e + l);
    }
    out[12] = (e > 0).then(|| roll_index(elements, e));
    out[13] = Some(roll_index(elements, e + 1));
    out
}

/// `d x / d local` at a point: the 8 x 14 Jacobian (rows `p, c, phi, phi'`).
fn jacobian(pt: &FramePoint, le: f64) -> [[f64; 14]; INPUTS] {
    let mut j = [[0.0; 14]; INPUTS];
    for a in 0..4 {
        for k in 0..3 {
            j[k][3 * a + k] = pt.dx[a];
            j[3 + k][3 * a + k] = pt.dxx[a];
        }
    }
    j[6][12] = 1.0 - pt.t;
    j[6][13] = pt.t;
    j[7][12] = -1.0 / le;
    j[7][13] = 1.0 / le;
    j
}

impl Mesh {
    /// Theory T3b: the anisotropic bending energy (with the twist penalty)
    /// of `d`, its gradient and tangent as [`Mesh::bending`].
    pub(crate) fn frame_bending(
        &self,
        fb: &FrameBending,
        d: &[f64],
        mut grad: Option<(&mut [f64], f64)>,
        mut hess: Option<TangentSink<'_>>,
    ) -> f64 {
        let mut energy = 0.0;
        for (e, pts) in fb.points.iter().enumerate() {
            let idx = local_indices(self.elements, e);
            let local: [f64; 14] = idx.map(|i| i.map_or(0.0, |i| d[i]));
            for pt in pts {
                let j = jacobian(pt, fb.le);
                let mut x = [0.0; INPUTS];
                for (r, row) in j.iter().enumerate() {
                    x[r] = row.iter().zip(&local).map(|(a, b)| a * b).sum();
                }
                x[0] += 1.0;
                let w = pt.weight;
                if let Some((add, s)) = hess.as_mut() {
                    let f = density(&std::array::from_fn(|i| Hyper::<INPUTS>::input(x[i], i)), pt.stiffness);
                    energy += w * f.v;
                    let mut hj = [[0.0; 14]; INPUTS];
                    for (r, row) in hj.iter_mut().enumerate() {
                        for (l, v) in row.iter_mut().enumerate() {
                            *v = (0..INPUTS).map(|q| f.h[r][q] * j[q][l]).sum();
                        }
                    }
                    for (a, ia) in idx.iter().enumerate() {
                        let Some(ia) = ia else { continue };
                        for (b, ib) in idx.iter().enumerate() {
                            let Some(ib) = ib else { continue };
                            let v: f64 = (0..INPUTS).map(|r| j[r][a] * hj[r][b]).sum();
                            if v != 0.0 {
                                add(*ia, *ib, *s * w * v);
                            }
                        }
                    }
                    if let Some((g, gs)) = grad.as_mut() {
                        add_gradient(g, *gs * w, &f.g, &j, &idx);
                    }
                } else if let Some((g, s)) = grad.as_mut() {
                    let f = density(&std::array::from_fn(|i| Dual::<INPUTS>::input(x[i], i)), pt.stiffness);
                    energy += w * f.v;
                    add_gradient(g, *s * w, &f.g, &j, &idx);
                } else {
                    energy += w * density(&x, pt.stiffness);
                }
            }
        }
        energy
    }
}

fn add_gradient(
    g: &mut [f64],
    s: f64,
    fg: &[f64; INPUTS],
    j: &[[f64; 14]; INPUTS],
    idx: &[Option<usize>; 14],
) {
    for (l, i) in idx.iter().enumerate() {
        if let Some(i) = i {
            g[*i] += s * (0..INPUTS).map(|r| j[r][l] * fg[r]).sum::<f64>();
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
        [a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]]
    }
    fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
        a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
    }

    /// Equal stiffnesses give T3's isotropic density at any roll; the
    /// frame is orthonormal with `t`; its twist rate is
    /// `-kappa_x / (1 + t_x)`: the density with only `GJ` against
    /// `d2' . d3` by central differences along a space curve.
    #[test]
    fn isotropic_limit_frame_and_twist() {
        let (p, c) = ([1.1, -0.3, 0.2], [0.4, 0.7, -0.5]);
        for phi in [0.0, 0.3, -1.2] {
            let x = [p[0], p[1], p[2], c[0], c[1], c[2], phi, 0.0];
            let f = density(&x, [2.5, 2.5, 0.0]);
            let iso = 0.5 * 2.5 * crate::curvature::density(&p, &c).0;
            assert!((f - iso).abs() < 1e-14 * iso, "{f} vs {iso}");
        }
        let curve =
            |s: f64| [(0.7 * s).cos() * 0.9, (0.7 * s).sin() * 0.5 + 0.3 * s * s, 0.4 * (1.3 * s).sin()];
        let h = 1e-4;
        let slope = |s: f64| {
            let (a, b) = (curve(s + 1e-5), curve(s - 1e-5));
            std::array::from_fn::<f64, 3, _>(|i| (a[i] - b[i]) / 2e-5)
        };
        let unit = |v: [f64; 3]| v.map(|x| x / dot(v, v).sqrt());
        let s0 = 0.4;
        let (p, pp, pm) = (slope(s0), slope(s0 + h), slope(s0 - h));
        let c: [f64; 3] = std::array::from_fn(|i| (pp[i] - pm[i]) / (2.0 * h));
        let (d2, d3, _) = axes(&unit(p));
        assert!(
            dot(d2, unit(p)).abs() < 1e-15 && dot(d3, unit(p)).abs() < 1e-15 && dot(d2, d3).abs() < 1e-15
        );
        assert!((dot(cross(d2, d3), unit(p)) - 1.0).abs() < 1e-15);
        let (a, b) = (axes(&unit(pp)).0, axes(&unit(pm)).0);
        let twist = dot(std::array::from_fn(|i| (a[i] - b[i]) / (2.0 * h)), d3);
        let f = density(&[p[0], p[1], p[2], c[0], c[1], c[2], 0.0, 0.0], [0.0, 0.0, 2.0]);
        assert!(twist.abs() > 0.1);
        assert!((f - twist * twist).abs() < 1e-6 * f, "{f} vs twist^2 {}", twist * twist);
    }

    /// A circular arc of curvature `k` in the plane of `e_x` and
    /// `n = cos(b) e_y + sin(b) e_z`: no twist, and the energy density of
    /// a beam whose principal axes are `e_y, e_z` is
    /// `k^2 / 2 (EI_flap sin^2 b + EI_edge cos^2 b)` at every point.
    #[test]
    fn an_arc_in_an_inclined_plane() {
        let (k, b) = (0.8_f64, 0.6_f64);
        let (eif, eie) = (4.0, 1.0);
        let n = [0.0, b.cos(), b.sin()];
        for s in [0.1_f64, 0.9, 2.0] {
            let (sn, cs) = (k * s).sin_cos();
            // r(s) = sin(ks)/k e_x + (1 - cos(ks))/k n: unit speed.
            let p = [cs, sn * n[1], sn * n[2]];
            let c = [-k * sn, k * cs * n[1], k * cs * n[2]];
            let f = density(&[p[0], p[1], p[2], c[0], c[1], c[2], 0.0, 0.0], [eif, eie, 1.0]);
            let want = 0.5 * k * k * (eif * b.sin().powi(2) + eie * b.cos().powi(2));
            assert!((f - want).abs() < 1e-14 * want, "s = {s}: {f} vs {want}");
        }
    }
}
