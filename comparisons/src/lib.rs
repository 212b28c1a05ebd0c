//! # flexhub-comparisons
//!
//! The harness behind `flexhub report`: runs every model on the same cases
//! and writes `comparisons/report/` — a `README.md` readable on its own,
//! one CSV per table and plot, and SVG plots.
//!
//! Determinism: every CSV is a pure function of the code and the options
//! (no timings, no thread-count dependence: parallel work is collected in
//! input order). Timings go to files whose names start with `timing_`.
#![deny(missing_docs)]

mod advisor_section;
pub mod campbell;
mod campbell_models;
mod campbell_section;
mod cells;
mod common;
mod error;
mod extremes;
pub mod families;
mod frequencies;
pub mod headline;
mod output;
mod plot;
mod seed_figures;
mod speed;
mod spinup;

pub use cells::NotARow;
pub use error::ReportError;
pub use families::{chains, hooked};
pub use output::Report;

/// The families under their former path (`flexhub_comparisons::family`).
pub use families as family;

use std::path::PathBuf;

/// Options of one report run.
#[derive(Debug, Clone)]
#[non_exhaustive]
pub struct ReportOptions {
    /// Output folder (created if missing).
    pub out: PathBuf,
    /// Fewer points and shorter runs, for CI (about two minutes).
    pub quick: bool,
    /// Show progress bars on stderr.
    pub progress: bool,
}

impl ReportOptions {
    /// Options writing to `out`.
    #[must_use]
    pub fn new(out: impl Into<PathBuf>, quick: bool) -> Self {
        Self { out: out.into(), quick, progress: true }
    }
}

/// Runs the whole report.
///
/// # Errors
/// [`ReportError`] when a model fails where it must not, or on I/O.
pub fn run(options: &ReportOptions) -> Result<(), ReportError> {
    let mut report = Report::create(&options.out, options.quick)?;
    seed_figures::write(&mut report, options)?;
    // The modal-beam sections; each runs every setting listed for it in
    // `families::settings`, so a new model family needs no change here.
    frequencies::write(&mut report, options)?;
    spinup::write(&mut report, options)?;
    speed::write(&mut report, options)?;
    extremes::write(&mut report, options)?;
    campbell_section::write(&mut report)?;
    advisor_section::write(&mut report)?;
    report.finish()
}
