//! # flexhub-chain
//!
//! The rotating hub-mounted cantilever (`shared/seed/MODEL.md`) as a chain
//! of rigid hinged links, independent of any physics engine: one
//! description ([`ChainSpec`]), its derived per-link physical data
//! ([`ChainSpec::segments`]), one MJCF writer ([`ChainSpec::to_mjcf`]) and
//! one MJCF reader ([`MjcfModel`]) for the subset chains use, and the
//! matrix-pencil fit ([`estimate`]) that turns a sampled free vibration
//! into frequencies; and the chain's own linearised equations at steady
//! spin ([`linear`], [`steady_spin_squares`]), the semi-discrete model
//! both engines integrate. `flexhub-mujoco` loads the MJCF this crate writes;
//! `flexhub-rapier-chain` builds its multibody from the same segments (or
//! from any MJCF file through the reader).
//!
//! ```
//! use flexhub_chain::{ChainSpec, Discretisation, MjcfModel, MjcfOptions, Plane};
//!
//! // The nondimensional chain (l = rhoA = EI = 1) of 20 links, hub radius 0.5.
//! let spec = ChainSpec::nondimensional(Plane::InPlane, 20, 0.5, 0.0)?;
//! let k: Vec<f64> = spec.joint_stiffness();
//! assert_eq!((k[0], k[1]), (40.0, 20.0)); // 2 EI/h at the root, EI/h inside
//!
//! // One writer, one reader: the file holds the segments' numbers exactly.
//! let xml = spec.to_mjcf(&MjcfOptions::for_chain(&spec))?;
//! let model = MjcfModel::parse(&xml)?;
//! let link3 = &model.bodies[model.body("link3").unwrap()];
//! assert_eq!(link3.inertial.unwrap(), spec.segments()[3].inertial);
//!
//! // The other scheme: hinges at the cell mid-points, all EI/h.
//! let mid = spec.with_discretisation(Discretisation::CellMidpoint);
//! assert_eq!(mid.joint_stiffness(), vec![20.0; 20]);
//! # Ok::<(), flexhub_chain::ChainError>(())
//! ```
//!
//! ## Discretisation (where the springs sit)
//! A rigid-link chain stores bending energy only in its hinges,
//! `U = sum_j k_j theta_j^2 / 2`, against the beam's
//! `EI/2 int kappa^2 dx`. A hinge of relative rotation `theta_j` stands for
//! the curvature of the segment it "owns", `kappa ~ theta_j / L_j`, so
//! `k_j = EI / L_j` with `L_j` the hinge's tributary length. Mass is the
//! links' own (each a uniform rod `rhoA h` at its centre, [`Section`] for
//! its rotary inertia), the tip mass a point at the free end, the first
//! hinge on the hub rim `x = R`.
//!
//! * [`Discretisation::RootSpring`] (default): `N` links of length
//!   `h = l/N`, hinges at `x_j = j h`; interior hinges own `h` (half of
//!   each neighbour), the root hinge owns only `h/2` (the hub side is
//!   rigid), so `k_0 = 2 EI/h`, `k_j = EI/h`. Equivalently: a link's angle
//!   approximates the slope at its mid-point, the curvature at joint `k` is
//!   the centred difference `(theta_k - theta_{k-1}) / h = u''(k h) + O(h^2)`
//!   (`theta_0 / (h/2)` at the clamp, `O(h)` but on a node of weight
//!   `h/2`), and `U` is the trapezoidal rule on the nodes.
//! * [`Discretisation::CellMidpoint`]: hinges at cell mid-points
//!   `x_j = (j + 1/2) h`, all `EI/h`; a welded stub `h/2`, `N - 1` links `h`
//!   and a free half link `h/2`.
//! * [`Discretisation::UniformSprings`]: the links of `RootSpring` with
//!   `EI/h` at the root too, `O(1/N)`.
//!
//! The first two are the midpoint-rule (Hencky bar-chain) discretisation
//! of the energy and converge as `1/N^2` (the `m h^2 / 12` rotary inertia
//! of the links, which the Euler-Bernoulli beam does not have, is `O(h^2)`
//! too). Measured on the rapier chain (f32, `dt = 1e-3`, N = 8 -> 16,
//! `alpha = mu = 0`, `flexhub-rapier-chain/tests/convergence.rs`): observed
//! order 1.99 (mode 1) and 1.95 (mode 2) at `eta = 0`, 1.85-1.96 at
//! `eta = 5, 10` (mode 1), 1.77 for mode 2 at `eta = 10`
//! (pre-asymptotic); relative errors at N = 16 are `-1.8e-3` (mode 1,
//! `eta = 0`), `-2.8e-3` (out-of-plane, `eta = 10`) and `-1.37e-2`
//! (in-plane, `eta = 10`, where `omega_in^2 = omega_out^2 - eta^2`
//! magnifies the error). `RootSpring` underestimates; `CellMidpoint` has
//! about half the error with the opposite sign (`+5.7e-4` at N = 20,
//! mode 1). On MuJoCo (`flexhub-mujoco/tests/convergence.rs`, no time
//! error) the order from N = 40 to 80 is 2 for `RootSpring` (worst measured
//! 1.92) and 1 (within `0.8..1.2`) for `UniformSprings`.
#![deny(missing_docs)]

mod error;
pub mod estimate;
pub mod linear;
pub mod mjcf;
pub mod modes;
mod segments;
mod spec;

pub use error::ChainError;
pub use estimate::{matrix_pencil, Pole};
pub use flexhub_check::{ParamError, Reason};
pub use linear::steady_spin_squares;
pub use mjcf::{Integrator, MjcfModel, MjcfOptions};
pub use modes::{
    identify, identify_against, in_frequency_order, separation, BeamMass, BeamReference, ChainGeometry,
    ChainMode, StepMap,
};
pub use segments::{Inertial, Segment};
pub use spec::{ChainSpec, Discretisation, Plane, Section, AXIAL_INERTIA_FRACTION, MAX_LINKS};

/// The README's example, run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctest;
