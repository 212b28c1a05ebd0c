//! The crate's one error type.

use flexhub_check::ParamError;
use flexhub_exact::ExactError;
use thiserror::Error;

/// Everything the reference beam can refuse or fail with.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum ReferenceError {
    /// A number out of its domain (beam, `ea_ratio`, `dt`, spin profile, gravity).
    #[error(transparent)]
    InvalidParameter(#[from] ParamError),
    /// The nondimensional problem of a modal request was refused.
    #[error(transparent)]
    Problem(#[from] ExactError),
    /// A count of zero or past its limit (`elements`, `modes`).
    #[error("invalid {name} {value}: {reason}")]
    InvalidCount {
        /// What is counted.
        name: &'static str,
        /// The rejected count.
        value: usize,
        /// Why it was rejected.
        reason: &'static str,
    },
    /// Newton's method did not converge (a step, or the steady state).
    #[error(
        "{stage}: Newton's method did not converge at t = {t} s in {iterations} iterations (last increment {increment:e})"
    )]
    NoConvergence {
        /// `time step` or `steady spin`.
        stage: &'static str,
        /// Time at the start of the step \[s\] (0 for the steady state).
        t: f64,
        /// Iterations made.
        iterations: usize,
        /// Max-norm of the last Newton increment, scaled by the beam's size.
        increment: f64,
    },
    /// Newton's matrix had a zero or non-finite pivot (a buckled or
    /// diverging state, or an absurd step).
    #[error("{stage}: singular Newton matrix at t = {t} s (pivot {pivot})")]
    Singular {
        /// `time step`, `steady spin` or `eigen-analysis`.
        stage: &'static str,
        /// Time at the start of the step \[s\].
        t: f64,
        /// Index of the failed pivot.
        pivot: usize,
    },
    /// The linearised motion about the steady spin has an eigenvalue that
    /// is not finite.
    #[error("eigen-analysis: eigenvalue {index} is not finite")]
    Eigen {
        /// Index of the eigenvalue.
        index: usize,
    },
}
