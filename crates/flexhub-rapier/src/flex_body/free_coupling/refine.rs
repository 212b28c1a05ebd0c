//! The spin-axis balance's later trials (H7) from the first trial's
//! factors: iterative refinement instead of a new elimination.
//!
//! Newton's trials of one step differ in the spin rate `w_z` alone, and
//! (F2)'s step matrix is quadratic in it and its right-hand side linear:
//! from the factored `S_0 = S(a)` to `S(b)`, `c = b - a`,
//!
//! ```text
//! S(b) = S_0 + c S_1 + c^2 S_2,   r(b) = r(a) + c r'
//! S_1 = h/2 [ 2a (G_W - M)   w_y M  ]     S_2 = h/2 [ G_W - M   0  ]     r' = [-p1; -h/2 w_x p1]
//!           [ w_y M          2a G_W ]               [ 0        G_W ]
//! ```
//!
//! (the `w_z` terms of `assemble` and `midpoint_rhs`). The first trial
//! solved `S_0 q_0 = r(a)` and its rate derivative `S_0 dq = r' - S_1 q_0`
//! (`slope.rs`), so the predictor `x_0 = q_0 + c dq` leaves the residual
//!
//! ```text
//! r(b) - S(b) x_0 = -c^2 (S_1 dq + S_2 x_0)                                   (R1)
//! ```
//!
//! exactly, beside the two solves' own round-off (their residuals, of the
//! backward error every elimination has; the fresh trial's too). Each
//! pass of refinement `x += d = S_0^{-1} rho` then leaves the residual
//! `rho = -(S(b) - S_0) d` (R2), again of small terms without
//! cancellation, and shrinks the error by `|S_0^{-1} (S(b) - S_0)|`: about
//! `|c|` times `h^2 |w_z|` and `1 / |w_z|` (the `M` and `G_W` parts against
//! the `2/h MM` and `h/2 s G_W` of `S_0`), far below 1 for a converging
//! Newton step's corrections. A refined `q_bar` is accepted once (R2) is
//! at round-off, the normwise backward error (Rigal and Gaches; Higham,
//! *Accuracy and Stability of Numerical Algorithms*, 2nd ed., sec. 7.1)
//!
//! ```text
//! |rho|_inf <= 2 gamma_m |S_0|_inf |x|_inf,   gamma_m = m eps / (1 - m eps),   m = 5n + 2          (R3)
//! ```
//!
//! twice the bound of the round-off of a residual `r - S(b) x` computed in
//! full (`m` terms in a row's sum: `S_0 x`'s `2n`, three `n`-term products
//! for `S(b) - S_0`, `r`): `x` then solves (F2) for a matrix within that
//! relative distance of `S(b)` beyond the elimination's own backward
//! error, the class of a fresh trial's `q_bar` (partial pivoting's bound
//! is `gamma_{6n}` times the growth; theory page, "Round-off of a trial",
//! "Cost"). A trial that does not reach (R3) in [`REFINEMENTS`] passes (a
//! rate far off the first, a large deflection), or that does not follow
//! a first trial and its derivative, is solved afresh by
//! [`FreeCoupling::trial_at_node`].

use super::{mat_vec, ElasticMidpoint, FreeCoupling, FreeMotion};
use crate::flex_body::elimination;
use crate::flex_body::FlexBodyError;
use nalgebra::DVector;

/// Refinement passes before a trial is solved afresh.
pub(crate) const REFINEMENTS: usize = 3;

impl FreeCoupling {
    /// [`FreeCoupling::trial_at_node`] for a `motion` that differs from
    /// the last factorisation's in `w_z` alone (same `h`, `w_x`, `w_y`,
    /// `f_x`; any other is solved afresh), from that factorisation and its
    /// rate derivative (module docs).
    ///
    /// # Errors
    /// [`FlexBodyError::Beam`] if a fresh step matrix is singular.
    pub(crate) fn trial_near(
        &mut self,
        h: f64,
        motion: &FreeMotion,
        q: &DVector<f64>,
    ) -> Result<ElasticMidpoint, FlexBodyError> {
        let w = motion.omega;
        let same = |x: f64, y: f64| x.to_bits() == y.to_bits();
        let a = match self.factored {
            Some((h0, w0, fx0))
                if self.slope_fresh
                    && self.alpha.is_none()
                    && same(h0, h)
                    && same(w0.x, w.x)
                    && same(w0.y, w.y)
                    && same(fx0, motion.axial_load) =>
            {
                w0.z
            }
            _ => return self.trial_at_node(h, motion, q),
        };
        let c = w.z - a;
        let [mut x, mut rho, mut t] = std::mem::take(&mut self.near);
        let (xs, ts, q0, dq) =
            (x.as_mut_slice(), t.as_mut_slice(), self.q_factored.as_slice(), self.dq.as_slice());
        // x_0 = q_0 + c dq; t = x_0 + 2a dq; rho = -c^2 (S_1 dq + S_2 x_0)   (R1)
        for (((x, t), q0), d) in xs.iter_mut().zip(ts.iter_mut()).zip(q0).zip(dq) {
            *x = q0 + c * d;
            *t = *x + 2.0 * a * d;
        }
        let k = -c * c * 0.5 * h;
        rho.fill(0.0);
        self.add_spin_terms(rho.as_mut_slice(), ts, dq, (k, k * w.y));
        // (S(b) - S_0 = c S_1 + c^2 S_2: its `(G_W - M)`, `G_W` and `w_y M` parts)
        let k = (-0.5 * h * c * (a + w.z), -0.5 * h * c * w.y);
        let m = (5 * self.n + 2) as f64;
        let gamma = m * f64::EPSILON / (1.0 - m * f64::EPSILON);
        let amax = |v: &[f64]| v.iter().fold(0.0_f64, |m, v| m.max(v.abs()));
        let mut accepted = false;
        for _ in 0..REFINEMENTS {
            elimination::solve(self.s.as_slice(), &self.pivots, rho.as_mut_slice());
            let d = rho.as_slice();
            for (x, d) in xs.iter_mut().zip(d) {
                *x += d;
            }
            // rho = -(S(b) - S_0) d   (R2)
            t.as_mut_slice().fill(0.0);
            self.add_spin_terms(t.as_mut_slice(), d, d, k);
            std::mem::swap(&mut rho, &mut t);
            let size = amax(rho.as_slice());
            if size <= 2.0 * gamma * self.s_norm * amax(xs) {
                accepted = true;
                break;
            }
            if !size.is_finite() {
                break;
            }
        }
        if !accepted {
            self.near = [x, rho, t];
            return self.trial_at_node(h, motion, q);
        }
        std::mem::swap(&mut self.q_mid, &mut x);
        self.near = [x, rho, t];
        self.motion = *motion;
        Ok(self.finish_trial(h, q))
    }

    /// `out += k_1 [(G_W - M) u_y; G_W u_z] + k_2 [M v_z; M v_y]`, the shape
    /// of the step matrix's `w_z` terms (module docs).
    fn add_spin_terms(&self, out: &mut [f64], u: &[f64], v: &[f64], (k1, k2): (f64, f64)) {
        let n = self.n;
        let (oy, oz) = out.split_at_mut(n);
        let (uy, uz, vy, vz) = (&u[..n], &u[n..], &v[..n], &v[n..]);
        mat_vec(oy, &self.gw, uy, k1);
        mat_vec(oy, &self.mass, uy, -k1);
        mat_vec(oy, &self.mass, vz, k2);
        mat_vec(oz, &self.gw, uz, k1);
        mat_vec(oz, &self.mass, vy, k2);
    }

    /// `|S|_inf` of the assembled (unfactored) step matrix: its rows' sums
    /// of magnitudes, column by column.
    pub(super) fn matrix_norm(&mut self) -> f64 {
        let sums = self.near[0].as_mut_slice();
        sums.fill(0.0);
        for col in self.s.as_slice().chunks_exact(2 * self.n) {
            for (sum, v) in sums.iter_mut().zip(col) {
                *sum += v.abs();
            }
        }
        sums.iter().fold(0.0, |m: f64, s| m.max(*s))
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{test_motion, test_start};
    use super::super::FreeMotion;
    use super::*;
    use flexhub_beam::FlexBeamBuilder;
    use nalgebra::{DMatrix, Vector3};

    /// A refined trial against a fresh one at the same rate: both solve
    /// (F2) to a small backward error (the fresh one the elimination's,
    /// at most `gamma_{6n}` with this matrix's unit growth, the refined one
    /// that plus (R3)'s `2 gamma_m`), so their `q_bar` differ by at most
    /// `kappa(S)` times the sum, `|q_bar|` (`kappa` the matrix's condition
    /// number in the infinity norm, computed here); a
    /// refinement that stopped short, or a wrong term of `S(b) - S_0`,
    /// leaves the predictor's error, of the order of `(b - a)^2`, far
    /// above that here. A rate far off the factorisation's (`w_z` 2 to 42
    /// rad/s: a contraction `h/2 (b^2 - a^2) / (2/h)` near 0.1 per pass,
    /// short of round-off in three) takes the fresh solve, bit for bit.
    #[test]
    fn refined_trials_match_fresh_ones() {
        for stiffened in [false, true] {
            let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(4).build().unwrap();
            if !stiffened {
                beam.set_model(flexhub_beam::Model::Linear);
            }
            let mut c = FreeCoupling::new(&beam);
            let n = 4;
            let h = 1.0 / 60.0;
            let (q, v) = test_start(n);
            let motion = test_motion(Vector3::new(0.01, -0.02, 2.0));
            let mut p = DVector::zeros(2 * n);
            c.momentum_of(&motion, &q, &v, &mut p);
            c.fix_node(h, motion.omega.x, &q, &p);
            let at = |wz: f64| FreeMotion { omega: Vector3::new(0.01, -0.02, wz), ..motion };
            for (dw, fresh_expected) in [(1e-4, false), (-3e-3, false), (40.0, true)] {
                c.trial_at_node(h, &at(2.0), &q).unwrap();
                c.spin_slope(h);
                // the step matrix at 2 + dw and its condition number
                let mut probe = c.clone();
                probe.assemble(h, &at(2.0 + dw).omega, motion.axial_load);
                let s = probe.s.clone();
                let fresh = probe.trial_at_node(h, &at(2.0 + dw), &q).unwrap();
                let inv: DMatrix<f64> = s.clone().try_inverse().unwrap();
                let norm = |m: &DMatrix<f64>| {
                    m.row_iter().map(|r| r.iter().map(|x| x.abs()).sum::<f64>()).fold(0.0, f64::max)
                };
                let kappa = norm(&s) * norm(&inv);
                let refined = c.trial_near(h, &at(2.0 + dw), &q).unwrap();
                let scale = probe.q_mid.amax();
                // (the two backward errors, each at most gamma_{6n}'s 2n x 2n
                // elimination bound plus (R3)'s 2 gamma_m, m = 5n + 2 < 6n)
                let bound = kappa * 2.0 * 3.0 * (6 * n) as f64 * f64::EPSILON * scale;
                let diff = (&c.q_mid - &probe.q_mid).amax();
                if fresh_expected {
                    assert_eq!(c.q_mid, probe.q_mid, "a far rate is solved afresh");
                    assert_eq!(refined.angular, fresh.angular);
                } else {
                    assert!(diff <= bound, "dw {dw}: |dq_bar| {diff:e} > {bound:e} (kappa {kappa:.1})");
                    // (v_bar: 2/h times that, and the difference quotient's own rounding)
                    let v_bound = 2.0 / h * (bound + 2.0 * f64::EPSILON * scale.max(q.amax()));
                    assert!((&c.v_mid - &probe.v_mid).amax() <= v_bound, "dw {dw}");
                    // and not afresh: the factors are still the first trial's
                    assert_eq!(c.factored.map(|f| f.1.z), Some(2.0));
                }
            }
        }
    }
}
