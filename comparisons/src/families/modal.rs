//! The modal beam of `flexhub-beam` as a family ([`ModalBeam`]), and its
//! start in one of its own modes ([`ModeStart`]) shared with the hooked beam.

use super::family::{fmt_dt, Description, Family, Measured, Mode, ModeQuery, ModesAt, SpinCase, Stepper};
use super::fit::fit_one_step;
use super::{FamilyError, FamilyResult};
use flexhub_beam::{
    spinup_in_basis, BaseMotion, Basis, FlexBeam, FlexBeamBuilder, Integrator, Model, Plane, Scene, SpinUpRow,
};
use nalgebra::DVector;

/// Formats an integrator.
#[must_use]
pub fn fmt_integrator(i: Integrator) -> String {
    match i {
        Integrator::ImplicitMidpoint => "midpoint".into(),
        Integrator::GeneralizedAlpha { rho_inf } => format!("gen-alpha({rho_inf})"),
        _ => "other".into(),
    }
}

/// The modal beam of `flexhub-beam`: model, basis, modes, integrator, step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModalBeam {
    /// Linear or Stiffened.
    pub model: Model,
    /// Assumed-mode basis (a rotating basis' `design_eta` is nondimensional).
    pub basis: Basis,
    /// Assumed modes per plane.
    pub n: usize,
    /// Time integrator.
    pub integrator: Integrator,
    /// Time step \[s\].
    pub dt: f64,
}

impl ModalBeam {
    /// The nondimensional beam (`l = rhoA = EI = 1`) of this setting with
    /// hub radius `alpha` and tip mass `mu`, not yet built.
    pub fn nondimensional_builder(&self, alpha: f64, mu: f64) -> FlexBeamBuilder {
        FlexBeamBuilder::new(1.0, 1.0, 1.0)
            .hub_radius(alpha)
            .tip_mass(mu)
            .modes(self.n)
            .basis(self.basis)
            .model(self.model)
    }

    /// Static basis, implicit midpoint, `dt` = 1 ms.
    #[must_use]
    pub fn new(model: Model, n: usize) -> Self {
        Self { model, basis: Basis::Static, n, integrator: Integrator::ImplicitMidpoint, dt: 1e-3 }
    }
    /// With basis `basis`.
    #[must_use]
    pub fn basis(self, basis: Basis) -> Self {
        Self { basis, ..self }
    }
    /// With step `dt` \[s\].
    #[must_use]
    pub fn dt(self, dt: f64) -> Self {
        Self { dt, ..self }
    }
    /// With integrator `integrator`.
    #[must_use]
    pub fn integrator(self, integrator: Integrator) -> Self {
        Self { integrator, ..self }
    }

    fn model_name(&self) -> &'static str {
        match self.model {
            Model::Linear => "Linear",
            Model::Stiffened => "Stiffened",
            Model::SecondOrder => "SecondOrder",
        }
    }

    fn basis_name(&self) -> String {
        match self.basis {
            Basis::Static => "static".into(),
            Basis::Rotating { design_eta } => format!("rotating(eta_d={design_eta})"),
            Basis::Enriched => "enriched".into(),
            _ => "other".into(),
        }
    }

    /// The physical beam of `case`.
    pub(crate) fn build(&self, case: &SpinCase) -> FamilyResult<FlexBeam> {
        let b = &case.beam;
        Ok(FlexBeamBuilder::new(b.length, b.rho_a, b.ei)
            .ei_out(b.ei_out)
            .tip_mass(b.tip_mass)
            .hub_radius(b.hub_radius)
            .modes(self.n)
            .basis(self.basis)
            .model(self.model)
            .integrator(self.integrator)
            // The report measures the Linear model's divergence on purpose.
            .allow_divergence(true)
            .build()?)
    }

    /// Names of the model and basis, for labels.
    pub(crate) fn names(&self) -> (&'static str, String) {
        (self.model_name(), self.basis_name())
    }

    /// The beam of `case` started in its own mode `mode` (`q_0 = x_k`,
    /// `v_0 = 0`, `x_k` the `k`-th eigenvector of the plane block at
    /// `case.omega`), with the projection and run length of
    /// [`Family::free_vibration`].
    pub(crate) fn mode_start(
        &self,
        case: &SpinCase,
        mode: usize,
        max_steps: usize,
    ) -> FamilyResult<ModeStart> {
        let mut beam = self.build(case)?;
        let n = self.n;
        if mode == 0 || mode > n {
            return Err(FamilyError::NoSuchMode { mode });
        }
        let motion = BaseMotion::spin_z(case.omega, 0.0);
        let (s, x) = beam.plane_modes(case.plane, &motion)?;
        let k = mode - 1;
        let w = s[k].abs().sqrt();
        let scale = if w > 0.0 { w } else { 1.0 };
        let off = if case.plane == Plane::InPlane { 0 } else { n };
        let xk: DVector<f64> = x.column(k).into_owned();
        // Projection weights: p = x_k^T M q (x_k is mass-normalised).
        let weights = &beam.matrices().mass * &xk;
        let mut q = DVector::zeros(2 * n);
        q.rows_mut(off, n).copy_from(&xk);
        beam.set_state(0.0, q, DVector::zeros(2 * n), &motion)?;
        let wanted = if w > 0.0 { (1.0 / (w * self.dt)).ceil() as usize } else { max_steps };
        let steps = wanted.clamp(MIN_STEPS.min(max_steps), max_steps);
        Ok(ModeStart {
            beam,
            motion,
            steps,
            weights,
            off,
            scale,
            skip_transient: self.integrator != Integrator::ImplicitMidpoint,
        })
    }
}

/// A modal beam started in one of its modes: what [`ModalBeam::mode_start`]
/// hands to a free-vibration driver.
pub(crate) struct ModeStart {
    /// The beam, in its mode.
    pub beam: FlexBeam,
    /// The constant spin.
    pub motion: BaseMotion,
    /// Steps to run (about one radian of phase, clamped).
    pub steps: usize,
    /// Projection weights `M x_k` of the plane block.
    pub weights: DVector<f64>,
    /// Offset of the plane block in `q`.
    pub off: usize,
    /// `|omega_k|` of the model (rate scale of the samples), or 1.
    pub scale: f64,
    /// The integrator has a spurious root whose transient is skipped.
    pub skip_transient: bool,
}

impl ModeStart {
    /// The sample `(p, p' / w)` of the current state of `beam`.
    pub fn sample(&self, beam: &FlexBeam) -> [f64; 2] {
        let n = self.weights.len();
        let st = beam.state();
        let p = self.weights.dot(&st.q.rows(self.off, n));
        let pd = self.weights.dot(&st.v.rows(self.off, n));
        [p, pd / self.scale]
    }

    /// Frequency and growth rate of the recorded samples `xs` at step `h`.
    ///
    /// # Errors
    /// When the one-step map is not identifiable.
    pub fn fit(&self, xs: &[[f64; 2]], h: f64) -> FamilyResult<Measured> {
        // Generalized-alpha's spurious root decays like rho^j: skip its transient.
        let skip = if self.skip_transient { (xs.len() / 10).min(40) } else { 0 };
        let (omega, sigma) = fit_one_step(&xs[skip..], h).ok_or(FamilyError::NotIdentifiable)?;
        Ok(Measured { omega, sigma, steps: xs.len() - 1 })
    }
}

impl Family for ModalBeam {
    fn describe(&self) -> Description {
        let (model, basis, n) = (self.model_name(), self.basis_name(), self.n);
        Description {
            family: "modal beam",
            label: format!("{model} {basis} n={n}"),
            knobs: format!(
                "model={};basis={basis};n={n};integrator={};dt={}",
                model.to_lowercase(),
                fmt_integrator(self.integrator),
                fmt_dt(self.dt)
            ),
            dt: self.dt,
        }
    }

    /// Eigen-analysis of the discrete (in space) model, `K_eff x = s M x`
    /// (`flexhub_beam::modal_eigen` with the beam built once per query).
    fn modes_at(&self, query: &ModeQuery) -> FamilyResult<ModesAt<'_>> {
        let beam = self.nondimensional_builder(query.alpha, query.mu).build()?;
        let (plane, modes) = (query.plane, query.modes);
        Ok(Box::new(move |eta| {
            let s = beam.plane_eigenvalues(plane, &BaseMotion::spin_z(eta, 0.0))?;
            Ok(s.iter()
                .take(modes)
                .map(|&s| {
                    if s >= 0.0 {
                        Mode { omega: s.sqrt(), sigma: 0.0 }
                    } else {
                        Mode { omega: 0.0, sigma: (-s).sqrt() }
                    }
                })
                .collect())
        }))
    }

    /// `flexhub_beam::spinup_in_basis` (static or enriched basis, implicit midpoint only).
    fn spinup(&self, scene: &Scene) -> FamilyResult<Vec<SpinUpRow>> {
        let spin_agnostic = matches!(self.basis, Basis::Static | Basis::Enriched);
        if !spin_agnostic || self.integrator != Integrator::ImplicitMidpoint {
            return Err(FamilyError::Unsupported(
                "the spin-up driver uses a spin-agnostic basis (static, enriched) and the implicit midpoint rule",
            ));
        }
        Ok(spinup_in_basis(scene, self.model, self.basis, self.dt, scene.spinup.t_end, self.n)?)
    }

    /// Starts in the discrete model's mode `mode` (`q_0 = x_k`, `v_0 = 0`,
    /// `x_k` the `k`-th eigenvector of the plane block at `case.omega`),
    /// steps, and fits the one-step map of the modal coordinate
    /// ([`fit_one_step`]). The run covers about one radian of the mode's
    /// phase (at least [`MIN_STEPS`] steps, at most `max_steps`) and stops
    /// early once the amplitude has grown `1e8`-fold.
    fn free_vibration(&self, case: &SpinCase, mode: usize, max_steps: usize) -> FamilyResult<Measured> {
        let mut start = self.mode_start(case, mode, max_steps)?;
        let h = self.dt;
        let mut xs = Vec::with_capacity(start.steps + 1);
        xs.push(start.sample(&start.beam));
        for _ in 0..start.steps {
            start.beam.step(h, &start.motion)?;
            let z = start.sample(&start.beam);
            xs.push(z);
            if z[0].hypot(z[1]) > 1e8 {
                break;
            }
        }
        start.fit(&xs, h)
    }

    fn stepper(&self, case: &SpinCase) -> FamilyResult<Stepper<'_>> {
        let mut beam = self.build(case)?;
        let n = self.n;
        let motion = BaseMotion::spin_z(case.omega, 0.0);
        let q = DVector::from_fn(2 * n, |i, _| 1e-3 / (1.0 + i as f64));
        beam.set_state(0.0, q, DVector::zeros(2 * n), &motion)?;
        let h = self.dt;
        Ok(Box::new(move || Ok(beam.step(h, &motion)?)))
    }
}

/// Fewest steps of a free-vibration run.
pub const MIN_STEPS: usize = 200;
