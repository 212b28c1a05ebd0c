//! The rapier-hooked beam as a report family: the modal beam of
//! [`ModalBeam`] attached through `flexhub_rapier::flex_body` to a
//! position-based kinematic hub in a rapier `PhysicsWorld`, each step the
//! hook's step and then rapier's.
//!
//! The hub is *prescribed*: the kinematic body follows the spin angle and
//! the beam is given the same `Omega(t)` in f64, so the hooked beam must
//! reproduce the standalone beam to round-off (`tests/hook_prescribed.rs`
//! checks it); the report shows it on the same plots, and its cost is the
//! standalone beam's plus the hook's book-keeping plus a rapier step of a
//! one-body world — what a game pays. The world and the two experiments
//! (spin-up, free-vibration frequencies) are in [`experiments`].

use super::{
    no_gravity, Description, Family, FamilyError, FamilyResult, Measured, ModalBeam, Mode, ModeQuery,
    ModesAt, SpinCase, Stepper,
};
use flexhub_beam::{Integrator, Scene, SpinProfile, SpinUpRow};

pub mod experiments;
use experiments::{hook_frequencies, hook_spinup, HookedHub};

/// The hooked beam: a [`ModalBeam`] setting (implicit midpoint) on a
/// prescribed rapier hub.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct HookedModalBeam {
    /// The beam's setting (its integrator must be the implicit midpoint rule,
    /// the hook's coupled scheme).
    pub beam: ModalBeam,
}

impl HookedModalBeam {
    /// The hooked version of `beam`.
    #[must_use]
    pub fn new(beam: ModalBeam) -> Self {
        Self { beam: beam.integrator(Integrator::ImplicitMidpoint) }
    }
}

/// A [`HookedHub`] at the constant spin `omega`, stepped `h` at a time.
struct World {
    hooked: HookedHub,
    step: usize,
    h: f64,
}

impl World {
    fn new(beam: flexhub_beam::FlexBeam, omega: f64, h: f64) -> FamilyResult<Self> {
        let hooked = HookedHub::new(beam, SpinProfile::Constant { omega }, h)?;
        Ok(Self { hooked, step: 0, h })
    }

    fn advance(&mut self) -> FamilyResult<()> {
        self.hooked.step(self.step as f64 * self.h, self.h)?;
        self.step += 1;
        Ok(())
    }
}

impl Family for HookedModalBeam {
    fn describe(&self) -> Description {
        let (model, basis) = self.beam.names();
        Description {
            family: "rapier-hooked beam",
            label: format!("hooked {model} {basis} n={}", self.beam.n),
            knobs: format!("{};host=rapier kinematic hub", self.beam.knobs()),
            dt: self.beam.dt,
        }
    }

    /// [`hook_frequencies`]: zero crossings of a
    /// free vibration simulated through the hook (64 steps per period,
    /// 32 periods, midpoint dispersion inverted; resolution below 1e-6).
    fn modes_at(&self, query: &ModeQuery) -> FamilyResult<ModesAt<'_>> {
        let builder = self.beam.nondimensional_builder(query.alpha, query.mu);
        let (plane, count) = (query.plane, query.modes.min(self.beam.n));
        Ok(Box::new(move |eta| {
            let f = hook_frequencies(builder, plane, eta, count)?;
            Ok(f.omega.iter().map(|&omega| Mode { omega, sigma: 0.0 }).collect())
        }))
    }

    /// [`hook_spinup`] (static basis).
    fn spinup(&self, scene: &Scene) -> FamilyResult<Vec<SpinUpRow>> {
        no_gravity(scene, "the hooked spin-up driver's rapier world has no gravity")?;
        if self.beam.basis != flexhub_beam::Basis::Static {
            return Err(FamilyError::Unsupported("the hooked spin-up driver uses the static basis"));
        }
        Ok(hook_spinup(scene, self.beam.model, self.beam.dt, scene.spinup.t_end, self.beam.n)?)
    }

    /// As [`ModalBeam`]'s (start in the model's mode, fit the one-step
    /// map), with every step taken through the hook and rapier.
    fn free_vibration(&self, case: &SpinCase, mode: usize, max_steps: usize) -> FamilyResult<Measured> {
        let start = self.beam.mode_start(case, mode, max_steps)?;
        let h = self.beam.dt;
        let mut w = World::new(start.beam.clone(), case.omega, h)?;
        let mut xs = Vec::with_capacity(start.steps + 1);
        xs.push(start.sample(w.hooked.beam()));
        for _ in 0..start.steps {
            w.advance()?;
            let z = start.sample(w.hooked.beam());
            xs.push(z);
            if z[0].hypot(z[1]) > 1e8 {
                break;
            }
        }
        start.fit(&xs, h)
    }

    fn stepper(&self, case: &SpinCase) -> FamilyResult<Stepper<'_>> {
        let start = self.beam.mode_start(case, 1, 1)?;
        let mut w = World::new(start.beam, case.omega, self.beam.dt)?;
        Ok(Box::new(move || w.advance()))
    }
}
