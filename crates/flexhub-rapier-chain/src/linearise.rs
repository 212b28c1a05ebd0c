//! Natural frequencies of the rapier chain by linearising its step map at
//! steady spin, each mode identified by its shape
//! ([`flexhub_chain::modes`]: mode `k` or "not identified", never another
//! mode, whatever the number of modes asked for).
//!
//! Procedure (nondimensional time `tau = t / T`, `T = sqrt(rhoA l^4 / EI)`,
//! so the hub rate is `eta` and frequencies are the seed's `omega`):
//! 1. The straight radial chain at hub rate `eta` is an exact equilibrium
//!    (hinge angles and rates zero). For each of the `2N` states (hinge
//!    angle `j`, hinge rate `j`) a fresh chain starts at `+eps_j` and at
//!    `-eps_j` and is stepped `K` times; the centred difference of the final
//!    states over `2 eps_j` is column `j` of the Jacobian of `K` steps.
//!    Cost: `4 N K` steps.
//! 2. [`flexhub_chain::BeamReference::identify`] takes its eigenvalues
//!    (`s = ln(lambda) / (K dt)` on the right branch) and identifies each by
//!    MAC, in the beam's mass metric, against the beam's mode shape on the
//!    chain's links (the rule of [`flexhub_chain::modes`], which MuJoCo's
//!    chains share).
//!
//! Error budget (f32 rapier; measured in `tests/linearise.rs` and while
//! choosing the defaults, N = 16 and 20, `eta` 0 and 10):
//! * `K` makes mode 1 turn [`LinearSettings::phase`] = 0.5 rad (from the
//!   exact `omega_1`); higher modes turn more (no aliasing issue: the branch
//!   comes from the eigenvector, see `flexhub_chain::modes`). The relative
//!   frequency error is the map's error over the phase turned.
//! * `eps` = [`LinearSettings::perturbation`] = 2e-3 rad for angles and
//!   `eps omega_1` for rates. f32 round-off that depends on the
//!   perturbation enters the map as `~1/eps` (measured: mode 2 of the
//!   `alpha = mu = 1`, `eta = 10` chain moved by `4e-4` relative between
//!   spans at `eps = 1e-4`, by `1.7e-5` at `1e-3`); round-off that does not
//!   (the hub angle's, which made the old free-vibration fit see lines at
//!   `2k eta`) cancels in the centred difference. The cubic terms (and
//!   rapier's amplitude-dependent energy guard) enter as `eps^2`: measured
//!   `-0.3 eps^2` on that mode 2 (`-3e-5` at `eps = 1e-2`, `-1.2e-6` at
//!   `2e-3`). At the defaults the spread over `eps` in `1e-3..3e-3` and
//!   spans `0.5..1` rad is below `2e-5` (the test).
//!
//! The frequencies include rapier's time error (`(omega dt)^2 (1/24 -
//! f/4)`, crate docs), like those of a simulated free vibration:
//! `omega_damped` is what a run oscillates at.

use flexhub_chain::{BeamReference, ChainGeometry, ChainMode, ChainSpec, ParamError, StepMap};
use flexhub_check::{check_all, non_negative, Rule};
use flexhub_exact::Problem;

use crate::chain::RapierChain;
use crate::{RapierChainError, SpinProfile, MAX_RATIO};

/// Growth or decay rates `|Re s|` up to this fraction of `|s|` are the
/// linearisation's noise and reported as 0: its relative frequency noise
/// (below `2e-5`, module docs) is a phase error `2e-5 |s| K dt` of the
/// eigenvalue, and its modulus is as uncertain, so `Re s = ln|lambda| /
/// (K dt)` is known to `~2e-5 |s|`.
pub const SIGMA_NOISE: f64 = 2e-5;

/// Linearisation settings (nondimensional time).
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct LinearSettings {
    /// Time step `dt` (nondimensional `tau`).
    pub dt: f64,
    /// Angle perturbation `eps` \[rad\]; rates are perturbed by `eps omega_1`.
    pub perturbation: f64,
    /// Phase mode 1 turns over the linearised span \[rad\]; sets `K`.
    pub phase: f64,
}

impl Default for LinearSettings {
    fn default() -> Self {
        Self { dt: 1e-3, perturbation: 2e-3, phase: 0.5 }
    }
}

impl LinearSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`RapierChainError::InvalidParameter`] for a non-positive or
    /// non-finite field.
    pub fn validate(&self) -> Result<(), RapierChainError> {
        Ok(check_all(&[
            ("dt", self.dt, Rule::Positive),
            ("perturbation", self.perturbation, Rule::Positive),
            ("phase", self.phase, Rule::Positive),
        ])?)
    }

    /// Steps `K` so that a mode of frequency `omega_1` turns `phase`.
    #[must_use]
    pub fn steps(&self, omega_1: f64) -> usize {
        ((self.phase / (omega_1 * self.dt)).round() as usize).max(1)
    }
}

/// The identified modes of one linearisation and what it cost.
#[derive(Debug, Clone, PartialEq)]
pub struct LinearModes {
    /// Modes `1..=modes`, nondimensional.
    pub modes: Vec<ChainMode>,
    /// Steps simulated (`4 N K`).
    pub steps: usize,
}

/// The units of a chain built in physical units: its time scale `T`, length
/// `l` and hub radius `R` (`1, 1, alpha` for a nondimensional chain).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ChainUnits {
    /// `T = sqrt(rhoA l^4 / EI)` \[s\].
    pub time_scale: f64,
    /// `l` \[m\].
    pub length: f64,
    /// `R` \[m\].
    pub hub_radius: f64,
}

impl ChainUnits {
    /// The units of `spec`.
    #[must_use]
    pub fn of(spec: &ChainSpec) -> Self {
        Self { time_scale: spec.time_scale(), length: spec.length, hub_radius: spec.hub_radius }
    }
}

/// The Jacobian of `steps` steps of `dt` (the chain's units) of the chains
/// `build` makes, spinning at `rate` (module docs, step 1); `eps` is the
/// angle perturbation, `eps_rate` the rate one.
///
/// # Errors
/// Whatever `build` returns, divergence, or a non-finite map.
pub fn step_map(
    build: &dyn Fn() -> Result<RapierChain, RapierChainError>,
    rate: f64,
    dt: f64,
    steps: usize,
    (eps, eps_rate): (f64, f64),
) -> Result<StepMap, RapierChainError> {
    let n = build()?.num_links();
    let profile = SpinProfile::Constant { omega: rate };
    let run = |state: &[f64]| -> Result<Vec<f64>, RapierChainError> {
        let mut chain = build()?;
        chain.set_hub_rate(rate);
        chain.set_hinge_angles(&state[..n]);
        chain.set_hinge_velocities(&state[n..]);
        for _ in 0..steps {
            chain.step(dt, &profile)?;
        }
        let mut out = chain.hinge_angles();
        out.extend(chain.hinge_velocities());
        Ok(out)
    };
    let columns = (0..2 * n)
        .map(|j| {
            let e = if j < n { eps } else { eps_rate };
            let mut x = vec![0.0; 2 * n];
            x[j] = e;
            let plus = run(&x)?;
            x[j] = -e;
            let minus = run(&x)?;
            Ok(plus.iter().zip(&minus).map(|(p, m)| (p - m) / (2.0 * e)).collect())
        })
        .collect::<Result<Vec<Vec<f64>>, RapierChainError>>()?;
    Ok(StepMap::from_columns(&columns, dt, steps)?)
}

/// Modes `1..=modes` of the chains `build` makes (in `units`), the beam
/// being `problem` (nondimensional: its `eta` is the spin), by
/// linearisation (module docs). Frequencies are nondimensional.
///
/// # Errors
/// Invalid settings or `modes`, whatever `build` returns, divergence, or
/// [`flexhub_chain::ChainError::ModeNotIdentified`] (as
/// [`RapierChainError::Chain`]) for the first mode not identified.
pub fn linear_modes(
    build: &dyn Fn() -> Result<RapierChain, RapierChainError>,
    units: ChainUnits,
    problem: &Problem,
    modes: usize,
    settings: &LinearSettings,
) -> Result<LinearModes, RapierChainError> {
    settings.validate()?;
    let reference = BeamReference::of_problem(problem, modes)?;
    identified(build, units, problem.eta, &reference, modes, settings)
}

/// The chains `build` makes linearised at `eta` and identified against
/// `reference`.
fn identified(
    build: &dyn Fn() -> Result<RapierChain, RapierChainError>,
    units: ChainUnits,
    eta: f64,
    reference: &BeamReference,
    modes: usize,
    settings: &LinearSettings,
) -> Result<LinearModes, RapierChainError> {
    let (nd, geometry, steps) = nondimensional_map(build, units, eta, reference.omega_1(), settings)?;
    let modes = reference.identify(&nd, &geometry, modes)?;
    Ok(LinearModes { modes: quiet(modes), steps })
}

/// Growth rates within [`SIGMA_NOISE`] reported as 0.
fn quiet(mut modes: Vec<ChainMode>) -> Vec<ChainMode> {
    for m in &mut modes {
        if m.sigma.abs() <= SIGMA_NOISE * m.omega {
            m.sigma = 0.0;
        }
    }
    modes
}

/// The step map of the chains `build` makes at the nondimensional spin
/// `eta`, in nondimensional time (module docs, step 1), the chain's
/// geometry and the steps it cost (`4 N K`).
fn nondimensional_map(
    build: &dyn Fn() -> Result<RapierChain, RapierChainError>,
    units: ChainUnits,
    eta: f64,
    omega_1: f64,
    settings: &LinearSettings,
) -> Result<(StepMap, ChainGeometry, usize), RapierChainError> {
    let k = settings.steps(omega_1);
    let t = units.time_scale;
    let eps = (settings.perturbation, settings.perturbation * omega_1 / t);
    let map = step_map(build, eta / t, settings.dt * t, k, eps)?;
    let chain = build()?;
    let (hinges, tip) = chain.radii();
    let geometry = ChainGeometry::from_radii(hinges, tip, units.hub_radius, units.length);
    // The map in nondimensional time: angles unchanged, rates times T.
    let mut nd = map.clone();
    let n = map.links();
    for i in 0..2 * n {
        for j in 0..2 * n {
            let row = if i < n { 1.0 } else { t };
            let col = if j < n { 1.0 } else { 1.0 / t };
            nd.matrix[(i, j)] *= row * col;
        }
    }
    nd.dt = settings.dt;
    Ok((nd, geometry, 4 * n * k))
}

/// Modes `1..=modes` of the chain of `spec` spinning at the nondimensional
/// rate `eta`, by linearisation: what `flexhub chain --engine rapier` and
/// the report's rapier chain both call. Each mode is identified by its
/// shape against the beam of `spec` ([`flexhub_chain::BeamReference::of_spec`]:
/// the exact shapes, or a section table's own at that spin; where two of
/// the beam's shapes are too alike on the chain's links for the rule to
/// certify a matching eigenvector, the frequency order, unchecked,
/// [`ChainMode::mac`] 0).
///
/// # Errors
/// Invalid spec, `eta`, `modes` or settings
/// ([`RapierChainError::InvalidParameter`]), divergence, or a mode not
/// identified or a table's mode shapes failed ([`RapierChainError::Chain`]).
pub fn chain_modes(
    spec: &ChainSpec,
    eta: f64,
    modes: usize,
    settings: &LinearSettings,
) -> Result<LinearModes, RapierChainError> {
    spec.validate()?;
    settings.validate()?;
    non_negative("eta", eta)?;
    if eta > MAX_RATIO {
        return Err(ParamError::rule("eta", eta, crate::assembly::ABSURD_RATIO).into());
    }
    if modes == 0 || modes > spec.links {
        return Err(ParamError::rule("modes", modes as f64, "must be in 1..=links").into());
    }
    let reference = BeamReference::of_spec(spec, eta, modes)?;
    identified(&|| RapierChain::from_spec(spec), ChainUnits::of(spec), eta, &reference, modes, settings)
}

/// The first `modes` nondimensional natural frequencies (`|s|`) of the
/// chain of `spec` at the nondimensional spin `eta` ([`chain_modes`]).
///
/// # Errors
/// See [`chain_modes`].
pub fn chain_frequencies(
    spec: &ChainSpec,
    eta: f64,
    modes: usize,
    settings: &LinearSettings,
) -> Result<Vec<f64>, RapierChainError> {
    Ok(chain_modes(spec, eta, modes, settings)?.modes.iter().map(|m| m.omega).collect())
}
