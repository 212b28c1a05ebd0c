//! [`ReportError`]: why a report could not be written.

use std::path::PathBuf;
use thiserror::Error;

/// Why a report could not be written.
#[derive(Debug, Error)]
#[non_exhaustive]
pub enum ReportError {
    /// File-system trouble.
    #[error("report I/O on {path}: {source}")]
    Io {
        /// The file or folder.
        path: PathBuf,
        /// The underlying error.
        source: std::io::Error,
    },
    /// CSV writer trouble.
    #[error("writing CSV {path}: {source}")]
    Csv {
        /// The file.
        path: PathBuf,
        /// The underlying error.
        source: csv::Error,
    },
    /// A row type the CSV writer cannot name the columns of (a bug).
    #[error("table {path}: {source}")]
    Table {
        /// The file.
        path: PathBuf,
        /// What is not a cell.
        source: crate::cells::NotARow,
    },
    /// The exact solver failed on a case the report relies on.
    #[error("exact solver: {0}")]
    Exact(#[from] flexhub_exact::ExactError),
    /// The modal beam (or its scene file) failed where the report relies on it.
    #[error("modal beam: {0}")]
    Beam(#[from] flexhub_beam::BeamError),
    /// The advisor failed on its validation set.
    #[error("advisor: {0}")]
    Advisor(#[from] flexhub_advisor::AdviceError),
    /// A model setting failed where the report relies on it.
    #[error("model setting: {0}")]
    Family(#[from] crate::families::FamilyError),
    /// The README given to `--readme` has no (or broken) headline markers.
    #[error("README headline block: {0} (see `flexhub_comparisons::headline::BEGIN`)")]
    Readme(&'static str),
    /// Plotting failed.
    #[error("plot {path}: {reason}")]
    Plot {
        /// The SVG file.
        path: PathBuf,
        /// What went wrong.
        reason: String,
    },
}
