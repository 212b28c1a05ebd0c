//! # flexhub-exact
//!
//! Exact natural frequencies and mode shapes of the seed model: a uniform
//! Euler-Bernoulli cantilever of length `l`, clamped radially to the rim of
//! a hub of radius `R` that spins at a constant rate `Omega`, with a point
//! mass `M` at its tip (Hu & Hong 1999, restated in `shared/seed/MODEL.md`).
//!
//! ## The problem
//!
//! With `xi = x/l`, `alpha = R/l`, `mu = M/(rhoA l)`,
//! `eta^2 = rhoA l^4 Omega^2 / EI` and the nondimensional frequency `omega`,
//! the mode shape `phi(xi)` obeys (seed eq. 20, in-plane)
//!
//! ```text
//! phi'''' - eta^2 g phi'' + eta^2 (alpha + xi) phi' - s phi = 0,
//! g(xi) = alpha (1 - xi) + (1 - xi^2)/2 + mu (1 + alpha)          (seed eq. 6)
//! phi(0) = phi'(0) = 0,   phi''(1) = 0,
//! phi'''(1) - mu (1 + alpha) eta^2 phi'(1) + mu s phi(1) = 0      (seed eq. 9)
//! ```
//!
//! with `s = eta^2 + omega^2` in-plane (chordwise) and `s = omega^2`
//! out-of-plane (flapwise). Both planes are the *same* eigenproblem in `s`;
//! hence `omega_in^2 = omega_out^2 - eta^2` exactly, and this crate solves
//! for `s` once and maps it to either plane ([`Plane`]).
//!
//! ## Method
//!
//! * [`series`]: the seed's Frobenius series about `xi = 0` (eqs. 21-28) and
//!   the 2x2 frequency determinant (eq. 29), in `f64`, with a running
//!   error bound carried through the recurrence. The series columns grow
//!   like `exp(0.6 eta)` while the determinant stays O(1), so `f64`
//!   loses about `0.52 eta` decimal digits; the running bound detects it.
//! * [`compound`]: the provably stable formulation used whenever the
//!   series' error bound is not small enough. It is the same Frobenius
//!   expansion, re-centred step by step along the beam, applied to the
//!   six 2x2 minors of the two clamp-satisfying solutions (the compound
//!   matrix method). The determinant is a linear function of those minors,
//!   and the minors' dominant growth is exactly the growth of the wanted
//!   2-plane, so nothing cancels; the vector is renormalised every step.
//!   The same integration counts the eigenvalues below `s`
//!   ([`compound::eigenvalue_count`], a Sturm / Wittrick-Williams count).
//! * [`roots`]: isolates each eigenvalue in a bracket whose two counts
//!   (`k - 1` and `k`) prove that it holds mode `k` and no other, placed
//!   around cheap finite-element estimates (private module `estimate`),
//!   then polishes with Brent's method inside it; so a skipped or
//!   duplicated root is impossible. Should the counts ever fail, a
//!   geometric scan from a proven lower bound takes over, certified by the
//!   node count of each mode shape (mode `k` has `k - 1` interior zeros);
//!   a failure is a typed error, never a silent answer.
//! * [`shape`]: mode shapes by Godunov-Conte continuous orthonormalisation
//!   of the two clamp solutions with the same local expansions.
//!
//! * [`section`] and [`nonuniform`]: beams whose mass and stiffness vary
//!   along the span ([`Section`] tables, linear between stations, read from
//!   CSV or OpenFAST ElastoDyn files; [`SectionBeam`] scenes): the same
//!   compound stepping with variable coefficients and steps ending at the
//!   stations, the same eigenvalue-count certificate and root search.
//!
//! Validated range: `eta` in `[0, 1000]`, `alpha` in `[0, 10]`, `mu` in
//! `[0, 100]`, modes `1..=10`; target relative accuracy `1e-10` on every
//! frequency (see the crate README for the measured figures).
#![deny(missing_docs)]

pub mod compound;
mod error;
mod estimate;
pub mod nonuniform;
pub mod problem;
pub mod published;
pub mod quadrature;
pub mod roots;
pub mod section;
pub mod series;
pub mod shape;
mod zeroin;

pub use error::ExactError;
pub use flexhub_check::{ParamError, Reason};
pub use nonuniform::{SectionProblem, SectionSpectrum};
pub use problem::{Plane, Problem, MAX_ALPHA, MAX_ETA, MAX_MODES, MAX_MU};
pub use roots::{frequencies, Certificate, Method, Spectrum};
pub use section::{Section, SectionBeam};
pub use shape::{mac, mode_shape, shape_steps, ModeShape};
