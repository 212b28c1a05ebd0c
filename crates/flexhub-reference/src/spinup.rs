//! The spin-up experiment on the reference beam: the workspace's one
//! [`SpinProfile`], [`SpinUpClock`] and [`SpinUpRow`], so its rows line up
//! with every other model's sample for sample.

use crate::mesh::Mesh;
use crate::step::{Drive, State, StepInfo, Stepper};
use crate::{ReferenceBeam, ReferenceError};
pub use flexhub_beam::rotating_gravity;
use flexhub_beam::{SpinProfile, SpinUpClock, SpinUpRow};
use flexhub_check::finite;
use flexhub_exact::{Plane, Section};

/// The hub's motion at `t` \[s\] from a profile, gravity turned into the
/// rotating frame; every value checked finite.
///
/// # Errors
/// [`ReferenceError::InvalidParameter`] naming `omega`, `omega_dot` or
/// `theta` when the profile gives a non-finite value.
pub fn drive_at(profile: &SpinProfile, gravity: [f64; 3], t: f64) -> Result<Drive, ReferenceError> {
    let omega = finite("omega", profile.rate(t))?;
    let omega_dot = finite("omega_dot", profile.acceleration(t))?;
    let theta = finite("theta", profile.angle(t))?;
    Ok(Drive { omega, omega_dot, gravity: rotating_gravity(gravity, theta) })
}

/// A running reference beam: mesh, state and integrator.
#[derive(Debug, Clone)]
pub struct ReferenceRun {
    mesh: Mesh,
    /// The state in the rotating frame.
    pub state: State,
    stepper: Stepper,
}

impl ReferenceRun {
    /// The beam straight and at rest at `t = 0`.
    ///
    /// # Errors
    /// As [`ReferenceBeam::validate`].
    pub fn new(beam: &ReferenceBeam) -> Result<Self, ReferenceError> {
        beam.validate()?;
        Ok(Self::on(Mesh::new(beam)))
    }

    /// The beam straight and at rest at `t = 0`, its section varying as
    /// `table` ([`Mesh::with_table`]: the `EI` of `plane` in every
    /// direction, exact for a spin-up in the plane of rotation).
    ///
    /// # Errors
    /// As [`ReferenceBeam::validate`].
    pub fn with_table(beam: &ReferenceBeam, table: &Section, plane: Plane) -> Result<Self, ReferenceError> {
        beam.validate()?;
        Ok(Self::on(Mesh::with_table(beam, table, plane)))
    }

    /// The beam straight and at rest at `t = 0`, its section varying as
    /// `table` with both bending columns ([`Mesh::with_section`]: flap
    /// `EI(x)` out of the plane of rotation, edge `EI(x)` in it, theory T3b).
    ///
    /// # Errors
    /// As [`ReferenceBeam::validate`].
    pub fn with_section(beam: &ReferenceBeam, table: &Section) -> Result<Self, ReferenceError> {
        beam.validate()?;
        Ok(Self::on(Mesh::with_section(beam, table)))
    }

    fn on(mesh: Mesh) -> Self {
        Self { state: State::at_rest(&mesh), stepper: Stepper::new(&mesh), mesh }
    }

    /// Runs this beam from its state under the hub's spin `profile` and
    /// `gravity` (inertial frame), as [`ReferenceBeam::spinup`].
    ///
    /// # Errors
    /// As [`ReferenceBeam::spinup`].
    pub fn spinup(
        mut self,
        profile: &SpinProfile,
        gravity: [f64; 3],
        dt: f64,
        t_end: f64,
    ) -> Result<Vec<SpinUpRow>, ReferenceError> {
        profile.validate()?;
        let clock = SpinUpClock::new(dt, t_end)?;
        clock.run(
            &mut self,
            |run, t0| {
                run.state.t = t0;
                let drive = drive_at(profile, gravity, t0 + 0.5 * clock.h)?;
                run.step(clock.h, &drive).map(|_| ())
            },
            |run| Ok(run.tip()),
        )
    }

    /// The mesh.
    #[must_use]
    pub fn mesh(&self) -> &Mesh {
        &self.mesh
    }

    /// One step of `h` \[s\] under `drive` (the hub's motion at the step's
    /// midpoint).
    ///
    /// # Errors
    /// As [`Stepper::step`].
    pub fn step(&mut self, h: f64, drive: &Drive) -> Result<StepInfo, ReferenceError> {
        self.stepper.step(&self.mesh, &mut self.state, h, drive)
    }

    /// Tip displacement in the rotating frame: `(in-plane y, axial x - (R + l),
    /// out-of-plane z)` \[m\].
    #[must_use]
    pub fn tip(&self) -> (f64, f64, f64) {
        let t = self.mesh.tip_index();
        (self.state.d[t + 1], self.state.d[t], self.state.d[t + 2])
    }
}

impl ReferenceBeam {
    /// Simulates the beam from rest under the hub's spin `profile` with
    /// steps of the largest `0.01 s / k <= dt` up to `t_end` \[s\], one
    /// [`SpinUpRow`] per 0.01 s (tip displacement in the rotating frame:
    /// `tip_inplane = y`, `tip_axial = x - (R + l)`, `tip_outofplane = z`).
    ///
    /// # Errors
    /// The checks of [`ReferenceBeam::validate`], of [`SpinUpClock::new`]
    /// and of the profile, and a step's [`ReferenceError::NoConvergence`]
    /// or [`ReferenceError::Singular`].
    pub fn spinup(
        &self,
        profile: &SpinProfile,
        dt: f64,
        t_end: f64,
    ) -> Result<Vec<SpinUpRow>, ReferenceError> {
        ReferenceRun::new(self)?.spinup(profile, self.gravity, dt, t_end)
    }
}
