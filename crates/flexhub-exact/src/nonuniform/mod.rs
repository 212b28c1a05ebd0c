//! Exact frequencies of beams whose section varies along the span.
//!
//! The mode equation of the seed model with a variable mass per length
//! `rhoA(x)` and bending stiffness `EI(x)` (Euler-Bernoulli; flap and edge
//! uncoupled, see [`crate::Section`]), nondimensionalised by the root
//! values as in [`SectionProblem`]:
//!
//! ```text
//! (e phi'')'' - eta^2 (g phi')' = s m phi,
//! g(xi) = int_xi^1 m(t) (alpha + t) dt + mu (1 + alpha)        (seed eq. 6)
//! phi(0) = phi'(0) = 0,   phi''(1) = 0,
//! (e phi'')'(1) - mu (1 + alpha) eta^2 phi'(1) + mu s phi(1) = 0 (seed eq. 9)
//! ```
//!
//! with `s = omega^2 + eta^2` in-plane (the softening `-rhoA Omega^2 u`
//! of seed eq. 8 and the tip's `M Omega^2 u(l)`) and `s = omega^2`
//! out-of-plane, exactly as for the uniform beam. The Frobenius series
//! about the clamp does not apply to tabulated data; the compound-matrix
//! stepping does, with local Taylor expansions that restart at every
//! station ([`compound`]), and it keeps the eigenvalue-count certificate.

pub mod compound;
mod problem;
mod solve;
mod transfer;

pub use problem::SectionProblem;
pub use solve::{frequencies, SectionSpectrum};
