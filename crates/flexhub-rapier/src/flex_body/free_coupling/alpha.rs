//! The generalized-alpha step of a beam on a free host (theory page,
//! "The game integrator on a free host", G1-G5): the beam's modes advanced
//! by Chung and Hulbert's scheme under the trial base motion, with the
//! same node kicks and the same balanced momenta as the midpoint rule
//! (F2-F4), so that the host's balance (F7) is unchanged.
//!
//! Over a step the base rate `Omega` and the origin's velocity are the
//! trial's (rapier's one velocity of the step). At the node the conjugate
//! momentum `p` takes the origin's impulse, and the node velocity follows
//! from it under the step's rate (G1):
//!
//! ```text
//! v_k^+ = MM^{-1} (p_k - p0 dV_O - b - w_x E q_k),      a_k^+ = a_k - MM^{-1} C (v_k^+ - v_k^-)      (G1)
//! ```
//!
//! (`a_k` the scheme's acceleration of the last step, `C = 2 w_x E + DD`);
//! then over the step the constant-coefficient equation `MM q'' + C q' +
//! K q = F` (`K = KK + f_x GA - A`, (F1)'s coefficients at the motion
//! extrapolated to the scheme's time `t_k + (1 - alpha_f) h`, G2) takes one
//! generalized-alpha step (G3, as [`flexhub_beam`]'s). The balanced momenta
//! are (F4) at the mean of the step's two node states under the trial's
//! motion (G4), and `p_{k+1} = MM v_{k+1} + b + w_x E q_{k+1}` (G5).

use super::{mat_vec, ElasticMidpoint, FreeCoupling, FreeMotion};
use crate::flex_body::{elimination, FlexBodyError};
use flexhub_beam::AlphaParameters;
use nalgebra::{DVector, Vector3};

/// The generalized-alpha state and scratch of one beam (sized at attach time).
#[derive(Debug, Clone)]
pub(crate) struct Alpha {
    par: AlphaParameters,
    /// The scheme's acceleration at the node, `a_k` (G1), 2n.
    acc: DVector<f64>,
    /// The node velocity at the end of the last step, `v_k^-`, 2n.
    v_node: DVector<f64>,
    /// The last step's trial motion (G2's extrapolation).
    prev: FreeMotion,
    /// Whether `acc`, `v_node` and `prev` hold a step (false before the
    /// first, and after [`FreeCoupling::restart`]).
    ready: bool,
    /// `v_k^+`, `a_k^+`, `a_{k+1}` of the last trial, and scratch, 2n each.
    v_plus: DVector<f64>,
    acc_plus: DVector<f64>,
    acc_next: DVector<f64>,
    x: DVector<f64>,
    y: DVector<f64>,
    /// The spin slope's scratch ([`FreeCoupling::alpha_mid_slope`]): the
    /// `w_z` derivatives of `v_k^+`, `a_k^+`, `a_{k+1}`, and one more, 2n each.
    d_v: DVector<f64>,
    d_a: DVector<f64>,
    d_next: DVector<f64>,
    d_t: DVector<f64>,
}

impl Alpha {
    pub(crate) fn new(par: AlphaParameters, n: usize) -> Self {
        let z = || DVector::zeros(2 * n);
        Self {
            par,
            acc: z(),
            v_node: z(),
            prev: FreeMotion::default(),
            ready: false,
            v_plus: z(),
            acc_plus: z(),
            acc_next: z(),
            x: z(),
            y: z(),
            d_v: z(),
            d_a: z(),
            d_next: z(),
            d_t: z(),
        }
    }
}

/// The coefficients of (F1)'s equation that a step holds: rate, axial load, gravity (base).
#[derive(Debug, Clone, Copy)]
struct Coefficients {
    w: Vector3<f64>,
    f_x: f64,
    g: Vector3<f64>,
}

impl Alpha {
    /// (G2): the trial's rate and gravity are the step's midpoint values,
    /// the axial load the node's (a backward difference of the origin's
    /// velocity): each extrapolated to `t_k + (1 - af) h` from the last
    /// step's (none at a first step).
    fn coefficients(&self, motion: &FreeMotion) -> Coefficients {
        let prev = if self.ready { self.prev } else { *motion };
        let (s_mid, s_node) = (0.5 - self.par.alpha_f, 1.0 - self.par.alpha_f);
        Coefficients {
            w: motion.omega + (motion.omega - prev.omega) * s_mid,
            f_x: motion.axial_load + (motion.axial_load - prev.axial_load) * s_node,
            g: motion.gravity + (motion.gravity - prev.gravity) * s_mid,
        }
    }

    /// `d w_a,z / d w_z` of (G2): `1 + (1/2 - af)` with a last step, 1 without.
    fn spin_weight(&self) -> f64 {
        if self.ready {
            1.5 - self.par.alpha_f
        } else {
            1.0
        }
    }
}

impl FreeCoupling {
    /// Forgets the generalized-alpha history (a beam's first free step,
    /// whose node momentum is set afresh); nothing for the midpoint rule.
    pub(crate) fn restart(&mut self) {
        if let Some(al) = self.alpha.as_mut() {
            al.ready = false;
        }
    }

    /// `out += alpha C x`, `C = 2 w_x E + DD` (2n).
    fn add_c(&self, w_x: f64, x: &[f64], alpha: f64, out: &mut [f64]) {
        let n = self.n;
        let (oy, oz) = out.split_at_mut(n);
        mat_vec(oy, &self.damping[0], &x[..n], alpha);
        mat_vec(oy, &self.mass, &x[n..], -2.0 * w_x * alpha);
        mat_vec(oz, &self.damping[1], &x[n..], alpha);
        mat_vec(oz, &self.mass, &x[..n], 2.0 * w_x * alpha);
    }

    /// `out += alpha K x`, `K = KK + f_x GA - A` (2n).
    fn add_k(&self, c: &Coefficients, x: &[f64], alpha: f64, out: &mut [f64]) {
        let n = self.n;
        let w = c.w;
        let spin = w.y * w.y + w.z * w.z;
        let soft = [w.x * w.x + w.z * w.z, w.x * w.x + w.y * w.y];
        for (b, soft_b) in soft.iter().enumerate() {
            let (r, o) = (b * n..(b + 1) * n, (1 - b) * n..(2 - b) * n);
            let ob = &mut out[r.clone()];
            mat_vec(ob, &self.stiffness[b], &x[r.clone()], alpha);
            mat_vec(ob, &self.gw, &x[r.clone()], spin * alpha);
            mat_vec(ob, &self.ga, &x[r.clone()], c.f_x * alpha);
            mat_vec(ob, &self.mass, &x[r], -soft_b * alpha);
            mat_vec(ob, &self.mass, &x[o], w.y * w.z * alpha);
        }
    }

    /// `out += F` (2n).
    fn add_f(&self, c: &Coefficients, out: &mut [f64]) {
        let n = self.n;
        let w = c.w;
        for i in 0..n {
            out[i] += c.g.y * self.p0[i] - w.x * w.y * self.p1[i];
            out[n + i] += c.g.z * self.p0[i] - w.x * w.z * self.p1[i];
        }
    }

    /// `out = MM^{-1} x` per plane (2n).
    fn mass_solve(&self, x: &[f64], out: &mut [f64]) {
        let n = self.n;
        out.fill(0.0);
        let (oy, oz) = out.split_at_mut(n);
        mat_vec(oy, &self.mass_inverse, &x[..n], 1.0);
        mat_vec(oz, &self.mass_inverse, &x[n..], 1.0);
    }

    /// `(1 - am) MM + (1 - af) gamma h C + (1 - af) beta h^2 K` into `s`.
    fn assemble_alpha(&mut self, h: f64, par: &AlphaParameters, c: &Coefficients) {
        let n = self.n;
        let (cm, cc, ck) =
            (1.0 - par.alpha_m, (1.0 - par.alpha_f) * par.gamma * h, (1.0 - par.alpha_f) * par.beta * h * h);
        let w = c.w;
        let spin = w.y * w.y + w.z * w.z;
        let soft = [w.x * w.x + w.z * w.z, w.x * w.x + w.y * w.y];
        let cross = ck * w.y * w.z;
        // rows y, columns z: cc (-2 w_x M) + ck w_y w_z M; rows z, columns y: cc (2 w_x M) + ck w_y w_z M
        let (upper, lower) = (cross - 2.0 * w.x * cc, cross + 2.0 * w.x * cc);
        let (m, gw, ga) = (self.mass.as_slice(), self.gw.as_slice(), self.ga.as_slice());
        let s = self.s.as_mut_slice();
        for j in 0..n {
            let col = j * n..(j + 1) * n;
            let (mj, gwj, gaj) = (&m[col.clone()], &gw[col.clone()], &ga[col.clone()]);
            for (b, soft_b) in soft.iter().enumerate() {
                let (d, k) =
                    (&self.damping[b].as_slice()[col.clone()], &self.stiffness[b].as_slice()[col.clone()]);
                let diag = &mut s[(b * n + j) * 2 * n + b * n..][..n];
                for i in 0..n {
                    diag[i] = cm * mj[i]
                        + cc * d[i]
                        + ck * (k[i] + spin * gwj[i] + c.f_x * gaj[i] - soft_b * mj[i]);
                }
            }
            for (mi, si) in mj.iter().zip(&mut s[(n + j) * 2 * n..][..n]) {
                *si = upper * mi;
            }
            for (mi, si) in mj.iter().zip(&mut s[j * 2 * n + n..][..n]) {
                *si = lower * mi;
            }
        }
    }

    /// A trial of the generalized-alpha step (module docs, G1-G4) from the
    /// node `(q_k, p_k)` under `motion`; the end state is kept for
    /// [`FreeCoupling::advance`]. The history (`a_k`, `v_k^-`, the last
    /// motion) is only read: trials of one step differ in `motion` alone.
    ///
    /// # Errors
    /// [`FlexBodyError::Beam`] if the step matrix is singular.
    pub(super) fn alpha_trial(
        &mut self,
        h: f64,
        motion: &FreeMotion,
        q: &DVector<f64>,
        p: &DVector<f64>,
    ) -> Result<ElasticMidpoint, FlexBodyError> {
        let Some(mut al) = self.alpha.take() else {
            unreachable!("alpha_trial on a midpoint beam");
        };
        let result = self.alpha_solve(&mut al, h, motion, q, p);
        self.alpha = Some(al);
        result?;
        self.last = self.midpoint_momenta();
        Ok(self.last)
    }

    fn alpha_solve(
        &mut self,
        al: &mut Alpha,
        h: f64,
        motion: &FreeMotion,
        q: &DVector<f64>,
        p: &DVector<f64>,
    ) -> Result<(), FlexBodyError> {
        let n = self.n;
        let par = al.par;
        self.motion = *motion;
        let (w, jump) = (motion.omega, motion.origin_jump);
        let c = al.coefficients(motion);
        // (G1) v_k^+ = MM^{-1} (p_k - p0 dV_O - b - w_x E q_k).
        {
            let (qs, x) = (q.as_slice(), al.x.as_mut_slice());
            x.copy_from_slice(p.as_slice());
            let (xy, xz) = x.split_at_mut(n);
            for i in 0..n {
                xy[i] -= jump.y * self.p0[i] + w.z * self.p1[i];
                xz[i] += -jump.z * self.p0[i] + w.y * self.p1[i];
            }
            mat_vec(xy, &self.mass, &qs[n..], w.x);
            mat_vec(xz, &self.mass, &qs[..n], -w.x);
        }
        self.mass_solve(al.x.as_slice(), al.v_plus.as_mut_slice());
        // a_k^+: the last step's, less the change of C v at the kick; at a
        // first step the equation's own acceleration at the node.
        let x = al.x.as_mut_slice();
        x.fill(0.0);
        if al.ready {
            for ((xi, vp), vn) in x.iter_mut().zip(al.v_plus.iter()).zip(al.v_node.iter()) {
                *xi = vp - vn;
            }
            al.y.as_mut_slice().fill(0.0);
            self.add_c(c.w.x, x, -1.0, al.y.as_mut_slice());
            self.mass_solve(al.y.as_slice(), al.acc_plus.as_mut_slice());
            al.acc_plus += &al.acc;
        } else {
            self.add_f(&c, x);
            self.add_c(c.w.x, al.v_plus.as_slice(), -1.0, x);
            self.add_k(&c, q.as_slice(), -1.0, x);
            self.mass_solve(x, al.acc_plus.as_mut_slice());
        }
        // (G3) S a_{k+1} = F - am MM a - C [v + (1-af) h (1-gamma) a] - K [q + (1-af)(h v + h^2 (1/2-beta) a)].
        self.assemble_alpha(h, &par, &c);
        let af1 = 1.0 - par.alpha_f;
        let (vp, ap) = (al.v_plus.as_slice(), al.acc_plus.as_slice());
        let r = al.acc_next.as_mut_slice();
        r.fill(0.0);
        self.add_f(&c, r);
        {
            let (ry, rz) = r.split_at_mut(n);
            mat_vec(ry, &self.mass, &ap[..n], -par.alpha_m);
            mat_vec(rz, &self.mass, &ap[n..], -par.alpha_m);
        }
        let y = al.y.as_mut_slice();
        for ((yi, v), a) in y.iter_mut().zip(vp).zip(ap) {
            *yi = v + af1 * h * (1.0 - par.gamma) * a;
        }
        self.add_c(c.w.x, y, -1.0, r);
        for (((yi, qi), v), a) in y.iter_mut().zip(q.as_slice()).zip(vp).zip(ap) {
            *yi = qi + af1 * (h * v + h * h * (0.5 - par.beta) * a);
        }
        self.add_k(&c, y, -1.0, r);
        elimination::factor(self.s.as_mut_slice(), &mut self.pivots)?;
        elimination::solve(self.s.as_slice(), &self.pivots, r);
        // Newmark's updates; (G4) the mean of the two node states.
        let an = al.acc_next.as_slice();
        for i in 0..2 * n {
            let qk = q[i];
            let qn = qk + h * vp[i] + h * h * ((0.5 - par.beta) * ap[i] + par.beta * an[i]);
            let vn = vp[i] + h * ((1.0 - par.gamma) * ap[i] + par.gamma * an[i]);
            self.q_next[i] = qn;
            self.v_next[i] = vn;
            self.q_mid[i] = 0.5 * (qk + qn);
            self.v_mid[i] = 0.5 * (vp[i] + vn);
        }
        Ok(())
    }

    /// `out += alpha (dK/dw_a,z) x` at the rate `w` (2n): `K = KK + f_x GA
    /// - A` takes `w_z` through `A`'s `s`, `soft_y` and `w_y w_z`.
    fn add_dk(&self, w: &Vector3<f64>, x: &[f64], alpha: f64, out: &mut [f64]) {
        let n = self.n;
        let (oy, oz) = out.split_at_mut(n);
        let (xy, xz) = (&x[..n], &x[n..]);
        mat_vec(oy, &self.gw, xy, 2.0 * w.z * alpha);
        mat_vec(oy, &self.mass, xy, -2.0 * w.z * alpha);
        mat_vec(oy, &self.mass, xz, w.y * alpha);
        mat_vec(oz, &self.gw, xz, 2.0 * w.z * alpha);
        mat_vec(oz, &self.mass, xy, w.y * alpha);
    }

    /// `out += alpha dF/dw_a,z = alpha [0; -w_x p1]` (2n).
    fn add_df(&self, w: &Vector3<f64>, alpha: f64, out: &mut [f64]) {
        let n = self.n;
        for (o, p1) in out[n..].iter_mut().zip(self.p1.iter()) {
            *o -= alpha * w.x * p1;
        }
    }

    /// The `w_z` derivatives of the last generalized-alpha trial's
    /// `q_bar`, `v_bar` (G4) into `dq`, `dv`, from the factors of its step
    /// matrix (theory page, G6): `w_z` enters the kick through `b`, and
    /// (G3)'s `K`, `F` through the rate `w_a` of (G2), `dw_a,z/dw_z = k`
    /// (`1 + 1/2 - af` with a last step, else 1); `C` holds `w_x` only.
    ///
    /// ```text
    /// dv^+ = -MM^{-1} [p1; 0]
    /// da^+ = -MM^{-1} C dv^+                       (with a last step; a first: MM^{-1} (k dF - C dv^+ - k dK q_k))
    /// S da_{k+1} = k dF - am MM da^+ - C (dv^+ + (1-af)(1-gamma) h da^+) - K (1-af)(h dv^+ + (1/2-beta) h^2 da^+)
    ///              - k dK (q_k + (1-af)(h v^+ + (1/2-beta) h^2 a^+) + (1-af) beta h^2 a_{k+1})
    /// ```
    ///
    /// then Newmark's updates and (G4)'s means. No allocation.
    pub(super) fn alpha_mid_slope(&mut self, h: f64) {
        let Some(mut al) = self.alpha.take() else {
            unreachable!("alpha_mid_slope on a midpoint beam");
        };
        let n = self.n;
        let par = al.par;
        let motion = self.motion;
        let c = al.coefficients(&motion);
        let k = al.spin_weight();
        let af1 = 1.0 - par.alpha_f;
        // dv^+ = MM^{-1} [-p1; 0]
        {
            let t = al.d_t.as_mut_slice();
            t.fill(0.0);
            for (ti, p1) in t[..n].iter_mut().zip(self.p1.iter()) {
                *ti = -p1;
            }
        }
        self.mass_solve(al.d_t.as_slice(), al.d_v.as_mut_slice());
        // da^+
        {
            let t = al.d_t.as_mut_slice();
            t.fill(0.0);
            self.add_c(c.w.x, al.d_v.as_slice(), -1.0, t);
            if !al.ready {
                self.add_df(&c.w, k, t);
                // (the node's q_k = 2 q_bar - q_{k+1} of the trial, in d_next for now)
                let qk = al.d_next.as_mut_slice();
                for ((qi, qm), qn) in qk.iter_mut().zip(self.q_mid.iter()).zip(self.q_next.iter()) {
                    *qi = 2.0 * qm - qn;
                }
                self.add_dk(&c.w, qk, -k, t);
            }
        }
        self.mass_solve(al.d_t.as_slice(), al.d_a.as_mut_slice());
        // S da_{k+1} = ...: the right-hand side into d_next.
        let (dvp, dap) = (al.d_v.as_slice(), al.d_a.as_slice());
        let r = al.d_next.as_mut_slice();
        r.fill(0.0);
        self.add_df(&c.w, k, r);
        {
            let (ry, rz) = r.split_at_mut(n);
            mat_vec(ry, &self.mass, &dap[..n], -par.alpha_m);
            mat_vec(rz, &self.mass, &dap[n..], -par.alpha_m);
        }
        let t = al.d_t.as_mut_slice();
        for ((ti, dv), da) in t.iter_mut().zip(dvp).zip(dap) {
            *ti = dv + af1 * h * (1.0 - par.gamma) * da;
        }
        self.add_c(c.w.x, t, -1.0, r);
        for ((ti, dv), da) in t.iter_mut().zip(dvp).zip(dap) {
            *ti = af1 * (h * dv + h * h * (0.5 - par.beta) * da);
        }
        self.add_k(&c, t, -1.0, r);
        // (the trial left q_k + (1-af)(h v^+ + (1/2-beta) h^2 a^+) in y)
        let ck = af1 * par.beta * h * h;
        for ((ti, y), an) in t.iter_mut().zip(al.y.iter()).zip(al.acc_next.iter()) {
            *ti = y + ck * an;
        }
        self.add_dk(&c.w, t, -k, r);
        elimination::solve(self.s.as_slice(), &self.pivots, r);
        // Newmark's updates and (G4)'s means.
        let dan = al.d_next.as_slice();
        for i in 0..2 * n {
            let dqn = h * dvp[i] + h * h * ((0.5 - par.beta) * dap[i] + par.beta * dan[i]);
            let dvn = dvp[i] + h * ((1.0 - par.gamma) * dap[i] + par.gamma * dan[i]);
            self.dq[i] = 0.5 * dqn;
            self.dv[i] = 0.5 * (dvp[i] + dvn);
        }
        self.alpha = Some(al);
    }

    /// (G5) at the last trial: `p_{k+1} = MM v_{k+1} + b + w_x E q_{k+1}`
    /// under its motion, and the history for the next step.
    pub(super) fn alpha_advance(&mut self, p: &mut DVector<f64>) {
        let Some(mut al) = self.alpha.take() else {
            unreachable!("alpha_advance on a midpoint beam");
        };
        let motion = self.motion;
        self.momentum_of(&motion, &self.q_next, &self.v_next, p);
        al.v_node.copy_from(&self.v_next);
        al.acc.copy_from(&al.acc_next);
        al.prev = motion;
        al.ready = true;
        self.alpha = Some(al);
    }
}
