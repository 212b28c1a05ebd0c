//! The [`Family`] trait, its [`Description`] and the data it answers with: [`Mode`],
//! [`SpinCase`], [`Measured`]; the question [`ModeQuery`].

use super::FamilyResult;
use flexhub_beam::{Plane, Scene, SceneBeam, SpinUpRow};

/// One eigenvalue pair `sigma +- i omega` of a model at constant spin.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Mode {
    /// Oscillation frequency `omega >= 0` (nondimensional or rad/s, as stated by the caller).
    pub omega: f64,
    /// Growth rate `sigma` (> 0: the mode grows), same units as `omega`.
    pub sigma: f64,
}

/// A frequency question: the seed problem of one bending plane with hub
/// ratio `alpha = R / l` and tip-mass ratio `mu = M / (rhoA l)` (its spin
/// `eta` varies), modes `1..=modes`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeQuery {
    /// Bending plane.
    pub plane: Plane,
    /// Hub ratio `alpha`.
    pub alpha: f64,
    /// Tip-mass ratio `mu`.
    pub mu: f64,
    /// Modes wanted.
    pub modes: usize,
}

/// The answer of a setting prepared for a [`ModeQuery`]: the modes at one
/// nondimensional spin `eta`.
pub type ModesAt<'a> = Box<dyn Fn(f64) -> FamilyResult<Vec<Mode>> + 'a>;

/// One step of a ready-to-run loop ([`Family::stepper`]).
pub type Stepper<'a> = Box<dyn FnMut() -> FamilyResult<()> + 'a>;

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

/// A measured growth rate counts as growth above this fraction of the
/// mode's own frequency scale (the fit of a conservative midpoint run
/// returns `|sigma| < 1e-9` of it; see the extremes CSV's `sim_sigma` columns).
pub const GROWTH_TOL: f64 = 1e-7;

impl Measured {
    /// The simulated motion grows: `sigma` above [`GROWTH_TOL`] of the
    /// larger of its frequency and `1 / time_scale` (a non-oscillating,
    /// purely growing mode has `omega = 0`).
    #[must_use]
    pub fn grows(&self, time_scale: f64) -> bool {
        self.sigma > GROWTH_TOL * self.omega.max(1.0 / time_scale)
    }
}

/// What names one setting in every table and what it steps with
/// ([`Family::describe`]).
#[derive(Debug, Clone, PartialEq)]
pub struct Description {
    /// Family name, the same for every setting ("modal beam").
    pub family: &'static str,
    /// Short label of this setting for legends and tables.
    pub label: String,
    /// Knob values, `name=value` joined by `;` (one CSV column).
    pub knobs: String,
    /// Time step of the time-stepping runs \[s\].
    pub dt: f64,
}

/// One setting of a model family (see the module docs).
pub trait Family: Send + Sync {
    /// The setting's family, label, knobs and step, computed together.
    fn describe(&self) -> Description;
    /// [`Description::family`].
    fn family(&self) -> &'static str {
        self.describe().family
    }
    /// [`Description::label`].
    fn label(&self) -> String {
        self.describe().label
    }
    /// [`Description::knobs`].
    fn knobs(&self) -> String {
        self.describe().knobs
    }
    /// [`Description::dt`] \[s\].
    fn dt(&self) -> f64 {
        self.describe().dt
    }
    /// Prepares the setting for `query` (what does not depend on `eta` is
    /// built once): the nondimensional modes `1..=query.modes` of the seed
    /// problem at a spin `eta`.
    ///
    /// # Errors
    /// Why the setting cannot answer `query` at all.
    fn modes_at(&self, query: &ModeQuery) -> FamilyResult<ModesAt<'_>>;
    /// The modes of `query` at each `eta` of `etas`, in order ([`Family::modes_at`]
    /// on a sweep; a setting that cannot answer gives its reason at every `eta`).
    fn frequencies(&self, query: &ModeQuery, etas: &[f64]) -> Vec<FamilyResult<Vec<Mode>>> {
        match self.modes_at(query) {
            Ok(at) => etas.iter().map(|&eta| at(eta)).collect(),
            Err(e) => etas.iter().map(|_| Err(e.clone())).collect(),
        }
    }
    /// The modes of `query` at one `eta`.
    ///
    /// # Errors
    /// As [`Family::modes_at`] and its answer.
    fn frequencies_at(&self, query: &ModeQuery, eta: f64) -> FamilyResult<Vec<Mode>> {
        self.modes_at(query).and_then(|at| at(eta))
    }
    /// The semi-discrete model's own modes `1..=query.modes` at one `eta`:
    /// its equations of motion without an integrator, so no time step and
    /// no time error. A growing run whose model modes all have
    /// `sigma <= 0` is a numerical instability (section 5's verdicts).
    /// The default is [`Family::frequencies_at`], which is that analysis
    /// for every family whose frequencies carry no time error; a family
    /// whose frequencies come from its step map at its own `dt` overrides it.
    ///
    /// # Errors
    /// Why the setting cannot answer `query`.
    fn model_modes(&self, query: &ModeQuery, eta: f64) -> FamilyResult<Vec<Mode>> {
        self.frequencies_at(query, eta)
    }
    /// The Kane-Ryan-Banerjee spin-up of `scene`: tip rows every 0.01 s
    /// to the scene's `t_end`.
    ///
    /// # Errors
    /// Why the setting cannot run the scene.
    fn spinup(&self, scene: &Scene) -> FamilyResult<Vec<SpinUpRow>>;
    /// Free vibration of mode `mode` (1-based) at the constant spin of
    /// `case`, simulated for at most `max_steps` steps.
    ///
    /// # Errors
    /// Why the setting cannot be built or stepped.
    fn free_vibration(&self, case: &SpinCase, mode: usize, max_steps: usize) -> FamilyResult<Measured>;
    /// A ready-to-run step loop at the constant spin of `case` (set-up
    /// excluded from what is timed): each call advances one step of [`Family::dt`].
    ///
    /// # Errors
    /// Why the setting cannot be built.
    fn stepper(&self, case: &SpinCase) -> FamilyResult<Stepper<'_>>;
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

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn dt_labels() {
        assert_eq!(fmt_dt(1.0 / 60.0), "1/60");
        assert_eq!(fmt_dt(1e-3), "1e-3");
        assert_eq!(fmt_dt(2.5e-4), "2.5e-4");
    }
}
