//! The energy-consistent step of [`Model::SecondOrder`](crate::Model::SecondOrder) and its
//! continuous accelerations.
//!
//! ## The scheme
//!
//! The implicit midpoint rule of the linear part (`integrate.rs`) with
//! the second-order terms (module `second_order`) as a discrete gradient, and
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
//! or linear in `q`, the potentials quadratic in them; with finite `EA`
//! the strain energy's Gauss mean is exact and the rational bending law's
//! mean carries Gonzalez's correction, `second_order/stretched.rs`) and the Coriolis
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
//! **Axial coordinates** (finite `EA`, [`crate::axial`]). The stretch
//! coordinates `a` join `q` in every vector of the solve (`2n + m`
//! entries); they have no linear part of their own (their inertia is in
//! the `sigma` term, their stiffness and load in `Q`), so their rows of
//! the residual are `-h^2/2 Q_a`, their rates `a'` are updated like `v`
//! (`a'_1 = 2 da / h - a'_0`), and the tangent's axial block is
//! `h^2/4 diag(k_j) + sum dm psi psi^T`.
//!
//! **Solve.** Newton's method with the tangent `S + sum dm u u^T` (`S` the
//! linear step matrix, the second term the axial inertia); the remaining
//! second-order terms of the tangent are left out (they are `O(eps h
//! Omega)` relative, `eps` the slope), so the iteration converges linearly
//! at that rate. Failure to converge in [`SECOND_ORDER_MAX_ITERATIONS`] is
//! [`BeamError::NoConvergence`]; the state is rolled back.

use crate::axial::Extensible;
use crate::beam::FlexBeam;
use crate::integrate::{within_state_limit, Integrator, Workspace};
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

/// The second-order model's tables, foreshortening rates, axial state and buffers.
#[derive(Debug, Clone)]
pub(crate) struct SecondOrder {
    pub(crate) tables: Tables,
    pub(crate) terms: SecondOrderTerms,
    /// The axial stiffness, if finite (S7).
    pub(crate) extensible: Option<Extensible>,
    /// Axial coordinates `a` and rates `a'` (`m`), and their step-start copies.
    pub(crate) axial: Vec<f64>,
    pub(crate) axial_rate: Vec<f64>,
    axial0: Vec<f64>,
    axial_rate0: Vec<f64>,
    /// `(q, a)` and `(v, a')` of a configuration (`2n + m`).
    qx: Vec<f64>,
    vx: Vec<f64>,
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
    /// The foreshortening remainder's running gradient (`2n + m`) and the
    /// rates' second derivatives `v^T s_k'' v` at every point.
    prefix: Vec<f64>,
    curving: Vec<f64>,
    dq: DVector<f64>,
    rate: DVector<f64>,
    delta: DVector<f64>,
    force: DVector<f64>,
    zero: DVector<f64>,
    jac: DMatrix<f64>,
    tangent: DMatrix<f64>,
}

impl SecondOrder {
    pub(crate) fn new(tables: Tables, extensible: Option<Extensible>) -> Self {
        let points = tables.len();
        let n2 = tables.coordinates();
        let m = tables.axial_modes();
        Self {
            values: tables.point_values(),
            tables,
            terms: SecondOrderTerms::all(),
            extensible,
            axial: vec![0.0; m],
            axial_rate: vec![0.0; m],
            axial0: vec![0.0; m],
            axial_rate0: vec![0.0; m],
            qx: vec![0.0; n2],
            vx: vec![0.0; n2],
            sigma: vec![0.0; points],
            sigma0: vec![0.0; points],
            sigma_valid: false,
            s_start: vec![0.0; points],
            u: vec![0.0; n2],
            u2: vec![0.0; n2],
            qm: vec![0.0; n2],
            prefix: vec![0.0; n2],
            curving: vec![0.0; points],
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
        if self.second.is_none() {
            self.build_second_order(None)?;
        }
        Ok(())
    }

    /// (Re)builds the second-order tables for the axial stiffness
    /// `extensible` (`None`: inextensible); the axial coordinates start at rest.
    pub(crate) fn build_second_order(&mut self, extensible: Option<Extensible>) -> Result<(), BeamError> {
        let section = self.section();
        if section.is_some() && extensible.is_some() {
            return Err(BeamError::SectionUnsupported { what: "a finite EA with a section table" });
        }
        if let Some(e) = extensible {
            e.validate()?;
        }
        let shapes = self.own_shapes()?;
        let tables = Tables::new(&shapes, &self.params, section, extensible);
        self.second = Some(Box::new(SecondOrder::new(tables, extensible)));
        Ok(())
    }

    /// The finite axial stiffness of an extensible
    /// [`Model::SecondOrder`](crate::Model::SecondOrder) beam
    /// ([`crate::FlexBeamBuilder::ea_ratio`]; `None`: inextensible).
    #[must_use]
    pub fn extensible(&self) -> Option<Extensible> {
        self.second.as_ref().and_then(|s| s.extensible)
    }

    /// The axial coordinates `a` \[m\] of an extensible beam (the stretch
    /// `u_e = sum a_j psi_j`, [`crate::axial`]; empty when inextensible).
    #[must_use]
    pub fn axial_coordinates(&self) -> &[f64] {
        self.second.as_ref().map_or(&[], |s| s.axial.as_slice())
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
        let n2 = 2 * n;
        let mut so = self.second.take().expect("tables built above");
        let st = &mut self.state;
        w.save_start(st);
        so.axial0.copy_from_slice(&so.axial);
        so.axial_rate0.copy_from_slice(&so.axial_rate);
        let solved = midpoint_matrices(h, w, &self.matrices.mass, n)
            .and_then(|()| newton(&mut so, h, w, loads))
            .and_then(|()| {
                st.q.copy_from(&w.q0);
                st.q += &so.dq.rows(0, n2);
                st.v.copy_from(&so.dq.rows(0, n2));
                st.v.scale_mut(2.0 / h);
                st.v -= &w.v0;
                for j in 0..so.axial.len() {
                    let da = so.dq[n2 + j];
                    so.axial[j] = so.axial0[j] + da;
                    so.axial_rate[j] = 2.0 * da / h - so.axial_rate0[j];
                }
                finish_rates(&mut so, h, st.q.as_slice());
                within_state_limit(st.time, st.q.iter().chain(st.v.iter()).chain(so.axial.iter()))
            });
        match solved {
            Ok(()) => st.time += h,
            Err(_) => {
                w.restore_start(st);
                so.sigma.copy_from_slice(&so.sigma0);
                so.axial.copy_from_slice(&so.axial0);
                so.axial_rate.copy_from_slice(&so.axial_rate0);
            }
        }
        self.second = Some(so);
        solved
    }

    /// `state.a` from the continuous equations under `motion` with
    /// `w.k, w.c, w.f` assembled for it: `(M_s + sum dm u u^T) a =
    /// F - C v - K q + Q(q, v) - sum dm u (u(v) . v)` over `(q, a)` (the
    /// axial accelerations are solved for and not kept). A singular solve
    /// leaves NaN (refused by the caller's finiteness check).
    pub(crate) fn second_order_acceleration(&mut self, w: &mut Workspace, motion: &BaseMotion) {
        let Some(so) = self.second.as_mut() else {
            self.state.a.fill(f64::NAN);
            return;
        };
        let n = self.matrices.modes();
        let n2 = 2 * n;
        let loads = Loads::new(motion);
        let st = &self.state;
        w.rhs.copy_from(&w.f);
        w.rhs.gemv(-1.0, &w.c, &st.v, 1.0);
        w.rhs.gemv(-1.0, &w.k, &st.q, 1.0);
        let SecondOrder {
            tables,
            terms,
            values,
            u,
            u2,
            qm,
            prefix,
            curving,
            force,
            zero,
            jac,
            delta,
            qx,
            vx,
            axial,
            axial_rate,
            ..
        } = &mut **so;
        join(qx, st.q.as_slice(), axial);
        join(vx, st.v.as_slice(), axial_rate);
        tables.values(qx, u, values);
        jac.fill(0.0);
        let v = vx.as_slice();
        tables.double_foreshortening(qx, v, u2, curving);
        tables.force(
            terms,
            &loads,
            (qx, values),
            zero.as_slice(),
            v,
            (u, qm, prefix),
            |k, _, _| curving[k],
            force.as_mut_slice(),
            Some(jac.as_mut_slice()),
        );
        add_mass(jac, &self.matrices.mass, n);
        delta.rows_mut(0, n2).copy_from(&w.rhs);
        delta.rows_mut(n2, delta.len() - n2).fill(0.0);
        *delta += &*force;
        if solve_in_place(jac, delta).is_ok() {
            self.state.a.copy_from(&delta.rows(0, n2));
        } else {
            self.state.a.fill(f64::NAN);
        }
    }

    /// The second-order part of [`FlexBeam::jacobi_energy`] \[J\] (with the
    /// axial strain energy and the load's work on the stretch, S7).
    pub(crate) fn second_order_energy(&self, motion: &BaseMotion) -> f64 {
        let Some(so) = self.second.as_ref() else { return 0.0 };
        let t = &so.tables;
        let (mut q, mut v) = (vec![0.0; t.coordinates()], vec![0.0; t.coordinates()]);
        join(&mut q, self.state.q.as_slice(), &so.axial);
        join(&mut v, self.state.v.as_slice(), &so.axial_rate);
        let mut values = t.point_values();
        let mut u = vec![0.0; q.len()];
        t.values(&q, &mut u, &mut values);
        let mut sigma = so.sigma.clone();
        if !so.sigma_valid {
            t.rates(&q, &v, &mut u, &mut sigma);
        }
        t.energy(&so.terms, &Loads::new(motion), &q, &values, &sigma)
    }
}

/// `out = (bending, axial)`.
fn join(out: &mut [f64], bending: &[f64], axial: &[f64]) {
    let (b, a) = out.split_at_mut(bending.len());
    b.copy_from_slice(bending);
    a.copy_from_slice(axial);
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
pub(crate) fn add_mass(s: &mut DMatrix<f64>, m: &DMatrix<f64>, n: usize) {
    for j in 0..n {
        for i in 0..n {
            s[(i, j)] += m[(i, j)];
            s[(n + i, n + j)] += m[(i, j)];
        }
    }
}

/// `m` (`(2n + m) x (2n + m)`) `= [s 0; 0 diag(axial)]`.
fn block_diagonal(m: &mut DMatrix<f64>, s: &DMatrix<f64>, axial: impl Iterator<Item = f64>) {
    let n2 = s.nrows();
    m.fill(0.0);
    m.view_mut((0, 0), (n2, n2)).copy_from(s);
    for (j, d) in axial.enumerate() {
        m[(n2 + j, n2 + j)] = d;
    }
}

/// Solves `R(dq) = S dq - rhs - h^2/2 Q(dq) = 0` for `so.dq` (module docs;
/// over `(q, a)`, the axial rows without a linear part).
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
        prefix,
        dq,
        rate,
        delta,
        force,
        jac,
        tangent,
        qx,
        vx,
        axial,
        axial_rate,
        ..
    } = so;
    let n2 = w.q0.len();
    let m = axial.len();
    join(qx, w.q0.as_slice(), axial);
    let q0 = qx.as_slice();
    if !*sigma_valid {
        join(vx, w.v0.as_slice(), axial_rate);
        tables.rates(q0, vx, u, sigma);
        *sigma_valid = true;
    }
    sigma0.copy_from_slice(sigma);
    tables.values(q0, u, values);
    s_start.copy_from_slice(&values.s);
    // Predictor: the linear (Stiffened) step, the axial coordinates at their rates.
    block_diagonal(jac, &w.s, std::iter::repeat_n(1.0, m));
    dq.rows_mut(0, n2).copy_from(&w.rhs);
    for (d, &r) in dq.as_mut_slice()[n2..].iter_mut().zip(axial_rate.iter()) {
        *d = h * r;
    }
    solve_in_place(jac, dq)?;
    let scale0 = q0.iter().fold(0.0_f64, |a, b| a.max(b.abs()));
    let mut last = f64::INFINITY;
    for it in 0..SECOND_ORDER_MAX_ITERATIONS {
        rate.copy_from(dq);
        rate.scale_mut(1.0 / h);
        // The tangent (S + h^2/4 diag(k) + sum dm u u^T at the predictor), frozen after the first iteration.
        if it == 0 {
            block_diagonal(tangent, &w.s, tables.axial_stiffness().iter().map(|k| 0.25 * h * h * k));
        }
        let s0 = &*sigma0;
        tables.force(
            terms,
            loads,
            (q0, values),
            dq.as_slice(),
            rate.as_slice(),
            (u, qm, prefix),
            |k, _, ds| 2.0 * (ds - h * s0[k]) / (h * h),
            force.as_mut_slice(),
            (it == 0).then_some(tangent.as_mut_slice()),
        );
        jac.copy_from(tangent);
        // delta = S dq - rhs - h^2/2 Q (no linear part in the axial rows).
        delta.rows_mut(0, n2).gemv(1.0, &w.s, &dq.rows(0, n2), 0.0);
        delta.rows_mut(0, n2).zip_apply(&w.rhs, |d, r| *d -= r);
        delta.rows_mut(n2, m).fill(0.0);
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

/// `sigma_1 = 2 (x(q_1) - x(q_0)) / h - sigma_0` at every point (with the
/// new axial coordinates in `so.axial`).
fn finish_rates(so: &mut SecondOrder, h: f64, q1: &[f64]) {
    let SecondOrder { tables, sigma, sigma0, values, s_start, u, qx, axial, .. } = so;
    join(qx, q1, axial);
    tables.values(qx, u, values);
    for k in 0..sigma.len() {
        sigma[k] = 2.0 * (values.s[k] - s_start[k]) / h - sigma0[k];
    }
}
