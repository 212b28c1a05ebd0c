//! The rapier-hooked beam as a report family: the modal beam of
//! [`ModalBeam`] attached through `flexhub_rapier::flex_body` to a
//! position-based kinematic hub in a rapier `PhysicsWorld`, each step the
//! hook's step and then rapier's.
//!
//! The hub is *prescribed*: the kinematic body follows the spin angle and
//! the beam is given the same `Omega(t)` in f64, so the hooked beam must
//! reproduce the standalone beam to round-off (`flexhub-rapier`'s
//! `tests/hook_prescribed.rs` checks it); the report shows it on the same
//! plots, and its cost is the standalone beam's plus the hook's
//! book-keeping plus a rapier step of a one-body world — what a game pays.

use super::{Family, FamilyError, Measured, ModalBeam, Mode, ModeQuery, ModesAt, SpinCase, Stepper};
use flexhub_beam::{Integrator, Scene, SpinupRow};
use flexhub_rapier::flex_body::{hook_frequencies, hook_spinup, FlexBodyHandle, FlexBodySet};
use flexhub_rapier::rapier::dynamics::{RigidBodyBuilder, RigidBodyHandle};
use flexhub_rapier::rapier::math::{Pose, Real, Rotation, Vector};
use flexhub_rapier::rapier::pipeline::PhysicsWorld;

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

/// A one-body rapier world with the beam of `start` hooked on a kinematic hub
/// spinning at the constant rate `omega` about `z`.
struct World {
    world: PhysicsWorld,
    hub: RigidBodyHandle,
    beams: FlexBodySet,
    handle: FlexBodyHandle,
    omega: f64,
    step: usize,
    h: f64,
}

impl World {
    fn new(beam: flexhub_beam::FlexBeam, omega: f64, h: f64) -> Result<Self, FamilyError> {
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        world.integration_parameters.dt = h as Real;
        let hub = world.insert_body(RigidBodyBuilder::kinematic_position_based());
        let mut beams = FlexBodySet::new();
        let handle = beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders)?;
        let motion = flexhub_beam::BaseMotion::spin_z(omega, 0.0);
        beams.prescribe(handle, &world.bodies, move |_| motion)?;
        Ok(Self { world, hub, beams, handle, omega, step: 0, h })
    }

    fn advance(&mut self) -> Result<(), FamilyError> {
        let t0 = self.step as f64 * self.h;
        self.beams.set_time(self.handle, t0)?;
        let angle = self.omega * (t0 + self.h);
        self.world.bodies[self.hub].set_next_kinematic_position(Pose::from_rotation(
            Rotation::from_axis_angle(Vector::Z, angle as Real),
        ));
        self.beams.step(self.h, self.world.gravity, &mut self.world.bodies)?;
        self.world.step();
        self.step += 1;
        Ok(())
    }
}

impl Family for HookedModalBeam {
    fn family(&self) -> &'static str {
        "rapier-hooked beam"
    }

    fn label(&self) -> String {
        let (model, basis) = self.beam.names();
        format!("hooked {model} {basis} n={}", self.beam.n)
    }

    fn knobs(&self) -> String {
        format!("{};host=rapier kinematic hub", self.beam.knobs())
    }

    fn dt(&self) -> f64 {
        self.beam.dt
    }

    /// `flexhub_rapier::flex_body::hook_frequencies`: zero crossings of a
    /// free vibration simulated through the hook (64 steps per period,
    /// 32 periods, midpoint dispersion inverted; resolution below 1e-6).
    fn modes_at(&self, query: &ModeQuery) -> Result<ModesAt<'_>, FamilyError> {
        let builder = self.beam.nondimensional_builder(query.alpha, query.mu);
        let (plane, count) = (query.plane, query.modes.min(self.beam.n));
        Ok(Box::new(move |eta| {
            let f = hook_frequencies(builder, plane, eta, count)?;
            Ok(f.omega.iter().map(|&omega| Mode { omega, sigma: 0.0 }).collect())
        }))
    }

    /// `flexhub_rapier::flex_body::hook_spinup` (static basis).
    fn spinup(&self, scene: &Scene) -> Result<Vec<SpinupRow>, FamilyError> {
        if self.beam.basis != flexhub_beam::Basis::Static {
            return Err(FamilyError::Unsupported("the hooked spin-up driver uses the static basis"));
        }
        Ok(hook_spinup(scene, self.beam.model, self.beam.dt, scene.spinup.t_end, self.beam.n)?)
    }

    /// As [`ModalBeam`]'s (start in the model's mode, fit the one-step
    /// map), with every step taken through the hook and rapier.
    fn free_vibration(
        &self,
        case: &SpinCase,
        mode: usize,
        max_steps: usize,
    ) -> Result<Measured, FamilyError> {
        let start = self.beam.mode_start(case, mode, max_steps)?;
        let h = self.beam.dt;
        let mut w = World::new(start.beam.clone(), case.omega, h)?;
        let mut xs = Vec::with_capacity(start.steps + 1);
        xs.push(start.sample(w.beams[w.handle].beam()));
        for _ in 0..start.steps {
            w.advance()?;
            let z = start.sample(w.beams[w.handle].beam());
            xs.push(z);
            if z[0].hypot(z[1]) > 1e8 {
                break;
            }
        }
        start.fit(&xs, h)
    }

    fn stepper(&self, case: &SpinCase) -> Result<Stepper<'_>, FamilyError> {
        let start = self.beam.mode_start(case, 1, 1)?;
        let mut w = World::new(start.beam, case.omega, self.beam.dt)?;
        Ok(Box::new(move || w.advance()))
    }
}
