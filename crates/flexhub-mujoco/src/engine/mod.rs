//! Safe wrapper over the MuJoCo 2.2.2 C API (the crate's only `unsafe`).
//!
//! * [`Model`] owns an `mjModel*` (freed with `mj_deleteModel`), [`Data`]
//!   owns an `mjData*` (freed with `mj_deleteData`) and borrows its model,
//!   so a `Data` can never outlive or change the model it was made for.
//! * Arrays are exposed as slices whose lengths come from the model sizes
//!   documented in `mjdata.h` (`qpos`: `nq`, `qvel`: `nv`, `xpos`:
//!   `3 nbody`, ...). No raw pointer leaves this module.
//! * MuJoCo does not fail a step: on a NaN or an `|x| > 1e10` it *resets the
//!   state*, bumps a counter in `d->warning` and carries on. [`Data::step`]
//!   compares those counters before and after every step and turns any
//!   increase into [`crate::MujocoError::Unstable`]; a reset run never yields
//!   numbers.
//! * MuJoCo's default warning handler prints and appends to
//!   `MUJOCO_LOG.TXT` in the working directory; it is replaced once per
//!   process by a silent one (the counters above carry the information).
//!   Fatal errors (`mju_error`) keep MuJoCo's default: print and exit. They
//!   only arise from allocation failures in this crate's usage; load errors
//!   are returned through MuJoCo's error buffer instead.
//!
//! One concept per file: `library` (process-wide libmujoco state: the
//! silent warning handler, [`version`]), `model` ([`Model`]: sizes,
//! options, names), `load` (compiling MJCF into a [`Model`]), `data`
//! ([`Data`]: the state arrays), `step` (stepping, linearisation, and the
//! warning counters turned into errors), `warning` ([`Warning`]),
//! `slices` (the raw-array views every accessor goes through).
#![allow(unsafe_code)]

mod data;
mod library;
mod load;
mod model;
mod slices;
mod step;
mod warning;

pub use data::Data;
pub use library::version;
pub use model::{Integrator, Model, ObjKind};
pub use warning::Warning;
