//! The derivative of a trial's momenta with respect to the spin rate
//! `w_z` (the spin-axis step's balance, H7, solved by Newton's method on
//! `w_z` alone), from the factors of the trial's step matrix: one more
//! back-substitution instead of a second trial.
//!
//! Differentiating (F2) `S(w) q_bar = r(w)` in `w_z` at the trial,
//!
//! ```text
//! S dq = dr/dw_z - (dS/dw_z) q_bar,     dv = 2/h dq
//! dr/dw_z = [-p1; -h/2 w_x p1]
//! (dS/dw_z) q_bar = h/2 [2 w_z (G_W - M) q_y + w_y M q_z;  2 w_z G_W q_z + w_y M q_y]
//! ```
//!
//! (from (F2)'s diagonal blocks `h/2 (K - soft M + s G_W + f_x G_A)`, with
//! `soft_y = w_x^2 + w_z^2`, `soft_z = w_x^2 + w_y^2`, `s = w_y^2 + w_z^2`,
//! and its off-diagonal `(h/2 w_y w_z -+ 2 w_x) M`), and (F4) along `(dq,
//! dv, e_z)` gives the derivatives of the elastic angular momentum and
//! first moment.

use super::{dot, mat_vec, FreeCoupling};
use crate::flex_body::elimination;
use nalgebra::{Matrix3, Vector3};

/// The rate derivatives of the last trial's momenta (base components).
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct SpinSlope {
    /// `dL/dw_z`, the elastic angular momentum's \[kg m^2\].
    pub angular: Vector3<f64>,
    /// `dS/dw_z`, the elastic first moment's \[kg m s\].
    pub first_moment: Vector3<f64>,
}

impl FreeCoupling {
    /// The derivatives in `w_z` of the last trial's
    /// ([`FreeCoupling::trial_at_node`]) angular momentum and first
    /// moment (module docs), at the trial's motion and node; straight
    /// after the trial (it reads the trial's `M q_bar` from the scratch).
    /// No allocation.
    pub(crate) fn spin_slope(&mut self, h: f64) -> SpinSlope {
        if self.alpha.is_some() {
            self.alpha_mid_slope(h);
        } else {
            self.midpoint_mid_slope(h);
        }
        self.momenta_slope()
    }

    /// `d q_bar / d w_z` and `d v_bar / d w_z` of the last midpoint trial
    /// into `dq`, `dv` (module docs).
    fn midpoint_mid_slope(&mut self, h: f64) {
        let n = self.n;
        let w = self.motion.omega;
        let half_h = 0.5 * h;
        // dq = S^{-1} (dr - dS q_bar) into dq, then dv = 2/h dq.
        let q = self.q_mid.as_slice();
        let (qy, qz) = (&q[..n], &q[n..]);
        let dq = self.dq.as_mut_slice();
        {
            let (dy, dz) = dq.split_at_mut(n);
            for i in 0..n {
                dy[i] = -self.p1[i];
                dz[i] = -half_h * w.x * self.p1[i];
            }
            mat_vec(dy, &self.gw, qy, -half_h * 2.0 * w.z);
            mat_vec(dy, &self.mass, qy, half_h * 2.0 * w.z);
            mat_vec(dy, &self.mass, qz, -half_h * w.y);
            mat_vec(dz, &self.gw, qz, -half_h * 2.0 * w.z);
            mat_vec(dz, &self.mass, qy, -half_h * w.y);
        }
        elimination::solve(self.s.as_slice(), &self.pivots, dq);
        let dv = self.dv.as_mut_slice();
        for (d, x) in dv.iter_mut().zip(dq.iter()) {
            *d = x * (2.0 / h);
        }
        // (the later trials of the step refine from it: FreeCoupling::trial_near)
        self.slope_fresh = true;
    }

    /// (F4) along `(dq, dv, e_z)` at the last trial's `(q_bar, v_bar)`
    /// and motion: the momenta's derivatives in `w_z` once `dq`, `dv`
    /// hold those of `q_bar`, `v_bar`.
    fn momenta_slope(&mut self) -> SpinSlope {
        let n = self.n;
        let w = self.motion.omega;
        let (q, v) = (self.q_mid.as_slice(), self.v_mid.as_slice());
        let (qy, qz) = (&q[..n], &q[n..]);
        let (dq, dv) = (self.dq.as_slice(), self.dv.as_slice());
        let (dqy, dqz, dvy, dvz) = (&dq[..n], &dq[n..], &dv[..n], &dv[n..]);
        let (vy, vz) = (&v[..n], &v[n..]);
        // (F4) along (dq, dv, e_z): M q (the trial's momenta left it in
        // the scratch, FreeCoupling::midpoint_momenta) and M dq, and the
        // quadratic forms' derivatives.
        let [mqy, mqz, t] = &mut self.t;
        let (mqy, mqz, t) = (mqy.as_slice(), mqz.as_slice(), t.as_mut_slice());
        let times = |m: &nalgebra::DMatrix<f64>, x: &[f64], out: &mut [f64]| {
            out.fill(0.0);
            mat_vec(out, m, x, 1.0);
        };
        // (M symmetric: d(x^T M y) = dx . M y + dy . M x)
        let d_qmq_y = 2.0 * dot(dqy, mqy);
        let d_qmq_z = 2.0 * dot(dqz, mqz);
        let d_qy_mqz = dot(dqy, mqz) + dot(dqz, mqy);
        let mut dmq = [0.0; 2];
        times(&self.mass, dqy, t);
        dmq[0] = dot(vz, t); // v_z . M dq_y
        times(&self.mass, dqz, t);
        dmq[1] = dot(vy, t); // v_y . M dq_z
        let d_veq = -dot(dvy, mqz) - dmq[1] + dot(dvz, mqy) + dmq[0];
        let mut d_quad = |m: &nalgebra::DMatrix<f64>| {
            times(m, qy, t);
            let a = dot(dqy, t);
            times(m, qz, t);
            2.0 * (a + dot(dqz, t))
        };
        let (d_gw, d_ga) = (d_quad(&self.gw), d_quad(&self.ga));
        let p1 = self.p1.as_slice();
        let (d_p1qy, d_p1qz, d_p1vy, d_p1vz) = (dot(p1, dqy), dot(p1, dqz), dot(p1, dvy), dot(p1, dvz));
        let p0 = self.p0.as_slice();
        let ds1 = Vector3::new(0.0, dot(p0, dqy), dot(p0, dqz));
        #[rustfmt::skip]
        let d_inertia = Matrix3::new(
            d_qmq_y + d_qmq_z, -d_p1qy, -d_p1qz,
            -d_p1qy, d_qmq_z - d_gw, -d_qy_mqz,
            -d_p1qz, -d_qy_mqz, d_qmq_y - d_gw,
        );
        let angular = d_inertia * w
            + self.last.inertia.column(2)
            + Vector3::new(d_veq, -d_p1vz, d_p1vy)
            + ds1.cross(&self.motion.origin_velocity);
        let first_moment = ds1 + Vector3::new(-0.5 * d_ga, 0.0, 0.0);
        SpinSlope { angular, first_moment }
    }
}

#[cfg(test)]
mod tests {
    use super::super::tests::{test_motion, test_start};
    use super::super::FreeMotion;
    use super::*;
    use flexhub_beam::FlexBeamBuilder;
    use nalgebra::DVector;

    /// The slope against a central difference of two trials at `w_z +- d`:
    /// its truncation `d^2 |f'''| / 6` and round-off `eps |f| / d` are
    /// both near `2e-11` of the slope's scale at `d = 1e-5` (rates and
    /// their scales of order 1 here), 50 times below the tolerance; a
    /// wrong or missing term of the slope is of the order of the slope.
    #[test]
    fn spin_slope_matches_a_central_difference_of_trials() {
        let beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(4).build().unwrap();
        let mut c = FreeCoupling::new(&beam);
        let n = 4;
        let h = 1.0 / 60.0;
        let (q, v) = test_start(n);
        let motion = test_motion(Vector3::new(0.3, -0.4, 2.0));
        let mut p = DVector::zeros(2 * n);
        c.momentum_of(&motion, &q, &v, &mut p);
        c.fix_node(h, motion.omega.x, &q, &p);
        let at = |c: &mut FreeCoupling, wz: f64| {
            let m = FreeMotion { omega: Vector3::new(motion.omega.x, motion.omega.y, wz), ..motion };
            c.trial_at_node(h, &m, &q).unwrap()
        };
        let d = 1e-5;
        let (up, down) = (at(&mut c, 2.0 + d), at(&mut c, 2.0 - d));
        at(&mut c, 2.0);
        let slope = c.spin_slope(h);
        let pairs = [
            (slope.angular, (up.angular - down.angular) / (2.0 * d)),
            (slope.first_moment, (up.first_moment - down.first_moment) / (2.0 * d)),
        ];
        for (analytic, difference) in pairs {
            let scale = difference.amax().max(1e-30);
            assert!((analytic - difference).amax() <= 1e-9 * scale, "{analytic} vs {difference}");
        }
    }
}

#[cfg(test)]
mod alpha_tests {
    use super::super::tests::{test_motion, test_start};
    use super::super::FreeMotion;
    use super::*;
    use flexhub_beam::{FlexBeamBuilder, Integrator};
    use nalgebra::DVector;

    /// The generalized-alpha trial's slope (G6) against a central
    /// difference of two trials at `w_z +- d`, at a beam's first step (no
    /// history: (G2) holds the trial's rate) and after one (the rate
    /// extrapolated, `dw_a/dw_z = 1.5 - af`): the error budget of the
    /// midpoint's test above (truncation and round-off near `2e-11` of
    /// the slope's scale at `d = 1e-5`); a missing term (the kick's `b`,
    /// `dK`, `dF`, the step matrix's `dS`, the extrapolation's weight) is
    /// of the order of the slope.
    #[test]
    fn the_alpha_spin_slope_matches_a_central_difference_of_trials() {
        let beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0)
            .modes(4)
            .integrator(Integrator::GeneralizedAlpha { rho_inf: 0.6 })
            .build()
            .unwrap();
        let n = 4;
        let h = 1.0 / 60.0;
        let (q, v) = test_start(n);
        let motion =
            FreeMotion { origin_velocity: Vector3::zeros(), ..test_motion(Vector3::new(0.3, -0.4, 2.0)) };
        for ready in [false, true] {
            let mut c = FreeCoupling::new(&beam);
            let mut p = DVector::zeros(2 * n);
            c.momentum_of(&motion, &q, &v, &mut p);
            let mut q = q.clone();
            if ready {
                // one step at another motion: a history to extrapolate from
                let before = FreeMotion { omega: Vector3::new(0.25, -0.35, 1.7), axial_load: -2.5, ..motion };
                c.spin_trial(h, &before, (&q, &p), true).unwrap();
                c.advance(h, &q, &mut p);
                q.copy_from(c.next_state().0);
            }
            let at = |c: &mut FreeCoupling, wz: f64| {
                let m = FreeMotion { omega: Vector3::new(motion.omega.x, motion.omega.y, wz), ..motion };
                c.spin_trial(h, &m, (&q, &p), true).unwrap()
            };
            let d = 1e-5;
            let (up, down) = (at(&mut c, 2.0 + d), at(&mut c, 2.0 - d));
            at(&mut c, 2.0);
            let slope = c.spin_slope(h);
            let pairs = [
                (slope.angular, (up.angular - down.angular) / (2.0 * d)),
                (slope.first_moment, (up.first_moment - down.first_moment) / (2.0 * d)),
            ];
            for (analytic, difference) in pairs {
                let scale = difference.amax().max(1e-30);
                assert!(
                    (analytic - difference).amax() <= 1e-9 * scale,
                    "ready {ready}: {analytic} vs {difference}"
                );
            }
        }
    }
}
