//! The simulation state of one model: ownership, time and the state
//! arrays (stepping it is `step`).

use std::ptr::NonNull;

use mujoco_rs_sys as sys;

use super::slices::{slice, slice_mut};
use super::Model;

/// Simulation state and scratch (`mjData`) for one [`Model`], owned.
#[derive(Debug)]
pub struct Data<'m> {
    pub(super) ptr: NonNull<sys::mjData>,
    pub(super) model: &'m Model,
    pub(super) steps: u64,
}

// SAFETY: an `mjData` has no thread affinity; it is used by one thread at a
// time because every mutation goes through `&mut Data`, and the `&Model` it
// holds is `Sync`.
unsafe impl Send for Data<'_> {}

impl Drop for Data<'_> {
    fn drop(&mut self) {
        // SAFETY: `ptr` came from `mj_makeData`, is owned by `self` and is
        // freed exactly once.
        unsafe { sys::mj_deleteData(self.ptr.as_ptr()) }
    }
}

macro_rules! array {
    ($(#[$doc:meta])* $get:ident, $get_mut:ident, $field:ident, $len:expr) => {
        $(#[$doc])*
        pub fn $get(&self) -> &[f64] {
            let len = $len(self.model);
            // SAFETY: MuJoCo allocates this array with exactly `len`
            // entries for this model inside `mjData`'s buffer, alive while
            // `self` is; `&self` excludes writers.
            unsafe { slice(self.raw().$field, len) }
        }
        $(#[$doc])*
        pub fn $get_mut(&mut self) -> &mut [f64] {
            let len = $len(self.model);
            // SAFETY: as above; `&mut self` makes the slice unique.
            unsafe { slice_mut(self.ptr.as_mut().$field, len) }
        }
    };
}

impl<'m> Data<'m> {
    /// Fresh data for `model`, state at `qpos0`, zero velocity.
    pub fn new(model: &'m Model) -> Self {
        // SAFETY: `model` is live for `'m`, outliving the data.
        let raw = unsafe { sys::mj_makeData(model.ptr.as_ptr()) };
        // mj_makeData only returns null after mju_error, which exits.
        let ptr = NonNull::new(raw).expect("mj_makeData returned null");
        Self { ptr, model, steps: 0 }
    }

    pub(super) fn raw(&self) -> &sys::mjData {
        // SAFETY: `ptr` is a live data block owned by `self`.
        unsafe { self.ptr.as_ref() }
    }

    /// The model this data belongs to.
    pub fn model(&self) -> &'m Model {
        self.model
    }

    /// Simulation time `d->time` \[s\].
    pub fn time(&self) -> f64 {
        self.raw().time
    }

    /// Set `d->time` \[s\].
    pub fn set_time(&mut self, t: f64) {
        // SAFETY: exclusive borrow; plain field write.
        unsafe { self.ptr.as_mut().time = t };
    }

    /// Steps taken through [`Data::step`] since creation or reset.
    pub fn steps(&self) -> u64 {
        self.steps
    }

    array!(
        /// Joint positions, `nq` \[rad for hinges\].
        qpos, qpos_mut, qpos, Model::nq
    );
    array!(
        /// Joint velocities, `nv` \[rad/s for hinges\].
        qvel, qvel_mut, qvel, Model::nv
    );
    array!(
        /// Joint accelerations from the last step or forward, `nv`.
        qacc, qacc_mut, qacc, Model::nv
    );
    array!(
        /// Applied generalised forces, `nv` \[N m for hinges\].
        qfrc_applied, qfrc_applied_mut, qfrc_applied, Model::nv
    );
    array!(
        /// Applied Cartesian wrenches, `nbody x 6` (force, torque) \[N, N m\], world frame, at the body's centre of mass.
        xfrc_applied, xfrc_applied_mut, xfrc_applied, |m: &Model| 6 * m.nbody()
    );
    array!(
        /// Actuator controls, `nu`.
        ctrl, ctrl_mut, ctrl, Model::nu
    );
    array!(
        /// Body frame origins, `nbody x 3` \[m\], world frame.
        xpos, xpos_mut, xpos, |m: &Model| 3 * m.nbody()
    );
    array!(
        /// Body frame orientations, `nbody x 9` (row-major 3x3), world frame.
        xmat, xmat_mut, xmat, |m: &Model| 9 * m.nbody()
    );
    array!(
        /// Site positions, `nsite x 3` \[m\], world frame.
        site_xpos, site_xpos_mut, site_xpos, |m: &Model| 3 * m.nsite()
    );
}
