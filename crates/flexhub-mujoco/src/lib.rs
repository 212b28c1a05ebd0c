//! # flexhub-mujoco
//!
//! The seed's rotating cantilever as a chain of rigid hinged links in
//! MuJoCo 2.2.2: the chain of `flexhub-chain` with MuJoCo's options
//! ([`ChainModel`], written by `flexhub-chain`'s MJCF writer), a safe wrapper over the C
//! API ([`engine`], the crate's only `unsafe`), hub driving ([`drive`]) and
//! natural frequencies by linearisation or by a fitted free vibration
//! ([`frequencies`]); time-step stability limits per integrator
//! ([`stability`]).
#![deny(missing_docs)]

mod chain_model;
pub mod engine;
mod error;

pub use chain_model::{canonical_models, ChainModel, MAX_LINKS};
pub use error::MujocoError;
pub use flexhub_chain::{ChainSpec, Discretisation, MjcfOptions};
pub use flexhub_check::{ParamError, Reason};
pub mod drive;
pub mod frequencies;
pub mod stability;

pub use drive::{spinup, spinup_tracked, HubDrive, Tracking};
pub use flexhub_beam::{SpinProfile, SpinUpRow};
pub use flexhub_chain::ChainMode;
pub use frequencies::{chain_frequencies, chain_modes, Method};
pub use stability::{stability_analysis, stability_limit, StabilityLimit};
