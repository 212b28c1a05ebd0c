//! The crate's one error type.

use flexhub_check::ParamError;
use thiserror::Error;

/// Everything that can go wrong when asking the exact solver a question.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ExactError {
    /// A parameter is NaN, infinite, negative or outside the validated range.
    #[error(transparent)]
    InvalidParameter(#[from] ParamError),
    /// A mode number of zero, or past the validated count.
    #[error("invalid mode number {mode}: modes are numbered 1..={max}")]
    InvalidMode {
        /// The rejected mode number.
        mode: usize,
        /// The largest mode the solver validates.
        max: usize,
    },
    /// A count (points, samples) of zero or past what is sensible.
    #[error("invalid {name} {value}: {reason}")]
    InvalidCount {
        /// What is counted (`quadrature points`, ...).
        name: &'static str,
        /// The rejected count.
        value: usize,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// A section table with a bad value.
    #[error("invalid section table, station {}{}, column `{column}` = {value}: {reason}", .row + 1, at_line(*.line))]
    InvalidSection {
        /// Station index, 0-based (messages count stations from 1).
        row: usize,
        /// 1-based line of the value in the text it was read from (0 when
        /// the table was not read from a text).
        line: usize,
        /// Column name (`station`, `mass`, `flap`, `edge`).
        column: &'static str,
        /// The rejected value.
        value: f64,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// A section table whose columns do not fit together: too few
    /// stations, or a column of another length than the stations'.
    #[error("invalid section table: column `{column}` has {len} value(s): {reason}")]
    SectionShape {
        /// Column name (`station`, `mass`, `flap`, `edge`).
        column: &'static str,
        /// How many values it has.
        len: usize,
        /// Why that is wrong.
        reason: &'static str,
    },
    /// A section table or scene that cannot be parsed.
    #[error("cannot read the section table{}: {reason}", at_line(*.line))]
    SectionFormat {
        /// 1-based line of the problem (0 when not known).
        line: usize,
        /// What is wrong.
        reason: String,
    },
    /// A section scene (TOML) that cannot be parsed: the line and, when
    /// known, the scene table (`beam`, `section`) the problem is in.
    #[error("cannot read the scene{}{}: {reason}", table.as_ref().map_or(String::new(), |t| format!("'s [{t}] table")), at_line(*.line))]
    SceneFormat {
        /// 1-based line of the problem (0 when not known).
        line: usize,
        /// The scene table at fault, or `None` at the top level.
        table: Option<String>,
        /// What is wrong.
        reason: String,
    },
    /// An error in a file: its path, the 1-based line of the field at
    /// fault when the inner error does not locate itself (0 otherwise),
    /// and the error. A table file named by a scene is one more level:
    /// the scene's error holds the table file's.
    #[error("`{path}`{}: {error}", at_line(*.line))]
    InFile {
        /// The file, as given.
        path: String,
        /// 1-based line, or 0.
        line: usize,
        /// What is wrong there.
        error: Box<ExactError>,
    },
    /// A file that cannot be read.
    #[error("cannot read `{path}`: {reason}")]
    Io {
        /// The path as given.
        path: String,
        /// The operating system's message.
        reason: String,
    },
    /// The root search could not certify the requested roots
    /// (a bracket was lost or a mode shape has the wrong number of nodes).
    #[error("root search failed for mode {mode} at eta = {eta}: {reason}")]
    RootSearch {
        /// Mode being searched (1-based).
        mode: usize,
        /// Rotation parameter of the failed problem.
        eta: f64,
        /// What went wrong.
        reason: String,
    },
    /// The error estimate of the answer exceeds the requested accuracy.
    #[error("accuracy lost: estimated relative error {estimate:e} exceeds {limit:e} ({method})")]
    AccuracyLost {
        /// Estimated relative error of the frequency.
        estimate: f64,
        /// The accuracy that was asked for.
        limit: f64,
        /// Which evaluation method lost it.
        method: &'static str,
    },
}

/// ` (line N)`, or nothing for an unknown line (0).
fn at_line(line: usize) -> String {
    if line == 0 {
        String::new()
    } else {
        format!(" (line {line})")
    }
}

impl ExactError {
    /// The error itself, under any [`ExactError::InFile`] wrappers (which
    /// only say where): for matching on what went wrong.
    #[must_use]
    pub fn innermost(&self) -> &ExactError {
        match self {
            ExactError::InFile { error, .. } => error.innermost(),
            other => other,
        }
    }
}
