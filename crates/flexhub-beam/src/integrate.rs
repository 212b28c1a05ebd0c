//! Time integration of the modal equations for a prescribed base motion.
//!
//! The equations (crate docs) are linear with time-varying coefficients,
//!
//! ```text
//! M_s q'' + C(t) q' + K(t) q = F(t),      M_s = diag(M, M) constant,
//! ```
//!
//! so each implicit step is one dense `2n x 2n` solve; the
//! parameter-only matrices are never rebuilt, only recombined with the
//! scalar coefficients of the current base motion.
//!
//! ## Schemes
//!
//! * [`Integrator::ImplicitMidpoint`] (reports): `x_{k+1} = x_k + h f(t_{k+1/2}, (x_k + x_{k+1})/2)`.
//!   Second order, A-stable, symplectic and symmetric; **no numerical
//!   damping** (amplification factor of modulus 1 for every undamped
//!   mode). Phase error: a mode of frequency `w` advances by
//!   `2 atan(w h / 2)` per step, i.e. its frequency is `w (1 - (w h)^2 / 12 + ...)`.
//!   For constant coefficients it is the Cayley transform and preserves
//!   every quadratic first integral exactly, so at constant spin the
//!   Jacobi integral [`crate::FlexBeam::jacobi_energy`] is conserved to
//!   round-off (tested). Eliminating the velocity, one step solves
//!   `(M_s + h/2 C + h^2/4 K) dq = h M_s v_k + h^2/2 (F - K q_k)`,
//!   `q_{k+1} = q_k + dq`, `v_{k+1} = 2 dq / h - v_k`.
//! * [`Integrator::GeneralizedAlpha`] (game steps): Chung & Hulbert (1993)
//!   with `alpha_m = (2 rho - 1)/(rho + 1)`, `alpha_f = rho/(rho + 1)`,
//!   `gamma = 1/2 - alpha_m + alpha_f`, `beta = (1 - alpha_m + alpha_f)^2 / 4`.
//!   Second order, unconditionally stable for linear systems, with
//!   spectral radius `rho_inf` as `w h -> infinity`: modes far above the
//!   step's resolution (`w h >> 1`, e.g. the high modes at `h = 1/60 s`)
//!   are damped instead of ringing at an aliased frequency, while the
//!   low modes keep an energy error of `O((w h)^3)` per period.
//!   `rho_inf = 1` is the trapezoidal rule (no damping).

use crate::beam::{BeamState, FlexBeam};
use crate::error::step_size;
use crate::linalg::solve_in_place;
use crate::motion::BaseMotion;
use crate::{BeamError, Model};
use flexhub_check::ParamError;
use nalgebra::{DMatrix, DVector};

/// Largest modal coordinate or rate a step may produce \[m, m/s\]:
/// beyond it the step counts as an overflow (refused, state rolled back),
/// so that quadratic outputs (foreshortening, energies: `q^T A q`) stay
/// far inside `f64` (`1e100^2 = 1e200`, times matrix norms up to `1e100`).
pub const STATE_LIMIT: f64 = 1e100;

/// Time-integration scheme.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
#[non_exhaustive]
pub enum Integrator {
    /// Implicit midpoint rule: second order, symplectic, no numerical damping.
    #[default]
    ImplicitMidpoint,
    /// Generalized-alpha (Chung & Hulbert 1993): second order, controlled
    /// high-frequency damping.
    GeneralizedAlpha {
        /// Spectral radius at infinite frequency, in `\[0, 1\]` (0.6 is a
        /// good game default; 1 gives no damping).
        rho_inf: f64,
    },
}

impl Integrator {
    /// The game-step default: generalized-alpha with `rho_inf = 0.6`.
    ///
    /// It steps a beam whose base motion is given (a standalone beam, a
    /// prescribed host). A coupling that solves the base's motion with the
    /// beam may take it or not: flexhub-rapier's hook takes it on every
    /// host (free, or stepped about a spin axis: a jointed hub).
    #[must_use]
    pub fn game() -> Self {
        Integrator::GeneralizedAlpha { rho_inf: 0.6 }
    }

    pub(crate) fn validate(&self) -> Result<(), BeamError> {
        if let Integrator::GeneralizedAlpha { rho_inf } = *self {
            flexhub_check::in_range("rho_inf", rho_inf, 0.0, 1.0)?;
        }
        Ok(())
    }

    /// The Chung-Hulbert parameters `(alpha_m, alpha_f, gamma, beta)` of
    /// [`Integrator::GeneralizedAlpha`] for `rho_inf` (module docs); `None`
    /// for the midpoint rule.
    #[must_use]
    pub fn alpha_parameters(&self) -> Option<AlphaParameters> {
        match *self {
            Integrator::ImplicitMidpoint => None,
            Integrator::GeneralizedAlpha { rho_inf } => {
                let alpha_m = (2.0 * rho_inf - 1.0) / (rho_inf + 1.0);
                let alpha_f = rho_inf / (rho_inf + 1.0);
                let gamma = 0.5 - alpha_m + alpha_f;
                let beta = 0.25 * (1.0 - alpha_m + alpha_f) * (1.0 - alpha_m + alpha_f);
                Some(AlphaParameters { alpha_m, alpha_f, gamma, beta })
            }
        }
    }

    /// Fraction `c` of the step at which the scheme samples the base
    /// motion (`t_k + c h`): 1/2 for the midpoint rule, `1 - alpha_f` for
    /// generalized-alpha.
    #[must_use]
    pub fn sample_fraction(&self) -> f64 {
        match *self {
            Integrator::ImplicitMidpoint => 0.5,
            Integrator::GeneralizedAlpha { rho_inf } => 1.0 - rho_inf / (rho_inf + 1.0),
        }
    }
}

/// The parameters of a generalized-alpha step ([`Integrator::alpha_parameters`]).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AlphaParameters {
    /// `alpha_m = (2 rho_inf - 1) / (rho_inf + 1)`, the weight of the start's acceleration.
    pub alpha_m: f64,
    /// `alpha_f = rho_inf / (rho_inf + 1)`, the weight of the start's state and load.
    pub alpha_f: f64,
    /// Newmark's `gamma = 1/2 - alpha_m + alpha_f`.
    pub gamma: f64,
    /// Newmark's `beta = (1 - alpha_m + alpha_f)^2 / 4`.
    pub beta: f64,
}

/// Preallocated buffers of one beam's step (no allocation per step).
#[derive(Debug, Clone)]
pub(crate) struct Workspace {
    pub k: DMatrix<f64>,
    pub c: DMatrix<f64>,
    pub s: DMatrix<f64>,
    pub f: DVector<f64>,
    pub rhs: DVector<f64>,
    pub tmp: DVector<f64>,
    /// Algorithmic acceleration of generalized-alpha.
    pub alg_a: DVector<f64>,
    /// State at the start of the step (restored if the step fails).
    pub q0: DVector<f64>,
    /// Rates at the start of the step.
    pub v0: DVector<f64>,
    /// Algorithmic acceleration at the start of the step.
    pub a0: DVector<f64>,
    /// Accelerations of the state at the start of the step.
    pub acc0: DVector<f64>,
}

impl Workspace {
    pub(crate) fn new(n: usize) -> Self {
        let n2 = 2 * n;
        Self {
            k: DMatrix::zeros(n2, n2),
            c: DMatrix::zeros(n2, n2),
            s: DMatrix::zeros(n2, n2),
            f: DVector::zeros(n2),
            rhs: DVector::zeros(n2),
            tmp: DVector::zeros(n2),
            alg_a: DVector::zeros(n2),
            q0: DVector::zeros(n2),
            v0: DVector::zeros(n2),
            a0: DVector::zeros(n2),
            acc0: DVector::zeros(n2),
        }
    }
}

impl Default for Workspace {
    fn default() -> Self {
        Self::new(0)
    }
}

impl Workspace {
    /// Saves the state `st` (coordinates, rates, accelerations) and the
    /// algorithmic acceleration as the start of a step.
    pub(crate) fn save_start(&mut self, st: &BeamState) {
        self.q0.copy_from(&st.q);
        self.v0.copy_from(&st.v);
        self.acc0.copy_from(&st.a);
        self.a0.copy_from(&self.alg_a);
    }

    /// Rolls `st` and the algorithmic acceleration back to what
    /// [`Workspace::save_start`] saved (the caller restores time and reaction).
    pub(crate) fn restore_start(&mut self, st: &mut BeamState) {
        st.q.copy_from(&self.q0);
        st.v.copy_from(&self.v0);
        st.a.copy_from(&self.acc0);
        self.alg_a.copy_from(&self.a0);
    }
}

/// Refuses a step whose `values` (coordinates, rates, ...) leave
/// [`STATE_LIMIT`] or are NaN: [`BeamError::StateOverflow`] for the step
/// from `time`.
pub(crate) fn within_state_limit<'a>(
    time: f64,
    mut values: impl Iterator<Item = &'a f64>,
) -> Result<(), BeamError> {
    if values.all(|x| x.abs() <= STATE_LIMIT) {
        Ok(())
    } else {
        Err(BeamError::StateOverflow { time })
    }
}

impl FlexBeam {
    /// Advances the deflection by `dt` \[s\] with the base motion held
    /// constant over the step (the usual game-engine coupling), then
    /// updates accelerations and [`FlexBeam::reaction`].
    ///
    /// # Errors
    /// [`BeamError::InvalidParameter`] for a non-finite or non-positive
    /// `dt`, one whose square under- or overflows or that overflows the
    /// clock, or a non-finite component of `motion`;
    /// [`BeamError::LinearDivergence`] for a Linear beam that would diverge
    /// under `motion` (unless opted in, [`FlexBeam::set_allow_divergence`]);
    /// [`BeamError::Singular`] if the step matrix is singular; [`BeamError::StateOverflow`] if the state
    /// overflows. On any error the state is left as it was.
    pub fn step(&mut self, dt: f64, motion: &BaseMotion) -> Result<(), BeamError> {
        step_size("dt", dt)?;
        if !(self.state.time + dt).is_finite() {
            return Err(ParamError::rule("dt", dt, "overflows the clock").into());
        }
        motion.validate()?;
        let c = motion.coefficients();
        self.check_divergence(&c)?;
        self.advance_and_finish(dt, (&c, motion), motion, false)
    }

    /// Advances by `dt` \[s\] under a base motion given as a function of
    /// time, sampled where the scheme needs it
    /// ([`Integrator::sample_fraction`]) and at the step's end.
    ///
    /// # Errors
    /// As [`FlexBeam::step`].
    pub fn step_with(&mut self, dt: f64, motion: impl Fn(f64) -> BaseMotion) -> Result<(), BeamError> {
        step_size("dt", dt)?;
        let t0 = self.state.time;
        let t1 = t0 + dt;
        if !t1.is_finite() {
            return Err(ParamError::rule("dt", dt, "overflows the clock").into());
        }
        let sampled = motion(t0 + self.integrator.sample_fraction() * dt);
        sampled.validate()?;
        let end = motion(t1);
        end.validate()?;
        let c = sampled.coefficients();
        self.check_divergence(&c)?;
        self.advance_and_finish(dt, (&c, &sampled), &end, true)
    }

    /// One step under the coefficients `c`, then the accelerations and the
    /// reaction under `end` (re-assembled if `reassemble`); any overflow
    /// rolls the whole state back and is an error.
    fn advance_and_finish(
        &mut self,
        dt: f64,
        (c, sampled): (&crate::motion::Coefficients, &BaseMotion),
        end: &BaseMotion,
        reassemble: bool,
    ) -> Result<(), BeamError> {
        let mut w = std::mem::take(&mut self.work);
        self.assemble(c, &mut w.k, &mut w.c, &mut w.f);
        let (t0, r0) = (self.state.time, self.reaction);
        let mut result = if self.model == Model::SecondOrder {
            self.advance_second_order(dt, &mut w, &crate::second_order::Loads::new(sampled))
        } else {
            self.advance(dt, &mut w)
        };
        if result.is_ok() {
            if reassemble {
                self.assemble(&end.coefficients(), &mut w.k, &mut w.c, &mut w.f);
            }
            self.residual_acceleration(&mut w, end);
            self.reaction = self.compute_reaction(end);
            if !self.outputs_finite() {
                w.restore_start(&mut self.state);
                self.state.time = t0;
                self.reaction = r0;
                result = Err(BeamError::Singular {
                    what: "accelerations or reaction overflow f64 (base motion of absurd magnitude)",
                });
            }
        }
        self.work = w;
        result
    }

    /// Accelerations and reaction are finite.
    pub(crate) fn outputs_finite(&self) -> bool {
        let r = &self.reaction;
        self.state.a.iter().chain(r.force.iter()).chain(r.torque.iter()).all(|x| x.is_finite())
    }

    fn check_divergence(&self, c: &crate::motion::Coefficients) -> Result<(), BeamError> {
        match self.linear_divergence(c) {
            Some(eigenvalue) => Err(BeamError::LinearDivergence { eigenvalue, time: self.state.time }),
            None => Ok(()),
        }
    }

    /// One step with `w.k, w.c, w.f` assembled at the scheme's sample time.
    #[allow(non_snake_case)]
    fn advance(&mut self, h: f64, w: &mut Workspace) -> Result<(), BeamError> {
        let n = self.modes();
        let mass = &self.matrices.mass;
        let st = &mut self.state;
        w.save_start(st);
        let solved = match self.integrator.alpha_parameters() {
            None => {
                // S = M_s + h/2 C + h^2/4 K; rhs = h M_s v + h^2/2 (F - K q).
                let (a, b) = (0.5 * h, 0.25 * h * h);
                for j in 0..2 * n {
                    for i in 0..2 * n {
                        w.s[(i, j)] = a * w.c[(i, j)] + b * w.k[(i, j)];
                    }
                }
                w.rhs.copy_from(&w.f);
                w.rhs.gemv(-1.0, &w.k, &st.q, 1.0);
                w.rhs.scale_mut(0.5 * h * h);
                add_block_mass(&mut w.s, &mut w.rhs, mass, 1.0, h, &st.v, n);
                solve_in_place(&mut w.s, &mut w.rhs).map(|()| {
                    st.q += &w.rhs;
                    st.v.axpy(2.0 / h, &w.rhs, -1.0);
                })
            }
            Some(AlphaParameters { alpha_m: am, alpha_f: af, gamma, beta }) => {
                let (cc, ck) = ((1.0 - af) * gamma * h, (1.0 - af) * beta * h * h);
                for j in 0..2 * n {
                    for i in 0..2 * n {
                        w.s[(i, j)] = cc * w.c[(i, j)] + ck * w.k[(i, j)];
                    }
                }
                // rhs = F - am M a - C [v + (1-af) h (1-gamma) a] - K [q + (1-af)(h v + h^2 (1/2-beta) a)]
                let a_n = &w.alg_a;
                w.tmp.copy_from(&st.v);
                w.tmp.axpy((1.0 - af) * h * (1.0 - gamma), a_n, 1.0);
                w.rhs.copy_from(&w.f);
                w.rhs.gemv(-1.0, &w.c, &w.tmp, 1.0);
                w.tmp.copy_from(&st.q);
                w.tmp.axpy((1.0 - af) * h, &st.v, 1.0);
                w.tmp.axpy((1.0 - af) * h * h * (0.5 - beta), a_n, 1.0);
                w.rhs.gemv(-1.0, &w.k, &w.tmp, 1.0);
                add_block_mass(&mut w.s, &mut w.rhs, mass, 1.0 - am, -am, &w.a0, n);
                solve_in_place(&mut w.s, &mut w.rhs).map(|()| {
                    // Newmark updates with a_{n+1} = rhs.
                    let (a0, a1) = (&w.a0, &w.rhs);
                    st.q.axpy(h, &st.v, 1.0);
                    st.q.axpy(h * h * (0.5 - beta), a0, 1.0);
                    st.q.axpy(h * h * beta, a1, 1.0);
                    st.v.axpy(h * (1.0 - gamma), a0, 1.0);
                    st.v.axpy(h * gamma, a1, 1.0);
                    w.alg_a.copy_from(a1);
                })
            }
        };
        let result = solved
            .and_then(|()| within_state_limit(st.time, st.q.iter().chain(st.v.iter()).chain(w.alg_a.iter())));
        match result {
            Ok(()) => st.time += h,
            Err(_) => w.restore_start(st),
        }
        result
    }
}

/// `s += sm diag(M, M)`, `rhs += sr diag(M, M) x`.
fn add_block_mass(
    s: &mut DMatrix<f64>,
    rhs: &mut DVector<f64>,
    m: &DMatrix<f64>,
    sm: f64,
    sr: f64,
    x: &DVector<f64>,
    n: usize,
) {
    for j in 0..n {
        for i in 0..n {
            let v = m[(i, j)];
            s[(i, j)] += sm * v;
            s[(n + i, n + j)] += sm * v;
            rhs[i] += sr * v * x[j];
            rhs[n + i] += sr * v * x[n + j];
        }
    }
}
