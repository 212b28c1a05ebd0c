//! The rapier link chain family (module docs of [`super`]).

use super::{plane_ei, reference_beam, time_scale};
use crate::families::{
    fmt_dt, no_gravity, Description, Family, FamilyError, FamilyResult, Measured, Mode, ModeQuery, ModesAt,
    SpinCase, Stepper,
};
use flexhub_beam::{Plane, Scene, SpinProfile, SpinUpRow};
use flexhub_chain::{ChainMode, ChainSpec, Section};
use flexhub_exact::Problem;
use flexhub_rapier_chain::{LinearSettings, RapierChain};
use std::collections::HashMap;
use std::sync::Mutex;

/// A cached linearisation: modes 1 and 2 and the steps it cost, or why it failed.
type ModeFit = FamilyResult<(Vec<ChainMode>, usize)>;

/// The rapier link chain: links and step.
#[derive(Debug)]
pub struct RapierLinkChain {
    /// Links `N`.
    pub links: usize,
    /// Time step \[s\] (for the nondimensional sweeps: in units of the time
    /// scale of `models/kane.toml`).
    pub dt: f64,
    cache: Mutex<HashMap<String, ModeFit>>,
}

impl RapierLinkChain {
    /// The scene's beam as this setting's in-plane chain (line sections).
    ///
    /// # Errors
    /// The chain description's checks.
    pub fn scene_chain(&self, scene: &Scene) -> FamilyResult<ChainSpec> {
        let b = &scene.beam;
        let spec = ChainSpec::physical(
            Plane::InPlane,
            self.links,
            b.length,
            b.rho_a,
            b.ei,
            b.hub_radius,
            b.tip_mass,
        )?;
        Ok(spec.with_section(Section::Line))
    }

    /// `N` links at `dt` \[s\].
    #[must_use]
    pub fn new(links: usize, dt: f64) -> Self {
        Self { links, dt, cache: Mutex::new(HashMap::new()) }
    }

    /// Modes 1 and 2 of the nondimensional chain (`l = rhoA = EI = 1`) of
    /// `query`'s plane, `alpha` and `mu` at spin `eta`, step `dt`, by
    /// [`flexhub_rapier_chain::chain_modes`] (the code `flexhub chain
    /// --engine rapier` runs), cached; refused when it needs more than
    /// `max_steps` steps.
    fn modes_nd(&self, query: &ModeQuery, eta: f64, dt: f64, max_steps: usize) -> ModeFit {
        let &ModeQuery { plane, alpha, mu, .. } = query;
        let mut settings = LinearSettings::default();
        settings.dt = dt;
        let omega_1 = flexhub_exact::frequencies(&Problem::new(plane, eta, alpha, mu)?, 1)?.omega[0];
        let steps = 4 * self.links * settings.steps(omega_1);
        if steps > max_steps {
            return Err(FamilyError::LinearisationTooLong { steps, max_steps });
        }
        let key = format!("{plane:?}|{alpha:e}|{mu:e}|{eta:.12e}|{dt:.12e}");
        if let Some(r) = self.cache.lock().ok().and_then(|c| c.get(&key).cloned()) {
            return r;
        }
        let r = (|| {
            let spec = ChainSpec::nondimensional(plane, self.links, alpha, mu)?.with_section(Section::Line);
            let m = flexhub_rapier_chain::chain_modes(&spec, eta, 2, &settings)?;
            Ok((m.modes, m.steps))
        })();
        if let Ok(mut c) = self.cache.lock() {
            c.insert(key, r.clone());
        }
        r
    }
}

/// Steps allowed to one nondimensional frequency estimate.
const FREQ_MAX_STEPS: usize = 50_000;

/// What the rapier estimate answers.
const TWO_MODES: FamilyError = FamilyError::Unsupported("the rapier estimate identifies modes 1 and 2");

impl Family for RapierLinkChain {
    fn describe(&self) -> Description {
        let knobs = format!("links={};dt={};precision=f32", self.links, fmt_dt(self.dt));
        Description { family: "rapier chain", label: format!("rapier N={}", self.links), knobs, dt: self.dt }
    }

    /// Linearised step map, modes identified by shape (time error
    /// included): `omega = |s|`, `sigma = Re s` (the implicit springs'
    /// numerical damping).
    fn modes_at(&self, query: &ModeQuery) -> FamilyResult<ModesAt<'_>> {
        if query.modes > 2 {
            return Err(TWO_MODES);
        }
        let (query, dt) = (*query, self.dt / time_scale(&reference_beam(), query.plane));
        Ok(Box::new(move |eta| {
            let (modes, _) = self.modes_nd(&query, eta, dt, FREQ_MAX_STEPS)?;
            Ok(modes.iter().take(query.modes).map(|m| Mode { omega: m.omega, sigma: m.sigma }).collect())
        }))
    }

    /// The chain's own equations at steady spin, no engine and no step
    /// ([`flexhub_chain::steady_spin_squares`] on the same nondimensional
    /// line-section chain): its modes in frequency order, `omega = sqrt(lambda)`
    /// or, for `lambda < 0`, `sigma = sqrt(-lambda)`. It does not depend on
    /// `dt`, unlike [`Family::modes_at`] (rapier's step map).
    fn model_modes(&self, query: &ModeQuery, eta: f64) -> FamilyResult<Vec<Mode>> {
        let spec = ChainSpec::nondimensional(query.plane, self.links, query.alpha, query.mu)?
            .with_section(Section::Line);
        let lambda = flexhub_chain::steady_spin_squares(&spec, eta)?;
        Ok(lambda
            .iter()
            .take(query.modes)
            .map(|&l| {
                if l >= 0.0 {
                    Mode { omega: l.sqrt(), sigma: 0.0 }
                } else {
                    Mode { omega: 0.0, sigma: (-l).sqrt() }
                }
            })
            .collect())
    }

    /// [`flexhub_rapier_chain::spinup()`] on the scene's profile (the step
    /// rounded down by the shared sub-step rule).
    fn spinup(&self, scene: &Scene) -> FamilyResult<Vec<SpinUpRow>> {
        no_gravity(scene, "the rapier chain is planar: it has no freedom along the spin axis for gravity")?;
        Ok(flexhub_rapier_chain::spinup(
            &self.scene_chain(scene)?,
            &scene.profile(),
            self.dt,
            scene.spinup.t_end,
        )?)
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
        let (modes, steps) = self.modes_nd(&query, case.omega * t, self.dt / t, max_steps)?;
        let m = modes[mode - 1];
        Ok(Measured { omega: m.omega_damped / t, sigma: m.sigma / t, steps })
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
