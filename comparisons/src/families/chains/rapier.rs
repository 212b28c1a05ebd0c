//! The rapier link chain family (module docs of [`super`]).

use super::{plane_ei, reference_beam, time_scale};
use crate::families::{
    fmt_dt, Family, FamilyError, FamilyResult, Measured, Mode, ModeQuery, ModesAt, SpinCase, Stepper,
};
use flexhub_beam::{BaseMotion, FlexBeamBuilder, Model as BeamModel, Plane, Scene, SpinProfile, SpinUpRow};
use flexhub_chain::{matrix_pencil, ChainSpec, Pole, Section};
use flexhub_rapier_chain::{RapierChain, SimSettings};
use std::collections::HashMap;
use std::sync::Mutex;

/// A cached matrix-pencil fit: the poles and the steps it cost, or why it failed.
type PoleFit = FamilyResult<(Vec<Pole>, usize)>;

/// The rapier link chain: links and step.
#[derive(Debug)]
pub struct RapierLinkChain {
    /// Links `N`.
    pub links: usize,
    /// Time step \[s\] (for the nondimensional sweeps: in units of the time
    /// scale of `models/kane.toml`).
    pub dt: f64,
    cache: Mutex<HashMap<String, PoleFit>>,
}

impl RapierLinkChain {
    /// `N` links at `dt` \[s\].
    #[must_use]
    pub fn new(links: usize, dt: f64) -> Self {
        Self { links, dt, cache: Mutex::new(HashMap::new()) }
    }

    /// Nondimensional free vibration (`l = rhoA = EI = 1`) of `query`'s
    /// plane, `alpha` and `mu` at spin `eta`, cached (modes 1 and 2).
    fn modes_nd(&self, query: &ModeQuery, eta: f64, dt: f64, max_steps: usize) -> PoleFit {
        let &ModeQuery { plane, alpha, mu, .. } = query;
        let plan = RecordPlan::new(plane, alpha, mu, eta, dt, max_steps)?;
        let key = format!("{plane:?}|{alpha:e}|{mu:e}|{eta:.12e}|{dt:.12e}|{}|{}", plan.steps, plan.stride);
        if let Some(r) = self.cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return r;
        }
        let r = (|| {
            let spec = ChainSpec::nondimensional(plane, self.links, alpha, mu)?.with_section(Section::Line);
            let mut settings = SimSettings::default();
            settings.dt = dt;
            settings.t_end = Some(plan.steps as f64 * dt);
            let fv = flexhub_rapier_chain::free_vibration(&spec, eta, 2, &settings)?;
            Ok((select_modes(&fv.poles, eta, 2)?, plan.steps))
        })();
        if let Ok(mut c) = self.cache.lock() {
            c.insert(key, r.clone());
        }
        r
    }
}

/// Samples per rapier free-vibration record (`flexhub_rapier_chain`'s default).
const SAMPLES: usize = 400;
/// Exponential pairs fitted above the wanted modes (`flexhub_rapier_chain`'s default).
const SPARE_MODES: usize = 3;

/// Record length, sampling and step count of one rapier free vibration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct RecordPlan {
    /// Step (nondimensional).
    pub dt: f64,
    /// Steps simulated.
    pub steps: usize,
    /// Steps per (box-averaged) sample.
    pub stride: usize,
    /// Excitation amplitude of the slope-rate field (`flexhub_rapier_chain`'s 1e-3).
    pub amplitude: f64,
}

impl RecordPlan {
    /// `flexhub_rapier_chain`'s record (four periods of its lower bound on
    /// `omega_1`, 400 box-averaged samples), shortened where that would
    /// leave fewer than six samples per period of `omega_2` (high `eta`;
    /// estimates from the Stiffened modal beam, n = 4), never below 1.5
    /// periods of `omega_1`.
    ///
    /// # Errors
    /// When 1.5 periods need more than `max_steps` steps.
    pub fn new(plane: Plane, alpha: f64, mu: f64, eta: f64, dt: f64, max_steps: usize) -> FamilyResult<Self> {
        let beam = FlexBeamBuilder::new(1.0, 1.0, 1.0)
            .hub_radius(alpha)
            .tip_mass(mu)
            .modes(4)
            .model(BeamModel::Stiffened)
            .build()?;
        let s = beam.plane_eigenvalues(plane, &BaseMotion::spin_z(eta, 0.0))?;
        let (w1, w2) = (s[0].abs().sqrt(), s[1].abs().sqrt());
        let period = 2.0 * std::f64::consts::PI / w1;
        // flexhub_rapier_chain's record: four periods of its lower bound on omega_1,
        // unless that leaves fewer than six of its 400 samples per period of omega_2.
        let pi = std::f64::consts::PI;
        let t_default = 4.0 * 2.0 * pi / flexhub_exact::roots::omega_in_lower_bound(mu);
        let t_end = t_default.min(SAMPLES as f64 * 2.0 * pi / (6.0 * w2)).max(1.5 * period);
        let steps = (t_end / dt).ceil() as usize;
        if steps > max_steps {
            return Err(FamilyError::RecordTooLong { periods: t_end / period, steps, max_steps });
        }
        let stride = steps.div_ceil(SAMPLES).max(1);
        Ok(Self { dt, steps, stride, amplitude: 1e-3 })
    }
}

/// Simulates the free vibration of `chain` (nondimensional, hinges at
/// `hinges[j]` along a beam of length 1) at constant spin `eta` and fits
/// the lowest `modes` modes with the matrix pencil (module docs). Returns
/// the fitted poles and the steps simulated.
///
/// # Errors
/// Divergence, a failed fit, or fewer modes than requested.
pub fn rapier_free_vibration(
    mut chain: RapierChain,
    hinges: &[f64],
    eta: f64,
    plan: &RecordPlan,
    modes: usize,
) -> FamilyResult<(Vec<Pole>, usize)> {
    let n = hinges.len();
    if chain.num_links() != n || n == 0 {
        return Err(FamilyError::HingeCount { hinges: n, links: chain.num_links() });
    }
    chain.set_hub_rate(eta);
    // The excitation of `flexhub_rapier_chain::free_vibration`: slope rates
    // beta(xi) at the link centres, hinge rates their differences.
    let pi = std::f64::consts::PI;
    let beta = |xi: f64| plan.amplitude * (xi + (2.5 * pi * xi).sin() + (4.5 * pi * xi).sin());
    let mut prev = 0.0;
    let rates: Vec<f64> = (0..n)
        .map(|j| {
            let end = if j + 1 < n { hinges[j + 1] } else { 1.0 };
            let r = beta(0.5 * (hinges[j] + end));
            let v = r - prev;
            prev = r;
            v
        })
        .collect();
    chain.set_hinge_velocities(&rates);
    let lever: Vec<f64> = hinges.iter().map(|x| 1.0 - x).collect();
    let profile = SpinProfile::Constant { omega: eta };
    let mut y = Vec::with_capacity(plan.steps / plan.stride + 1);
    let mut acc = 0.0;
    for k in 0..plan.steps {
        chain.step(plan.dt, &profile)?;
        acc += chain.hinge_velocities().iter().zip(&lever).map(|(v, l)| v * l).sum::<f64>();
        if (k + 1) % plan.stride == 0 {
            y.push(acc / plan.stride as f64);
            acc = 0.0;
        }
    }
    let delta = plan.dt * plan.stride as f64;
    let order = 2 * (modes + SPARE_MODES).min(n);
    let poles = matrix_pencil(&y, delta, order)?;
    Ok((select_modes(&poles, eta, modes)?, plan.steps))
}

/// The lowest `modes` fitted poles that are modes: damping ratio below 0.3,
/// amplitude above 1e-3 of the largest, and not a round-off line (a pole
/// within 0.5 % of a multiple of `2 eta` with less than 1 % of the largest
/// amplitude; module docs).
///
/// # Errors
/// Fewer than `modes` such poles.
pub fn select_modes(poles: &[Pole], eta: f64, modes: usize) -> FamilyResult<Vec<Pole>> {
    let biggest = poles.iter().map(|p| p.amplitude).fold(0.0, f64::max);
    let round_off_line = |p: &Pole| {
        let k = (p.omega_damped / (2.0 * eta)).round();
        eta > 0.0
            && k >= 1.0
            && (p.omega_damped - 2.0 * k * eta).abs() < 5e-3 * p.omega_damped
            && p.amplitude < 1e-2 * biggest
    };
    let selected: Vec<Pole> = poles
        .iter()
        .copied()
        .filter(|p| p.zeta < 0.3 && p.amplitude > 1e-3 * biggest && !round_off_line(p))
        .take(modes)
        .collect();
    if selected.len() < modes {
        return Err(FamilyError::ModesFound { found: selected.len(), wanted: modes });
    }
    Ok(selected)
}

/// Steps allowed to one nondimensional frequency estimate.
const FREQ_MAX_STEPS: usize = 50_000;

/// What the rapier estimate answers.
const TWO_MODES: FamilyError = FamilyError::Unsupported("the rapier estimate fits modes 1 and 2");

impl Family for RapierLinkChain {
    fn family(&self) -> &'static str {
        "rapier chain"
    }

    fn label(&self) -> String {
        format!("rapier N={}", self.links)
    }

    fn knobs(&self) -> String {
        format!("links={};dt={};precision=f32", self.links, fmt_dt(self.dt))
    }

    fn dt(&self) -> f64 {
        self.dt
    }

    /// Matrix pencil on a simulated free vibration (time error included),
    /// `sigma = -zeta |s|` (the implicit springs' numerical damping).
    fn modes_at(&self, query: &ModeQuery) -> FamilyResult<ModesAt<'_>> {
        if query.modes > 2 {
            return Err(TWO_MODES);
        }
        let (query, dt) = (*query, self.dt / time_scale(&reference_beam(), query.plane));
        Ok(Box::new(move |eta| {
            let (poles, _) = self.modes_nd(&query, eta, dt, FREQ_MAX_STEPS)?;
            Ok(poles
                .iter()
                .take(query.modes)
                .map(|p| Mode { omega: p.omega, sigma: -p.zeta * p.omega })
                .collect())
        }))
    }

    /// [`flexhub_rapier_chain::spinup()`] on the scene's profile (the step
    /// rounded down by the shared sub-step rule).
    fn spinup(&self, scene: &Scene) -> FamilyResult<Vec<SpinUpRow>> {
        let b = &scene.beam;
        let phys = ChainSpec::physical(
            Plane::InPlane,
            self.links,
            b.length,
            b.rho_a,
            b.ei,
            b.hub_radius,
            b.tip_mass,
        )?
        .with_section(Section::Line);
        Ok(flexhub_rapier_chain::spinup(&phys, &scene.profile(), self.dt, scene.spinup.t_end)?)
    }

    /// The nondimensional run of the case (`eta = Omega T`, `dt / T`),
    /// converted back: `omega = Im(s) / T`, `sigma = Re(s) / T`.
    fn free_vibration(&self, case: &SpinCase, mode: usize, max_steps: usize) -> FamilyResult<Measured> {
        if mode == 0 || mode > 2 {
            return Err(TWO_MODES);
        }
        let b = &case.beam;
        let t = time_scale(b, case.plane);
        let (alpha, mu) = (b.hub_radius / b.length, b.tip_mass / (b.rho_a * b.length));
        let query = ModeQuery { plane: case.plane, alpha, mu, modes: 2 };
        let (poles, steps) = self.modes_nd(&query, case.omega * t, self.dt / t, max_steps)?;
        let p = poles[mode - 1];
        Ok(Measured { omega: p.omega_damped / t, sigma: -p.zeta * p.omega / t, steps })
    }

    fn stepper(&self, case: &SpinCase) -> FamilyResult<Stepper<'_>> {
        let b = &case.beam;
        let ei = plane_ei(b, case.plane);
        let phys =
            ChainSpec::physical(case.plane, self.links, b.length, b.rho_a, ei, b.hub_radius, b.tip_mass)?
                .with_section(Section::Line);
        let mut chain = RapierChain::from_spec(&phys)?;
        chain.set_hub_rate(case.omega);
        chain.set_hinge_velocities(&vec![1e-3; self.links]);
        let (dt, spin) = (self.dt, SpinProfile::Constant { omega: case.omega });
        Ok(Box::new(move || Ok(chain.step(dt, &spin)?)))
    }
}
