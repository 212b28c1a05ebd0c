//! (S7) The stretch-scaled bending law of an extensible beam (module docs
//! of [`super`] and [`crate::axial`]): the bending energy is that of the
//! rate of turn of the tangent per unit reference length, the slope and
//! curvature measured on the stretched centreline,
//!
//! ```text
//! U_b = 1/2 int sum_i EI_i b_i^2 (1 + S6) dx,   b_y = (v'/lambda)',  b_z = (w'/lambda)',  lambda = 1 + u_e'
//! S6:   1/2 int c (EI_y p_y b_y + EI_z p_z b_z) dx,  c = p_y b_y + p_z b_z,  p_y = v'/lambda,  p_z = w'/lambda
//! ```
//!
//! (the S6 quartic of the exact curvature with the stretched slope
//! `p = sin theta`). This module keeps the part beyond the linear
//! model's `EI/2 int (v''^2 + w''^2)`, which stays in the linear stiffness,
//! so at `u_e = 0` it is the inextensible S6 exactly. It is rational in the
//! stretch, so its discrete gradient is the mean of its gradient along the
//! step on the 3-point Gauss rule (error `O(|dq|^7)`) plus, along `dq`, the
//! defect of the energy balance (Gonzalez's correction), as in
//! `flexhub-reference` (its theory T7): `-Q . dq = U_b(q_1) - U_b(q_0)`
//! to round-off.

use super::Tables;

/// The point values of the law at a beam node, physical derivatives:
/// `[v', w', v'', w'', e, e']` (`e = u_e'`).
type Values = [f64; 6];

impl Tables {
    /// The law's values at beam node `k` of the configuration `x = (q, a)`.
    fn bending_values(&self, k: usize, x: &[f64]) -> Values {
        let (n2, m, l) = (2 * self.n, self.m, self.length);
        let (py, pz) = self.pair(&self.dphi, k, x);
        let (ry, rz) = self.pair(&self.ddphi, k, x);
        let a = &x[n2..];
        let dot = |f: &[f64]| f[k * m..(k + 1) * m].iter().zip(a).map(|(p, c)| p * c).sum::<f64>();
        let l2 = l * l;
        [py / l, pz / l, ry / l2, rz / l2, dot(&self.dpsi) / l, dot(&self.ddpsi) / l2]
    }

    /// The law's energy beyond `EI/2 (v''^2 + w''^2)` per unit length at
    /// beam node `k` \[J/m\] and its gradient in the values `z` (with the
    /// S6 quartic if `quartic`). With `b - v'' = -(v'' e + p e') / lambda`
    /// computed as such, it vanishes exactly at `e = e' = 0` but for S6.
    fn stretched_density(&self, k: usize, z: &Values, quartic: bool) -> (f64, Values) {
        let ei = self.ei[k];
        let (e, g) = (z[4], z[5]);
        let il = 1.0 / (1.0 + e);
        let (mut p, mut b, mut d) = ([0.0; 2], [0.0; 2], [0.0; 2]);
        for i in 0..2 {
            p[i] = z[i] * il;
            d[i] = -(z[2 + i] * e + p[i] * g) * il;
            b[i] = z[2 + i] + d[i];
        }
        let mut f = 0.5 * (ei[0] * d[0] * (b[0] + z[2]) + ei[1] * d[1] * (b[1] + z[3]));
        let mut c = [0.0; 2];
        if quartic {
            let cc = p[0] * b[0] + p[1] * b[1];
            let ce = ei[0] * p[0] * b[0] + ei[1] * p[1] * b[1];
            f += 0.5 * cc * ce;
            c = [0.5 * (ce + ei[0] * cc), 0.5 * (ce + ei[1] * cc)];
        }
        let mut grad = [0.0; 6];
        for i in 0..2 {
            // df/db_i and df/dp_i, then the chain rule through b(z), p(z).
            let (beta, pi) = (ei[i] * b[i] + c[i] * p[i], c[i] * b[i]);
            grad[i] = (pi - beta * g * il) * il;
            grad[2 + i] = (ei[i] * (d[i] - z[2 + i] * e) + c[i] * p[i]) * il;
            grad[4] -= (beta * (z[2 + i] - 2.0 * p[i] * g) * il + pi * p[i]) * il;
            grad[5] -= beta * p[i] * il;
        }
        (f, grad)
    }

    /// The law's energy (beyond the linear model's) at beam node `k` of the
    /// configuration `x` \[J\].
    pub(super) fn stretched_energy(&self, k: usize, x: &[f64], quartic: bool) -> f64 {
        self.weight[k] * self.length * self.stretched_density(k, &self.bending_values(k, x), quartic).0
    }

    /// Subtracts the mean of the law's gradient along the step `q0 -> q0 +
    /// dq` at beam node `k` (3-point Gauss) from `out` and returns the
    /// node's energies at both ends and the mean gradient's work `[U_0, U_1,
    /// W]` \[J\] (for [`balance`]).
    pub(super) fn stretched_force(
        &self,
        k: usize,
        q0: &[f64],
        dq: &[f64],
        quartic: bool,
        out: &mut [f64],
    ) -> [f64; 3] {
        let (n, m, l) = (self.n, self.m, self.length);
        let n2 = 2 * n;
        let (z0, dz) = (self.bending_values(k, q0), self.bending_values(k, dq));
        let at = |tau: f64| -> Values { std::array::from_fn(|i| z0[i] + tau * dz[i]) };
        let mut mean = [0.0; 6];
        for (&tau, &wt) in self.avf.nodes.iter().zip(&self.avf.weights) {
            let (_, g) = self.stretched_density(k, &at(tau), quartic);
            for (a, b) in mean.iter_mut().zip(g) {
                *a += wt * b;
            }
        }
        let wl = self.weight[k] * l;
        let (f0, f1) =
            (self.stretched_density(k, &z0, quartic).0, self.stretched_density(k, &at(1.0), quartic).0);
        let work: f64 = mean.iter().zip(&dz).map(|(a, b)| a * b).sum();
        let (dphi, ddphi) = (&self.dphi[k * n..(k + 1) * n], &self.ddphi[k * n..(k + 1) * n]);
        let (cy, cz, hy, hz) =
            (wl * mean[0] / l, wl * mean[1] / l, wl * mean[2] / (l * l), wl * mean[3] / (l * l));
        for i in 0..n {
            out[i] -= cy * dphi[i] + hy * ddphi[i];
            out[n + i] -= cz * dphi[i] + hz * ddphi[i];
        }
        let (dpsi, ddpsi) = (&self.dpsi[k * m..(k + 1) * m], &self.ddpsi[k * m..(k + 1) * m]);
        let (ce, cg) = (wl * mean[4] / l, wl * mean[5] / (l * l));
        for j in 0..m {
            out[n2 + j] -= ce * dpsi[j] + cg * ddpsi[j];
        }
        [wl * f0, wl * f1, wl * work]
    }
}

/// Gonzalez's correction (module docs): subtracts `D dq / |dq|^2` from
/// the force `out`, `D = U_1 - U_0 - W` the defect of the energy balance
/// of the mean gradient (`ends = [U_0, U_1, W]` summed over the nodes,
/// `scale` the sum of the nodes' `|U_0| + |U_1|`), when `D` exceeds the
/// energies' round-off `4 eps scale`.
pub(super) fn balance(out: &mut [f64], dq: &[f64], ends: [f64; 3], scale: f64) {
    let norm: f64 = dq.iter().map(|d| d * d).sum();
    let defect = ends[1] - ends[0] - ends[2];
    if norm > 0.0 && defect.abs() > 4.0 * f64::EPSILON * scale {
        for (o, d) in out.iter_mut().zip(dq) {
            *o -= defect / norm * d;
        }
    }
}

#[cfg(test)]
mod tests {
    use crate::second_order::{Loads, SecondOrderTerms, Tables};
    use crate::{FlexBeamBuilder, Model};

    /// A short, stiff extensible beam's tables (`K = 1e3`, 6 + 4 modes).
    fn tables() -> Tables {
        let beam = FlexBeamBuilder::new(1.0, 1.0, 1.0)
            .modes(6)
            .model(Model::SecondOrder)
            .ea_ratio(1e3)
            .axial_modes(4)
            .build()
            .unwrap();
        beam.second.as_ref().unwrap().tables.clone()
    }

    /// A configuration with slopes ~0.3 and stretches ~3e-2 (`scale = 1`).
    fn state(t: &Tables, scale: f64, phase: f64) -> Vec<f64> {
        (0..t.coordinates())
            .map(|i| {
                let size =
                    if i < 2 * t.n { 0.1 / (1 + i % t.n) as f64 } else { 1e-2 / (1 + i - 2 * t.n) as f64 };
                scale * size * (1.3 * i as f64 + phase).sin()
            })
            .collect()
    }

    fn energy(t: &Tables, x: &[f64]) -> f64 {
        let mut v = t.point_values();
        t.values(x, &mut vec![0.0; x.len()], &mut v);
        t.energy(&SecondOrderTerms::all(), &Loads::default(), x, &v, &vec![0.0; t.len()])
    }

    /// Without a base motion the force is the elastic energies' discrete
    /// gradient: `-Q . dq = V(q_1) - V(q_0)` to round-off (`64 eps` of the
    /// energies) for a large step, where the Gauss mean of the law's
    /// gradient alone misses by more (its defect, measured, is what
    /// Gonzalez's correction adds); and at `dq = 0` the force is the
    /// gradient (central differences, `h = 1e-6`: truncation `~h^2`).
    #[test]
    fn the_force_is_the_discrete_gradient_of_the_stretched_law() {
        let t = tables();
        let nx = t.coordinates();
        let (q0, dq) = (state(&t, 1.0, 0.0), state(&t, 1.0, 2.0));
        let q1: Vec<f64> = q0.iter().zip(&dq).map(|(a, b)| a + b).collect();
        let mut v0 = t.point_values();
        let (mut u, mut qm, mut out) = (vec![0.0; nx], vec![0.0; nx], vec![0.0; nx]);
        t.values(&q0, &mut u, &mut v0);
        let force = |dq: &[f64], out: &mut Vec<f64>, u: &mut Vec<f64>, qm: &mut Vec<f64>| {
            let terms = SecondOrderTerms::all();
            let rate = vec![0.0; nx];
            let mut prefix = vec![0.0; nx];
            let scratch = (u.as_mut_slice(), qm.as_mut_slice(), prefix.as_mut_slice());
            t.force(&terms, &Loads::default(), (&q0, &v0), dq, &rate, scratch, |_, _, _| 0.0, out, None);
        };
        force(&dq, &mut out, &mut u, &mut qm);
        let work: f64 = -out.iter().zip(&dq).map(|(a, b)| a * b).sum::<f64>();
        let (e0, e1) = (energy(&t, &q0), energy(&t, &q1));
        let (mut ends, mut scratch) = ([0.0; 3], vec![0.0; nx]);
        for k in 0..t.points {
            let node = t.stretched_force(k, &q0, &dq, true, &mut scratch);
            ends.iter_mut().zip(node).for_each(|(a, b)| *a += b);
        }
        let defect = ends[1] - ends[0] - ends[2];
        let round_off = 64.0 * f64::EPSILON * (e0.abs() + e1.abs());
        println!("V0 {e0:.6e}, V1 {e1:.6e}, balance {:.1e}, Gauss defect {defect:.1e}", e1 - e0 - work);
        assert!((e1 - e0 - work).abs() <= round_off, "{} vs {round_off}", e1 - e0 - work);
        assert!(defect.abs() > round_off, "the correction is exercised: {defect}");
        // At dq = 0: the gradient.
        force(&vec![0.0; nx], &mut out, &mut u, &mut qm);
        let h = 1e-6;
        for i in 0..nx {
            let (mut p, mut m) = (q0.clone(), q0.clone());
            p[i] += h;
            m[i] -= h;
            let fd = (energy(&t, &p) - energy(&t, &m)) / (2.0 * h);
            assert!((fd + out[i]).abs() <= 1e-6 * (1.0 + fd.abs()), "{i}: {fd} vs {}", -out[i]);
        }
    }
}
