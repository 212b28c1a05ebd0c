//! The beam side of a free host's coupled step (theory page, F1-F5): the
//! discrete Euler-Lagrange equations of one beam's `2n` modal coordinates
//! for a trial base motion (angular velocity about every axis, specific
//! load `f = g - a_O`), the elastic momenta and energy at the step's
//! midpoint, and the advance to the end of the step.
//!
//! With `Omega = (w_x, w_y, w_z)` and `f` in base components, held over
//! the step, the Lagrangian of the deflection (second order, the kinetic
//! energy `1/2 int |V_O + Omega x r + r'|^2 dm` of [`flexhub_beam`] less
//! its rigid part) is
//!
//! ```text
//! L = 1/2 q'^T MM q' + q'^T (b + w_x E q) + 1/2 q^T (A - KK - f_x GA) q + q^T F          (F1)
//! b = [w_z p1; -w_y p1]    E = [0 -M; M 0]    F = [g_y p0 - w_x w_y p1; g_z p0 - w_x w_z p1]
//! A = [(w_x^2 + w_z^2) M - s G_W    -w_y w_z M ;  -w_y w_z M    (w_x^2 + w_y^2) M - s G_W],  s = w_y^2 + w_z^2
//! ```
//!
//! (`MM`, `KK`, `GA` block-diagonal; `G_W = G_A = 0` for the Linear
//! model; `f_x = g_x - a_Ox`); with the origin's acceleration `a_O`
//! taken as the impulse `-p0 R^T (v_O,k - v_O,k-1)` on `p` at each node,
//! its Euler-Lagrange equation is the beam crate's (K4). The
//! variational midpoint rule (`q_bar`, `v_bar = (q_{k+1} - q_k) / h`,
//! conjugate momentum `p = MM v + b + w_x E q`, `Omega` and `V_O` held at
//! their midpoint values over the step) gives
//!
//! ```text
//! (2/h MM + 2 w_x E + h/2 (KK + f_x GA - A) + DD) q_bar = p_k^+ + (2/h MM + w_x E + DD) q_k - b + h/2 F   (F2)
//! p_{k+1} = p_k^+ + h (-w_x E v_bar + (A - KK - f_x GA) q_bar + F) - h DD v_bar,  p_k^+ = p_k - p0 dV_O      (F3)
//! ```
//!
//! (`DD` the modal damping). The midpoint elastic angular momentum about
//! the base origin is `dL/dOmega` (F4 in [`FreeCoupling::trial`]).

use super::elimination;
use crate::flex_body::FlexBodyError;
use flexhub_beam::{FlexBeam, Model};
use nalgebra::{DMatrix, DVector, Matrix3, Vector3};

mod alpha;
mod refine;
mod slope;

/// The base motion of one trial, base-frame components.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct FreeMotion {
    /// Angular velocity `Omega` \[rad/s\].
    pub omega: Vector3<f64>,
    /// Axial part `f_x` of the specific load `f = g - a_O` \[m/s^2\], the
    /// Stiffened model's `G_A` term (the only part used: the transverse
    /// loads are gravity's plus the origin's velocity `V_O` in the conjugate
    /// momentum).
    pub axial_load: f64,
    /// Gravity \[m/s^2\].
    pub gravity: Vector3<f64>,
    /// Velocity of the base origin `V_O` \[m/s\] (the momenta's `S x V_O`, the energy's `V_O . P`).
    pub origin_velocity: Vector3<f64>,
    /// The change of the origin's velocity since the last step, `R^T (v_O,k - v_O,k-1)`
    /// \[m/s\]: an impulse `-p0 dV` on the modes at the node.
    pub origin_jump: Vector3<f64>,
}

/// What one trial gives the host's balance, base-frame components.
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct ElasticMidpoint {
    /// Elastic linear momentum `S' + Omega x S` \[kg m/s\].
    pub linear: Vector3<f64>,
    /// Elastic angular momentum about the base origin, `dL/dOmega + S x V_O` \[kg m^2/s\].
    pub angular: Vector3<f64>,
    /// Elastic first moment `S = (-1/2 q^T GA q, p0 . q_y, p0 . q_z)` \[kg m\].
    pub first_moment: Vector3<f64>,
    /// Elastic change of the inertia about the base origin, `dL/dOmega`
    /// at the midpoint deflection (the `Omega` terms of F4, symmetric) \[kg m^2\].
    pub inertia: Matrix3<f64>,
    /// The round-off scale of a trial's momenta through `v_bar` (theory
    /// page, "Round-off of a trial"): `(|p0|_1, |p1|_1 + |M q|_1) 2 |q|_inf / h`,
    /// what the velocity `2 |q|_inf / h` of the difference quotient `v_bar
    /// = 2 (q_bar - q_k) / h` would carry into `linear` and `angular`; their
    /// absolute round-off is a small multiple of `eps` times these. Zero for
    /// a node state ([`FreeCoupling::node_momenta`], whose velocity is given)
    /// \[kg m/s, kg m^2/s\].
    pub roundoff: (f64, f64),
}

/// One beam's matrices of (F1) and the scratch of its trials (sized at attach time).
#[derive(Debug, Clone)]
pub(crate) struct FreeCoupling {
    n: usize,
    mass: DMatrix<f64>,
    mass_inverse: DMatrix<f64>,
    stiffness: [DMatrix<f64>; 2],
    damping: [DMatrix<f64>; 2],
    /// `G_W` (zero for Linear).
    gw: DMatrix<f64>,
    /// `G_A` (zero for Linear).
    ga: DMatrix<f64>,
    p0: DVector<f64>,
    p1: DVector<f64>,
    /// `|p0|_1`, `|p1|_1` (the round-off scale of a trial, [`ElasticMidpoint::roundoff`]).
    p0_l1: f64,
    p1_l1: f64,
    /// `int X^2 dm - p1^T M^-1 p1 >= 0` (Bessel): the beam's inertia about
    /// its base `z` that its modes cannot carry, what it adds to the
    /// host's effective spin inertia when straight (theory page, "Large
    /// deflection") \[kg m^2\].
    unheld: f64,
    /// Step matrix of (F2), factored in place ([`elimination::factor`]), 2n x 2n.
    s: DMatrix<f64>,
    /// The `(h, Omega, f_x)` of the last factorisation of `s`, its
    /// `|S|_inf` and its trial's `q_bar`, 2n (`refine.rs`).
    factored: Option<(f64, Vector3<f64>, f64)>,
    s_norm: f64,
    q_factored: DVector<f64>,
    /// Whether `dq` is the rate derivative at the last factorisation.
    slope_fresh: bool,
    /// Scratch of a refined trial (`refine.rs`), 2n each.
    near: [DVector<f64>; 3],
    /// The row exchanges of `s`'s factors, 2n.
    pivots: Vec<usize>,
    /// `2/h MM + DD` per plane, the part of the step matrix's diagonal
    /// blocks that only the step `h` changes, for the step [`Self::base_h`].
    base: [DMatrix<f64>; 2],
    /// The step `base` was formed for (NaN before the first trial) \[s\].
    base_h: f64,
    /// The part of (F2)'s right-hand side that only the node `(q_k, p_k)`,
    /// `h` and `w_x` set ([`FreeCoupling::fix_node`]), 2n.
    rhs_node: DVector<f64>,
    /// The `(h, w_x)` that `rhs_node` was formed for.
    rhs_key: (f64, f64),
    /// `q_bar` of the last trial, 2n.
    q_mid: DVector<f64>,
    /// `v_bar` of the last trial, 2n.
    v_mid: DVector<f64>,
    /// `d q_bar / d w_z` and `d v_bar / d w_z` of the last trial ([`FreeCoupling::spin_slope`]), 2n each.
    dq: DVector<f64>,
    dv: DVector<f64>,
    /// Scratch, n (three).
    t: [DVector<f64>; 3],
    /// Motion of the last trial.
    motion: FreeMotion,
    /// Momenta of the last trial.
    last: ElasticMidpoint,
    /// End of step from [`FreeCoupling::advance`], 2n each.
    q_next: DVector<f64>,
    v_next: DVector<f64>,
    /// The midpoint and motion of [`FreeCoupling::keep_midpoint`], 2n each.
    kept_q: DVector<f64>,
    kept_v: DVector<f64>,
    kept: Option<FreeMotion>,
    /// The generalized-alpha step's state, for a beam with that integrator
    /// (theory page, G1-G5; `None`: the midpoint rule, F2-F3).
    alpha: Option<alpha::Alpha>,
}

/// `y[i] += alpha (A x)[i]` for a column-major n x n `A` given as a slice.
fn mat_vec(y: &mut [f64], a: &DMatrix<f64>, x: &[f64], alpha: f64) {
    let n = y.len();
    for (col, xj) in a.as_slice().chunks_exact(n).zip(x) {
        let s = alpha * xj;
        for (yi, aij) in y.iter_mut().zip(col) {
            *yi += aij * s;
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// `x^T A y` for a column-major n x n `A`, row by row with no scratch: the
/// sums of [`mat_vec`] into zeros then [`dot`] with `x`, term for term in
/// the same order (so the same bits), but strided (slower than
/// [`mat_vec`] on the hot paths).
fn quadratic_form(a: &DMatrix<f64>, x: &[f64], y: &[f64]) -> f64 {
    let n = x.len();
    let a = a.as_slice();
    x.iter()
        .enumerate()
        .map(|(i, xi)| xi * y.iter().enumerate().fold(0.0, |s, (j, yj)| s + a[j * n + i] * yj))
        .sum()
}

impl FreeCoupling {
    /// The beam's matrices for (F1); scratch for its trials.
    pub(crate) fn new(beam: &FlexBeam) -> Self {
        let m = beam.matrices();
        let n = m.modes();
        let stiff = beam.model() == Model::Stiffened;
        let zero = DMatrix::zeros(n, n);
        let (gw, ga) =
            if stiff { (m.geometric_spin.clone(), m.geometric_axial.clone()) } else { (zero.clone(), zero) };
        let (dy, dz) = beam.damping_matrices();
        Self {
            n,
            mass: m.mass.clone(),
            mass_inverse: beam.mass_inverse().clone(),
            stiffness: [m.stiffness_y.clone(), m.stiffness_z.clone()],
            damping: [dy.clone(), dz.clone()],
            gw,
            ga,
            p0: m.load_uniform.clone(),
            p1: m.load_moment.clone(),
            p0_l1: m.load_uniform.lp_norm(1),
            p1_l1: m.load_moment.lp_norm(1),
            unheld: m.second_moment - m.load_moment.dot(&(beam.mass_inverse() * &m.load_moment)),
            s: DMatrix::zeros(2 * n, 2 * n),
            factored: None,
            s_norm: 0.0,
            q_factored: DVector::zeros(2 * n),
            slope_fresh: false,
            near: [DVector::zeros(2 * n), DVector::zeros(2 * n), DVector::zeros(2 * n)],
            pivots: vec![0; 2 * n],
            base: [DMatrix::zeros(n, n), DMatrix::zeros(n, n)],
            base_h: f64::NAN,
            rhs_node: DVector::zeros(2 * n),
            rhs_key: (f64::NAN, f64::NAN),
            q_mid: DVector::zeros(2 * n),
            v_mid: DVector::zeros(2 * n),
            dq: DVector::zeros(2 * n),
            dv: DVector::zeros(2 * n),
            t: [DVector::zeros(n), DVector::zeros(n), DVector::zeros(n)],
            motion: FreeMotion::default(),
            last: ElasticMidpoint::default(),
            q_next: DVector::zeros(2 * n),
            v_next: DVector::zeros(2 * n),
            kept_q: DVector::zeros(2 * n),
            kept_v: DVector::zeros(2 * n),
            kept: None,
            alpha: beam.integrator().alpha_parameters().map(|par| alpha::Alpha::new(par, n)),
        }
    }

    /// Conjugate momentum `p = MM v + b + w_x E q` of a node state under `motion` (base).
    pub(crate) fn momentum_of(
        &self,
        motion: &FreeMotion,
        q: &DVector<f64>,
        v: &DVector<f64>,
        p: &mut DVector<f64>,
    ) {
        let n = self.n;
        let omega = &motion.omega;
        let (qs, vs) = (q.as_slice(), v.as_slice());
        let ps = p.as_mut_slice();
        ps.fill(0.0);
        let (py, pz) = ps.split_at_mut(n);
        mat_vec(py, &self.mass, &vs[..n], 1.0);
        mat_vec(pz, &self.mass, &vs[n..], 1.0);
        // w_x E q = w_x [-M q_z; M q_y]
        mat_vec(py, &self.mass, &qs[n..], -omega.x);
        mat_vec(pz, &self.mass, &qs[..n], omega.x);
        for i in 0..n {
            py[i] += omega.z * self.p1[i];
            pz[i] -= omega.y * self.p1[i];
        }
    }

    /// [`FreeCoupling::unheld`]: `int X^2 dm - p1^T M^-1 p1` \[kg m^2\].
    pub(crate) fn unheld_inertia(&self) -> f64 {
        self.unheld
    }

    /// The elastic change of the inertia about the base `z`, `q_y^T M q_y
    /// - q^T G_W q` (F4's `L_z` factor of `w_z`), of the deflection `q` \[kg m^2\].
    pub(crate) fn spin_inertia_of(&self, q: &DVector<f64>) -> f64 {
        let (qy, qz) = (&q.as_slice()[..self.n], &q.as_slice()[self.n..]);
        quadratic_form(&self.mass, qy, qy)
            - quadratic_form(&self.gw, qy, qy)
            - quadratic_form(&self.gw, qz, qz)
    }

    /// `p -= p0 dV` in both planes for a change `dV` of the origin's velocity (base).
    pub(crate) fn add_origin_impulse(&self, dv: &Vector3<f64>, p: &mut DVector<f64>) {
        let n = self.n;
        for i in 0..n {
            p[i] -= dv.y * self.p0[i];
            p[n + i] -= dv.z * self.p0[i];
        }
    }

    /// `p += b(dOmega)` for a change `dOmega` of the base's angular velocity (base).
    pub(crate) fn add_rate_change(&self, dw: &Vector3<f64>, p: &mut DVector<f64>) {
        let n = self.n;
        for i in 0..n {
            p[i] += dw.z * self.p1[i];
            p[n + i] -= dw.y * self.p1[i];
        }
    }

    /// The transverse elastic first moment `(0, p0 . q_y, p0 . q_z)` of a
    /// node state (the part of `S` an origin impulse `-p0 dV` acts on) \[kg m\].
    pub(crate) fn transverse_moment(&self, q: &DVector<f64>) -> Vector3<f64> {
        let n = self.n;
        let (p0, q) = (self.p0.as_slice(), q.as_slice());
        Vector3::new(0.0, dot(p0, &q[..n]), dot(p0, &q[n..]))
    }

    /// Solves (F2) for the trial `motion` from the node `(q_k, p_k)` and
    /// returns the midpoint elastic momenta (F4):
    ///
    /// ```text
    /// L_x = v_bar^T E q_bar + w_x (q_y^T M q_y + q_z^T M q_z) - w_y p1.q_y - w_z p1.q_z
    /// L_y = -p1.v_z + w_y (q_z^T M q_z - Gq) - w_z q_y^T M q_z - w_x p1.q_y
    /// L_z =  p1.v_y + w_z (q_y^T M q_y - Gq) - w_y q_y^T M q_z - w_x p1.q_z        (F4)
    /// ```
    ///
    /// (`Gq = q_y^T G_W q_y + q_z^T G_W q_z`) plus `S x V_O`, the moment of
    /// the elastic first moment carried at the origin's velocity.
    ///
    /// # Errors
    /// [`FlexBodyError::Beam`] if the step matrix is singular.
    pub(crate) fn trial(
        &mut self,
        h: f64,
        motion: &FreeMotion,
        q: &DVector<f64>,
        p: &DVector<f64>,
    ) -> Result<ElasticMidpoint, FlexBodyError> {
        if self.alpha.is_some() {
            return self.alpha_trial(h, motion, q, p);
        }
        self.fix_node(h, motion.omega.x, q, p);
        self.trial_at_node(h, motion, q)
    }

    /// Forms the part of (F2)'s right-hand side that the node `(q_k, p_k)`,
    /// the step `h` and the roll rate `w_x` set, `p_k + (2/h MM + w_x E +
    /// DD) q_k`, for the trials of [`FreeCoupling::trial_at_node`] (the
    /// spin-axis step's trials differ in `w_z` alone).
    pub(crate) fn fix_node(&mut self, h: f64, w_x: f64, q: &DVector<f64>, p: &DVector<f64>) {
        let n = self.n;
        let (qs, x) = (q.as_slice(), self.rhs_node.as_mut_slice());
        x.copy_from_slice(p.as_slice());
        let (xy, xz) = x.split_at_mut(n);
        mat_vec(xy, &self.mass, &qs[..n], 2.0 / h);
        mat_vec(xz, &self.mass, &qs[n..], 2.0 / h);
        mat_vec(xy, &self.mass, &qs[n..], -w_x);
        mat_vec(xz, &self.mass, &qs[..n], w_x);
        mat_vec(xy, &self.damping[0], &qs[..n], 1.0);
        mat_vec(xz, &self.damping[1], &qs[n..], 1.0);
        self.rhs_key = (h, w_x);
    }

    /// [`FreeCoupling::trial`] from the node of the last
    /// [`FreeCoupling::fix_node`], which must have been given this `h`,
    /// this `motion`'s `w_x` and the same `q` (and `p`).
    ///
    /// # Errors
    /// [`FlexBodyError::Beam`] if the step matrix is singular.
    pub(crate) fn trial_at_node(
        &mut self,
        h: f64,
        motion: &FreeMotion,
        q: &DVector<f64>,
    ) -> Result<ElasticMidpoint, FlexBodyError> {
        let w = motion.omega;
        debug_assert!(self.rhs_key == (h, w.x), "trial_at_node after fix_node of another (h, w_x)");
        self.motion = *motion;
        self.assemble(h, &w, motion.axial_load);
        // Right-hand side of (F2) into q_mid.
        let mut x = std::mem::take(&mut self.q_mid);
        self.midpoint_rhs(h, motion, x.as_mut_slice());
        self.q_mid = x;
        (self.factored, self.slope_fresh) = (None, false);
        self.s_norm = self.matrix_norm();
        elimination::factor(self.s.as_mut_slice(), &mut self.pivots)?;
        self.factored = Some((h, w, motion.axial_load));
        elimination::solve(self.s.as_slice(), &self.pivots, self.q_mid.as_mut_slice());
        self.q_factored.copy_from(&self.q_mid);
        Ok(self.finish_trial(h, q))
    }

    /// The right-hand side of (F2) for `motion` from the node of the last
    /// [`FreeCoupling::fix_node`], into `x` (2n).
    fn midpoint_rhs(&self, h: f64, motion: &FreeMotion, x: &mut [f64]) {
        let n = self.n;
        let (w, jump) = (motion.omega, motion.origin_jump);
        let f = Vector3::new(motion.axial_load, motion.gravity.y, motion.gravity.z);
        x.copy_from_slice(self.rhs_node.as_slice());
        let (xy, xz) = x.split_at_mut(n);
        for i in 0..n {
            let (p0, p1) = (self.p0[i], self.p1[i]);
            xy[i] += -w.z * p1 - jump.y * p0 + 0.5 * h * (f.y * p0 - w.x * w.y * p1);
            xz[i] += w.y * p1 - jump.z * p0 + 0.5 * h * (f.z * p0 - w.x * w.z * p1);
        }
    }

    /// A trial's momenta (F4) and round-off scale from its `q_bar` (in
    /// `q_mid`) and the node `q`: `v_bar` into `v_mid`, the momenta into `last`.
    fn finish_trial(&mut self, h: f64, q: &DVector<f64>) -> ElasticMidpoint {
        let qs = q.as_slice();
        for ((v, qm), qk) in self.v_mid.as_mut_slice().iter_mut().zip(self.q_mid.as_slice()).zip(qs) {
            *v = (qm - qk) * (2.0 / h);
        }
        self.last = self.midpoint_momenta();
        self.last.roundoff = self.roundoff_scale(h, q);
        self.last
    }

    /// The trial of the spin-axis step (H10) at `motion` from the node
    /// `(q_k, p_k)`: for the midpoint rule after [`FreeCoupling::fix_node`],
    /// the step's `first` trial [`FreeCoupling::trial_at_node`] and the
    /// later ones [`FreeCoupling::trial_near`] (refined from its factors);
    /// for generalized-alpha its trial (G1-G4) with the round-off scale of
    /// its momenta ([`ElasticMidpoint::roundoff`]).
    ///
    /// # Errors
    /// [`FlexBodyError::Beam`] if the step matrix is singular.
    pub(crate) fn spin_trial(
        &mut self,
        h: f64,
        motion: &FreeMotion,
        (q, p): (&DVector<f64>, &DVector<f64>),
        first: bool,
    ) -> Result<ElasticMidpoint, FlexBodyError> {
        if self.alpha.is_none() {
            return if first { self.trial_at_node(h, motion, q) } else { self.trial_near(h, motion, q) };
        }
        self.alpha_trial(h, motion, q, p)?;
        self.last.roundoff = self.roundoff_scale(h, q);
        Ok(self.last)
    }

    /// The round-off scale of the last trial's momenta
    /// ([`ElasticMidpoint::roundoff`]), with `M q_bar` in the scratch
    /// `t[0]`, `t[1]` ([`FreeCoupling::midpoint_momenta`]). The midpoint's
    /// `v_bar` has the absolute error `(2/h)` times `q_bar`'s, `eps |q|`
    /// (the solve is backward stable on the well-conditioned `2/h MM +
    /// ...`): far above `eps |v_bar|` at small `h`, where `q_bar - q_k` is
    /// small. The generalized-alpha `v_bar` takes `h a_{k+1}`, whose stiff
    /// part `S^{-1} K q` is `q / ((1 - af) beta h^2)` with the error `eps`
    /// of it: the same scale within a factor of order one.
    fn roundoff_scale(&self, h: f64, q: &DVector<f64>) -> (f64, f64) {
        // (on slices: nalgebra's generic `amax` and `lp_norm(1)` cost
        // more than the rest of the bookkeeping; same values)
        let amax = |x: &DVector<f64>| x.as_slice().iter().fold(0.0_f64, |m, x| m.max(x.abs()));
        let l1 = |x: &DVector<f64>| x.as_slice().iter().fold(0.0, |s, x| s + x.abs());
        let q_max = amax(&self.q_mid).max(amax(q));
        let mq = l1(&self.t[0]) + l1(&self.t[1]);
        let v_scale = 2.0 * q_max / h;
        (self.p0_l1 * v_scale, (self.p1_l1 + mq) * v_scale)
    }

    /// The step matrix of (F2) for the angular velocity `w` and the axial
    /// load `f_x`, block by block, into `s` (column-major slices; `2/h MM +
    /// DD` formed once per step length).
    fn assemble(&mut self, h: f64, w: &Vector3<f64>, f_x: f64) {
        let n = self.n;
        if self.base_h.to_bits() != h.to_bits() {
            for (base, d) in self.base.iter_mut().zip(&self.damping) {
                for ((b, m), d) in base.as_mut_slice().iter_mut().zip(self.mass.as_slice()).zip(d.as_slice())
                {
                    *b = (2.0 / h) * m + d;
                }
            }
            self.base_h = h;
        }
        let half_h = 0.5 * h;
        let spin = w.y * w.y + w.z * w.z;
        let soft = [w.x * w.x + w.z * w.z, w.x * w.x + w.y * w.y];
        let cross = half_h * w.y * w.z;
        // rows y, columns z: 2 w_x E_yz + h/2 w_y w_z M = (-2 w_x + h/2 w_y w_z) M
        let (upper, lower) = (cross - 2.0 * w.x, cross + 2.0 * w.x);
        let (m, gw, ga) = (self.mass.as_slice(), self.gw.as_slice(), self.ga.as_slice());
        let s = self.s.as_mut_slice();
        for j in 0..n {
            let col = j * n..(j + 1) * n;
            let (mj, gwj, gaj) = (&m[col.clone()], &gw[col.clone()], &ga[col.clone()]);
            for (b, soft_b) in soft.iter().enumerate() {
                let (base, k) =
                    (&self.base[b].as_slice()[col.clone()], &self.stiffness[b].as_slice()[col.clone()]);
                let diag = &mut s[(b * n + j) * 2 * n + b * n..][..n];
                for i in 0..n {
                    let g = half_h * (spin * gwj[i] + f_x * gaj[i]);
                    diag[i] = base[i] + half_h * (k[i] - soft_b * mj[i]) + g;
                }
            }
            // The off-diagonal blocks: column j of the z columns holds the
            // y rows' entries, column j of the y columns the z rows'.
            for (mi, si) in mj.iter().zip(&mut s[(n + j) * 2 * n..][..n]) {
                *si = upper * mi;
            }
            for (mi, si) in mj.iter().zip(&mut s[j * 2 * n + n..][..n]) {
                *si = lower * mi;
            }
        }
    }

    /// (F4) of a node state `(q, v)` under `motion` (a beam's first step).
    pub(crate) fn node_momenta(
        &mut self,
        motion: &FreeMotion,
        q: &DVector<f64>,
        v: &DVector<f64>,
    ) -> ElasticMidpoint {
        self.motion = *motion;
        self.q_mid.copy_from(q);
        self.v_mid.copy_from(v);
        self.midpoint_momenta()
    }

    /// (F4) at the last trial, plus `S x V_O`; leaves `M q_y`, `M q_z` in
    /// the scratch `t[0]`, `t[1]` (for the round-off scale and
    /// [`FreeCoupling::spin_slope`]).
    fn midpoint_momenta(&mut self) -> ElasticMidpoint {
        let n = self.n;
        let FreeMotion { omega: w, origin_velocity, .. } = self.motion;
        let (q, v) = (self.q_mid.as_slice(), self.v_mid.as_slice());
        let (qy, qz, vy, vz) = (&q[..n], &q[n..], &v[..n], &v[n..]);
        let [mqy, mqz, gq] = &mut self.t;
        mqy.fill(0.0);
        mqz.fill(0.0);
        mat_vec(mqy.as_mut_slice(), &self.mass, qy, 1.0);
        mat_vec(mqz.as_mut_slice(), &self.mass, qz, 1.0);
        let (mqy, mqz) = (mqy.as_slice(), mqz.as_slice());
        let (qmq_y, qmq_z, qy_mqz) = (dot(qy, mqy), dot(qz, mqz), dot(qy, mqz));
        // v^T E q = -v_y . M q_z + v_z . M q_y
        let v_e_q = -dot(vy, mqz) + dot(vz, mqy);
        let gqs = gq.as_mut_slice();
        let mut quad = |m: &DMatrix<f64>| {
            gqs.fill(0.0);
            mat_vec(gqs, m, qy, 1.0);
            let a = dot(qy, gqs);
            gqs.fill(0.0);
            mat_vec(gqs, m, qz, 1.0);
            a + dot(qz, gqs)
        };
        let (gw_q, ga_q) = (quad(&self.gw), quad(&self.ga));
        let (p0, p1) = (self.p0.as_slice(), self.p1.as_slice());
        let (p1qy, p1qz, p1vy, p1vz) = (dot(p1, qy), dot(p1, qz), dot(p1, vy), dot(p1, vz));
        let s1 = Vector3::new(0.0, dot(p0, qy), dot(p0, qz));
        #[rustfmt::skip]
        let inertia = Matrix3::new(
            qmq_y + qmq_z, -p1qy, -p1qz,
            -p1qy, qmq_z - gw_q, -qy_mqz,
            -p1qz, -qy_mqz, qmq_y - gw_q,
        );
        let angular = inertia * w + Vector3::new(v_e_q, -p1vz, p1vy) + s1.cross(&origin_velocity);
        let linear = Vector3::new(0.0, dot(p0, vy), dot(p0, vz)) + w.cross(&s1);
        let first_moment = s1 + Vector3::new(-0.5 * ga_q, 0.0, 0.0);
        ElasticMidpoint { linear, angular, first_moment, inertia, roundoff: (0.0, 0.0) }
    }

    /// Advances the node momentum `p` in place by (F3) at the last trial and
    /// leaves `q_{k+1}`, `v_{k+1} = MM^{-1} (p_{k+1} - b - w_x E q_{k+1})` in
    /// [`FreeCoupling::next_state`] (their energy: [`FreeCoupling::end_energy`]).
    pub(crate) fn advance(&mut self, h: f64, q: &DVector<f64>, p: &mut DVector<f64>) {
        if self.alpha.is_some() {
            self.alpha_advance(p);
            return;
        }
        let n = self.n;
        let FreeMotion { omega: w, origin_jump: jump, .. } = self.motion;
        let f = Vector3::new(self.motion.axial_load, self.motion.gravity.y, self.motion.gravity.z);
        let (qs, ps) = (q.as_slice(), p.as_mut_slice());
        // The origin's velocity change, an impulse at the node k.
        for i in 0..n {
            ps[i] -= jump.y * self.p0[i];
            ps[n + i] -= jump.z * self.p0[i];
        }
        let (qm, vm) = (self.q_mid.as_slice(), self.v_mid.as_slice());
        let soft = [w.x * w.x + w.z * w.z, w.x * w.x + w.y * w.y];
        let spin = w.y * w.y + w.z * w.z;
        for (b, soft_b) in soft.iter().enumerate() {
            let (r, o) = (b * n..(b + 1) * n, (1 - b) * n..(2 - b) * n);
            let [t0, t1, t2] = &mut self.t;
            let (mq, kq, gq) = (t0.as_mut_slice(), t1.as_mut_slice(), t2.as_mut_slice());
            // (A - KK - f_x GA) q_bar in this block's rows:
            // soft M q_b - w_y w_z M q_o - (spin G_W + f_x G_A) q_b - K q_b
            mq.fill(0.0);
            kq.fill(0.0);
            gq.fill(0.0);
            mat_vec(mq, &self.mass, &qm[r.clone()], *soft_b);
            mat_vec(mq, &self.mass, &qm[o.clone()], -w.y * w.z);
            mat_vec(kq, &self.stiffness[b], &qm[r.clone()], 1.0);
            mat_vec(gq, &self.gw, &qm[r.clone()], spin);
            mat_vec(gq, &self.ga, &qm[r.clone()], f.x);
            let pb = &mut ps[r.clone()];
            for i in 0..n {
                pb[i] += h * (mq[i] - gq[i] - kq[i]);
            }
            // -w_x E v_bar (rows y: +w_x M v_z, rows z: -w_x M v_y), the
            // loads F and the damping -DD v_bar.
            let sign = if b == 0 { 1.0 } else { -1.0 };
            mq.fill(0.0);
            mat_vec(mq, &self.mass, &vm[o], sign * w.x);
            mat_vec(mq, &self.damping[b], &vm[r], -1.0);
            let (ft, wt) = if b == 0 { (f.y, w.y) } else { (f.z, w.z) };
            for i in 0..n {
                pb[i] += h * (mq[i] + ft * self.p0[i] - w.x * wt * self.p1[i]);
            }
        }
        // q_{k+1} = 2 q_bar - q_k; v_{k+1} = MM^{-1} (p_{k+1} - b - w_x E q_{k+1}).
        for i in 0..2 * n {
            self.q_next[i] = 2.0 * qm[i] - qs[i];
        }
        let p1 = self.p1.as_slice();
        let qn = self.q_next.as_slice();
        let [t0, t1, _] = &mut self.t;
        let (ry, rz) = (t0.as_mut_slice(), t1.as_mut_slice());
        for i in 0..n {
            ry[i] = ps[i] - w.z * p1[i];
            rz[i] = ps[n + i] + w.y * p1[i];
        }
        mat_vec(ry, &self.mass, &qn[n..], w.x);
        mat_vec(rz, &self.mass, &qn[..n], -w.x);
        let vn = self.v_next.as_mut_slice();
        vn.fill(0.0);
        let (vy_next, vz_next) = vn.split_at_mut(n);
        mat_vec(vy_next, &self.mass_inverse, ry, 1.0);
        mat_vec(vz_next, &self.mass_inverse, rz, 1.0);
    }

    /// The energy of the deflection at the end node of the last
    /// [`FreeCoupling::advance`] under its trial's motion
    /// ([`FreeCoupling::node_energy`]) \[J\].
    pub(crate) fn end_energy(&self) -> f64 {
        self.node_energy(&self.motion, &self.q_next, &self.v_next)
    }

    /// The deflection's energy in a node state `(q, v)` under `motion`: its
    /// share of the kinetic energy `1/2 int |V|^2 dm` (the kinetic terms of
    /// (F1) plus `V_O . (S' + Omega x S)`), its strain energy and its
    /// potential in gravity `-g . S` \[J\].
    pub(crate) fn node_energy(&self, motion: &FreeMotion, q: &DVector<f64>, v: &DVector<f64>) -> f64 {
        let n = self.n;
        let FreeMotion { omega: w, gravity, origin_velocity, .. } = *motion;
        let (q, v) = (q.as_slice(), v.as_slice());
        let (qy, qz, vy, vz) = (&q[..n], &q[n..], &v[..n], &v[n..]);
        let quad = quadratic_form;
        let (qmq_y, qmq_z, qy_mqz) =
            (quad(&self.mass, qy, qy), quad(&self.mass, qz, qz), quad(&self.mass, qy, qz));
        let (vmv, gw_q, ga_q) = (
            quad(&self.mass, vy, vy) + quad(&self.mass, vz, vz),
            quad(&self.gw, qy, qy) + quad(&self.gw, qz, qz),
            quad(&self.ga, qy, qy) + quad(&self.ga, qz, qz),
        );
        let strain = 0.5 * (quad(&self.stiffness[0], qy, qy) + quad(&self.stiffness[1], qz, qz));
        let v_e_q = quad(&self.mass, qy, vz) - quad(&self.mass, qz, vy);
        let (p0, p1) = (self.p0.as_slice(), self.p1.as_slice());
        let spin = w.y * w.y + w.z * w.z;
        let half_a = 0.5 * ((w.x * w.x + w.z * w.z) * qmq_y + (w.x * w.x + w.y * w.y) * qmq_z - spin * gw_q)
            - w.y * w.z * qy_mqz;
        let kinetic = 0.5 * vmv + w.z * dot(p1, vy) - w.y * dot(p1, vz) + w.x * v_e_q + half_a
            - w.x * (w.y * dot(p1, qy) + w.z * dot(p1, qz));
        let s1 = Vector3::new(0.0, dot(p0, qy), dot(p0, qz));
        let linear = Vector3::new(0.0, dot(p0, vy), dot(p0, vz)) + w.cross(&s1);
        let first = s1 + Vector3::new(-0.5 * ga_q, 0.0, 0.0);
        kinetic + origin_velocity.dot(&linear) + strain - gravity.dot(&first)
    }

    /// Keeps the last trial's midpoint `(q_bar, v_bar)` and motion, whose
    /// energy (H6) [`FreeCoupling::kept_energy`] gives when asked (the
    /// spin-axis step's energy, at its midpoint rate: computed only when
    /// read, not at every step).
    pub(crate) fn keep_midpoint(&mut self) {
        self.kept_q.copy_from(&self.q_mid);
        self.kept_v.copy_from(&self.v_mid);
        self.kept = Some(self.motion);
    }

    /// Forgets the kept midpoint (the energy is then a value set by the step).
    pub(crate) fn forget_midpoint(&mut self) {
        self.kept = None;
    }

    /// [`FreeCoupling::node_energy`] at the midpoint of the last
    /// [`FreeCoupling::keep_midpoint`] under its motion; `None` if none is kept \[J\].
    pub(crate) fn kept_energy(&self) -> Option<f64> {
        self.kept.map(|motion| self.node_energy(&motion, &self.kept_q, &self.kept_v))
    }

    /// `(q_{k+1}, v_{k+1})` of the last [`FreeCoupling::advance`].
    pub(crate) fn next_state(&self) -> (&DVector<f64>, &DVector<f64>) {
        (&self.q_next, &self.v_next)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexhub_beam::FlexBeamBuilder;

    /// The unit tests' deformed, moving start of `n` modes per plane
    /// (slope.rs, refine.rs): `q` falling as `0.02 / (1 + i)` with mixed
    /// signs, `v` a ramp of 0.01 per entry.
    pub(super) fn test_start(n: usize) -> (DVector<f64>, DVector<f64>) {
        let q = DVector::from_fn(2 * n, |i, _| 0.02 / (1.0 + i as f64) * if i % 3 == 0 { -1.0 } else { 1.0 });
        let v = DVector::from_fn(2 * n, |i, _| 0.01 * (i as f64 - 3.0));
        (q, v)
    }

    /// The unit tests' base motion with the angular velocity `omega`: an
    /// axial load, gravity off every axis, a moving origin and a jump.
    pub(super) fn test_motion(omega: Vector3<f64>) -> FreeMotion {
        FreeMotion {
            omega,
            axial_load: -3.0,
            gravity: Vector3::new(-1.0, -9.0, 2.0),
            origin_velocity: Vector3::new(0.5, 1.5, -0.7),
            origin_jump: Vector3::new(0.0, 0.01, -0.02),
        }
    }

    #[test]
    fn fixed_base_midpoint_conserves_energy() {
        let beam = FlexBeamBuilder::new(3.0, 1.0, 4000.0).modes(3).build().unwrap();
        let mut c = FreeCoupling::new(&beam);
        let n = 3;
        let mut q = DVector::zeros(2 * n);
        q[0] = 0.05;
        q[n] = -0.02;
        let v = DVector::zeros(2 * n);
        let mut p = DVector::zeros(2 * n);
        let motion = FreeMotion::default();
        c.momentum_of(&motion, &q, &v, &mut p);
        let e0 = c.node_energy(&motion, &q, &v);
        let mut worst = 0.0_f64;
        for _ in 0..600 {
            c.trial(1.0 / 60.0, &motion, &q, &p).unwrap();
            c.advance(1.0 / 60.0, &q, &mut p);
            let e = c.end_energy();
            q.copy_from(&c.q_next);
            worst = worst.max(((e - e0) / e0).abs());
        }
        assert!(worst < 1e-12, "{worst}");
    }
}
