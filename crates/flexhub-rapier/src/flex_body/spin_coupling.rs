//! The implicit spin-axis step of a dynamic host: the discrete
//! Euler-Lagrange equations of one beam's modal coordinates for a trial
//! hub rate, and their derivative with respect to it (module docs of
//! [`crate::flex_body`], eqs. H1-H6).
//!
//! **Cost.** Everything a step needs is preallocated at attach time
//! ([`StepBlock`]): a step allocates nothing unless a step matrix is not
//! positive definite (fallback below). Per step, [`SpinCoupling::prepare`]
//! forms the rate-independent part of the step matrix and right-hand side
//! of (H4) once (`O(n^2)` per plane); each Newton trial then only adds
//! `-h/2 w^2 A`, factors the symmetric `n x n` matrix in place (Cholesky,
//! `n^3 / 6`) and solves twice (`q_bar` and `dq_bar/dw`, `2 n^2`). The
//! constant modal matrices are recombined once, at attach time
//! ([`SpinCoupling::new`]).
//! The step matrix `S = (2/h) M + (h/2) (K + f_x G_A - w^2 A)` is
//! symmetric (all modal matrices are). Out of plane `A = -G_W` only adds
//! to it; in plane `S = (2/h - h w^2 / 2) M + (h/2)(K + w^2 G_W + f_x G_A)`,
//! positive definite whenever `w h < 2` (120 rad/s at 60 Hz) and
//! `K + f_x G_A` is, and in the Stiffened model far beyond (its `G_W`
//! outweighs `M`). Otherwise (the Linear model above `w h ~ 2`, or a
//! strongly compressive axial load) the trial falls back to an LU
//! factorisation with partial pivoting, which allocates.

use crate::flex_body::FlexBodyError;
use flexhub_beam::{FlexBeam, Model};
use nalgebra::{DMatrix, DVector, DVectorView};

/// Base-frame specific loads on the beam over one step: `f = g - a_O`
/// \[m/s^2\].
#[derive(Debug, Clone, Copy, Default)]
pub(crate) struct Loads {
    /// `f_x`, the axial component (multiplies `G_A` in the Stiffened model).
    pub axial: f64,
    /// `f_y`, multiplies `p0` in the in-plane load.
    pub y: f64,
    /// `f_z`, multiplies `p0` in the out-of-plane load.
    pub z: f64,
}

impl Loads {
    /// `(axial specific force, transverse specific force of plane b)`.
    fn of_block(&self, b: usize) -> (f64, f64) {
        (self.axial, if b == 0 { self.y } else { self.z })
    }
}

/// One plane's constant matrices of the Lagrangian (H1).
#[derive(Debug, Clone)]
struct Block {
    /// `M`, n x n \[kg\].
    mass: DMatrix<f64>,
    /// `K` (elastic), n x n \[N/m\].
    stiffness: DMatrix<f64>,
    /// `A` of `1/2 Omega^2 q^T A q`: `M - G_W` in-plane, `-G_W` out-of-plane
    /// (Stiffened; `M` and `0` for Linear), n x n \[kg\].
    spin: DMatrix<f64>,
    /// `G_A` (Stiffened; 0 for Linear), n x n \[kg/m\].
    axial: DMatrix<f64>,
    /// `c` of `Omega c^T q'`: `p1` in-plane, 0 out-of-plane, n \[kg m\].
    coupling: DVector<f64>,
    /// Modal damping `D` (`flexhub_beam::damping`), n x n \[N s/m\].
    damping: DMatrix<f64>,
}

/// One plane's per-step scratch (sizes fixed at attach time).
#[derive(Debug, Clone)]
struct StepBlock {
    /// Rate-independent part of the step matrix of (H4),
    /// `(2/h) M + (h/2)(K + f_x G_A)`, n x n \[kg/s\].
    base: DMatrix<f64>,
    /// Rate-independent part of the right-hand side of (H4),
    /// `p_k + (2/h) M q_k + (h/2) f_t p0`, n \[kg m/s\].
    rhs: DVector<f64>,
    /// Buffer the step matrix is factored in, n x n.
    factor: DMatrix<f64>,
    /// `q_bar` of the last trial (shifted by [`SpinCoupling::shift`]), n \[m\].
    q_mid: DVector<f64>,
    /// `dq_bar / dw` of the last trial, n \[m s\].
    dq: DVector<f64>,
    /// `A q_bar`, n \[kg m\].
    aq: DVector<f64>,
    /// Scratch, n.
    tmp: DVector<f64>,
}

impl StepBlock {
    fn new(n: usize) -> Self {
        Self {
            base: DMatrix::zeros(n, n),
            rhs: DVector::zeros(n),
            factor: DMatrix::zeros(n, n),
            q_mid: DVector::zeros(n),
            dq: DVector::zeros(n),
            aq: DVector::zeros(n),
            tmp: DVector::zeros(n),
        }
    }
}

/// What one trial contributes to the spin equation.
#[derive(Debug, Clone, Copy)]
pub(crate) struct TrialSums {
    /// Elastic spin momentum `g` (H3) \[kg m^2/s\].
    pub momentum: f64,
    /// `dg / dw` \[kg m^2\].
    pub d_momentum: f64,
    /// Load torque on the deflection `tau` (H7) \[N m\].
    pub torque: f64,
    /// `d tau / dw` \[N m s\].
    pub d_torque: f64,
}

/// The modal Lagrangian of one beam spinning about its base `z` axis,
/// with its step scratch.
#[derive(Debug, Clone)]
pub(crate) struct SpinCoupling {
    n: usize,
    blocks: [Block; 2],
    /// `p0`, n \[kg\].
    p0: DVector<f64>,
    /// `M^{-1}`, n x n \[1/kg\].
    mass_inverse: DMatrix<f64>,
    step: [StepBlock; 2],
    /// Rate of the last trial (after [`SpinCoupling::shift`]) \[rad/s\].
    w: f64,
    /// Elastic spin momentum `g = w q^T A q + c^T v_bar` at the trial's midpoint (H3) \[kg m^2/s\].
    momentum: f64,
    /// `dg / dw` at the trial \[kg m^2\].
    d_momentum: f64,
    /// Torque of the specific loads on the deflection about the base `z`
    /// at the trial's midpoint, `tau` (H7) \[N m\].
    torque: f64,
    /// `d tau / dw` \[N m s\].
    d_torque: f64,
    /// Loads of the step (from [`SpinCoupling::prepare`]).
    loads: Loads,
    /// True if `G_A` is not zero (Stiffened model).
    stiffened: bool,
    /// True if the beam has modal damping (`D != 0`).
    damped: bool,
    /// End-of-step coordinates from [`SpinCoupling::advance`], 2n \[m\].
    q_next: DVector<f64>,
    /// End-of-step rates from [`SpinCoupling::advance`], 2n \[m/s\].
    v_next: DVector<f64>,
}

// Small dense kernels on column-major slices. The step's matrices are
// n x n with n the modes per plane (1-16 in practice), where nalgebra's
// dynamically sized Cholesky, solves and views cost several times the
// arithmetic (measured with callgrind: ~2.1k instructions per 4 x 4
// factor-and-two-solves against ~0.5k here); the LU fallback stays nalgebra's.

/// `y += alpha A x` for a column-major n x n `A` (`n = y.len()`).
fn mat_vec(y: &mut [f64], a: &[f64], x: &[f64], alpha: f64) {
    let n = y.len();
    for (col, xj) in a.chunks_exact(n).zip(x) {
        let s = alpha * xj;
        for (yi, aij) in y.iter_mut().zip(col) {
            *yi += aij * s;
        }
    }
}

fn dot(a: &[f64], b: &[f64]) -> f64 {
    a.iter().zip(b).map(|(x, y)| x * y).sum()
}

/// Cholesky factorisation `A = L L^T` in place of a symmetric column-major
/// n x n matrix (only the lower triangle is read; `L` overwrites it).
/// `false` if `A` is not (numerically) positive definite or has a NaN.
fn cholesky_in_place(a: &mut [f64], n: usize) -> bool {
    for j in 0..n {
        let mut d = a[j + j * n];
        for k in 0..j {
            d -= a[j + k * n] * a[j + k * n];
        }
        if d.is_nan() || d <= 0.0 {
            return false;
        }
        let d = d.sqrt();
        a[j + j * n] = d;
        for i in j + 1..n {
            let mut s = a[i + j * n];
            for k in 0..j {
                s -= a[i + k * n] * a[j + k * n];
            }
            a[i + j * n] = s / d;
        }
    }
    true
}

/// Solves `L L^T x = b` in place (`x` holds `b` on entry) with the factor of [`cholesky_in_place`].
fn cholesky_solve(l: &[f64], n: usize, x: &mut [f64]) {
    for i in 0..n {
        let mut s = x[i];
        for k in 0..i {
            s -= l[i + k * n] * x[k];
        }
        x[i] = s / l[i + i * n];
    }
    for i in (0..n).rev() {
        let mut s = x[i];
        for k in i + 1..n {
            s -= l[k + i * n] * x[k];
        }
        x[i] = s / l[i + i * n];
    }
}

impl SpinCoupling {
    /// The beam's matrices recombined into the spin-axis Lagrangian.
    ///
    /// # Errors
    /// [`FlexBodyError::Singular`] if the modal mass is not positive definite.
    pub(crate) fn new(beam: &FlexBeam) -> Result<Self, FlexBodyError> {
        let m = beam.matrices();
        let n = m.modes();
        let stiff = beam.model() == Model::Stiffened;
        let zero = DMatrix::zeros(n, n);
        let (gw, ga) = if stiff {
            (m.geometric_spin.clone(), m.geometric_axial.clone())
        } else {
            (zero.clone(), zero.clone())
        };
        let y = Block {
            mass: m.mass.clone(),
            stiffness: m.stiffness_y.clone(),
            spin: &m.mass - &gw,
            axial: ga.clone(),
            coupling: m.load_moment.clone(),
            damping: beam.damping_matrices().0.clone(),
        };
        let z = Block {
            mass: m.mass.clone(),
            stiffness: m.stiffness_z.clone(),
            spin: -gw,
            axial: ga,
            coupling: DVector::zeros(n),
            damping: beam.damping_matrices().1.clone(),
        };
        let mass_inverse = beam.mass_inverse().clone();
        Ok(Self {
            n,
            blocks: [y, z],
            p0: m.load_uniform.clone(),
            mass_inverse,
            step: [StepBlock::new(n), StepBlock::new(n)],
            w: 0.0,
            momentum: 0.0,
            d_momentum: 0.0,
            torque: 0.0,
            d_torque: 0.0,
            loads: Loads::default(),
            stiffened: stiff,
            damped: beam.modal_damping().iter().any(|&z| z > 0.0),
            q_next: DVector::zeros(2 * n),
            v_next: DVector::zeros(2 * n),
        })
    }

    /// Conjugate modal momentum `p = M v + w c` (H2) for a node state.
    pub(crate) fn momentum_of(&self, w: f64, v: &DVector<f64>) -> DVector<f64> {
        let n = self.n;
        let mut p = DVector::zeros(2 * n);
        for (b, blk) in self.blocks.iter().enumerate() {
            let pb = &blk.mass * v.rows(b * n, n) + &blk.coupling * w;
            p.rows_mut(b * n, n).copy_from(&pb);
        }
        p
    }

    /// `sum_b f(block_b, q_b, v_b)` over the two planes of a node state.
    fn sum_blocks(
        &self,
        q: &DVector<f64>,
        v: &DVector<f64>,
        f: impl Fn(&Block, DVectorView<'_, f64>, DVectorView<'_, f64>) -> f64,
    ) -> f64 {
        let n = self.n;
        self.blocks.iter().enumerate().map(|(b, blk)| f(blk, q.rows(b * n, n), v.rows(b * n, n))).sum()
    }

    /// Elastic spin momentum `g = w q^T A q + c^T v` of a node state (H3).
    pub(crate) fn spin_momentum_of(&self, w: f64, q: &DVector<f64>, v: &DVector<f64>) -> f64 {
        self.sum_blocks(q, v, |blk, qb, vb| w * (qb.transpose() * &blk.spin * qb)[0] + blk.coupling.dot(&vb))
    }

    /// Energy (H6 per beam, no loads) of a node state \[J\].
    pub(crate) fn energy_of(&self, w: f64, q: &DVector<f64>, v: &DVector<f64>) -> f64 {
        self.sum_blocks(q, v, |blk, qb, vb| {
            0.5 * w * w * (qb.transpose() * &blk.spin * qb)[0]
                + w * blk.coupling.dot(&vb)
                + 0.5 * (vb.transpose() * &blk.mass * vb)[0]
                + 0.5 * (qb.transpose() * &blk.stiffness * qb)[0]
        })
    }

    /// Forms the rate-independent parts of (H4) for a step of `h` from
    /// `(q_k, p_k)` under `loads`; call once per step before the trials.
    pub(crate) fn prepare(&mut self, h: f64, loads: &Loads, q: &DVector<f64>, p: &DVector<f64>) {
        let n = self.n;
        self.loads = *loads;
        for (b, (blk, sb)) in self.blocks.iter().zip(self.step.iter_mut()).enumerate() {
            let (fa, ft) = loads.of_block(b);
            let (qk, pk) = (&q.as_slice()[b * n..(b + 1) * n], &p.as_slice()[b * n..(b + 1) * n]);
            // base = 2/h M + h/2 (K + f_x G_A) + D
            let (mass, stiffness, axial, damping) =
                (blk.mass.as_slice(), blk.stiffness.as_slice(), blk.axial.as_slice(), blk.damping.as_slice());
            for (k, x) in sb.base.as_mut_slice().iter_mut().enumerate() {
                *x = (2.0 / h) * mass[k] + (0.5 * h) * (stiffness[k] + fa * axial[k]) + damping[k];
            }
            // rhs = p_k + 2/h M q_k + D q_k + h/2 f_t p0
            let rhs = sb.rhs.as_mut_slice();
            for ((r, pk), p0) in rhs.iter_mut().zip(pk).zip(self.p0.as_slice()) {
                *r = pk + (0.5 * h * ft) * p0;
            }
            mat_vec(rhs, mass, qk, 2.0 / h);
            if self.damped {
                mat_vec(rhs, damping, qk, 1.0);
            }
        }
    }

    /// Solves (H4) for the midpoint coordinates at the trial rate `w`
    /// (after [`SpinCoupling::prepare`]) and differentiates them with
    /// respect to `w`; returns the elastic spin momentum `g` (H3), the
    /// load torque `tau` (H7) and their derivatives.
    ///
    /// # Errors
    /// [`FlexBodyError::Singular`] if the step matrix is singular.
    pub(crate) fn trial(&mut self, h: f64, w: f64, q: &DVector<f64>) -> Result<TrialSums, FlexBodyError> {
        let n = self.n;
        let (mut g, mut dg) = (0.0, 0.0);
        // tau = -f_x p0.q_y - 1/2 f_y (q_y^T G_A q_y + q_z^T G_A q_z)   (H7)
        let (mut tau, mut dtau) = (0.0, 0.0);
        let (fx, fy) = (self.loads.axial, self.loads.y);
        for (b, (blk, sb)) in self.blocks.iter().zip(self.step.iter_mut()).enumerate() {
            let qk = &q.as_slice()[b * n..(b + 1) * n];
            let (spin, c) = (blk.spin.as_slice(), blk.coupling.as_slice());
            // S = base - h/2 w^2 A;  q_bar = S^{-1} (rhs - w c)
            let beta = 0.5 * h * w * w;
            for ((s, base), a) in sb.factor.as_mut_slice().iter_mut().zip(sb.base.as_slice()).zip(spin) {
                *s = base - beta * a;
            }
            for ((x, r), ci) in sb.q_mid.as_mut_slice().iter_mut().zip(sb.rhs.as_slice()).zip(c) {
                *x = r - w * ci;
            }
            let positive = cholesky_in_place(sb.factor.as_mut_slice(), n);
            let lu = if positive {
                cholesky_solve(sb.factor.as_slice(), n, sb.q_mid.as_mut_slice());
                None
            } else {
                // Not positive definite (module docs): LU, allocating.
                let lu = (&sb.base - &blk.spin * beta).lu();
                if !lu.solve_mut(&mut sb.q_mid) {
                    return Err(FlexBodyError::Singular { what: "coupled step matrix" });
                }
                Some(lu)
            };
            // dq/dw = S^{-1} (-c + h w A q_bar)
            let aq = sb.aq.as_mut_slice();
            aq.fill(0.0);
            mat_vec(aq, spin, sb.q_mid.as_slice(), 1.0);
            for ((d, a), ci) in sb.dq.as_mut_slice().iter_mut().zip(aq.iter()).zip(c) {
                *d = h * w * a - ci;
            }
            match &lu {
                None => cholesky_solve(sb.factor.as_slice(), n, sb.dq.as_mut_slice()),
                Some(lu) => {
                    lu.solve_mut(&mut sb.dq);
                }
            }
            let (qm, dq) = (sb.q_mid.as_slice(), sb.dq.as_slice());
            let qaq = dot(qm, aq);
            let vbar_c = (dot(c, qm) - dot(c, qk)) * (2.0 / h);
            g += w * qaq + vbar_c;
            dg += qaq + 2.0 * w * dot(aq, dq) + dot(c, dq) * (2.0 / h);
            if b == 0 && fx != 0.0 {
                tau -= fx * dot(self.p0.as_slice(), qm);
                dtau -= fx * dot(self.p0.as_slice(), dq);
            }
            if self.stiffened && fy != 0.0 {
                // G_A q_bar into tmp
                let gq = sb.tmp.as_mut_slice();
                gq.fill(0.0);
                mat_vec(gq, blk.axial.as_slice(), qm, 1.0);
                tau -= 0.5 * fy * dot(qm, gq);
                dtau -= fy * dot(dq, gq);
            }
        }
        self.w = w;
        self.momentum = g;
        self.d_momentum = dg;
        self.torque = tau;
        self.d_torque = dtau;
        Ok(TrialSums { momentum: g, d_momentum: dg, torque: tau, d_torque: dtau })
    }

    /// Moves the last trial to `w + dw` to first order (`q_bar += dq dw`,
    /// `g += dg dw`): exact to round-off for the Newton iteration's last,
    /// round-off-sized correction (the error is `O(dw^2)`).
    pub(crate) fn shift(&mut self, dw: f64) {
        for sb in &mut self.step {
            sb.q_mid.axpy(dw, &sb.dq, 1.0);
        }
        self.w += dw;
        self.momentum += self.d_momentum * dw;
        self.torque += self.d_torque * dw;
    }

    /// The deflection's share of the spin-axis inertia at the last trial's
    /// midpoint, `q_bar^T A q_bar` over both planes (H2) \[kg m^2\].
    pub(crate) fn spin_inertia(&self) -> f64 {
        let n = self.n;
        let mut sum = 0.0;
        for (blk, sb) in self.blocks.iter().zip(&self.step) {
            let (a, q) = (blk.spin.as_slice(), sb.q_mid.as_slice());
            for (j, qj) in q.iter().enumerate() {
                sum += qj * dot(&a[j * n..(j + 1) * n], q);
            }
        }
        sum
    }

    /// Elastic spin momentum `g` of the last trial (H3) \[kg m^2/s\].
    pub(crate) fn trial_momentum(&self) -> f64 {
        self.momentum
    }

    /// End-of-step state from the converged trial (H5): `p` is advanced in
    /// place to `p_{k+1}`, `q_{k+1}` and `v_{k+1}` are left in
    /// [`SpinCoupling::next_state`]; returns the midpoint energy (H6) \[J\].
    pub(crate) fn advance(&mut self, h: f64, loads: &Loads, q: &DVector<f64>, p: &mut DVector<f64>) -> f64 {
        let n = self.n;
        let w = self.w;
        let mut energy = 0.0;
        for (b, (blk, sb)) in self.blocks.iter().zip(self.step.iter_mut()).enumerate() {
            let (fa, ft) = loads.of_block(b);
            let range = b * n..(b + 1) * n;
            let qk = &q.as_slice()[range.clone()];
            let (qm, aq, kq) = (sb.q_mid.as_slice(), sb.aq.as_mut_slice(), sb.tmp.as_mut_slice());
            let c = blk.coupling.as_slice();
            let p0 = self.p0.as_slice();
            aq.fill(0.0);
            mat_vec(aq, blk.spin.as_slice(), qm, 1.0);
            // kq = (K + f_x G_A) q_bar
            kq.fill(0.0);
            mat_vec(kq, blk.stiffness.as_slice(), qm, 1.0);
            mat_vec(kq, blk.axial.as_slice(), qm, fa);
            let (qkq, qaq, p0q) = (dot(qm, kq), dot(qm, aq), dot(p0, qm));
            // p_{k+1} = p_k + h (w^2 A q_bar - K q_bar + f p0) - h D v_bar, in place
            // (h D v_bar = 2 D (q_bar - q_k)); then kq <- p_{k+1} - w c
            let pb = &mut p.as_mut_slice()[range.clone()];
            if self.damped {
                let d = blk.damping.as_slice();
                for (j, (qmj, qkj)) in qm.iter().zip(qk).enumerate() {
                    let s = -2.0 * (qmj - qkj);
                    for (pi, dij) in pb.iter_mut().zip(&d[j * n..(j + 1) * n]) {
                        *pi += dij * s;
                    }
                }
            }
            for i in 0..n {
                pb[i] += h * (w * w * aq[i] - kq[i] + ft * p0[i]);
                kq[i] = pb[i] - w * c[i];
            }
            // v_{k+1} = M^{-1} (p_{k+1} - w c)
            let vn = &mut self.v_next.as_mut_slice()[range.clone()];
            vn.fill(0.0);
            mat_vec(vn, self.mass_inverse.as_slice(), kq, 1.0);
            // q_{k+1} = 2 q_bar - q_k;  v_bar = (q_bar - q_k) 2/h (into aq, no longer needed)
            let qn = &mut self.q_next.as_mut_slice()[range];
            for i in 0..n {
                qn[i] = 2.0 * qm[i] - qk[i];
                aq[i] = (qm[i] - qk[i]) * (2.0 / h);
            }
            kq.fill(0.0);
            mat_vec(kq, blk.mass.as_slice(), aq, 1.0);
            energy += 0.5 * w * w * qaq + w * dot(c, aq) + 0.5 * dot(aq, kq) + 0.5 * qkq - ft * p0q;
        }
        energy
    }

    /// `(q_{k+1}, v_{k+1})` of the last [`SpinCoupling::advance`], 2n each.
    pub(crate) fn next_state(&self) -> (&DVector<f64>, &DVector<f64>) {
        (&self.q_next, &self.v_next)
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexhub_beam::FlexBeamBuilder;

    /// `(H4)` solved directly with nalgebra's LU, and `(g, tau)` (H3, H7), for comparison.
    fn direct(
        c: &SpinCoupling,
        h: f64,
        w: f64,
        loads: &Loads,
        q: &DVector<f64>,
        p: &DVector<f64>,
    ) -> (f64, f64) {
        let n = c.n;
        let (mut g, mut tau) = (0.0, 0.0);
        for (b, blk) in c.blocks.iter().enumerate() {
            let (fa, ft) = loads.of_block(b);
            let s =
                &blk.mass * (2.0 / h) + (&blk.stiffness + &blk.axial * fa - &blk.spin * (w * w)) * (0.5 * h);
            let qk = q.rows(b * n, n);
            let r =
                p.rows(b * n, n) + &blk.mass * qk * (2.0 / h) - &blk.coupling * w + &c.p0 * (0.5 * h * ft);
            let qb = s.lu().solve(&r).unwrap();
            g += w * qb.dot(&(&blk.spin * &qb)) + blk.coupling.dot(&(&qb - qk)) * (2.0 / h);
            if b == 0 {
                tau -= loads.axial * c.p0.dot(&qb);
            }
            tau -= 0.5 * loads.y * qb.dot(&(&blk.axial * &qb));
        }
        (g, tau)
    }

    fn setup(model: Model) -> (SpinCoupling, DVector<f64>, DVector<f64>, Loads) {
        let beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(3).model(model).build().unwrap();
        let c = SpinCoupling::new(&beam).unwrap();
        let q = DVector::from_fn(6, |i, _| 0.01 * (i as f64 + 1.0).sin());
        let p = DVector::from_fn(6, |i, _| 0.3 * (i as f64 * 0.7).cos());
        (c, q, p, Loads { axial: -4.0, y: 1.5, z: -9.81 })
    }

    /// The in-place Cholesky path and the LU fallback (Linear model at
    /// `w h = 3`: indefinite step matrix) both agree with a direct LU
    /// solve to round-off (`1e3 eps` relative: condition of the 3 x 3 step
    /// matrices times the entries summed), and `dg/dw` agrees with a
    /// central difference to its `O(dw^2)` truncation; likewise the load
    /// torque `tau` (H7) and its derivative.
    #[test]
    fn trial_matches_a_direct_solve_on_both_paths() {
        let h = 1.0 / 60.0;
        for (model, w, positive) in [
            (Model::Stiffened, 2.0, true),
            (Model::Stiffened, 3.0 / h, true),
            (Model::Linear, 3.0 / h, false),
        ] {
            let (mut c, q, p, loads) = setup(model);
            c.prepare(h, &loads, &q, &p);
            let mut s = &c.step[0].base - &c.blocks[0].spin * (0.5 * h * w * w);
            assert_eq!(cholesky_in_place(s.as_mut_slice(), c.n), positive, "path taken at w = {w}");
            let t = c.trial(h, w, &q).unwrap();
            let (g_ref, tau_ref) = direct(&c, h, w, &loads, &q, &p);
            for (what, x, r) in [("g", t.momentum, g_ref), ("tau", t.torque, tau_ref)] {
                assert!((x - r).abs() <= 1e3 * f64::EPSILON * r.abs(), "w = {w}: {what} {x} vs {r}");
            }
            let dw = 1e-4 * w;
            let (gp, tp) = direct(&c, h, w + dw, &loads, &q, &p);
            let (gm, tm) = direct(&c, h, w - dw, &loads, &q, &p);
            for (what, d, fd) in
                [("dg", t.d_momentum, (gp - gm) / (2.0 * dw)), ("dtau", t.d_torque, (tp - tm) / (2.0 * dw))]
            {
                assert!((d - fd).abs() <= 1e-6 * fd.abs(), "w = {w}: {what} {d} vs {fd}");
            }
        }
    }

    #[test]
    fn small_cholesky_solves_an_spd_system() {
        let n = 4;
        let b = DMatrix::from_fn(n, n, |i, j| 1.0 / (i + j + 1) as f64);
        let a = &b * b.transpose() + DMatrix::identity(n, n);
        let rhs = DVector::from_fn(n, |i, _| i as f64 - 1.5);
        let mut l = a.clone();
        assert!(cholesky_in_place(l.as_mut_slice(), n));
        let mut x = rhs.clone();
        cholesky_solve(l.as_slice(), n, x.as_mut_slice());
        assert!((&a * &x - &rhs).amax() <= 16.0 * f64::EPSILON * rhs.amax());
        let mut not_pd = -a;
        assert!(!cholesky_in_place(not_pd.as_mut_slice(), n));
    }
}
