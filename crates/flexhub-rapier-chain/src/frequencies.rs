//! Natural frequencies from simulated free vibration at constant spin.
//!
//! Procedure (in the nondimensional time `tau = t / T`,
//! `T = sqrt(rhoA l^4 / EI)`, so the hub rate is `eta` and frequencies are
//! the seed's `omega`; a nondimensional spec has `T = 1`):
//! 1. Build the chain from its spec ([`RapierChain::from_spec`]) and start it
//!    at the rotating equilibrium: straight and radial (centrifugal forces are
//!    radial along a radial chain, so it is an exact equilibrium in both
//!    planes), hub at `eta / T`, links co-rotating.
//! 2. Excite: a smooth lateral velocity field with slope
//!    `beta(xi) = A (xi + sin(2.5 pi xi) + sin(4.5 pi xi))` (clamp-compatible,
//!    `beta(0) = 0`, `xi = x / l`) sets each link's rate at its centre, the
//!    hinge rates being the differences. It excites modes 1-3 with comparable
//!    tip amplitudes; the chain's high modes, weakly excited, are also damped
//!    by the implicit springs' numerical damping (`zeta ~ omega dt / 2`).
//! 3. Record the tip's lateral deflection over `l` in the hub frame (`y`
//!    in-plane, `z` out-of-plane) every step for `t_end`, box-average it over
//!    windows of `stride` steps (an FIR filter: it keeps the exponentials'
//!    poles) and fit with [`flexhub_chain::matrix_pencil`].

use flexhub_chain::{matrix_pencil, ChainError, ChainSpec, ParamError, Plane, Pole};
use flexhub_check::{non_negative, positive};

use crate::chain::RapierChain;
use crate::{RapierChainError, MAX_RATIO};
use flexhub_beam::SpinProfile;

/// Simulation and estimation settings.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct SimSettings {
    /// Time step (nondimensional `tau`). Integrator error on `omega` is
    /// about `-(omega dt)^2 / 3` (backward-Euler springs).
    pub dt: f64,
    /// Record length; `None`: four periods of the lower bound on `omega_1`
    /// (`flexhub_exact::roots::omega_in_lower_bound(mu)`).
    pub t_end: Option<f64>,
    /// Excitation amplitude `A` of the slope-rate field \[rad / tau\].
    pub amplitude: f64,
    /// Most samples handed to the estimator (the record is box-averaged down).
    pub max_samples: usize,
    /// Spare exponential pairs fitted above the wanted modes.
    pub spare_modes: usize,
}

impl Default for SimSettings {
    fn default() -> Self {
        Self { dt: 1e-3, t_end: None, amplitude: 1e-3, max_samples: 400, spare_modes: 3 }
    }
}

impl SimSettings {
    /// Checks every field.
    ///
    /// # Errors
    /// [`RapierChainError::InvalidParameter`] for a non-positive or non-finite
    /// `dt`, `t_end` or `amplitude`, or `max_samples < 30`.
    pub fn validate(&self) -> Result<(), RapierChainError> {
        positive("dt", self.dt)?;
        if let Some(t) = self.t_end {
            positive("t_end", t)?;
            if t < 10.0 * self.dt {
                return Err(ParamError::rule("t_end", t, "must cover at least 10 steps").into());
            }
        }
        positive("amplitude", self.amplitude)?;
        if self.max_samples < 30 {
            return Err(ParamError::rule(
                "max_samples",
                self.max_samples as f64,
                "the estimator needs at least 30 samples",
            )
            .into());
        }
        Ok(())
    }
}

/// A simulated free response and its fit.
#[derive(Debug, Clone, PartialEq)]
pub struct FreeVibration {
    /// Sample interval of `tip` (after box-averaging).
    pub delta: f64,
    /// Box-averaged tip lateral deflection (hub frame), one per `delta`.
    pub tip: Vec<f64>,
    /// Every oscillatory pole found, lowest first.
    pub poles: Vec<Pole>,
    /// The wanted modes: poles with `zeta < 0.3` and amplitude above
    /// `1e-3` of the largest, lowest first, at most `modes`.
    pub modes: Vec<Pole>,
}

/// Simulates and fits the free vibration of `spec` spinning at the
/// nondimensional rate `eta` (see the module docs); times, rates and
/// frequencies are nondimensional.
///
/// # Errors
/// Invalid spec, `eta` or settings ([`RapierChainError::InvalidParameter`]),
/// `modes` zero or above the number of links, divergence, or an estimation
/// failure (including fewer than `modes` modes found).
pub fn free_vibration(
    spec: &ChainSpec,
    eta: f64,
    modes: usize,
    settings: &SimSettings,
) -> Result<FreeVibration, RapierChainError> {
    spec.validate()?;
    non_negative("eta", eta)?;
    if eta > MAX_RATIO {
        return Err(ParamError::rule("eta", eta, crate::assembly::ABSURD_RATIO).into());
    }
    settings.validate()?;
    if modes == 0 || modes > spec.links {
        return Err(ParamError::rule("modes", modes as f64, "must be in 1..=links").into());
    }
    let t_scale = spec.time_scale();
    let mut chain = RapierChain::from_spec(spec)?;
    chain.set_hub_rate(eta / t_scale);
    // Excitation: link rates from the slope-rate field at the link centres.
    let pi = std::f64::consts::PI;
    let beta = |xi: f64| settings.amplitude * (xi + (2.5 * pi * xi).sin() + (4.5 * pi * xi).sin());
    let mut x = 0.0;
    let mut prev_rate = 0.0;
    let mut hinge = Vec::new();
    for seg in spec.segments() {
        let rate = beta((x + seg.length / 2.0) / spec.length) / t_scale;
        if seg.stiffness.is_some() {
            hinge.push(rate - prev_rate);
        }
        prev_rate = rate;
        x += seg.length;
    }
    chain.set_hinge_velocities(&hinge);

    let mu = spec.tip_mass / (spec.rho_a * spec.length);
    let t_end =
        settings.t_end.unwrap_or_else(|| 4.0 * 2.0 * pi / flexhub_exact::roots::omega_in_lower_bound(mu));
    let steps = (t_end / settings.dt).ceil() as usize;
    let stride = steps.div_ceil(settings.max_samples).max(1);
    let lateral = match spec.plane {
        Plane::InPlane => 1,
        Plane::OutOfPlane => 2,
    };
    let profile = SpinProfile::Constant { omega: eta / t_scale };
    let dt = settings.dt * t_scale;
    let mut tip = Vec::with_capacity(steps / stride + 1);
    let mut acc = 0.0;
    for k in 0..steps {
        chain.step(dt, &profile)?;
        acc += chain.tip_in_hub_frame()[lateral] / spec.length;
        if (k + 1) % stride == 0 {
            tip.push(acc / stride as f64);
            acc = 0.0;
        }
    }
    let delta = settings.dt * stride as f64;
    let order = 2 * (modes + settings.spare_modes).min(spec.links);
    let poles = matrix_pencil(&tip, delta, order)?;
    let biggest = poles.iter().map(|p| p.amplitude).fold(0.0, f64::max);
    let selected: Vec<Pole> =
        poles.iter().copied().filter(|p| p.zeta < 0.3 && p.amplitude > 1e-3 * biggest).take(modes).collect();
    if selected.len() < modes {
        return Err(RapierChainError::Chain(ChainError::Estimation("fewer modes found than requested")));
    }
    Ok(FreeVibration { delta, tip, poles, modes: selected })
}

/// The first `modes` nondimensional natural frequencies of the chain,
/// estimated from simulated free vibration at the constant nondimensional
/// spin `eta`.
///
/// # Errors
/// See [`free_vibration`].
pub fn chain_frequencies(
    spec: &ChainSpec,
    eta: f64,
    modes: usize,
    settings: &SimSettings,
) -> Result<Vec<f64>, RapierChainError> {
    Ok(free_vibration(spec, eta, modes, settings)?.modes.iter().map(|p| p.omega).collect())
}
