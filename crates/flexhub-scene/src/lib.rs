#![doc = include_str!("../README.md")]
#![deny(missing_docs)]

mod assembly;
mod build;
mod error;
mod mjcf_check;
pub mod record;
mod simulation;
pub mod tables;

pub use error::SimError;
pub use record::{Row, BEAM_COLUMNS, BODY_COLUMNS};
pub use simulation::{Simulation, DEFAULT_DT, DEFAULT_T_END, OUTPUT_INTERVAL};
