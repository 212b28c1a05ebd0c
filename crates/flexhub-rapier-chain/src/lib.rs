//! # flexhub-rapier-chain
//!
//! The rotating hub-mounted cantilever (`shared/seed/MODEL.md`) as a chain
//! of rigid links in rapier3d 0.36: the baseline the modal beam of
//! `flexhub-rapier` is compared with. The chain is built directly from a
//! [`flexhub_chain::ChainSpec`] (the description MuJoCo's chain is written
//! from) or from any MJCF file through `flexhub-chain`'s reader, spun by a
//! prescribed hub, and compared with the exact frequencies of
//! `flexhub-exact`.
//!
//! ```
//! use flexhub_chain::{ChainSpec, Plane, Section};
//! use flexhub_rapier_chain::{chain_frequencies, LinearSettings};
//!
//! // 16 links, nondimensional (l = rhoA = EI = 1), line-of-mass links.
//! let spec = ChainSpec::nondimensional(Plane::OutOfPlane, 16, 0.0, 0.0)?.with_section(Section::Line);
//! let w = chain_frequencies(&spec, 5.0, 1, &LinearSettings::default())?;
//! let exact = flexhub_exact::frequencies(&flexhub_exact::Problem::new(Plane::OutOfPlane, 5.0, 0.0, 0.0)?, 1)?;
//! // O(1/N^2) from below: -0.3 % at N = 16 (see flexhub-chain's docs).
//! assert!((w[0] / exact.omega[0] - 1.0).abs() < 5e-3);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! * [`chain`]: [`RapierChain`], a multibody: fixed ground, the hub on a
//!   *kinematic* revolute joint about `z` following a [`SpinProfile`]
//!   (exact angle), the links on revolute joints with rapier's implicit
//!   joint springs. Why the hub is not a kinematic root body, and how the
//!   hub's angular acceleration is fed back, is in the module docs.
//! * [`linearise`]: [`chain_modes`] / [`chain_frequencies`], the step map
//!   linearised at constant spin by centred finite differences, each mode
//!   identified by its shape against the exact mode
//!   ([`flexhub_chain::modes`]): mode `k` or an error, never another mode.
//! * [`mod@spinup`]: Kane's spin-up ([`spinup()`], rows of the shared
//!   [`SpinUpRow`] on the shared clock of `flexhub-beam`).
//!
//! The discretisation (where the springs sit, `1/N^2` convergence, measured
//! errors) is described once, in `flexhub-chain`'s crate docs.
//!
//! ## Springs and the time step
//! rapier's multibody joint springs are implicit (backward Euler in the
//! multibody's mass-matrix solve): stable at any `dt` and `N`, with
//! numerical damping `zeta ~ f omega dt / 2` and a frequency error
//! `|s| / omega - 1 = (omega dt)^2 (1/24 - f/4)` per mode, `f` the share of
//! the mode's stiffness carried by the springs (the centrifugal share is
//! explicit): `-5 (omega dt)^2 / 24` at `eta = 0`, `+0.023 (omega dt)^2` for
//! mode 2 at `eta = 10` (derivation and measurements in the workspace test
//! `tests/models_in_both_engines.rs`). The centrifugal, Coriolis and
//! gyroscopic terms are rapier's own (semi-implicit Coriolis).
//!
//! ## Precision
//! Feature `f32` (default) uses `rapier3d`; feature `f64` uses
//! `rapier3d-f64` (same API; it wins when both are on). Frequencies agree
//! between the two to ~`1e-6` relative at the default settings; f64 is for
//! long spin-ups and very fine chains.
//!
//! ## Known rapier behaviours (0.36.1)
//! * A multibody rooted on a kinematic body has its root velocity zeroed by
//!   `Multibody::update_velocities` (the root joint is fixed, 0 dofs), so the
//!   hub is a kinematic *joint* here (see [`chain`]).
//! * Kinematic multibody dofs get no acceleration in the forward dynamics;
//!   the hub's Euler load is added as link forces (see [`chain`]).
//! * Every multibody angular dof gets a default damping of 0.1; the chain's
//!   (MJCF `damping`, default 0) overwrites it.
//! * The free-velocity "energy guard" (`Multibody::free_velocity_energy_guard`,
//!   active when `dt * max|qdot| >= 1e-3`, with an absolute margin of `1e-8`)
//!   switches between the semi-implicit and the explicit Coriolis solve
//!   depending on the state, which makes the integrator slightly
//!   amplitude-dependent: in f64 an excitation amplitude of `1e-2` shifted
//!   mode 1 at N = 16, `eta = 0` by 0.5 % and one f64 case at `dt = 5e-4`,
//!   amplitude `1e-3` (N = 20, in-plane, `eta = 10`) by 0.4 %; amplitudes
//!   `1e-4`-`1e-3` at `dt = 1e-3` (the defaults) agree with each other and
//!   with f32 to ~`1e-6`. Check a new regime at two amplitudes.
#![deny(missing_docs)]

#[cfg(all(feature = "f32", not(feature = "f64")))]
pub use rapier3d as rapier;
#[cfg(feature = "f64")]
pub use rapier3d_f64 as rapier;
mod assembly;
pub mod chain;
mod error;
pub mod linearise;
pub mod spinup;

pub use assembly::MAX_RATIO;
pub use chain::RapierChain;
pub use error::RapierChainError;
pub use flexhub_beam::{SpinProfile, SpinUpRow};
pub use linearise::{
    chain_frequencies, chain_modes, linear_modes, ChainUnits, LinearModes, LinearSettings, SIGMA_NOISE,
};
pub use spinup::{spinup, spinup_observed};

/// The README's example, run as a doctest.
#[doc = include_str!("../README.md")]
#[cfg(doctest)]
pub struct ReadmeDoctest;

// Without a precision feature there is no rapier to build on.
#[cfg(not(any(feature = "f32", feature = "f64")))]
compile_error!("enable feature `f32` (default) or `f64`");
