//! The crate's error type.

use flexhub_check::ParamError;

/// Everything that can go wrong describing, writing or reading a chain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum ChainError {
    /// A numeric input is out of its domain (NaN, infinite, negative, zero...).
    #[error(transparent)]
    InvalidParameter(#[from] ParamError),
    /// The MJCF text is not well-formed XML.
    #[error("MJCF is not well-formed XML: {0}")]
    Xml(String),
    /// The MJCF is well-formed but uses something outside the supported subset,
    /// or misses something the chain needs.
    #[error("MJCF {element}: {reason}")]
    Mjcf {
        /// The element (and attribute) at fault, e.g. `body/@pos`.
        element: String,
        /// What is wrong.
        reason: String,
    },
    /// No eigenvector of a chain's step map is this mode of the beam
    /// ([`crate::modes::identify`]'s rule).
    #[error(
        "mode {mode} not identified: best MAC against the exact mode {best_mac:.4} (needs >= {})",
        crate::modes::MAC_MIN
    )]
    ModeNotIdentified {
        /// Mode number, 1-based.
        mode: usize,
        /// Largest MAC of any eigenvector against the exact mode (0 if none).
        best_mac: f64,
    },
    /// The exact solver refused the beam the chain discretises.
    #[error(transparent)]
    Exact(#[from] flexhub_exact::ExactError),
    /// A section table's mode shapes, which its chain is identified
    /// against ([`flexhub_beam::SectionModeShapes`]), failed.
    #[error("section table's mode shapes: {0}")]
    Beam(#[from] flexhub_beam::BeamError),
    /// The Schur iteration on a step map did not converge within its
    /// bound (an absurdly small time step, whose map is the identity to
    /// round-off).
    #[error("eigenvalues of the {size}x{size} step map did not converge")]
    EigenSolver {
        /// Matrix size.
        size: usize,
    },
    /// A sampled response could not be turned into frequencies.
    #[error("frequency estimation failed: {0}")]
    Estimation(&'static str),
}
