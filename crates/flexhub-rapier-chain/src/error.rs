//! The crate's error type.

use flexhub_chain::{ChainError, ParamError};

/// Everything that can go wrong building or running a rapier chain.
#[derive(Debug, Clone, PartialEq, thiserror::Error)]
#[non_exhaustive]
pub enum RapierChainError {
    /// A numeric input is out of its domain (NaN, infinite, negative, zero...).
    #[error(transparent)]
    InvalidParameter(#[from] ParamError),
    /// The chain description or its MJCF was refused (not well-formed XML,
    /// outside the supported subset, a failed fit): [`ChainError`]'s kinds
    /// other than a bad parameter, which is lifted to
    /// [`RapierChainError::InvalidParameter`].
    #[error(transparent)]
    Chain(ChainError),
    /// rapier refused a joint (e.g. it would close a kinematic loop).
    #[error("rapier rejected the joint into body `{body}`")]
    JointRejected {
        /// The MJCF body name (or index) of the child.
        body: String,
    },
    /// The simulation produced non-finite values.
    #[error("simulation diverged at t = {t}")]
    Diverged {
        /// Time at which a non-finite state appeared \[s or nondimensional\].
        t: f64,
    },
}

/// A bad parameter stays [`RapierChainError::InvalidParameter`] whichever
/// crate found it; the description's other errors are
/// [`RapierChainError::Chain`].
impl From<ChainError> for RapierChainError {
    fn from(e: ChainError) -> Self {
        match e {
            ChainError::InvalidParameter(p) => Self::InvalidParameter(p),
            other => Self::Chain(other),
        }
    }
}
