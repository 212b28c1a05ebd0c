//! The implicit spin-axis step of a dynamic host: the discrete
//! Euler-Lagrange equations of one beam's modal coordinates for a trial
//! hub rate, and their derivative with respect to it (module docs of
//! [`crate::hook`], eqs. H1-H6).

use crate::hook::HookError;
use flexhub_beam::{FlexBeam, Model};
use nalgebra::{DMatrix, DVector};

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
}

/// The modal Lagrangian of one beam spinning about its base `z` axis.
#[derive(Debug, Clone)]
pub(crate) struct SpinCoupling {
    n: usize,
    blocks: [Block; 2],
    /// `p0`, n \[kg\].
    p0: DVector<f64>,
    /// `M^{-1}`, n x n \[1/kg\].
    mass_inverse: DMatrix<f64>,
}

/// The modal solution for one trial rate `w` (the beam's own `Omega_b`).
#[derive(Debug, Clone)]
pub(crate) struct Trial {
    /// Rate the trial was evaluated at \[rad/s\].
    pub w: f64,
    /// Midpoint coordinates `q_bar`, 2n \[m\].
    pub q_mid: DVector<f64>,
    /// Elastic spin momentum `g = w q^T A q + c^T v_bar` at the midpoint (H3) \[kg m^2/s\].
    pub momentum: f64,
    /// `dg / dw` \[kg m^2\].
    pub d_momentum: f64,
}

/// The end-of-step modal state.
#[derive(Debug, Clone)]
pub(crate) struct Advanced {
    pub q: DVector<f64>,
    pub p: DVector<f64>,
    pub v: DVector<f64>,
    /// Elastic energy at the midpoint (H6), \[J\].
    pub energy: f64,
}

impl SpinCoupling {
    /// The beam's matrices recombined into the spin-axis Lagrangian.
    ///
    /// # Errors
    /// [`HookError::Singular`] if the modal mass is not positive definite.
    pub(crate) fn new(beam: &FlexBeam) -> Result<Self, HookError> {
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
        };
        let z = Block {
            mass: m.mass.clone(),
            stiffness: m.stiffness_z.clone(),
            spin: -gw,
            axial: ga,
            coupling: DVector::zeros(n),
        };
        let mass_inverse =
            m.mass.clone().cholesky().ok_or(HookError::Singular { what: "modal mass matrix" })?.inverse();
        Ok(Self { n, blocks: [y, z], p0: m.load_uniform.clone(), mass_inverse })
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

    /// Elastic spin momentum `g = w q^T A q + c^T v` of a node state (H3).
    pub(crate) fn spin_momentum_of(&self, w: f64, q: &DVector<f64>, v: &DVector<f64>) -> f64 {
        let n = self.n;
        self.blocks
            .iter()
            .enumerate()
            .map(|(b, blk)| {
                let qb = q.rows(b * n, n);
                w * (qb.transpose() * &blk.spin * qb)[0] + blk.coupling.dot(&v.rows(b * n, n))
            })
            .sum()
    }

    /// Energy (H6 per beam, no loads) of a node state \[J\].
    pub(crate) fn energy_of(&self, w: f64, q: &DVector<f64>, v: &DVector<f64>) -> f64 {
        let n = self.n;
        self.blocks
            .iter()
            .enumerate()
            .map(|(b, blk)| {
                let (qb, vb) = (q.rows(b * n, n), v.rows(b * n, n));
                0.5 * w * w * (qb.transpose() * &blk.spin * qb)[0]
                    + w * blk.coupling.dot(&vb)
                    + 0.5 * (vb.transpose() * &blk.mass * vb)[0]
                    + 0.5 * (qb.transpose() * &blk.stiffness * qb)[0]
            })
            .sum()
    }

    fn block_load(&self, b: usize, loads: &Loads) -> (f64, f64) {
        // (axial specific force, transverse specific force of this plane)
        (loads.axial, if b == 0 { loads.y } else { loads.z })
    }

    /// Solves (H4) for the midpoint coordinates at the trial rate `w` and
    /// differentiates them with respect to `w`.
    ///
    /// # Errors
    /// [`HookError::Singular`] if the step matrix is singular.
    pub(crate) fn trial(
        &self,
        h: f64,
        w: f64,
        loads: &Loads,
        q: &DVector<f64>,
        p: &DVector<f64>,
    ) -> Result<Trial, HookError> {
        let n = self.n;
        let mut q_mid = DVector::zeros(2 * n);
        let (mut g, mut dg) = (0.0, 0.0);
        for (b, blk) in self.blocks.iter().enumerate() {
            let (fa, ft) = self.block_load(b, loads);
            // S = 2/h M + h/2 (K + f_x G_A - w^2 A)
            let s =
                &blk.mass * (2.0 / h) + (&blk.stiffness + &blk.axial * fa - &blk.spin * (w * w)) * (0.5 * h);
            // r = p_k + 2/h M q_k - w c + h/2 f p0
            let qk = q.rows(b * n, n);
            let r =
                p.rows(b * n, n) + &blk.mass * qk * (2.0 / h) - &blk.coupling * w + &self.p0 * (0.5 * h * ft);
            let lu = s.lu();
            let qb = lu.solve(&r).ok_or(HookError::Singular { what: "coupled step matrix" })?;
            // dq/dw = S^{-1} (-c + h w A q_bar)
            let aq = &blk.spin * &qb;
            let rhs = -&blk.coupling + &aq * (h * w);
            let dq = lu.solve(&rhs).ok_or(HookError::Singular { what: "coupled step matrix" })?;
            let qaq = qb.dot(&aq);
            let vbar_c = blk.coupling.dot(&(&qb - qk)) * (2.0 / h);
            g += w * qaq + vbar_c;
            dg += qaq + 2.0 * w * aq.dot(&dq) + blk.coupling.dot(&dq) * (2.0 / h);
            q_mid.rows_mut(b * n, n).copy_from(&qb);
        }
        Ok(Trial { w, q_mid, momentum: g, d_momentum: dg })
    }

    /// End-of-step state from a converged trial (H5) and the midpoint energy (H6).
    pub(crate) fn advance(
        &self,
        h: f64,
        trial: &Trial,
        loads: &Loads,
        q: &DVector<f64>,
        p: &DVector<f64>,
    ) -> Advanced {
        let n = self.n;
        let w = trial.w;
        let (mut q1, mut p1, mut v1) = (DVector::zeros(2 * n), DVector::zeros(2 * n), DVector::zeros(2 * n));
        let mut energy = 0.0;
        for (b, blk) in self.blocks.iter().enumerate() {
            let (fa, ft) = self.block_load(b, loads);
            let qb = trial.q_mid.rows(b * n, n);
            let qk = q.rows(b * n, n);
            let keff = &blk.stiffness + &blk.axial * fa;
            let vbar = (qb - qk) * (2.0 / h);
            let aq = &blk.spin * qb;
            let kq = &keff * qb;
            // p_{k+1} = p_k + h (w^2 A q_bar - K q_bar + f p0)
            let pb = p.rows(b * n, n) + (&aq * (w * w) - &kq + &self.p0 * ft) * h;
            let qn = qb * 2.0 - qk;
            // v_{k+1} = M^{-1} (p_{k+1} - w c)
            let vn = &self.mass_inverse * (&pb - &blk.coupling * w);
            energy += 0.5 * w * w * qb.dot(&aq)
                + w * blk.coupling.dot(&vbar)
                + 0.5 * vbar.dot(&(&blk.mass * &vbar))
                + 0.5 * qb.dot(&kq)
                - ft * self.p0.dot(&qb);
            q1.rows_mut(b * n, n).copy_from(&qn);
            p1.rows_mut(b * n, n).copy_from(&pb);
            v1.rows_mut(b * n, n).copy_from(&vn);
        }
        Advanced { q: q1, p: p1, v: v1, energy }
    }

    /// `p0`, n \[kg\].
    pub(crate) fn p0(&self) -> &DVector<f64> {
        &self.p0
    }

    /// `p1`, n \[kg m\].
    pub(crate) fn p1(&self) -> &DVector<f64> {
        &self.blocks[0].coupling
    }
}
