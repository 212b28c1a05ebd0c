//! The compiled model: ownership, sizes, options and names (compiling
//! MJCF into one is `load`).

use std::ffi::{c_int, CString};
use std::ptr::NonNull;

use mujoco_rs_sys as sys;

use super::slices::slice;
use crate::MujocoError;

/// A compiled MuJoCo model (`mjModel`), owned.
#[derive(Debug)]
pub struct Model {
    pub(super) ptr: NonNull<sys::mjModel>,
}

// SAFETY: an `mjModel` is a self-contained heap block with no thread
// affinity; moving its ownership to another thread is sound.
unsafe impl Send for Model {}
// SAFETY: through `&Model` this module only passes `const mjModel*` to
// MuJoCo, whose functions do not write through it; concurrent reads are
// sound. Mutation needs `&mut Model`.
unsafe impl Sync for Model {}

impl Drop for Model {
    fn drop(&mut self) {
        // SAFETY: `ptr` came from `mj_loadXML`, is owned by `self` and is
        // freed exactly once; every `Data` borrowing it has been dropped.
        unsafe { sys::mj_deleteModel(self.ptr.as_ptr()) }
    }
}

/// MuJoCo's `mjtIntegrator` (the MJCF vocabulary lives in flexhub-chain).
pub use flexhub_chain::Integrator;

fn integrator_to_raw(i: Integrator) -> c_int {
    match i {
        Integrator::Euler => 0,
        Integrator::Rk4 => 1,
        Integrator::Implicit => 2,
    }
}

fn integrator_from_raw(raw: c_int) -> Integrator {
    match raw {
        1 => Integrator::Rk4,
        2 => Integrator::Implicit,
        _ => Integrator::Euler,
    }
}

/// Object kinds for [`Model::id`].
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash)]
pub enum ObjKind {
    /// `mjOBJ_BODY`.
    Body,
    /// `mjOBJ_JOINT`.
    Joint,
    /// `mjOBJ_SITE`.
    Site,
}

impl ObjKind {
    pub(super) fn raw(self) -> c_int {
        match self {
            ObjKind::Body => sys::mjtObj::BODY as c_int,
            ObjKind::Joint => sys::mjtObj::JOINT as c_int,
            ObjKind::Site => sys::mjtObj::SITE as c_int,
        }
    }

    pub(super) fn label(self) -> &'static str {
        match self {
            ObjKind::Body => "body",
            ObjKind::Joint => "joint",
            ObjKind::Site => "site",
        }
    }
}

/// One `usize` getter per model size field (`mjModel`'s `int` counts).
macro_rules! sizes {
    ($($(#[$doc:meta])* $field:ident;)*) => {
        $(
            $(#[$doc])*
            pub fn $field(&self) -> usize {
                self.raw().$field as usize
            }
        )*
    };
}

impl Model {
    pub(super) fn raw(&self) -> &sys::mjModel {
        // SAFETY: `ptr` is a live model owned by `self`.
        unsafe { self.ptr.as_ref() }
    }

    sizes!(
        /// Number of position coordinates `nq`.
        nq;
        /// Number of degrees of freedom `nv`.
        nv;
        /// Number of actuators `nu`.
        nu;
        /// Number of bodies `nbody` (including the world body 0).
        nbody;
        /// Number of sites `nsite`.
        nsite;
        /// Number of joints `njnt`.
        njnt;
    );

    /// Time step `opt.timestep` \[s\].
    pub fn timestep(&self) -> f64 {
        self.raw().opt.timestep
    }

    /// Set `opt.timestep` \[s\].
    ///
    /// # Errors
    /// [`MujocoError::InvalidParameter`] unless `dt` is finite and positive.
    pub fn set_timestep(&mut self, dt: f64) -> Result<(), MujocoError> {
        flexhub_check::positive("dt", dt)?;
        // SAFETY: exclusive borrow of a live model; plain field write.
        unsafe { self.ptr.as_mut().opt.timestep = dt };
        Ok(())
    }

    /// Integrator `opt.integrator`.
    pub fn integrator(&self) -> Integrator {
        integrator_from_raw(self.raw().opt.integrator)
    }

    /// Set `opt.integrator`.
    pub fn set_integrator(&mut self, integrator: Integrator) {
        // SAFETY: exclusive borrow of a live model; plain field write.
        unsafe { self.ptr.as_mut().opt.integrator = integrator_to_raw(integrator) };
    }

    /// Index of a named object.
    ///
    /// # Errors
    /// [`MujocoError::UnknownName`] if there is none.
    pub fn id(&self, kind: ObjKind, name: &str) -> Result<usize, MujocoError> {
        let unknown = || MujocoError::UnknownName { kind: kind.label(), name: name.to_owned() };
        let cname = CString::new(name).map_err(|_| unknown())?;
        // SAFETY: live model, NUL-terminated name; MuJoCo only reads both.
        let id = unsafe { sys::mj_name2id(self.ptr.as_ptr(), kind.raw(), cname.as_ptr()) };
        usize::try_from(id).map_err(|_| unknown())
    }

    /// First DOF (`qvel` index) of joint `joint`.
    ///
    /// # Panics
    /// If `joint >= njnt()`.
    pub fn joint_dof(&self, joint: usize) -> usize {
        assert!(joint < self.njnt(), "joint index out of range");
        // SAFETY: `jnt_dofadr` has `njnt` entries and `joint < njnt`.
        unsafe { *self.raw().jnt_dofadr.add(joint) as usize }
    }

    /// First `qpos` index of joint `joint`.
    ///
    /// # Panics
    /// If `joint >= njnt()`.
    pub fn joint_qpos(&self, joint: usize) -> usize {
        assert!(joint < self.njnt(), "joint index out of range");
        // SAFETY: `jnt_qposadr` has `njnt` entries and `joint < njnt`.
        unsafe { *self.raw().jnt_qposadr.add(joint) as usize }
    }

    /// Armature of every DOF, `nv` entries \[kg m^2\].
    pub fn dof_armature(&self) -> &[f64] {
        // SAFETY: `dof_armature` has `nv` entries living as long as `self`.
        unsafe { slice(self.raw().dof_armature, self.nv()) }
    }

    /// Mass of every body, `nbody` entries \[kg\].
    pub fn body_mass(&self) -> &[f64] {
        // SAFETY: `body_mass` has `nbody` entries living as long as `self`.
        unsafe { slice(self.raw().body_mass, self.nbody()) }
    }
}
