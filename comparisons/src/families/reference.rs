//! The geometrically exact reference beam (`flexhub-reference`) as a
//! family: the time-domain truth of the spin-up section, with `N` ANCF
//! elements and step `dt` as its knobs.

use super::{FamilyError, FamilyResult, Measured, Mode, ModeQuery, ModesAt, SpinCase, Stepper};
use crate::families::{fmt_dt, Description, Family};
use flexhub_beam::{Scene, SpinUpRow};
use flexhub_exact::Problem;
use flexhub_reference::{modal, Drive, ReferenceBeam, ReferenceRun, DEFAULT_EA_RATIO};

/// One setting of the reference beam: `elements` elements, step `dt`,
/// `K = EA l^2 / EI` at [`DEFAULT_EA_RATIO`] (nearly inextensible).
#[derive(Debug, Clone, Copy)]
pub struct ReferenceFamily {
    /// Elements `N`.
    pub elements: usize,
    /// Step \[s\].
    pub dt: f64,
}

impl Family for ReferenceFamily {
    /// The step is a knob, not in the label: the step study's points
    /// share the label of the space study's point they refine.
    fn describe(&self) -> Description {
        let knobs =
            format!("elements={};dt={};ea_ratio={DEFAULT_EA_RATIO:e}", self.elements, fmt_dt(self.dt));
        let label = format!("reference N={}", self.elements);
        Description { family: "reference beam", label, knobs, dt: self.dt }
    }

    /// Linearised about the steady spin (`flexhub_reference::modal`).
    fn modes_at(&self, query: &ModeQuery) -> FamilyResult<ModesAt<'_>> {
        let q = *query;
        Ok(Box::new(move |eta| {
            let problem = Problem { plane: q.plane, eta, alpha: q.alpha, mu: q.mu };
            let modes = modal(&problem, self.elements, DEFAULT_EA_RATIO, q.modes)?;
            Ok(modes.into_iter().map(|m| Mode { omega: m.omega, sigma: m.sigma }).collect())
        }))
    }

    /// [`ReferenceBeam::spinup`] on the scene's beam and profile.
    fn spinup(&self, scene: &Scene) -> FamilyResult<Vec<SpinUpRow>> {
        let beam = ReferenceBeam::new(scene.beam).elements(self.elements).gravity(scene.spinup.gravity);
        Ok(beam.spinup(&scene.profile(), self.dt, scene.spinup.t_end)?)
    }

    fn free_vibration(&self, _case: &SpinCase, _mode: usize, _max_steps: usize) -> FamilyResult<Measured> {
        Err(FamilyError::Unsupported("the reference beam answers frequencies by linearisation only"))
    }

    /// From rest at the constant spin of `case` (no gravity): the beam
    /// stretches and vibrates axially, so every step runs its Newton loop.
    fn stepper(&self, case: &SpinCase) -> FamilyResult<Stepper<'_>> {
        let beam = ReferenceBeam::new(case.beam).elements(self.elements);
        let mut run = ReferenceRun::new(&beam)?;
        let drive = Drive { omega: case.omega, omega_dot: 0.0, gravity: [0.0; 3] };
        let h = self.dt;
        Ok(Box::new(move || {
            run.step(h, &drive)?;
            Ok(())
        }))
    }
}
