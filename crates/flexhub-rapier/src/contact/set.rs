//! The set of capsule chains: which beams collide, their settings, and
//! the contact step (shapes, detection, loads, impulses).

use super::{FlexBodyGeometry, FlexBodyShape, FlexContact, FlexContactSettings};
use crate::convert::vec_out;
use crate::flex_body::{FlexBodyError, FlexBodyHandle, FlexBodySet};
use crate::rapier::dynamics::{RigidBodyHandle, RigidBodySet};
use crate::rapier::geometry::{ColliderHandle, ColliderSet};
use crate::rapier::pipeline::PhysicsWorld;
use nalgebra::Vector3;

/// A raw parry contact before the loads are resolved.
#[derive(Debug, Clone, Copy)]
pub(super) struct Raw {
    pub(super) entry: usize,
    pub(super) collider: ColliderHandle,
    pub(super) segment: usize,
    pub(super) point: Vector3<f64>,
    pub(super) normal: Vector3<f64>,
    pub(super) depth: f64,
}

/// The collision shapes of hooked beams and their contacts with a rapier scene.
#[derive(Debug, Default)]
pub struct FlexContactSet {
    pub(super) settings: FlexContactSettings,
    pub(super) entries: Vec<FlexBodyGeometry>,
    pub(super) raw: Vec<Raw>,
    pub(super) contacts: Vec<FlexContact>,
    /// Generalised impulses of the step, 2n per entry, flat.
    pub(super) impulses: Vec<f64>,

    pub(super) offsets: Vec<usize>,
    /// `(body, impulse, point)` for dynamic bodies, world.
    pub(super) body_impulses: Vec<(RigidBodyHandle, Vector3<f64>, Vector3<f64>)>,
    pub(super) scratch: Vec<f64>,
}

impl FlexContactSet {
    /// An empty set with `settings`.
    ///
    /// # Errors
    /// [`FlexBodyError::InvalidParameter`] for a bad setting.
    pub fn new(settings: FlexContactSettings) -> Result<Self, FlexBodyError> {
        settings.validate()?;
        Ok(Self { settings, ..Self::default() })
    }

    /// The contact settings.
    #[must_use]
    pub fn settings(&self) -> &FlexContactSettings {
        &self.settings
    }

    /// Replaces the settings.
    ///
    /// # Errors
    /// [`FlexBodyError::InvalidParameter`] for a bad setting (nothing changes).
    pub fn set_settings(&mut self, settings: FlexContactSettings) -> Result<(), FlexBodyError> {
        settings.validate()?;
        self.settings = settings;
        Ok(())
    }

    /// Gives the beam `handle` a chain of capsules (`shape`), placed on its
    /// current deflection.
    ///
    /// # Errors
    /// [`FlexBodyError::InvalidParameter`] for a zero, negative or
    /// non-finite radius, [`FlexBodyError::AlreadyAttached`],
    /// [`FlexBodyError::MissingBeam`] / [`FlexBodyError::MissingBody`] for a missing beam or host,
    /// [`FlexBodyError::Beam`] for zero (or more than
    /// [`MAX_SEGMENTS`](super::MAX_SEGMENTS)) segments (the beam's
    /// [`flexhub_beam::CentrelineTable`] refuses them) and when the rebuilt
    /// shapes do not match the beam.
    pub fn insert(
        &mut self,
        beams: &FlexBodySet,
        bodies: &RigidBodySet,
        handle: FlexBodyHandle,
        shape: FlexBodyShape,
    ) -> Result<(), FlexBodyError> {
        if self.entries.iter().any(|g| g.handle == handle) {
            return Err(FlexBodyError::AlreadyAttached(handle));
        }
        let hooked = beams.get(handle).ok_or(FlexBodyError::MissingBeam(handle))?;
        let mut g = FlexBodyGeometry::new(handle, hooked.beam(), &shape)?;
        g.update(hooked, hooked.base_pose(bodies)?);
        self.entries.push(g);
        self.offsets.clear();
        let mut off = 0;
        for g in &self.entries {
            self.offsets.push(off);
            off += 2 * g.modes;
        }
        self.impulses.resize(off, 0.0);
        let widest = self.entries.iter().map(|g| g.modes).max().unwrap_or(0);
        self.scratch.resize(6 * widest, 0.0);
        Ok(())
    }

    /// Removes a beam's shapes; false if it had none.
    pub fn remove(&mut self, handle: FlexBodyHandle) -> bool {
        let before = self.entries.len();
        self.entries.retain(|g| g.handle != handle);
        let mut off = 0;
        self.offsets.clear();
        for g in &self.entries {
            self.offsets.push(off);
            off += 2 * g.modes;
        }
        self.impulses.truncate(off);
        before != self.entries.len()
    }

    /// The capsule chain of a beam.
    #[must_use]
    pub fn geometry(&self, handle: FlexBodyHandle) -> Option<&FlexBodyGeometry> {
        self.entries.iter().find(|g| g.handle == handle)
    }

    /// Every beam's capsule chain.
    pub fn iter(&self) -> impl Iterator<Item = &FlexBodyGeometry> {
        self.entries.iter()
    }

    /// The contacts found (and loaded) by the last [`FlexContactSet::step`].
    #[must_use]
    pub fn contacts(&self) -> &[FlexContact] {
        &self.contacts
    }

    /// The generalised impulse `dt Q` (2n, `[J_y; J_z]`) \[N s\] the last
    /// [`FlexContactSet::step`] applied to a beam's modes.
    #[must_use]
    pub fn generalized_impulse(&self, handle: FlexBodyHandle) -> Option<&[f64]> {
        let e = self.entries.iter().position(|g| g.handle == handle)?;
        Some(&self.impulses[self.offsets[e]..self.offsets[e] + 2 * self.entries[e].modes])
    }

    /// Moves every capsule chain onto its beam's current deflection and
    /// host pose (G1; no allocation).
    ///
    /// # Errors
    /// [`FlexBodyError::MissingBeam`] / [`FlexBodyError::MissingBody`] if a beam or its host is gone.
    pub fn update_shapes(&mut self, beams: &FlexBodySet, bodies: &RigidBodySet) -> Result<(), FlexBodyError> {
        for g in &mut self.entries {
            let hooked = beams.get(g.handle).ok_or(FlexBodyError::MissingBeam(g.handle))?;
            g.update(hooked, hooked.base_pose(bodies)?);
        }
        Ok(())
    }

    /// Convenience: [`FlexContactSet::step`] with the world's `dt`, then
    /// [`FlexBodySet::step_world`] (the beams' step and rapier's).
    ///
    /// # Errors
    /// As [`FlexContactSet::step`] and [`FlexBodySet::step`].
    pub fn step_world(
        &mut self,
        beams: &mut FlexBodySet,
        world: &mut PhysicsWorld,
    ) -> Result<(), FlexBodyError> {
        let dt = f64::from(world.integration_parameters.dt);
        self.step(dt, beams, &mut world.bodies, &world.colliders)?;
        beams.step_world(world)?;
        Ok(())
    }

    /// Finds the contacts of every beam with the colliders and applies
    /// their impulses for a step of `dt` \[s\] (module docs): call once per
    /// frame *before* [`FlexBodySet::step`] and rapier's step, with the same `dt`.
    ///
    /// # Errors
    /// [`FlexBodyError::InvalidParameter`] for a bad `dt`,
    /// [`FlexBodyError::MissingBeam`] / [`FlexBodyError::MissingBody`] if a beam or body is gone.
    pub fn step(
        &mut self,
        dt: f64,
        beams: &mut FlexBodySet,
        bodies: &mut RigidBodySet,
        colliders: &ColliderSet,
    ) -> Result<(), FlexBodyError> {
        flexhub_check::positive("dt", dt)?;
        self.update_shapes(beams, bodies)?;
        self.raw.clear();
        self.contacts.clear();
        self.body_impulses.clear();
        self.impulses.iter_mut().for_each(|x| *x = 0.0);
        self.find(beams, colliders)?;
        let mut i = 0;
        while i < self.raw.len() {
            let (e, c) = (self.raw[i].entry, self.raw[i].collider);
            let end = i + self.raw[i..].iter().take_while(|r| r.entry == e && r.collider == c).count();
            for k in i..end {
                let raw = self.raw[k];
                self.resolve(dt, &raw, end - i, beams, bodies, colliders)?;
            }
            i = end;
        }
        for g in &mut self.entries {
            let q =
                beams.get(g.handle).ok_or(FlexBodyError::MissingBeam(g.handle))?.beam().state().q.as_slice();
            g.previous_q.copy_from_slice(q);
            g.has_previous = true;
        }
        for (e, g) in self.entries.iter().enumerate() {
            let j = &self.impulses[self.offsets[e]..self.offsets[e] + 2 * g.modes];
            if j.iter().any(|x| *x != 0.0) {
                beams.apply_generalized_impulse(g.handle, j)?;
            }
        }
        for &(body, imp, p) in &self.body_impulses {
            if let Some(rb) = bodies.get_mut(body) {
                rb.apply_impulse_at_point(vec_out(&imp), vec_out(&p), true);
            }
        }
        Ok(())
    }
}
