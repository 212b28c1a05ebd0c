//! The energy-consistent step of [`Model::SecondOrder`](crate::Model::SecondOrder) and its
//! continuous accelerations.
//!
//! ## The scheme
//!
//! The implicit midpoint rule of the linear part (`integrate.rs`) with
//! the second-order terms (`second_order.rs`) as a discrete gradient, and
//! the axial kinetic energy `1/2 sum dm_k sigma_k^2` carried by the
//! foreshortening rates `sigma_k` of the quadrature points, updated like
//! the midpoint rule's rates (`sigma_1 = 2 (s_k(q_1) - s_k(q_0)) / h - sigma_0`):
//!
//! ```text
//! M_s (v_1 - v_0)/h + sum dm_k u_k(q_m) (sigma_1 - sigma_0)_k / h + C dq/h + K q_m = F + Q(q_0, q_1, dq/h)
//! ```
//!
//! **Energy.** At constant motion (`dot omega = 0`, undamped) every
//! conservative term of `Q` is the exact discrete gradient of its
//! potential (`V(q_1) - V(q_0) = -Q . dq`: the point values are quadratic
//! or linear in `q`, the potentials quadratic in them) and the Coriolis
//! terms are `G(q_m) dq/h` with `G` skew; the `sigma` update makes the
//! kinetic term's work `sum dm sigma_bar dsigma`. So
//! `E = 1/2 v^T M_s v + 1/2 sum dm sigma^2 + V(q)` ([`FlexBeam::jacobi_energy`])
//! is conserved exactly by the exact solution of each step; the Newton
//! solve stops at a step increment below [`SECOND_ORDER_TOLERANCE`] times
//! the state's size, and the energy it can leave per step is the residual's
//! work `|R . dq|` (measured in `tests/second_order.rs`). `sigma_k` equals
//! `ds_k/dt = u_k . v` to `O(h^2)` (both are second-order accurate rates
//! of the same `s_k(t)`); [`FlexBeam::set_state`] resets it to `u_k . v`.
//!
//! **Solve.** Newton's method with the tangent `S + sum dm u u^T` (`S` the
//! linear step matrix, the second term the axial inertia); the remaining
//! second-order terms of the tangent are left out (they are `O(eps h
//! Omega)` relative, `eps` the slope), so the iteration converges linearly
//! at that rate. Failure to converge in [`SECOND_ORDER_MAX_ITERATIONS`] is
//! [`BeamError::NoConvergence`]; the state is rolled back.

use crate::beam::FlexBeam;
use crate::integrate::{Integrator, Workspace, STATE_LIMIT};
use crate::linalg::solve_in_place;
use crate::motion::BaseMotion;
use crate::second_order::{Loads, PointValues, SecondOrderTerms, Tables};
use crate::BeamError;
use flexhub_check::ParamError;
use nalgebra::{DMatrix, DVector};

/// Newton stops when the max-norm of its increment is at most this times
/// the max-norm of the state and its step (`|q_0| + |dq|`) \[-\].
pub const SECOND_ORDER_TOLERANCE: f64 = 1e-13;

/// Newton iterations allowed per step before [`BeamError::NoConvergence`].
pub const SECOND_ORDER_MAX_ITERATIONS: usize = 50;

/// The second-order model's tables, foreshortening rates and buffers.
#[derive(Debug, Clone)]
pub(crate) struct SecondOrder {
    tables: Tables,
    pub(crate) terms: SecondOrderTerms,
    sigma: Vec<f64>,
    sigma0: Vec<f64>,
    /// Whether `sigma` belongs to the current state (else rebuilt from `u . v`).
    pub(crate) sigma_valid: bool,
    values: PointValues,
    /// Foreshortening of the step's start at every point \[m\].
    s_start: Vec<f64>,
    u: Vec<f64>,
    u2: Vec<f64>,
    qm: Vec<f64>,
    dq: DVector<f64>,
    rate: DVector<f64>,
    delta: DVector<f64>,
    force: DVector<f64>,
    zero: DVector<f64>,
    jac: DMatrix<f64>,
    tangent: DMatrix<f64>,
}

impl SecondOrder {
    pub(crate) fn new(tables: Tables, n: usize) -> Self {
        let points = tables.len();
        let n2 = 2 * n;
        Self {
            values: tables.point_values(),
            tables,
            terms: SecondOrderTerms::all(),
            sigma: vec![0.0; points],
            sigma0: vec![0.0; points],
            sigma_valid: false,
            s_start: vec![0.0; points],
            u: vec![0.0; n2],
            u2: vec![0.0; n2],
            qm: vec![0.0; n2],
            dq: DVector::zeros(n2),
            rate: DVector::zeros(n2),
            delta: DVector::zeros(n2),
            force: DVector::zeros(n2),
            zero: DVector::zeros(n2),
            jac: DMatrix::zeros(n2, n2),
            tangent: DMatrix::zeros(n2, n2),
        }
    }
}

impl FlexBeam {
    /// The second-order terms kept by a [`Model::SecondOrder`](crate::Model::SecondOrder) beam
    /// (all by default).
    #[must_use]
    pub fn second_order_terms(&self) -> SecondOrderTerms {
        self.second.as_ref().map_or_else(SecondOrderTerms::all, |s| s.terms)
    }

    /// Chooses the second-order terms a [`Model::SecondOrder`](crate::Model::SecondOrder) beam keeps
    /// (a measurement tool: a partial set is not energy-consistent).
    ///
    /// # Errors
    /// Errors of the basis construction when the beam was not built as
    /// [`Model::SecondOrder`](crate::Model::SecondOrder) (its tables are built now).
    pub fn set_second_order_terms(&mut self, terms: SecondOrderTerms) -> Result<(), BeamError> {
        self.ensure_second_order()?;
        if let Some(s) = self.second.as_mut() {
            s.terms = terms;
        }
        Ok(())
    }

    /// Builds the second-order tables if missing (a beam switched to
    /// [`Model::SecondOrder`](crate::Model::SecondOrder) by [`FlexBeam::set_model`]).
    pub(crate) fn ensure_second_order(&mut self) -> Result<(), BeamError> {
        if self.section.is_some() {
            return Err(BeamError::SectionUnsupported { what: "the SecondOrder model" });
        }
        if self.second.is_none() {
            let (alpha, mu) = self.shape_ratios;
            let (shapes, _) = crate::basis::Shapes::new(self.basis, self.modes(), alpha, mu)?;
            let tables = Tables::new(&shapes, &self.params);
            self.second = Some(Box::new(SecondOrder::new(tables, self.modes())));
        }
        Ok(())
    }

    /// One second-order step of `h` with `w.k, w.c, w.f` assembled at the
    /// step's midpoint and `loads` of the same motion. Rolls back on error.
    pub(crate) fn advance_second_order(
        &mut self,
        h: f64,
        w: &mut Workspace,
        loads: &Loads,
    ) -> Result<(), BeamError> {
        if let Integrator::GeneralizedAlpha { rho_inf } = self.integrator {
            return Err(ParamError::rule(
                "rho_inf",
                rho_inf,
                "the SecondOrder model steps with the implicit midpoint rule only",
            )
            .into());
        }
        self.ensure_second_order()?;
        let n = self.modes();
        let mut so = self.second.take().expect("tables built above");
        let st = &mut self.state;
        w.q0.copy_from(&st.q);
        w.v0.copy_from(&st.v);
        w.a0.copy_from(&w.alg_a);
        let solved = midpoint_matrices(h, w, &self.matrices.mass, n)
            .and_then(|()| newton(&mut so, h, w, loads))
            .and_then(|()| {
                st.q.copy_from(&w.q0);
                st.q += &so.dq;
                st.v.copy_from(&so.dq);
                st.v.scale_mut(2.0 / h);
                st.v -= &w.v0;
                finish_rates(&mut so, h, st.q.as_slice());
                if st.q.iter().chain(st.v.iter()).all(|x| x.abs() <= STATE_LIMIT) {
                    Ok(())
                } else {
                    Err(BeamError::Singular {
                        what: "step produced a non-finite or overflowing state (|q|, |v| > 1e100)",
                    })
                }
            });
        match solved {
            Ok(()) => st.time += h,
            Err(_) => {
                st.q.copy_from(&w.q0);
                st.v.copy_from(&w.v0);
                so.sigma.copy_from_slice(&so.sigma0);
            }
        }
        self.second = Some(so);
        solved
    }

    /// `state.a` from the continuous equations under `motion` with
    /// `w.k, w.c, w.f` assembled for it: `(M_s + sum dm u u^T) a =
    /// F - C v - K q + Q(q, v) - sum dm u (u(v) . v)`. A singular solve
    /// leaves NaN (refused by the caller's finiteness check).
    pub(crate) fn second_order_acceleration(&mut self, w: &mut Workspace, motion: &BaseMotion) {
        let Some(so) = self.second.as_mut() else {
            self.state.a.fill(f64::NAN);
            return;
        };
        let n = self.matrices.modes();
        let loads = Loads::new(motion);
        let st = &self.state;
        w.rhs.copy_from(&w.f);
        w.rhs.gemv(-1.0, &w.c, &st.v, 1.0);
        w.rhs.gemv(-1.0, &w.k, &st.q, 1.0);
        let SecondOrder { tables, terms, values, u, u2, qm, force, zero, jac, delta, .. } = &mut **so;
        tables.values(st.q.as_slice(), u, values);
        jac.fill(0.0);
        let v = st.v.as_slice();
        tables.force(
            terms,
            &loads,
            (st.q.as_slice(), values),
            zero.as_slice(),
            v,
            (u, qm),
            |k, _, _| tables.double_foreshortening(k, v, u2),
            force.as_mut_slice(),
            Some(jac.as_mut_slice()),
        );
        add_mass(jac, &self.matrices.mass, n);
        delta.copy_from(&w.rhs);
        *delta += &*force;
        if solve_in_place(jac, delta).is_ok() {
            self.state.a.copy_from(delta);
        } else {
            self.state.a.fill(f64::NAN);
        }
    }

    /// The second-order part of [`FlexBeam::jacobi_energy`] \[J\].
    pub(crate) fn second_order_energy(&self, motion: &BaseMotion) -> f64 {
        let Some(so) = self.second.as_ref() else { return 0.0 };
        let t = &so.tables;
        let (q, v) = (self.state.q.as_slice(), self.state.v.as_slice());
        let mut values = t.point_values();
        let mut u = vec![0.0; q.len()];
        t.values(q, &mut u, &mut values);
        let mut sigma = so.sigma.clone();
        if !so.sigma_valid {
            t.rates(q, v, &mut u, &mut sigma);
        }
        t.energy(&so.terms, &Loads::new(motion), q, &values, &sigma)
    }
}

/// `w.s = M_s + h/2 C + h^2/4 K`, `w.rhs = h M_s v_0 + h^2/2 (F - K q_0)`.
fn midpoint_matrices(h: f64, w: &mut Workspace, mass: &DMatrix<f64>, n: usize) -> Result<(), BeamError> {
    let (a, b) = (0.5 * h, 0.25 * h * h);
    for j in 0..2 * n {
        for i in 0..2 * n {
            w.s[(i, j)] = a * w.c[(i, j)] + b * w.k[(i, j)];
        }
    }
    add_mass(&mut w.s, mass, n);
    w.rhs.copy_from(&w.f);
    w.rhs.gemv(-1.0, &w.k, &w.q0, 1.0);
    w.rhs.scale_mut(0.5 * h * h);
    for j in 0..n {
        for i in 0..n {
            let m = mass[(i, j)];
            w.rhs[i] += h * m * w.v0[j];
            w.rhs[n + i] += h * m * w.v0[n + j];
        }
    }
    Ok(())
}

/// `s += diag(M, M)`.
fn add_mass(s: &mut DMatrix<f64>, m: &DMatrix<f64>, n: usize) {
    for j in 0..n {
        for i in 0..n {
            s[(i, j)] += m[(i, j)];
            s[(n + i, n + j)] += m[(i, j)];
        }
    }
}

/// Solves `R(dq) = S dq - rhs - h^2/2 Q(dq) = 0` for `so.dq` (module docs).
fn newton(so: &mut SecondOrder, h: f64, w: &Workspace, loads: &Loads) -> Result<(), BeamError> {
    let SecondOrder {
        tables,
        terms,
        sigma,
        sigma0,
        sigma_valid,
        values,
        s_start,
        u,
        qm,
        dq,
        rate,
        delta,
        force,
        jac,
        tangent,
        ..
    } = so;
    let q0 = w.q0.as_slice();
    if !*sigma_valid {
        tables.rates(q0, w.v0.as_slice(), u, sigma);
        *sigma_valid = true;
    }
    sigma0.copy_from_slice(sigma);
    tables.values(q0, u, values);
    s_start.copy_from_slice(&values.s);
    // Predictor: the linear (Stiffened) step.
    jac.copy_from(&w.s);
    dq.copy_from(&w.rhs);
    solve_in_place(jac, dq)?;
    let scale0 = w.q0.amax();
    let mut last = f64::INFINITY;
    for it in 0..SECOND_ORDER_MAX_ITERATIONS {
        rate.copy_from(dq);
        rate.scale_mut(1.0 / h);
        // The tangent (S + sum dm u u^T at the predictor), frozen after the first iteration.
        if it == 0 {
            tangent.copy_from(&w.s);
        }
        let s0 = &*sigma0;
        tables.force(
            terms,
            loads,
            (q0, values),
            dq.as_slice(),
            rate.as_slice(),
            (u, qm),
            |k, _, ds| 2.0 * (ds - h * s0[k]) / (h * h),
            force.as_mut_slice(),
            (it == 0).then_some(tangent.as_mut_slice()),
        );
        jac.copy_from(tangent);
        // delta = S dq - rhs - h^2/2 Q.
        delta.gemv(1.0, &w.s, dq, 0.0);
        *delta -= &w.rhs;
        delta.axpy(-0.5 * h * h, force, 1.0);
        solve_in_place(jac, delta)?;
        *dq -= &*delta;
        last = delta.amax();
        if !last.is_finite() {
            break;
        }
        if last <= SECOND_ORDER_TOLERANCE * (scale0 + dq.amax()) {
            return Ok(());
        }
    }
    Err(BeamError::NoConvergence { iterations: SECOND_ORDER_MAX_ITERATIONS, increment: last })
}

/// `sigma_1 = 2 (s(q_1) - s(q_0)) / h - sigma_0` at every point.
fn finish_rates(so: &mut SecondOrder, h: f64, q1: &[f64]) {
    let SecondOrder { tables, sigma, sigma0, values, s_start, u, .. } = so;
    tables.values(q1, u, values);
    for k in 0..sigma.len() {
        sigma[k] = 2.0 * (values.s[k] - s_start[k]) / h - sigma0[k];
    }
}
