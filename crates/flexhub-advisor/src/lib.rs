//! # flexhub-advisor
//!
//! Model only what a scene requires: given a beam, the envelope of its
//! base motion (spin range, angular acceleration, gravity, bandwidth), the
//! host's time step and the accuracy wanted on a quantity, [`advise`]
//! returns the cheapest model that meets the tolerance on the ladder
//! rigid < Linear < Stiffened < SecondOrder (< reference) -- rigid, Linear
//! with `n` modes, Stiffened with `n` modes on a static, rotating or
//! enriched basis, or SecondOrder with `n` modes on a static or enriched
//! basis -- with the modes to integrate and the ones the host's `dt`
//! cannot resolve (quasi-static), the predicted error, the predicted cost
//! per step and one line of reasoning per decision. The top rung, the
//! geometrically exact reference beam, is reported with its cost
//! ([`Advice::reference_cost_ns`]) and never chosen: it is the truth the
//! validation measures against, not a real-time model.
//!
//! ```
//! use flexhub_advisor::{advise, AdviceScene, Quantity};
//! # let kane = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml");
//! # /*
//! let kane = "models/kane.toml";
//! # */
//! let scene = AdviceScene::from_path(kane)?;
//! let request = scene.request(Some(1e-3), Some(Quantity::Frequency))?;
//! let advice = advise(&scene, &request)?;
//! println!("{advice}");
//! let beam = advice.build_beam()?; // None for a rigid choice
//! # Ok::<(), flexhub_advisor::AdviceError>(())
//! ```
//!
//! ## Where the predictions come from
//!
//! * Modal error ([`predict`]): the discrete model's eigen-analysis
//!   against `flexhub-exact` at the ends of the spin range, computed for
//!   `n <= 8` on one nested 8-mode basis per static or rotating basis, and
//!   on the enriched basis built for each `n` (its functions change with
//!   `n`), extrapolated to `n <= 16` with the observed order `p(6 -> 8)`
//!   (the beam README's measured algebraic convergence). SecondOrder,
//!   linearised about the straight beam, is Stiffened: same modal error.
//! * Model error of the tip quantity (`floor`, F1/F2): the quasi-static
//!   effect of the terms each model drops, from the physics: Stiffened's
//!   floor is SecondOrder's static equilibrium under the envelope's loads
//!   minus its own (`~ (delta/l)^3` of the length), SecondOrder's that
//!   times `(delta/l)^2`, the next order.
//! * Time step ([`timestep`]): the integrator's discrete frequency,
//!   `(2/h) atan(w h / 2)` for the midpoint rule (`(w h)^2 / 12` phase
//!   error), the amplification matrix for generalized-alpha.
//! * Quasi-static truncation: a mode's dynamic part at the excitation
//!   bandwidth, `r^2 / |1 - r^2|`, `r = bandwidth / omega_k`.
//! * Cost ([`cost`]): `c0 + c2 (2n)^2 + c3 (2n)^3` fitted per model
//!   (Stiffened, SecondOrder) to measured step costs; deterministic.
//!
//! ## Section tables
//!
//! A scene with a `[section]` table (the beam of `flexhub exact/modal
//! --section`, [`section`]; [`AdviceScene::with_section`] in code) is
//! advised on the table itself: the table's exact frequencies
//! (`flexhub-exact`'s non-uniform solver) against the table's modal beam
//! (`flexhub_beam::SectionBuilder`) for each `n`, the floors from the
//! table's SecondOrder and Stiffened equilibria, the uniform cost fits
//! (same step operations), on the table's own static, rotating and
//! enriched bases (flexhub-beam's `section` docs).
//! [`validation::tables`] simulates the choices on two tables (a tapered
//! blade, a tapered robot-arm link) against the reference beam on the
//! same table.
//!
//! [`validation_set`] runs the advisor on its validation scenes (65; a
//! quick subset of 16, three of them below Stiffened's floor, one quick) and *simulates* each choice against independent
//! references: frequency scenes against `flexhub-exact` (the frequency of
//! a simulated free vibration), tip scenes against a converged run of the
//! geometrically exact reference beam (`flexhub-reference`) of a spin-up
//! inside the motion envelope; the cheapest adequate configuration is
//! found by simulating the candidates too ([`validation`]).
#![deny(missing_docs)]

mod advice;
mod advise;
mod build;
mod candidates;
pub mod cost;
mod error;
mod floor;
pub mod predict;
mod request;
mod scene;
pub mod section;
pub mod timestep;
pub mod validation;

pub use advice::{Advice, Candidate, Choice, ModeAdvice};
pub use advise::{advise, PREDICTION_SPINS};
pub use build::{builder_for, section_builder_for};
pub use error::AdviceError;
pub use flexhub_beam::SceneError;
pub use flexhub_check::{ParamError, Reason};
pub use predict::Role;
pub use request::{AdviceRequest, Allowed, PlaneSet, Quantity, MAX_MODES_OF_INTEREST};
pub use scene::{AdviceScene, Host, MotionEnvelope, SceneAccuracy, DEFAULT_DT};
pub use validation::{validation_set, ValidationRow, ValidationScope};
