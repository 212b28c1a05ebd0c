//! Finite axial stiffness `EA` in [`crate::Model::SecondOrder`] (term S7
//! of [`crate::second_order`]), chosen on the builder by
//! [`crate::FlexBeamBuilder::ea_ratio`] as `K = EA l^2 / EI` (`EI` the
//! in-plane stiffness; unset: the inextensible model, unchanged).
//!
//! ## Kinematics and strain
//!
//! A point at `X` moves to `(X + u, v, w)` with the axial displacement
//! `u = u_e - s`: the elastic stretch `u_e(X) = sum_j a_j psi_j(X/l)` (new
//! coordinates `a`, \[m\]) minus the foreshortening `s` of the bending
//! shape (`s' = (v'^2 + w'^2)/2`). The Green strain of the centreline is
//! then, with `e = u_e'`, exactly
//!
//! ```text
//! eps = u' + (u'^2 + v'^2 + w'^2)/2 = e + e^2/2 - e s' + s'^2/2
//! U_a = EA/2 int_0^l (e + e^2/2 - e s')^2 dx
//! ```
//!
//! The dropped `s'^2/2` is the fourth-order foreshortening S5 already
//! keeps (with the inextensible tension; the difference is `O(eps s'^2)`).
//! `U_a` is a polynomial of degree 6 in `(q, a)`. Its quadratic part
//! `1/2 sum_j k_j a_j^2`, `k_j = EA / (l (2j - 1))` (diagonal), is the
//! step's Newton tangent; the term `-EA e^2 s'` is what makes the bending
//! tension the second Piola-Kirchhoff `S = T / (1 + e)` of the axial force
//! `T`, a first-order effect in `1/K` as large as the tension of the
//! stretched position (below). The shapes are the integrated Legendre
//! polynomials `psi_j(xi) = int_0^xi P_{j-1}(2t - 1) dt` (`psi_j(0) = 0`,
//! `psi_j'` orthogonal, so the basis is well conditioned; `psi_1 = xi` and
//! `psi_j(1) = 0` for `j >= 2`, so the tip stretch is `a_1`). They span the
//! polynomials of degree `m` that vanish at the clamp, which converge
//! exponentially to the smooth stretch of a centrifugally loaded bar, also
//! with a tip mass (whose load gives `u_e'(l) != 0`, which the fixed-free
//! bar modes `sin((2j-1) pi xi / 2)` cannot represent).
//!
//! ## What changes in the equations
//!
//! Every second-order term S1-S4 of [`crate::second_order`] was written
//! for the axial position `-s`; with `x = s - psi . a` (the shortening, the
//! negative axial displacement) in its place, each keeps its form and
//! its gradient `u = ds/dq` extends to `(ds/dq, -psi)` over `(q, a)`:
//!
//! * S1: the Coriolis force of the axial velocity `-x'` on `(v, w)` and of
//!   the transverse velocities on the axial coordinate: now linear in the
//!   rates (`-2 omega_z a' psi` on `v`, its transpose on `a`), the coupling
//!   that lowers the in-plane frequencies;
//! * S2, S3: the rigid loads on the stretched position `X - x`, so the
//!   tension gains the centrifugal load of the stretch
//!   (`omega^2 int_x^l u_e dm`) and the bar its centrifugal softening
//!   (`-A_xx int psi psi^T dm`);
//! * S4: the axial inertia `int x'^2 dm / 2` carries the bar's kinetic
//!   energy (the mass matrix `M_s + int u u^T dm` now includes
//!   `int psi psi^T dm`).
//!
//! New are `U_a`, the work of the undeformed configuration's axial load
//! `F_0 = f_x + A_xx (R + X)` (per unit mass) on `u_e`, `-int F_0 psi . a
//! dm` (on `-s` it is the Stiffened geometric stiffness, already in the
//! linear part), and the bending law below. The step's discrete gradient
//! of `U_a` is the average of its gradient along the step (3-point Gauss,
//! exact for its degree), so the step stays energy-consistent.
//!
//! ## The bending law
//!
//! The beam bends with the rate of turn of its tangent per unit reference
//! length, as `flexhub-reference` does (its theory T3; Reissner's rod):
//! with the stretch `lambda = 1 + e`, the slope of the stretched
//! centreline `p = v'/lambda` (`sin` of its angle) and its rate `b = p'`,
//!
//! ```text
//! U_b = EI/2 int b^2 (1 + p^2) dx,   b = (v'/lambda)' = v''/lambda - v' e'/lambda^2
//! ```
//!
//! (both planes, the `p^2` the S6 quartic; `second_order/stretched.rs`).
//! At `e = 0` it is the inextensible `EI/2 int v''^2 (1 + v'^2)`; about the
//! stretched straight beam it is `EI/2 int ((v'/lambda)')^2`, whose free
//! end has `v'' = v' e'/lambda` (the tip's stretch gradient is the
//! centrifugal load's), which [`crate::Basis::Polynomial`] represents and
//! the modal bases (`v''(1) = 0`) reach only algebraically. The law is
//! rational in `e`: its discrete gradient is the 3-point Gauss mean of its
//! gradient along the step plus Gonzalez's correction of the energy
//! balance (module `stretched`). At finite `K` the law matters as much as
//! `EA` itself: the transverse curvature `EI/2 int v''^2` (not scaled by
//! the stretch, this model's law before) makes the in-plane shift of
//! omega_1 at eta = 10 smaller by 29.6 % (`alpha = mu = 0`) and 8 %
//! (`alpha = mu = 0.5`). With this law the shift is that of an independent
//! extensible beam to `<= 7e-8` relative of `omega_1`
//! (`tests/extensible.rs`) and the reference's to `<= 9.2e-7`
//! (`flexhub-reference/tests/axial_shift.rs`), for `K = 1e3..1e5`.
//!
//! ## Dropped, and the limit `K -> infinity`
//!
//! The stretch gradient `u_e''` bends the beam only through `b`, and the
//! root clamps `u_e(0) = 0` only, not the root strain. The stretch of
//! the centreline is taken as `lambda = 1 + u_e'`: the exact
//! `|r'| = lambda + O(e v'^2)` differs at sixth order in the energy. As
//! `K` grows the axial modes stiffen like `sqrt(K)` and the model tends to
//! the inextensible one at the rate `1/K`.

use crate::second_order::Tables;
use flexhub_check::ParamError;

/// Axial modes of an extensible beam unless
/// [`crate::FlexBeamBuilder::axial_modes`] says otherwise.
pub const DEFAULT_AXIAL_MODES: usize = 6;

/// Largest number of axial modes accepted: the second-order tables'
/// 12-point Gauss panels integrate `psi_i' psi_j'` (degree `2m - 2`)
/// exactly up to it.
pub const MAX_AXIAL_MODES: usize = 12;

/// An extensible beam's axial stiffness and its Ritz basis.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Extensible {
    /// `K = EA l^2 / EI` \[-\].
    pub ea_ratio: f64,
    /// Number `m` of axial shapes `psi_1..psi_m`.
    pub modes: usize,
}

impl Extensible {
    /// Checks `ea_ratio` (finite, positive) and `modes` (`1..=`[`MAX_AXIAL_MODES`]).
    ///
    /// # Errors
    /// [`crate::BeamError::InvalidParameter`] for a bad `ea_ratio`,
    /// [`crate::BeamError::InvalidCount`] for a bad `modes`.
    pub fn validate(&self) -> Result<(), crate::BeamError> {
        flexhub_check::positive("ea_ratio", self.ea_ratio)?;
        if !self.ea_ratio.is_finite() {
            return Err(
                ParamError::rule("ea_ratio", self.ea_ratio, "must be finite (unset: inextensible)").into()
            );
        }
        if self.modes == 0 || self.modes > MAX_AXIAL_MODES {
            return Err(crate::BeamError::InvalidCount {
                name: "axial_modes",
                value: self.modes,
                reason: "must be in 1..=12",
            });
        }
        Ok(())
    }

    /// The stiffnesses `k_j = EA / (l (2j - 1))` \[N/m\] for a beam of
    /// `length` \[m\] and in-plane `ei` \[N m^2\] (module docs).
    #[must_use]
    pub fn stiffnesses(&self, length: f64, ei: f64) -> Vec<f64> {
        let ea = self.ea_ratio * ei / (length * length);
        (1..=self.modes).map(|j| ea / (length * (2 * j - 1) as f64)).collect()
    }
}

/// `psi_j(xi)`, `psi_j'(xi)` and `psi_j''(xi)` (`xi`-derivatives), `j = 1..m`,
/// appended to `out` (module docs; Legendre values and slopes by their
/// recurrences, `P'_{k+1} = P'_{k-1} + (2k + 1) P_k`).
pub(crate) fn shapes(xi: f64, m: usize, out: &mut [Vec<f64>; 3]) {
    let y = 2.0 * xi - 1.0;
    let (mut p, mut dp) = (vec![1.0, y], vec![0.0, 1.0]);
    for k in 1..m {
        let kf = k as f64;
        p.push(((2.0 * kf + 1.0) * y * p[k] - kf * p[k - 1]) / (kf + 1.0));
        dp.push(dp[k - 1] + (2.0 * kf + 1.0) * p[k]);
    }
    for j in 1..=m {
        let value = if j == 1 { xi } else { (p[j] - p[j - 2]) / (2.0 * (2 * j - 1) as f64) };
        out[0].push(value);
        out[1].push(p[j - 1]);
        out[2].push(2.0 * dp[j - 1]);
    }
}

/// The strain energy (module docs) on the second-order tables' points.
impl Tables {
    /// (S7) The strain energy density `EA/2 eps^2` of module `axial` per
    /// unit `xi` \[J\] and its derivatives in `e` and `s'`, for the stretch
    /// `e = u_e'` and `s' = (v'^2 + w'^2)/2`: `eps = e + e^2/2 - e s'`.
    pub(crate) fn strain_density(&self, e: f64, sp: f64) -> (f64, [f64; 2]) {
        let (l, ea) = (self.length, self.ea);
        let eps = e + 0.5 * e * e - e * sp;
        (0.5 * l * ea * eps * eps, [l * ea * eps * (1.0 + e - sp), -l * ea * eps * e])
    }

    /// `(e, s')` at beam node `k` of the configuration `q` (physical derivatives).
    pub(crate) fn strain_values(&self, k: usize, q: &[f64]) -> [f64; 2] {
        let (n2, m, l) = (2 * self.n, self.m, self.length);
        let (py, pz) = self.pair(&self.dphi, k, q);
        let e: f64 = self.dpsi[k * m..(k + 1) * m].iter().zip(&q[n2..]).map(|(p, a)| p * a).sum::<f64>() / l;
        [e, (py * py + pz * pz) / (2.0 * l * l)]
    }

    /// Subtracts the discrete gradient of the strain energy (S7) at beam
    /// node `k` over the step `q0 -> q0 + dq`: the average of the gradient
    /// along the segment (exact on the 3-point rule: the energy is a
    /// polynomial of degree 6 in the coordinates).
    pub(crate) fn strain_force(&self, k: usize, q0: &[f64], dq: &[f64], out: &mut [f64]) {
        let (n, m, l) = (self.n, self.m, self.length);
        let n2 = 2 * n;
        let (py0, pz0) = self.pair(&self.dphi, k, q0);
        let (dpy, dpz) = self.pair(&self.dphi, k, dq);
        let [e0, _] = self.strain_values(k, q0);
        let dpsi = &self.dpsi[k * m..(k + 1) * m];
        let de: f64 = dpsi.iter().zip(&dq[n2..]).map(|(p, a)| p * a).sum::<f64>() / l;
        let l2 = l * l;
        let (mut ce, mut cy, mut cz) = (0.0, 0.0, 0.0);
        for (&tau, &wt) in self.avf.nodes.iter().zip(&self.avf.weights) {
            let (py, pz, e) = (py0 + tau * dpy, pz0 + tau * dpz, e0 + tau * de);
            let (_, [ue, usp]) = self.strain_density(e, (py * py + pz * pz) / (2.0 * l2));
            ce += wt * ue / l;
            cy += wt * usp * py / l2;
            cz += wt * usp * pz / l2;
        }
        let w = self.weight[k];
        let dphi = &self.dphi[k * n..(k + 1) * n];
        for i in 0..n {
            out[i] -= w * cy * dphi[i];
            out[n + i] -= w * cz * dphi[i];
        }
        for j in 0..m {
            out[n2 + j] -= w * ce * dpsi[j];
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexhub_exact::quadrature::GaussLegendre;

    /// The derivatives are those of the values (central differences:
    /// truncation `h^2/6 |psi_j'''| <= h^2/6 4 P_7''(1) < 3e-10` for the
    /// slope and `h^2/6 8 P_7'''(1) < 5e-9` for the second derivative at
    /// `h = 1e-6`, round-off `~1e-10`), `psi_j(0) = 0`, `psi_j(1) = [j = 1]`,
    /// and the stiffness integral `int psi_i' psi_j' = delta_ij / (2j - 1)`
    /// (Gauss with `m + 1` points, exact for degree `2m - 2`: round-off only).
    #[test]
    fn shapes_are_integrated_legendre_polynomials() {
        let m = 8;
        let eval = |x: f64| {
            let mut out = [Vec::new(), Vec::new(), Vec::new()];
            shapes(x, m, &mut out);
            out
        };
        assert!(eval(0.0)[0].iter().all(|v| v.abs() < 1e-15));
        let tip = eval(1.0);
        assert!((tip[0][0] - 1.0).abs() < 1e-15 && tip[0][1..].iter().all(|v| v.abs() < 1e-14));
        let rule = GaussLegendre::new(m + 1);
        let h = 1e-6;
        let mut gram = vec![0.0; m * m];
        for (&x, &w) in rule.nodes.iter().zip(&rule.weights) {
            let (at, plus, minus) = (eval(x), eval(x + h), eval(x - h));
            for j in 0..m {
                let fd = (plus[0][j] - minus[0][j]) / (2.0 * h);
                assert!((fd - at[1][j]).abs() < 1e-7 * (1.0 + at[1][j].abs()), "{j}");
                let fd = (plus[1][j] - minus[1][j]) / (2.0 * h);
                assert!((fd - at[2][j]).abs() < 1e-7 * (1.0 + at[2][j].abs()), "{j}''");
            }
            for i in 0..m {
                for j in 0..m {
                    gram[i + j * m] += w * at[1][i] * at[1][j];
                }
            }
        }
        for i in 0..m {
            for j in 0..m {
                let want = if i == j { 1.0 / (2 * j + 1) as f64 } else { 0.0 };
                assert!((gram[i + j * m] - want).abs() < 1e-14, "{i} {j} {}", gram[i + j * m]);
            }
        }
    }

    #[test]
    fn bad_stiffness_and_counts_are_typed_errors() {
        for k in [0.0, -1.0, f64::NAN, f64::INFINITY] {
            let e = Extensible { ea_ratio: k, modes: 4 }.validate().unwrap_err();
            assert!(e.to_string().contains("ea_ratio"), "{e}");
        }
        for m in [0, MAX_AXIAL_MODES + 1] {
            let e = Extensible { ea_ratio: 1e4, modes: m }.validate().unwrap_err();
            assert!(e.to_string().contains("axial_modes"), "{e}");
        }
    }
}
