//! Model families: the common face every model shows the report.
//!
//! A *family* is one way of modelling the spinning cantilever: the modal
//! beam (here), the MuJoCo and the rapier link chains ([`crate::chains`]);
//! the rapier-hooked beam ([`crate::hooked`]). One value of a type implementing [`Family`] is one
//! *setting* of that family's knobs (modes `n`, links `N`, step `dt`,
//! integrator, ...). The sections ask a setting three questions:
//!
//! * [`Family::frequencies`]: the nondimensional `omega_k` (and growth
//!   rates `sigma_k`) of the seed problem at constant spin, on an `eta`
//!   sweep (section a, section d's eigen column);
//! * [`Family::spinup`]: the Kane-Ryan-Banerjee spin-up of a scene
//!   (section b);
//! * [`Family::free_vibration`] and [`Family::stepper`]: a simulated free
//!   vibration at constant spin, and a bare step loop to time (sections c
//!   and d).
//!
//! A family that cannot answer a question returns `Err(reason)`; the
//! sections print the reason instead of a number. To add a family:
//! implement [`Family`] for its settings struct and add settings to the
//! lists in [`settings`] (one list per section).

use flexhub_beam::{
    spinup, BaseMotion, Basis, FlexBeam, FlexBeamBuilder, Integrator, Model, Plane, Scene, SceneBeam,
    SpinupRow,
};
use nalgebra::DVector;

/// One eigenvalue pair `sigma +- i omega` of a model at constant spin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Oscillation frequency `omega >= 0` (nondimensional or rad/s, as stated by the caller).
    pub omega: f64,
    /// Growth rate `sigma` (> 0: the mode grows), same units as `omega`.
    pub sigma: f64,
}

/// A physical beam spinning at a constant rate about an axis
/// perpendicular to it: the setting of the time-stepping measurements.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpinCase {
    /// Beam parameters (a scene's beam with its tip mass and hub radius set).
    pub beam: SceneBeam,
    /// Spin rate `Omega` \[rad/s\].
    pub omega: f64,
    /// Bending plane observed.
    pub plane: Plane,
}

impl SpinCase {
    /// The beam of `scene` with `alpha = R / l`, `mu = M / (rhoA l)` and
    /// the spin `Omega = eta / T`, `T = sqrt(rhoA l^4 / EI)` (MODEL.md).
    #[must_use]
    pub fn nondimensional(scene: &Scene, plane: Plane, eta: f64, alpha: f64, mu: f64) -> Self {
        let mut beam = scene.beam;
        beam.hub_radius = alpha * beam.length;
        beam.tip_mass = mu * beam.rho_a * beam.length;
        let t = (beam.rho_a * beam.length.powi(4) / beam.ei).sqrt();
        Self { beam, omega: eta / t, plane }
    }

    /// Time scale `T = sqrt(rhoA l^4 / EI)` \[s\]: physical `omega` = nondimensional / `T`.
    #[must_use]
    pub fn time_scale(&self) -> f64 {
        (self.beam.rho_a * self.beam.length.powi(4) / self.beam.ei).sqrt()
    }
}

/// A free vibration measured from a simulation.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Measured {
    /// Frequency of the simulated oscillation \[rad/s\].
    pub omega: f64,
    /// Growth rate of the simulated oscillation \[1/s\] (< 0: numerical damping).
    pub sigma: f64,
    /// Steps simulated.
    pub steps: usize,
}

/// One setting of a model family (see the module docs).
pub trait Family: Send + Sync {
    /// Family name, the same for every setting ("modal beam").
    fn family(&self) -> &'static str;
    /// Short label of this setting for legends and tables.
    fn label(&self) -> String;
    /// Knob values, `name=value` joined by `;` (one CSV column).
    fn knobs(&self) -> String;
    /// Time step of the time-stepping runs \[s\].
    fn dt(&self) -> f64;
    /// Nondimensional modes `1..=modes` of the seed problem (spin at
    /// `eta`, hub ratio `alpha`, tip-mass ratio `mu`, one `plane`), one
    /// entry per `eta` in `etas`, in order.
    fn frequencies(
        &self,
        plane: Plane,
        alpha: f64,
        mu: f64,
        etas: &[f64],
        modes: usize,
    ) -> Vec<Result<Vec<Mode>, String>>;
    /// The Kane-Ryan-Banerjee spin-up of `scene`: tip rows every 0.01 s
    /// to the scene's `t_end`.
    ///
    /// # Errors
    /// A reason, when the setting cannot run the scene.
    fn spinup(&self, scene: &Scene) -> Result<Vec<SpinupRow>, String>;
    /// Free vibration of mode `mode` (1-based) at the constant spin of
    /// `case`, simulated for at most `max_steps` steps.
    ///
    /// # Errors
    /// A reason, when the setting cannot be built or stepped.
    fn free_vibration(&self, case: &SpinCase, mode: usize, max_steps: usize) -> Result<Measured, String>;
    /// A ready-to-run step loop at the constant spin of `case` (set-up
    /// excluded from what is timed): each call advances one step of [`Family::dt`].
    ///
    /// # Errors
    /// A reason, when the setting cannot be built.
    fn stepper(&self, case: &SpinCase) -> Result<Box<dyn FnMut() -> Result<(), String> + '_>, String>;
}

/// Formats a time step: `1/60` for the game step, else `1e-3`-style.
#[must_use]
pub fn fmt_dt(dt: f64) -> String {
    if (dt * 60.0 - 1.0).abs() < 1e-12 {
        "1/60".into()
    } else {
        format!("{dt:e}")
    }
}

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
        }
    }

    fn basis_name(&self) -> String {
        match self.basis {
            Basis::Static => "static".into(),
            Basis::Rotating { design_eta } => format!("rotating(eta_d={design_eta})"),
            _ => "other".into(),
        }
    }

    /// The physical beam of `case`.
    pub(crate) fn build(&self, case: &SpinCase) -> Result<FlexBeam, String> {
        let b = &case.beam;
        FlexBeamBuilder::new(b.length, b.rho_a, b.ei)
            .ei_out(b.ei_out)
            .tip_mass(b.tip_mass)
            .hub_radius(b.hub_radius)
            .modes(self.n)
            .basis(self.basis)
            .model(self.model)
            .integrator(self.integrator)
            // The report measures the Linear model's divergence on purpose.
            .allow_divergence(true)
            .build()
            .map_err(|e| e.to_string())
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
    ) -> Result<ModeStart, String> {
        let mut beam = self.build(case)?;
        let n = self.n;
        if mode == 0 || mode > n {
            return Err(format!("mode {mode} needs n >= {mode}"));
        }
        let motion = BaseMotion::spin_z(case.omega, 0.0);
        let (s, x) = beam.plane_modes(case.plane, &motion).map_err(|e| e.to_string())?;
        let k = mode - 1;
        let w = s[k].abs().sqrt();
        let scale = if w > 0.0 { w } else { 1.0 };
        let off = if case.plane == Plane::InPlane { 0 } else { n };
        let xk: DVector<f64> = x.column(k).into_owned();
        // Projection weights: p = x_k^T M q (x_k is mass-normalised).
        let weights = &beam.matrices().mass * &xk;
        let mut q = DVector::zeros(2 * n);
        q.rows_mut(off, n).copy_from(&xk);
        beam.set_state(0.0, q, DVector::zeros(2 * n), &motion).map_err(|e| e.to_string())?;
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
    pub fn fit(&self, xs: &[[f64; 2]], h: f64) -> Result<Measured, String> {
        // Generalized-alpha's spurious root decays like rho^j: skip its transient.
        let skip = if self.skip_transient { (xs.len() / 10).min(40) } else { 0 };
        let (omega, sigma) = fit_one_step(&xs[skip..], h)
            .ok_or_else(|| "free vibration: one-step map not identifiable".to_string())?;
        Ok(Measured { omega, sigma, steps: xs.len() - 1 })
    }
}

impl Family for ModalBeam {
    fn family(&self) -> &'static str {
        "modal beam"
    }

    fn label(&self) -> String {
        format!("{} {} n={}", self.model_name(), self.basis_name(), self.n)
    }

    fn knobs(&self) -> String {
        format!(
            "model={};basis={};n={};integrator={};dt={}",
            self.model_name().to_lowercase(),
            self.basis_name(),
            self.n,
            fmt_integrator(self.integrator),
            fmt_dt(self.dt)
        )
    }

    fn dt(&self) -> f64 {
        self.dt
    }

    /// Eigen-analysis of the discrete (in space) model, `K_eff x = s M x`
    /// (`flexhub_beam::modal_eigen` with the beam built once per sweep).
    fn frequencies(
        &self,
        plane: Plane,
        alpha: f64,
        mu: f64,
        etas: &[f64],
        modes: usize,
    ) -> Vec<Result<Vec<Mode>, String>> {
        let beam = FlexBeamBuilder::new(1.0, 1.0, 1.0)
            .hub_radius(alpha)
            .tip_mass(mu)
            .modes(self.n)
            .basis(self.basis)
            .model(self.model)
            .build();
        let beam = match beam {
            Ok(b) => b,
            Err(e) => return etas.iter().map(|_| Err(e.to_string())).collect(),
        };
        etas.iter()
            .map(|&eta| {
                let s = beam
                    .plane_eigenvalues(plane, &BaseMotion::spin_z(eta, 0.0))
                    .map_err(|e| e.to_string())?;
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
            })
            .collect()
    }

    /// `flexhub_beam::spinup` (static basis, implicit midpoint only).
    fn spinup(&self, scene: &Scene) -> Result<Vec<SpinupRow>, String> {
        if self.basis != Basis::Static || self.integrator != Integrator::ImplicitMidpoint {
            return Err("the spin-up driver uses the static basis and the implicit midpoint rule".into());
        }
        spinup(scene, self.model, self.dt, scene.spinup.t_end, self.n).map_err(|e| e.to_string())
    }

    /// Starts in the discrete model's mode `mode` (`q_0 = x_k`, `v_0 = 0`,
    /// `x_k` the `k`-th eigenvector of the plane block at `case.omega`),
    /// steps, and fits the one-step map of the modal coordinate
    /// ([`fit_one_step`]). The run covers about one radian of the mode's
    /// phase (at least [`MIN_STEPS`] steps, at most `max_steps`) and stops
    /// early once the amplitude has grown `1e8`-fold.
    fn free_vibration(&self, case: &SpinCase, mode: usize, max_steps: usize) -> Result<Measured, String> {
        let mut start = self.mode_start(case, mode, max_steps)?;
        let h = self.dt;
        let mut xs = Vec::with_capacity(start.steps + 1);
        xs.push(start.sample(&start.beam));
        for _ in 0..start.steps {
            start.beam.step(h, &start.motion).map_err(|e| e.to_string())?;
            let z = start.sample(&start.beam);
            xs.push(z);
            if z[0].hypot(z[1]) > 1e8 {
                break;
            }
        }
        start.fit(&xs, h)
    }

    fn stepper(&self, case: &SpinCase) -> Result<Box<dyn FnMut() -> Result<(), String> + '_>, String> {
        let mut beam = self.build(case)?;
        let n = self.n;
        let motion = BaseMotion::spin_z(case.omega, 0.0);
        let q = DVector::from_fn(2 * n, |i, _| 1e-3 / (1.0 + i as f64));
        beam.set_state(0.0, q, DVector::zeros(2 * n), &motion).map_err(|e| e.to_string())?;
        let h = self.dt;
        Ok(Box::new(move || beam.step(h, &motion).map_err(|e| e.to_string())))
    }
}

/// Fewest steps of a free-vibration run.
pub const MIN_STEPS: usize = 200;

/// Frequency and growth rate of a sampled free vibration `x_j` (2-vectors
/// `(p, p'/w)` of one mode, step `h`).
///
/// The samples of one mode of a linear one-step scheme at constant
/// coefficients obey `x_{j+1} = A x_j` exactly (A is 2 x 2); `B = A - I`
/// is fitted by least squares, each pair weighted by `1/|x_j|^2` so that
/// a growing signal does not drown its start. The eigenvalues
/// `lambda = 1 + mu` of `A` give
///
/// ```text
/// omega = arg(lambda) / h,     sigma = ln|lambda| / h
/// ```
///
/// Fitting `B` rather than `A` keeps the relative precision of a small
/// phase step `theta = omega h` at about `eps / theta` instead of `eps / theta^2`.
#[must_use]
pub fn fit_one_step(xs: &[[f64; 2]], h: f64) -> Option<(f64, f64)> {
    let (mut g, mut r) = ([[0.0; 2]; 2], [[0.0; 2]; 2]);
    for pair in xs.windows(2) {
        let (a, b) = (pair[0], pair[1]);
        let norm2 = a[0] * a[0] + a[1] * a[1];
        if !(norm2 > 0.0 && norm2.is_finite()) {
            continue;
        }
        let d = [b[0] - a[0], b[1] - a[1]];
        for i in 0..2 {
            for j in 0..2 {
                g[i][j] += a[i] * a[j] / norm2;
                r[i][j] += d[i] * a[j] / norm2;
            }
        }
    }
    let det_g = g[0][0] * g[1][1] - g[0][1] * g[1][0];
    if det_g.is_nan() || det_g.abs() <= 1e-300 {
        return None;
    }
    let gi = [[g[1][1] / det_g, -g[0][1] / det_g], [-g[1][0] / det_g, g[0][0] / det_g]];
    let mut b = [[0.0; 2]; 2];
    for i in 0..2 {
        for j in 0..2 {
            b[i][j] = r[i][0] * gi[0][j] + r[i][1] * gi[1][j];
        }
    }
    let tr = b[0][0] + b[1][1];
    let det = b[0][0] * b[1][1] - b[0][1] * b[1][0];
    let disc = 0.25 * tr * tr - det;
    let (omega, sigma) = if disc < 0.0 {
        // |lambda|^2 = (1 + tr/2)^2 - disc = 1 + tr + det.
        let theta = (-disc).sqrt().atan2(1.0 + 0.5 * tr);
        (theta / h, 0.5 * (tr + det).ln_1p() / h)
    } else {
        let root = disc.sqrt();
        let (l1, l2) = (1.0 + 0.5 * tr + root, 1.0 + 0.5 * tr - root);
        let l = if l1.abs() >= l2.abs() { l1 } else { l2 };
        let omega = if l > 0.0 { 0.0 } else { std::f64::consts::PI / h };
        (omega, l.abs().ln() / h)
    };
    (omega.is_finite() && sigma.is_finite()).then_some((omega, sigma))
}

/// The settings each section sweeps, one list per section. A new family
/// adds its settings here.
pub mod settings {
    use super::{Family, ModalBeam};
    use crate::chains::{ChainStep, MujocoChain, RapierLinkChain};
    use crate::hooked::HookedModalBeam;
    use flexhub_beam::{Basis, Integrator, Model};
    use flexhub_mujoco::engine::Integrator as MjIntegrator;

    /// Design `eta` of the rotating basis in the frequency sweeps.
    pub const DESIGN_ETA: f64 = 10.0;
    /// Step of the rapier chain \[s\] (of the Kane beam; 1.08e-3 in units of its time scale).
    pub const RAPIER_DT: f64 = 1e-3;
    /// Step of the MuJoCo spin-up runs: this fraction of semi-implicit Euler's limit.
    pub const MUJOCO_SPINUP_LIMIT: f64 = 0.5;

    fn boxed<F: Family + 'static>(f: F) -> Box<dyn Family> {
        Box::new(f)
    }

    /// Section a: every setting whose frequencies are plotted against `eta`.
    #[must_use]
    pub fn frequency_sweep(quick: bool) -> Vec<Box<dyn Family>> {
        let mut v: Vec<Box<dyn Family>> = Vec::new();
        for basis in [Basis::Static, Basis::Rotating { design_eta: DESIGN_ETA }] {
            for n in [1, 2, 4, 8] {
                v.push(Box::new(ModalBeam::new(Model::Stiffened, n).basis(basis)));
            }
        }
        v.push(Box::new(ModalBeam::new(Model::Linear, 4)));
        v.push(boxed(HookedModalBeam::new(ModalBeam::new(Model::Stiffened, 4))));
        for n in [10, 20, 40, 80] {
            v.push(boxed(MujocoChain::new(n)));
        }
        let rapier: &[usize] = if quick { &[8, 16] } else { &[8, 16, 32] };
        for &n in rapier {
            v.push(boxed(RapierLinkChain::new(n, RAPIER_DT)));
        }
        v
    }

    /// Section b: the settings drawn against time (`Linear`, `Stiffened`,
    /// `n = 4`, 1 ms; MuJoCo and rapier chains with 32 links; the
    /// Stiffened beam through the rapier hook).
    #[must_use]
    pub fn spinup_curves() -> Vec<Box<dyn Family>> {
        vec![
            Box::new(ModalBeam::new(Model::Linear, 4)),
            Box::new(ModalBeam::new(Model::Stiffened, 4)),
            boxed(MujocoChain::new(32).step(ChainStep::Limit(MUJOCO_SPINUP_LIMIT))),
            boxed(RapierLinkChain::new(32, RAPIER_DT)),
            boxed(HookedModalBeam::new(ModalBeam::new(Model::Stiffened, 4))),
        ]
    }

    /// Section b: convergence studies, `(knob, settings from coarse to fine)`.
    #[must_use]
    pub fn spinup_convergence(quick: bool) -> Vec<(&'static str, Vec<Box<dyn Family>>)> {
        let ns: &[usize] = if quick { &[1, 2, 4, 8] } else { &[1, 2, 4, 8, 12] };
        let dts: &[f64] =
            if quick { &[0.01, 0.005, 0.0025, 0.00125] } else { &[0.01, 0.005, 0.0025, 0.00125, 0.000625] };
        let by_n =
            ns.iter().map(|&n| Box::new(ModalBeam::new(Model::Stiffened, n)) as Box<dyn Family>).collect();
        let by_dt = dts
            .iter()
            .map(|&dt| Box::new(ModalBeam::new(Model::Stiffened, 4).dt(dt)) as Box<dyn Family>)
            .collect();
        let mj: &[usize] = if quick { &[8, 16, 32] } else { &[8, 16, 32, 64] };
        let by_mj = mj
            .iter()
            .map(|&n| boxed(MujocoChain::new(n).step(ChainStep::Limit(MUJOCO_SPINUP_LIMIT))))
            .collect();
        let by_rp = [8, 16, 32].iter().map(|&n| boxed(RapierLinkChain::new(n, RAPIER_DT))).collect();
        let by_hook = dts
            .iter()
            .map(|&dt| boxed(HookedModalBeam::new(ModalBeam::new(Model::Stiffened, 4).dt(dt))))
            .collect();
        vec![
            ("n", by_n),
            ("dt", by_dt),
            ("N (MuJoCo)", by_mj),
            ("N (rapier)", by_rp),
            ("dt (hooked)", by_hook),
        ]
    }

    /// Section c: the speed-vs-accuracy grid (`design_eta` is the case's
    /// `eta` for the rotating basis: exact in space by construction).
    #[must_use]
    pub fn speed_grid(quick: bool, design_eta: f64) -> Vec<Box<dyn Family>> {
        let dts: &[f64] = if quick {
            &[1e-4, 1e-3, 1e-2, 1.0 / 60.0]
        } else {
            &[1e-4, 2.5e-4, 5e-4, 1e-3, 2.5e-3, 5e-3, 1e-2, 1.0 / 60.0]
        };
        let mut v: Vec<Box<dyn Family>> = Vec::new();
        for integrator in [Integrator::ImplicitMidpoint, Integrator::game()] {
            for n in [1, 2, 4, 8] {
                for &dt in dts {
                    v.push(Box::new(ModalBeam::new(Model::Stiffened, n).integrator(integrator).dt(dt)));
                }
            }
        }
        for n in [2, 4] {
            for &dt in dts {
                v.push(Box::new(
                    ModalBeam::new(Model::Stiffened, n).basis(Basis::Rotating { design_eta }).dt(dt),
                ));
            }
        }
        // MuJoCo: links N at three steps (fractions of the Euler limit), and
        // the other two integrators at the default step.
        let mj: &[usize] = if quick { &[10, 20, 40, 64, 95] } else { &[10, 20, 30, 40, 50, 64, 80, 95] };
        for f in [0.25, 0.5, 0.9] {
            for &n in mj {
                v.push(boxed(MujocoChain::new(n).step(ChainStep::Limit(f))));
            }
        }
        for integrator in [MjIntegrator::Rk4, MjIntegrator::Implicit] {
            for n in [20, 64] {
                v.push(boxed(MujocoChain::new(n).integrator(integrator)));
            }
        }
        // rapier: links N at 1 ms (its cost grows about as N^3).
        let rp: &[usize] = if quick { &[8, 16, 32] } else { &[8, 16, 32, 48, 64] };
        for &n in rp {
            v.push(boxed(RapierLinkChain::new(n, RAPIER_DT)));
        }
        // The hooked beam: the Stiffened beam through rapier, both bases.
        for n in [1, 2, 4, 8] {
            for &dt in dts {
                v.push(boxed(HookedModalBeam::new(ModalBeam::new(Model::Stiffened, n).dt(dt))));
            }
        }
        for n in [2, 4] {
            for &dt in dts {
                let beam = ModalBeam::new(Model::Stiffened, n).basis(Basis::Rotating { design_eta }).dt(dt);
                v.push(boxed(HookedModalBeam::new(beam)));
            }
        }
        v
    }

    /// Section d: the settings run at the extremes, at step `dt` (`n = 4`,
    /// implicit midpoint; MuJoCo N = 20, Euler; rapier N = 8).
    #[must_use]
    pub fn extremes(dt: f64) -> Vec<Box<dyn Family>> {
        vec![
            Box::new(ModalBeam::new(Model::Linear, 4).dt(dt)),
            Box::new(ModalBeam::new(Model::Stiffened, 4).dt(dt)),
            boxed(MujocoChain::new(20).step(ChainStep::Seconds(dt))),
            boxed(RapierLinkChain::new(8, dt)),
            boxed(HookedModalBeam::new(ModalBeam::new(Model::Stiffened, 4).dt(dt))),
        ]
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn one_step_fit_recovers_a_rotation_and_a_growth() {
        let (h, w, s) = (1e-3, 3.0, 0.2);
        let xs: Vec<[f64; 2]> = (0..400)
            .map(|j| {
                let t = j as f64 * h;
                let a = (s * t).exp();
                [a * (w * t).cos(), a * (w * t).sin()]
            })
            .collect();
        let (om, sg) = fit_one_step(&xs, h).unwrap();
        assert!((om - w).abs() < 1e-9 * w, "{om}");
        assert!((sg - s).abs() < 1e-8, "{sg}");
        let grow: Vec<[f64; 2]> =
            (0..400).map(|j| [(2.0 * j as f64 * h).cosh(), (2.0 * j as f64 * h).sinh()]).collect();
        let (om, sg) = fit_one_step(&grow, h).unwrap();
        assert_eq!(om, 0.0);
        assert!((sg - 2.0).abs() < 1e-7, "{sg}");
    }

    #[test]
    fn dt_labels() {
        assert_eq!(fmt_dt(1.0 / 60.0), "1/60");
        assert_eq!(fmt_dt(1e-3), "1e-3");
        assert_eq!(fmt_dt(2.5e-4), "2.5e-4");
    }
}
