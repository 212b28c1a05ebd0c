//! Prescribing the hub's motion: the hub servo following a
//! [`SpinProfile`] (flexhub-beam's, shared by every backend), and the
//! spin-up run built on it ([`spinup`]).
//!
//! MuJoCo has no prescribed-motion joint, so the hub is a hinge with a
//! huge armature `I_a = armature_ratio * J` (see `flexhub_chain::mjcf`) driven by
//! a generalised torque, recomputed before every step,
//! ```text
//! tau = I (Omega_ref(t + dt) - Omega_ref(t)) / dt          feed-forward
//!     + I (w_c^2 (theta_ref - theta) + 2 w_c (Omega_ref - Omega))   servo
//! ```
//! with `I = I_a + J_hub + J` the hub's total inertia about its axis for the
//! straight beam. The feed-forward uses the reference's difference quotient
//! over the step, which is the acceleration the (semi-implicit Euler)
//! velocity update needs to land on `Omega_ref(t + dt)`. The beam's reaction
//! beyond the rigid `J` enters the hub only through `1 / I`, i.e. at relative
//! order `1 / armature_ratio`, and the critically damped servo (`w_c =
//! 0.1 / dt`, well inside the explicit stability limit `w_c dt < 1`) removes
//! the drift. [`HubDrive::tracking`] measures what is left.

use flexhub_beam::{SpinProfile, SpinUpClock, SpinUpRow};

use crate::engine::{Data, Model, ObjKind};
use crate::{ChainModel, MujocoError};

/// Largest hub-tracking errors seen so far.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct Tracking {
    /// `max |theta - theta_ref|` \[rad\].
    pub angle: f64,
    /// `max |Omega - Omega_ref|` \[rad/s\].
    pub rate: f64,
}

/// Drives a chain model's hub along a [`SpinProfile`].
#[derive(Debug, Clone)]
pub struct HubDrive {
    profile: SpinProfile,
    dof: usize,
    qadr: usize,
    inertia: f64,
    bandwidth: f64,
    tracking: Tracking,
}

impl HubDrive {
    /// Servo for the hub joint `"hub"` of a model generated from `spec`.
    ///
    /// # Errors
    /// [`MujocoError::UnknownName`] if the model has no `hub` joint;
    /// [`MujocoError::InvalidParameter`] for a non-finite profile.
    pub fn new(model: &Model, spec: &ChainModel, profile: SpinProfile) -> Result<Self, MujocoError> {
        profile.validate()?;
        let joint = model.id(ObjKind::Joint, "hub")?;
        let dof = model.joint_dof(joint);
        let qadr = model.joint_qpos(joint);
        // armature + hub body's own izz (written as J) + rigid beam J.
        let inertia = model.dof_armature()[dof] + 2.0 * spec.axial_inertia();
        Ok(Self {
            profile,
            dof,
            qadr,
            inertia,
            bandwidth: 0.1 / model.timestep(),
            tracking: Tracking::default(),
        })
    }

    /// The profile being followed.
    pub fn profile(&self) -> &SpinProfile {
        &self.profile
    }

    /// Index of the hub DOF in `qvel`.
    pub fn dof(&self) -> usize {
        self.dof
    }

    /// Hub angle \[rad\] in `data`.
    pub fn angle(&self, data: &Data<'_>) -> f64 {
        data.qpos()[self.qadr]
    }

    /// Put the hub on its reference (angle and rate) at `data.time()`,
    /// leaving the chain's joint coordinates as they are (they are relative
    /// to the hub, so a straight chain at rest relative to the hub is the
    /// steady-spin state).
    pub fn place(&self, data: &mut Data<'_>) {
        let t = data.time();
        data.qpos_mut()[self.qadr] = self.profile.angle(t);
        data.qvel_mut()[self.dof] = self.profile.rate(t);
    }

    /// Set the hub torque for the coming step and take it.
    ///
    /// # Errors
    /// As [`Data::step`].
    pub fn step(&mut self, data: &mut Data<'_>) -> Result<(), MujocoError> {
        let t = data.time();
        let dt = data.model().timestep();
        let p = &self.profile;
        let e = p.angle(t) - data.qpos()[self.qadr];
        let ed = p.rate(t) - data.qvel()[self.dof];
        self.tracking.angle = self.tracking.angle.max(e.abs());
        self.tracking.rate = self.tracking.rate.max(ed.abs());
        let wc = self.bandwidth;
        let ff = (p.rate(t + dt) - p.rate(t)) / dt;
        data.qfrc_applied_mut()[self.dof] = self.inertia * (ff + wc * wc * e + 2.0 * wc * ed);
        data.step()
    }

    /// Largest tracking errors over the steps taken so far (sampled before
    /// each step).
    pub fn tracking(&self) -> Tracking {
        self.tracking
    }
}

/// Tip `(in-plane, axial)` displacement \[m\] in the hub's rotating frame,
/// relative to the undeformed tip `(R + l, 0, 0)`: in-plane positive in
/// the direction of rotation, axial positive outward (the chain only
/// shortens).
fn tip_deflection(data: &Data<'_>, drive: &HubDrive, spec: &ChainModel, tip_site: usize) -> (f64, f64, f64) {
    let th = drive.angle(data);
    let p = &data.site_xpos()[3 * tip_site..3 * tip_site + 3];
    let (s, c) = th.sin_cos();
    (-s * p[0] + c * p[1], c * p[0] + s * p[1] - (spec.chain.hub_radius + spec.chain.length), p[2])
}

/// The spin-up of `spec` with its hub on `profile`, one [`SpinUpRow`] per
/// [`flexhub_beam::SPINUP_OUTPUT_INTERVAL`] from the straight chain at
/// rest relative to the hub up to `t_end` \[s\]. The model's time step
/// `spec.options.timestep` is rounded down by the sub-step rule
/// ([`SpinUpClock`], as every backend's spin-up).
///
/// # Errors
/// As [`spinup_tracked`].
pub fn spinup(spec: &ChainModel, profile: &SpinProfile, t_end: f64) -> Result<Vec<SpinUpRow>, MujocoError> {
    Ok(spinup_tracked(spec, profile, t_end)?.0)
}

/// [`spinup`], with the hub-tracking errors over the whole run.
///
/// # Errors
/// [`MujocoError::InvalidParameter`] for a bad `t_end` or profile or a run
/// of more than [`flexhub_beam::SPINUP_MAX_STEPS`] steps; a model that does
/// not load; [`MujocoError::Unstable`] if MuJoCo warned (the run is then
/// discarded).
pub fn spinup_tracked(
    spec: &ChainModel,
    profile: &SpinProfile,
    t_end: f64,
) -> Result<(Vec<SpinUpRow>, Tracking), MujocoError> {
    spec.validate()?;
    let clock = SpinUpClock::new(spec.options.timestep, t_end)?;
    let spec = spec.clone().with_timestep(clock.h)?;
    let model = Model::from_xml_str(&spec.to_mjcf()?)?;
    let tip = model.id(ObjKind::Site, "tip")?;
    let drive = HubDrive::new(&model, &spec, profile.clone())?;
    let mut data = Data::new(&model);
    drive.place(&mut data);
    let mut state = (data, drive);
    let rows = clock.run(
        &mut state,
        |(data, drive), _| drive.step(data),
        |(data, drive)| {
            // site_xpos is from the start of the step just taken; refresh.
            data.forward()?;
            Ok(tip_deflection(data, drive, &spec, tip))
        },
    )?;
    Ok((rows, state.1.tracking()))
}
