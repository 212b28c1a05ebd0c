//! The beam object and the assembly of the equations of motion from the
//! precomputed matrices (its builder: `builder.rs`).

use crate::basis::{Basis, ModalBasis, ShapeFunctions};
use crate::builder::{BeamParameters, Model};
use crate::damping::ModalDamping;
use crate::integrate::{Integrator, Workspace};
use crate::matrices::BeamMatrices;
use crate::motion::{BaseMotion, Coefficients};
use crate::BeamError;
use flexhub_check::ParamError;
use nalgebra::{DMatrix, DVector};

/// Deflection state: generalised coordinates of both planes,
/// `q = [q_y; q_z]` (2n) \[m\], their rates \[m/s\] and accelerations \[m/s^2\].
#[derive(Debug, Clone, PartialEq)]
pub struct BeamState {
    /// Time \[s\].
    pub time: f64,
    /// Modal coordinates `[q_y; q_z]`, 2n \[m\].
    pub q: DVector<f64>,
    /// Modal rates, 2n \[m/s\].
    pub v: DVector<f64>,
    /// Modal accelerations from the equations of motion at `time`, 2n \[m/s^2\].
    pub a: DVector<f64>,
}

/// Force and torque of the beam on its base at the clamp's base frame
/// origin, base-frame components.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Reaction {
    /// Force on the base \[N\].
    pub force: nalgebra::Vector3<f64>,
    /// Torque on the base about the base frame's origin \[N m\].
    pub torque: nalgebra::Vector3<f64>,
}

/// A flexible cantilever on a moving base (see the crate docs).
#[derive(Debug, Clone)]
pub struct FlexBeam {
    pub(crate) params: BeamParameters,
    pub(crate) basis: Basis,
    pub(crate) matrices: BeamMatrices,
    pub(crate) model: Model,
    pub(crate) integrator: Integrator,
    pub(crate) state: BeamState,
    /// `M^{-1}`, n x n \[1/kg\].
    pub(crate) mass_inverse: DMatrix<f64>,
    pub(crate) work: Workspace,
    pub(crate) reaction: Reaction,
    /// Time and reaction saved with the state by `backup_state`.
    backup_time_reaction: (f64, Reaction),
    /// `alpha`, `mu` the basis' shapes were computed for (to rebuild them, [`FlexBeam::shape_functions`]).
    pub(crate) shape_ratios: (f64, f64),
    /// Whether a Linear beam may step under a diverging motion.
    pub(crate) allow_divergence: bool,
    /// Eigenvalues of `K_y x = lambda M x`, ascending, n \[1/s^2\].
    pub(crate) bending_eigenvalues: Vec<f64>,
    /// `ei_out / ei`: the out-of-plane eigenvalues are this times `bending_eigenvalues` \[-\].
    pub(crate) ei_ratio: f64,
    /// Modal damping (`crate::damping`; zero by default).
    pub(crate) damping: ModalDamping,
    /// Tables and rates of [`Model::SecondOrder`] (built for it).
    pub(crate) second: Option<Box<crate::second_step::SecondOrder>>,
    /// The section table of a beam built from one ([`crate::SectionBuilder`]).
    pub(crate) section: Option<Box<crate::section::SectionData>>,
}

impl FlexBeam {
    /// A beam from parameters and an existing basis (whose `alpha`, `mu`
    /// need not match: any basis is admissible; it is only optimal for its own).
    ///
    /// # Errors
    /// [`BeamError::InvalidParameter`] for a bad parameter
    /// ([`BeamParameters::validate`]) or `rho_inf`; [`BeamError::Singular`]
    /// if the matrices overflow `f64` (absurd magnitudes) or the modal mass
    /// is not positive definite.
    pub fn from_basis(
        params: BeamParameters,
        modal: &ModalBasis,
        model: Model,
        integrator: Integrator,
    ) -> Result<Self, BeamError> {
        let p = params;
        p.validate()?;
        let matrices =
            BeamMatrices::new(&modal.integrals, p.length, p.rho_a, p.ei, p.ei_out, p.tip_mass, p.hub_radius);
        let mut beam =
            Self::from_matrices(params, modal.basis, (modal.alpha, modal.mu), matrices, integrator)?;
        beam.model = model;
        if model == Model::SecondOrder {
            beam.build_second_order(None)?;
        }
        Ok(beam)
    }

    /// A [`Model::Stiffened`] beam from its matrices on the shapes of
    /// `basis` for the ratios `shape_ratios = (alpha, mu)`.
    pub(crate) fn from_matrices(
        params: BeamParameters,
        basis: Basis,
        shape_ratios: (f64, f64),
        matrices: BeamMatrices,
        integrator: Integrator,
    ) -> Result<Self, BeamError> {
        let p = params;
        integrator.validate()?;
        if !matrices.is_finite() {
            return Err(BeamError::Singular {
                what: "beam matrices overflow f64 (parameters of absurd magnitude)",
            });
        }
        let (bending_eigenvalues, natural_modes) =
            crate::linalg::sym_generalized(&matrices.stiffness_y, &matrices.mass)?;
        let n = matrices.modes();
        let mass_inverse = matrices
            .mass
            .clone()
            .cholesky()
            .ok_or(BeamError::Singular { what: "modal mass matrix" })?
            .inverse();
        let state = BeamState {
            time: 0.0,
            q: DVector::zeros(2 * n),
            v: DVector::zeros(2 * n),
            a: DVector::zeros(2 * n),
        };
        Ok(Self {
            second: None,
            section: None,
            params,
            basis,
            matrices,
            model: Model::Stiffened,
            integrator,
            state,
            mass_inverse,
            work: Workspace::new(n),
            reaction: Reaction::default(),
            backup_time_reaction: (0.0, Reaction::default()),
            shape_ratios,
            allow_divergence: false,
            bending_eigenvalues,
            ei_ratio: p.ei_out / p.ei,
            damping: ModalDamping::none(natural_modes),
        })
    }

    /// Whether a [`Model::Linear`] beam may step under a diverging motion.
    #[must_use]
    pub fn allows_divergence(&self) -> bool {
        self.allow_divergence
    }
    /// Lets (`true`) or forbids (`false`, the default) a [`Model::Linear`]
    /// beam to step under a base motion that makes it diverge.
    ///
    /// Forbidden steps return [`BeamError::LinearDivergence`] and leave
    /// the state untouched. The test, on the motion held over the step:
    /// the symmetric rotating-frame stiffness `K_eff` has a negative
    /// eigenvalue and either there is no gyroscopic term (`omega_x = 0`)
    /// or the number of negative eigenvalues is odd (Kelvin-Tait-Chetaev:
    /// gyroscopic forces cannot stabilise an odd degree of instability).
    /// An even count with `omega_x != 0` may be gyroscopically stable and
    /// is let through.
    pub fn set_allow_divergence(&mut self, allow: bool) {
        self.allow_divergence = allow;
    }

    /// Checks a base motion held over a step as [`FlexBeam::step`] does
    /// for a [`Model::Linear`] beam (see [`FlexBeam::set_allow_divergence`]),
    /// without stepping: for drivers that advance the modes themselves
    /// (the rapier hook's coupled step of a free hub).
    ///
    /// # Errors
    /// [`BeamError::LinearDivergence`] if a Linear beam that does not
    /// allow divergence would diverge under `motion`;
    /// [`BeamError::InvalidParameter`] for a non-finite `motion`.
    pub fn check_linear_divergence(&self, motion: &BaseMotion) -> Result<(), BeamError> {
        motion.validate()?;
        match self.linear_divergence(&motion.coefficients()) {
            Some(eigenvalue) => Err(BeamError::LinearDivergence { eigenvalue, time: self.state.time }),
            None => Ok(()),
        }
    }

    /// The most negative eigenvalue of the symmetric rotating-frame
    /// stiffness \[1/s^2\] when a Linear step under `c` must be refused
    /// (see [`FlexBeam::set_allow_divergence`]), else `None`.
    ///
    /// `K_y = (EI / EI_out) K_z` share their `M`-orthonormal eigenvectors,
    /// so the symmetric part of `K_eff` splits into one 2x2 block per mode:
    /// `[lambda_i - c_yy, b; b, r lambda_i - c_zz]`, `b = omega_y omega_z`
    /// (for a section table whose planes are not proportional, the coupled
    /// `2n` problem, [`crate::section`]).
    pub(crate) fn linear_divergence(&self, c: &Coefficients) -> Option<f64> {
        if self.model != Model::Linear || self.allow_divergence {
            return None;
        }
        let b = -0.5 * (c.couple_yz + c.couple_zy);
        let (mut negatives, mut lowest) = (0usize, f64::INFINITY);
        let mut count = |e: f64| {
            if e < 0.0 {
                negatives += 1;
                lowest = lowest.min(e);
            }
        };
        if let Some(planes) = self.general_planes() {
            planes.linear_stiffness_eigenvalues(c, b).into_iter().for_each(&mut count);
        } else {
            for &ly in &self.bending_eigenvalues {
                let (p, r) = (ly - c.soft_yy, self.ei_ratio * ly - c.soft_zz);
                let (mid, half) = (0.5 * (p + r), (0.5 * (p - r)).hypot(b));
                count(mid - half);
                count(mid + half);
            }
        }
        (negatives > 0 && (c.gyro == 0.0 || negatives % 2 == 1)).then_some(lowest)
    }

    /// Physical parameters.
    #[must_use]
    pub fn parameters(&self) -> &BeamParameters {
        &self.params
    }
    /// The basis the beam was built with.
    #[must_use]
    pub fn basis(&self) -> Basis {
        self.basis
    }
    /// The precomputed matrices.
    #[must_use]
    pub fn matrices(&self) -> &BeamMatrices {
        &self.matrices
    }
    /// Number of modes per plane.
    #[must_use]
    pub fn modes(&self) -> usize {
        self.matrices.modes()
    }
    /// Current model.
    #[must_use]
    pub fn model(&self) -> Model {
        self.model
    }
    /// Switches the model (no matrix is rebuilt; a switch to
    /// [`Model::SecondOrder`] builds its tables at the next step).
    pub fn set_model(&mut self, model: Model) {
        self.model = model;
        self.invalidate_rates();
    }

    /// Forgets the second-order foreshortening rates (rebuilt from the
    /// state at the next step).
    pub(crate) fn invalidate_rates(&mut self) {
        if let Some(s) = self.second.as_mut() {
            s.sigma_valid = false;
        }
    }
    /// Current integrator.
    #[must_use]
    pub fn integrator(&self) -> Integrator {
        self.integrator
    }
    /// Switches the integrator.
    ///
    /// # Errors
    /// [`BeamError::InvalidParameter`] for a bad `rho_inf`.
    pub fn set_integrator(&mut self, integrator: Integrator) -> Result<(), BeamError> {
        integrator.validate()?;
        self.integrator = integrator;
        Ok(())
    }
    /// The deflection state.
    #[must_use]
    pub fn state(&self) -> &BeamState {
        &self.state
    }
    /// Replaces the deflection state (e.g. an initial condition); `a` is
    /// recomputed from the equations of motion under `motion`.
    ///
    /// # Errors
    /// [`BeamError::InvalidCount`] if the vectors are not `2n` long,
    /// [`BeamError::InvalidParameter`] if an entry, `time` or a component
    /// of `motion` is not finite, or if the state is so large that the
    /// accelerations overflow (`q`). On error the state is unchanged.
    pub fn set_state(
        &mut self,
        time: f64,
        q: DVector<f64>,
        v: DVector<f64>,
        motion: &BaseMotion,
    ) -> Result<(), BeamError> {
        self.check_state(time, &q, &v, motion)?;
        self.backup_state();
        self.invalidate_rates();
        self.state.time = time;
        self.state.q = q;
        self.state.v = v;
        self.install(motion)
    }

    /// [`FlexBeam::set_state`] copying from borrowed vectors into the
    /// beam's own storage (no allocation: for per-step use).
    ///
    /// # Errors
    /// As [`FlexBeam::set_state`].
    pub fn set_state_from(
        &mut self,
        time: f64,
        q: &DVector<f64>,
        v: &DVector<f64>,
        motion: &BaseMotion,
    ) -> Result<(), BeamError> {
        self.check_state(time, q, v, motion)?;
        self.backup_state();
        self.invalidate_rates();
        self.state.time = time;
        self.state.q.copy_from(q);
        self.state.v.copy_from(v);
        self.install(motion)
    }

    /// Copies the state and reaction into the workspace's start-of-step
    /// buffers (no allocation), for [`FlexBeam::install`] to roll back.
    fn backup_state(&mut self) {
        self.work.save_start(&self.state);
        self.backup_time_reaction = (self.state.time, self.reaction);
    }

    /// Recomputes the accelerations and reaction of a newly set state; if
    /// they overflow, restores the state saved by
    /// [`FlexBeam::backup_state`] and refuses.
    fn install(&mut self, motion: &BaseMotion) -> Result<(), BeamError> {
        self.refresh_acceleration(motion);
        if !self.outputs_finite() {
            let value = self.state.q.amax().max(self.state.v.amax());
            self.work.restore_start(&mut self.state);
            (self.state.time, self.reaction) = self.backup_time_reaction;
            return Err(ParamError::rule(
                "q",
                value,
                "state of absurd magnitude: the accelerations or reaction overflow f64",
            )
            .into());
        }
        self.work.alg_a.copy_from(&self.state.a);
        Ok(())
    }

    fn check_state(
        &self,
        time: f64,
        q: &DVector<f64>,
        v: &DVector<f64>,
        motion: &BaseMotion,
    ) -> Result<(), BeamError> {
        let n2 = 2 * self.modes();
        for (name, x) in [("q", q), ("v", v)] {
            if x.len() != n2 {
                return Err(BeamError::InvalidCount {
                    name,
                    value: x.len(),
                    reason: "must have 2 n entries",
                });
            }
            flexhub_check::all_finite(name, x.iter())?;
        }
        flexhub_check::finite("time", time)?;
        if let (Model::SecondOrder, Some(so)) = (self.model, self.second.as_deref()) {
            so.tables.check_slopes(q.as_slice())?;
        }
        motion.validate()
    }

    /// Assembles `K_eff` (2n x 2n) \[N/m\], the gyroscopic matrix `C`
    /// (2n x 2n) \[N s/m\] and the load `F` (2n) \[N\] for one base motion.
    ///
    /// ```text
    /// K_eff = | K_y + s G - c_yy M      -c_yz M       |     C = 2 omega_x | 0  -M | + | D_y  0  |
    ///         |  -c_zy M            K_z + s G - c_zz M |                   | M   0 |   |  0  D_z |
    /// s G   = (omega_y^2 + omega_z^2) G_W + (g_x - a_Ox) G_A     (Stiffened only)
    /// F_y   = (g_y - a_Oy) p0 - (dot omega_z + omega_x omega_y) p1
    /// F_z   = (g_z - a_Oz) p0 + (dot omega_y - omega_x omega_z) p1
    /// ```
    /// (`D_y`, `D_z` the modal damping, [`crate::damping`]) with `c_yy = omega_x^2 + omega_z^2`, `c_zz = omega_x^2 + omega_y^2`,
    /// `c_yz = dot omega_x - omega_y omega_z`, `c_zy = -(dot omega_x + omega_y omega_z)`.
    #[allow(non_snake_case)]
    pub(crate) fn assemble(
        &self,
        c: &Coefficients,
        K: &mut DMatrix<f64>,
        C: &mut DMatrix<f64>,
        F: &mut DVector<f64>,
    ) {
        let m = &self.matrices;
        let n = m.modes();
        let stiff = self.model != Model::Linear;
        // Column-major slices (same arithmetic as element indexing, without
        // the bounds checks): entry (i, j) of an n x n block is `[i + j n]`,
        // of the 2n x 2n matrices `[i + j 2n]`.
        let (mass, ky, kz) = (m.mass.as_slice(), m.stiffness_y.as_slice(), m.stiffness_z.as_slice());
        let (gw, ga) = (m.geometric_spin.as_slice(), m.geometric_axial.as_slice());
        let [dy, dz] = &self.damping.matrices;
        let (dy, dz) = (dy.as_slice(), dz.as_slice());
        let (k, cm) = (K.as_mut_slice(), C.as_mut_slice());
        let n2 = 2 * n;
        for j in 0..n {
            let (top, bottom) = (j * n2, (n + j) * n2);
            for i in 0..n {
                let e = i + j * n;
                let mass = mass[e];
                let mut geo = 0.0;
                if stiff {
                    geo = c.spin_tension * gw[e] + c.axial_force * ga[e];
                }
                k[top + i] = ky[e] + geo - c.soft_yy * mass;
                k[bottom + n + i] = kz[e] + geo - c.soft_zz * mass;
                k[bottom + i] = -c.couple_yz * mass;
                k[top + n + i] = -c.couple_zy * mass;
                cm[top + i] = dy[e];
                cm[bottom + n + i] = dz[e];
                cm[bottom + i] = -c.gyro * mass;
                cm[top + n + i] = c.gyro * mass;
            }
            F[j] = c.uniform_y * m.load_uniform[j] + c.moment_y * m.load_moment[j];
            F[n + j] = c.uniform_z * m.load_uniform[j] + c.moment_z * m.load_moment[j];
        }
    }

    /// `y <- M_s^{-1} x` for the block-diagonal `M_s = diag(M, M)`.
    pub(crate) fn apply_mass_inverse(&self, x: &DVector<f64>, y: &mut DVector<f64>) {
        let n = self.modes();
        mass_inverse_blocks(&self.mass_inverse, x.as_slice(), |i, sy, sz| {
            y[i] = sy;
            y[n + i] = sz;
        });
    }

    /// Recomputes `state.a = M^{-1} (F - C v - K q)` and the reaction under
    /// `motion` (Linear and Stiffened: without forming `K` and `C`, the same
    /// bits, `refresh.rs`).
    pub(crate) fn refresh_acceleration(&mut self, motion: &BaseMotion) {
        let c = motion.coefficients();
        let mut w = std::mem::take(&mut self.work);
        if self.model == Model::SecondOrder {
            self.assemble(&c, &mut w.k, &mut w.c, &mut w.f);
            self.residual_acceleration(&mut w, motion);
        } else {
            self.load_residual(&c, w.rhs.as_mut_slice());
            let mut a = std::mem::replace(&mut self.state.a, DVector::zeros(0));
            self.apply_mass_inverse(&w.rhs, &mut a);
            self.state.a = a;
        }
        self.work = w;
        self.reaction = self.compute_reaction(motion);
    }

    /// `state.a = M^{-1}(F - C v - K q)` with `w.k, w.c, w.f` already
    /// assembled for `motion` (for [`Model::SecondOrder`] its continuous
    /// equations, [`crate::second_step`]).
    pub(crate) fn residual_acceleration(&mut self, w: &mut Workspace, motion: &BaseMotion) {
        if self.model == Model::SecondOrder {
            self.second_order_acceleration(w, motion);
            return;
        }
        w.rhs.copy_from(&w.f);
        w.rhs.gemv(-1.0, &w.c, &self.state.v, 1.0);
        w.rhs.gemv(-1.0, &w.k, &self.state.q, 1.0);
        let mut a = std::mem::replace(&mut self.state.a, DVector::zeros(0));
        self.apply_mass_inverse(&w.rhs, &mut a);
        self.state.a = a;
    }

    /// Tip deflection `(axial, in-plane, out-of-plane)` in the base frame \[m\]:
    /// `axial = -1/2 int (v'^2 + w'^2) dx` (foreshortening, negative = inward;
    /// for [`Model::SecondOrder`] the exact `-int (1 - sqrt(1 - v'^2 - w'^2)) dx`
    /// of its kinematics, plus the stretch `u_e(l)` if extensible),
    /// `in-plane = v(l)` (`+y`, the direction of rotation for a spin about `+z`),
    /// `out-of-plane = w(l)` (`+z`).
    #[must_use]
    pub fn tip_deflection(&self) -> [f64; 3] {
        let n = self.modes();
        let m = &self.matrices;
        let q = &self.state.q;
        // Quadratic forms by hand: no temporary matrices (no allocation).
        let mut quad = 0.0;
        for j in 0..n {
            for i in 0..n {
                let f = m.foreshortening[(i, j)];
                quad += f * (q[i] * q[j] + q[n + i] * q[n + j]);
            }
        }
        // SecondOrder's exact foreshortening beyond the quadratic and, if
        // extensible, its tip stretch u_e(l) = a_1 (`crate::axial`).
        let (stretch, beyond) = match (&self.second, self.model) {
            (Some(so), Model::SecondOrder) => {
                (so.axial.first().copied(), so.tables.tip_remainder(q.as_slice()))
            }
            _ => (None, 0.0),
        };
        let axial = -0.5 * quad - beyond;
        [stretch.map_or(axial, |a| axial + a), m.tip.dot(&q.rows(0, n)), m.tip.dot(&q.rows(n, n))]
    }

    /// The rotating-frame energy (Jacobi integral) under a constant base
    /// motion: `H = 1/2 v^T M v + 1/2 q^T K_sym q - F^T q` \[J\]. Conserved
    /// by the exact flow when `motion` is constant, `dot omega_x = 0` and
    /// the beam is undamped ([`crate::damping`]; with damping it decays).
    /// For [`Model::SecondOrder`] plus its second-order potential and the
    /// axial kinetic energy of the foreshortening rates the step carries
    /// (the energy its step conserves, [`crate::second_step`]).
    #[must_use]
    pub fn jacobi_energy(&self, motion: &BaseMotion) -> f64 {
        let n2 = 2 * self.modes();
        let (mut k, mut c, mut f) = (DMatrix::zeros(n2, n2), DMatrix::zeros(n2, n2), DVector::zeros(n2));
        self.assemble(&motion.coefficients(), &mut k, &mut c, &mut f);
        let ks = (&k + k.transpose()) * 0.5;
        let s = &self.state;
        let n = self.modes();
        let kin = 0.5
            * ((s.v.rows(0, n).transpose() * &self.matrices.mass * s.v.rows(0, n))[0]
                + (s.v.rows(n, n).transpose() * &self.matrices.mass * s.v.rows(n, n))[0]);
        let second = if self.model == Model::SecondOrder { self.second_order_energy(motion) } else { 0.0 };
        kin + 0.5 * (s.q.transpose() * ks * &s.q)[0] - f.dot(&s.q) + second
    }

    /// Applies a generalised impulse `J` (2n, `[J_y; J_z]`) \[N s\] to the
    /// modal rates: `v <- v + diag(M, M)^{-1} J` (the velocity jump of a
    /// force `Q` acting over a short time, `J = int Q dt`). A point force
    /// `F` at arc length `x` gives `Q_yk = phi_k(x / l) F_y`,
    /// `Q_zk = phi_k(x / l) F_z` (the virtual work `F . delta r`,
    /// [`FlexBeam::shape_functions`]). The accelerations `state().a` are
    /// those of the next step (they are not recomputed here).
    ///
    /// # Errors
    /// [`BeamError::InvalidCount`] if `impulse` is not `2n` long,
    /// [`BeamError::InvalidParameter`] if an entry is not finite.
    pub fn apply_generalized_impulse(&mut self, impulse: &[f64]) -> Result<(), BeamError> {
        let n = self.modes();
        if impulse.len() != 2 * n {
            return Err(BeamError::InvalidCount {
                name: "impulse",
                value: impulse.len(),
                reason: "must have 2 n entries",
            });
        }
        flexhub_check::all_finite("impulse", impulse)?;
        self.invalidate_rates();
        let v = &mut self.state.v;
        mass_inverse_blocks(&self.mass_inverse, impulse, |i, dy, dz| {
            v[i] += dy;
            v[n + i] += dz;
        });
        Ok(())
    }

    /// The modal mass matrix' inverse `M^{-1}` (n x n, one plane's block;
    /// both planes share it) \[1/kg\].
    #[must_use]
    pub fn mass_inverse(&self) -> &DMatrix<f64> {
        &self.mass_inverse
    }

    /// The beam's shape functions `phi_k(xi)`, rebuilt from its basis
    /// (the same computation the basis used, so the values agree with
    /// the matrices; [`crate::basis`]). Costly (an eigen- or Ritz
    /// solve): call once, then evaluate.
    ///
    /// # Errors
    /// Errors of the basis construction.
    pub fn shape_functions(&self) -> Result<ShapeFunctions, BeamError> {
        Ok(ShapeFunctions::from_shapes(self.own_shapes()?))
    }

    /// Reaction of the beam on its base after the last step (or `set_state`).
    #[must_use]
    pub fn reaction(&self) -> Reaction {
        self.reaction
    }
}

/// `M^{-1} x_y` and `M^{-1} x_z` for `x = [x_y; x_z]` (2n), row by row:
/// `out(i, (M^{-1} x_y)_i, (M^{-1} x_z)_i)`. No allocation.
fn mass_inverse_blocks(mi: &DMatrix<f64>, x: &[f64], mut out: impl FnMut(usize, f64, f64)) {
    let n = mi.nrows();
    for i in 0..n {
        let (mut sy, mut sz) = (0.0, 0.0);
        for j in 0..n {
            sy += mi[(i, j)] * x[j];
            sz += mi[(i, j)] * x[n + j];
        }
        out(i, sy, sz);
    }
}
