#![doc = include_str!("../README.md")]
//!
//! ## Precision
//! Feature `f32` (default) uses `rapier3d`; feature `f64` uses
//! `rapier3d-f64` (same API; it wins when both are on).
//!
//! The rigid-link chain baseline (the same beam as a chain of rapier links,
//! built from the engine-independent `flexhub-chain` description) lives in
//! the crate `flexhub-rapier-chain`.
#![deny(missing_docs)]

#[cfg(all(feature = "f32", not(feature = "f64")))]
pub use rapier3d as rapier;
#[cfg(feature = "f64")]
pub use rapier3d_f64 as rapier;
#[cfg(not(any(feature = "f32", feature = "f64")))]
compile_error!("enable feature `f32` (default) or `f64`");

pub mod contact;
pub mod convert;
pub mod flex_body;

pub use contact::{FlexBodyShape, FlexContactSet, FlexContactSettings};
pub use flex_body::{FlexBody, FlexBodyError, FlexBodyHandle, FlexBodySet, FlexBodyWarning, StepRate};
/// The beam model, re-exported so that one dependency suffices (section
/// tables: `flexhub_beam::{Section, SectionBeam, SectionBuilder}`).
pub use flexhub_beam;
/// The nalgebra of the beam's API (`FlexBeam::set_state`, `BaseMotion`):
/// not rapier's own `rapier::na`, which is another version.
pub use flexhub_beam::nalgebra;
