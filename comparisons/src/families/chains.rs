//! The two link-chain families: the MuJoCo 2.2.2 chain (`flexhub-mujoco`)
//! and the rapier chain (`flexhub-rapier-chain`), each behind [`Family`].
//!
//! Both chains are `N` rigid links on hinges with springs `2 EI/h` at the
//! root and `EI/h` between links (`h = l/N`): the same `flexhub-chain`
//! description (`Discretisation::RootSpring`), frequency errors `O(1/N^2)`,
//! always from below. The MuJoCo links are cylinders of radius `1e-3 l`,
//! the rapier links lines of mass (`Section::Line`).
//!
//! * [`MujocoChain`] (knobs: links `N <= 95`, MuJoCo integrator, step):
//!   frequencies by **linearisation** (`mjd_transitionFD` at steady spin,
//!   eigenvalues of the step map). [`Family::frequencies`] converts the phase
//!   per step with the integrator's dispersion relation (the chain's own
//!   frequency, no time error: `flexhub_mujoco::chain_frequencies`);
//!   [`Family::free_vibration`] reports what the simulation does,
//!   `omega = arg(lambda)/dt`, `sigma = ln|lambda|/dt` of the same step map
//!   (`lambda` of mode `k`), and counts the `4 (N + 1)` steps the
//!   finite-difference linearisation costs. A step map with spectral radius
//!   above `1 + 1e-6` makes every mode grow at the rate of its worst
//!   eigenvalue (round-off seeds it), which is what a run beyond
//!   semi-implicit Euler's limit `dt < 2 / omega_max` shows.
//! * [`RapierLinkChain`] (knobs: links `N`, step `dt`; rapier3d 0.36 in
//!   `f32`): frequencies from rapier's step map at steady spin, linearised
//!   by centred finite differences and each mode identified by MAC against
//!   the exact mode shape (`flexhub_rapier_chain::chain_modes`, the code
//!   `flexhub chain --engine rapier` runs; the rule is
//!   `flexhub_chain::modes`): mode `k` or a listed failure, never another
//!   mode. Both [`Family::frequencies`] (`|s|`) and
//!   [`Family::free_vibration`] (`Im s`, `Re s`) come from it (rapier's
//!   implicit springs have no separable time error). The f32 round-off
//!   lines at multiples of `2 eta` that made the former free-vibration fit
//!   return another mode do not depend on the perturbation and cancel in
//!   the centred difference. Runs are made in the nondimensional form
//!   (`l = rhoA = EI = 1`, the same chain rescaled) and cached per setting.
//!   Its [`Family::model_modes`] is not the step map but the chain's own
//!   equations (`flexhub_chain::steady_spin_squares`), the same at every
//!   `dt`: what says whether a growing run is the model's instability.

use super::{
    fmt_dt, kane_scene, no_gravity, Description, Family, FamilyError, FamilyResult, Measured, Mode,
    ModeQuery, ModesAt, SpinCase, Stepper,
};
use flexhub_beam::{Plane, Scene, SceneBeam, SpinProfile, SpinUpRow};
use flexhub_chain::ChainSpec;
use flexhub_mujoco::engine::{Data, Integrator as MjIntegrator, Model as MjModel};
use flexhub_mujoco::{ChainModel as MjSpec, HubDrive, Method};
use nalgebra::DMatrix;
use std::sync::OnceLock;

mod rapier;
pub use rapier::RapierLinkChain;

/// The beam the physical time steps refer to: `models/kane.toml`.
fn reference_beam() -> SceneBeam {
    static BEAM: OnceLock<SceneBeam> = OnceLock::new();
    *BEAM.get_or_init(|| {
        kane_scene().map(|s| s.beam).unwrap_or(SceneBeam {
            length: 10.0,
            rho_a: 1.2,
            ei: 14_000.0,
            ei_out: 14_000.0,
            tip_mass: 0.0,
            hub_radius: 0.0,
        })
    })
}

fn plane_ei(beam: &SceneBeam, plane: Plane) -> f64 {
    if plane == Plane::OutOfPlane {
        beam.ei_out
    } else {
        beam.ei
    }
}

/// Time scale `sqrt(rhoA l^4 / EI)` of `beam` in `plane` \[s\].
fn time_scale(beam: &SceneBeam, plane: Plane) -> f64 {
    (beam.rho_a * beam.length.powi(4) / plane_ei(beam, plane)).sqrt()
}

/// Allowed excess of a step map's spectral radius over 1 (finite-difference noise).
const RADIUS_TOL: f64 = 1e-6;

/// The time step of a MuJoCo chain setting.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum ChainStep {
    /// A fraction of semi-implicit Euler's stability limit `2 / omega_max`
    /// of the chain (`omega_max^2 = 48 EI / (rhoA h^4)`, the zig-zag mode);
    /// `0.25` is `flexhub-mujoco`'s default.
    Limit(f64),
    /// A fixed step \[s\] (for the nondimensional sweeps: in units of the
    /// time scale of `models/kane.toml`).
    Seconds(f64),
}

/// The MuJoCo 2.2.2 link chain: links, integrator, step.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MujocoChain {
    /// Links `N` (`1..=95`).
    pub links: usize,
    /// MuJoCo integrator.
    pub integrator: MjIntegrator,
    /// Time step.
    pub step: ChainStep,
}

impl MujocoChain {
    /// `N` links, Euler, the default step (a quarter of the Euler limit);
    /// another step or integrator by struct update
    /// (`MujocoChain { step, ..MujocoChain::new(n) }`).
    #[must_use]
    pub fn new(links: usize) -> Self {
        Self { links, integrator: MjIntegrator::Euler, step: ChainStep::Limit(0.25) }
    }

    /// The step of `spec` (`t_scale` converts seconds to the spec's time unit).
    fn dt_for(&self, spec: &MjSpec, t_scale: f64) -> f64 {
        match self.step {
            ChainStep::Limit(f) => f * 2.0 / spec.omega_max_estimate(),
            ChainStep::Seconds(s) => s / t_scale,
        }
    }

    /// The chain of a physical beam, in `plane`.
    fn physical(&self, beam: &SceneBeam, plane: Plane) -> FamilyResult<MjSpec> {
        let spec = MjSpec::new(ChainSpec::physical(
            plane,
            self.links,
            beam.length,
            beam.rho_a,
            plane_ei(beam, plane),
            beam.hub_radius,
            beam.tip_mass,
        )?)?;
        let dt = self.dt_for(&spec, 1.0);
        Ok(spec.with_timestep(dt)?.with_integrator(self.integrator))
    }
}

/// The oscillatory eigenvalues of one MuJoCo step at steady spin.
#[derive(Debug, Clone, PartialEq)]
pub struct StepModes {
    /// Per mode, ascending: `(arg(lambda)/dt, ln|lambda|/dt)` \[1/time\]
    /// (`sigma = 0` within the finite-difference noise `| |lambda| - 1 | <= 1e-6`).
    pub modes: Vec<(f64, f64)>,
    /// Spectral radius of the chain block.
    pub radius: f64,
    /// Time step \[time unit of the model\].
    pub dt: f64,
    /// Steps the centred finite differences took (`4 nv`).
    pub steps: usize,
}

/// Linearises one step of `model` (a chain generated from `spec`, or a file
/// with the same hub joint) at steady spin `omega`: `mjd_transitionFD`
/// (centred, `eps = 1e-6`), hub rows and columns dropped, eigenvalues.
///
/// # Errors
/// [`FamilyError::Mujoco`].
pub fn mujoco_step_modes(model: &MjModel, spec: &MjSpec, omega: f64) -> FamilyResult<StepModes> {
    let mut data = Data::new(model);
    let drive = HubDrive::new(model, spec, SpinProfile::Constant { omega })?;
    drive.place(&mut data);
    data.forward()?;
    let a = data.transition_matrix(1e-6, true)?;
    let nv = model.nv();
    let hub = drive.dof();
    let keep: Vec<usize> = (0..2 * nv).filter(|&i| i != hub && i != nv + hub).collect();
    let chain = DMatrix::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])]);
    let eig = chain.complex_eigenvalues();
    let radius = eig.iter().map(|z| z.norm()).fold(0.0, f64::max);
    let dt = model.timestep();
    let mut osc: Vec<(f64, f64)> =
        eig.iter().filter(|z| z.im > 0.0).map(|z| (z.im.atan2(z.re), z.norm())).collect();
    osc.sort_by(|a, b| a.0.total_cmp(&b.0));
    let sigma = |r: f64| if (r - 1.0).abs() <= RADIUS_TOL { 0.0 } else { r.ln() / dt };
    Ok(StepModes {
        modes: osc.iter().map(|&(th, r)| (th / dt, sigma(r))).collect(),
        radius,
        dt,
        steps: 4 * nv,
    })
}

fn integrator_name(i: MjIntegrator) -> &'static str {
    i.mjcf_name()
}

impl Family for MujocoChain {
    /// The step `dt` on the beam of `models/kane.toml`.
    fn describe(&self) -> Description {
        let (label_dt, knob_dt) = match self.step {
            ChainStep::Limit(f) if (f - 0.25).abs() < 1e-12 => (String::new(), format!("{f}*euler_limit")),
            ChainStep::Limit(f) => (format!(" dt={f}lim"), format!("{f}*euler_limit")),
            ChainStep::Seconds(s) => (String::new(), fmt_dt(s)),
        };
        let (links, integrator) = (self.links, integrator_name(self.integrator));
        let beam = reference_beam();
        Description {
            family: "MuJoCo chain",
            label: format!("MuJoCo {integrator}{label_dt} N={links}"),
            knobs: format!("links={links};integrator={integrator};dt={knob_dt}"),
            dt: self.physical(&beam, Plane::InPlane).map_or(f64::NAN, |s| s.options.timestep),
        }
    }

    /// `flexhub_mujoco::chain_frequencies` by linearisation (no time error).
    fn modes_at(&self, query: &ModeQuery) -> FamilyResult<ModesAt<'_>> {
        let spec = MjSpec::new(ChainSpec::nondimensional(query.plane, self.links, query.alpha, query.mu)?)?;
        let dt = self.dt_for(&spec, time_scale(&reference_beam(), query.plane));
        let spec = spec.with_timestep(dt)?.with_integrator(self.integrator);
        let modes = query.modes.min(self.links);
        Ok(Box::new(move |eta| {
            let w = flexhub_mujoco::chain_frequencies(&spec, eta, modes, Method::Linearise)?;
            Ok(w.into_iter().map(|omega| Mode { omega, sigma: 0.0 }).collect())
        }))
    }

    /// [`flexhub_mujoco::spinup`] on the scene's profile (the step rounded
    /// down by the shared sub-step rule).
    fn spinup(&self, scene: &Scene) -> FamilyResult<Vec<SpinUpRow>> {
        no_gravity(scene, "the MuJoCo chain is planar: it has no freedom along the spin axis for gravity")?;
        let spec = self.physical(&scene.beam, Plane::InPlane)?;
        Ok(flexhub_mujoco::spinup(&spec, &scene.profile(), scene.spinup.t_end)?)
    }

    fn free_vibration(&self, case: &SpinCase, mode: usize, _max_steps: usize) -> FamilyResult<Measured> {
        let spec = self.physical(&case.beam, case.plane)?;
        let model = MjModel::from_xml_str(&spec.to_mjcf()?)?;
        let m = mujoco_step_modes(&model, &spec, case.omega)?;
        let &(omega, sigma) = m
            .modes
            .get(mode.wrapping_sub(1))
            .ok_or(FamilyError::StepMapModes { found: m.modes.len(), mode })?;
        let sigma = if m.radius > 1.0 + RADIUS_TOL { sigma.max(m.radius.ln() / m.dt) } else { sigma };
        Ok(Measured { omega, sigma, steps: m.steps })
    }

    fn stepper(&self, case: &SpinCase) -> FamilyResult<Stepper<'_>> {
        let spec = self.physical(&case.beam, case.plane)?;
        let model = MjModel::from_xml_str(&spec.to_mjcf()?)?;
        // `Data` borrows its model; the model (a few hundred kB) lives for
        // the rest of the process, once per timed setting.
        let model: &'static MjModel = Box::leak(Box::new(model));
        let mut data = Data::new(model);
        let mut drive = HubDrive::new(model, &spec, SpinProfile::Constant { omega: case.omega })?;
        drive.place(&mut data);
        let hub = drive.dof();
        for (i, v) in data.qvel_mut().iter_mut().enumerate() {
            if i != hub {
                *v = 1e-3;
            }
        }
        data.forward()?;
        Ok(Box::new(move || Ok(drive.step(&mut data)?)))
    }
}
