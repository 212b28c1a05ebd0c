//! # flexhub-beam
//!
//! A uniform Euler-Bernoulli cantilever on a moving rigid base, in a
//! floating frame, expanded in `n` assumed modes per bending plane; three
//! models ([`Model::Linear`], [`Model::Stiffened`], [`Model::SecondOrder`]), three bases
//! ([`Basis::Static`], [`Basis::Rotating`], [`Basis::Enriched`]), eigen-analysis at constant
//! spin ([`modal_eigen`], [`FlexBeam::eigen`]), time integration for a
//! prescribed base motion ([`FlexBeam::step`], [`Integrator`]), the
//! reaction on the base ([`FlexBeam::reaction`]) and TOML scenes with the
//! Kane-Ryan-Banerjee spin-up ([`Scene`], [`spinup()`]) on one spin
//! profile type shared by every backend ([`SpinProfile`]).
//!
//! ```
//! use flexhub_beam::{BaseMotion, FlexBeamBuilder, Model};
//! let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(4).model(Model::Stiffened).build()?;
//! beam.step(1.0 / 60.0, &BaseMotion::spin_z(1.0, 0.5))?;
//! let [_axial, inplane, _out] = beam.tip_deflection();
//! assert!(inplane < 0.0); // the tip lags behind an accelerating hub
//! # Ok::<(), flexhub_beam::BeamError>(())
//! ```
//!
//! ## Kinematics
//!
//! The base frame has origin `O`, angular velocity `omega`, angular
//! acceleration `dot omega`, origin acceleration `a_O`, and feels gravity
//! `g` (all in base-frame components, [`BaseMotion`]). The beam (length
//! `l`, mass per length `rhoA`, bending stiffnesses `EI_y`, `EI_z`, tip
//! point mass `M`) is clamped at `(R, 0, 0)` and lies along `x`. A point
//! at arc length `x` moves to
//!
//! ```text
//! r = (X - s(x), v(x, t), w(x, t)),   X = R + x,   s(x) = 1/2 int_0^x (v'^2 + w'^2)      (K1)
//! ```
//!
//! (inextensible beam: `s` is the foreshortening). `v` is the in-plane
//! (chordwise) deflection, `w` the out-of-plane (flapwise) one; for a
//! spin about `+z`, `+y` is the direction of rotation. The seed's
//! velocity (seed eq. 1) is the planar special case of
//! `V = omega x r + r'`.
//!
//! ## Energy
//!
//! In the base frame, the kinetic energy `T = 1/2 int |V_O + omega x r + r'|^2 dm`
//! (seed eq. 2 generalised) splits, for a *prescribed* base motion, into
//! the relative kinetic energy `1/2 int |r'|^2 dm`, the gyroscopic term
//! `int r' . (omega x r) dm` and the potential of the inertial (d'Alembert)
//! body force per unit mass
//!
//! ```text
//! f = g - a_O - dot omega x r - omega x (omega x r)                                       (K2)
//! ```
//!
//! The potential energy is the bending energy (seed eq. 4)
//! `U_1 = 1/2 int (EI_y v''^2 + EI_z w''^2) dx`. The work of the axial
//! component of `f` on the axial displacement `-s(x)` is, after one
//! integration by parts (`s(0) = 0`),
//!
//! ```text
//! - int f_x s dm = -1/2 int N(x) (v'^2 + w'^2) dx,
//! N(x) = int_x^l rhoA f_x(xi) dxi + M f_x(l)                                                (K3)
//! ```
//!
//! on the undeformed beam, where `f_x = (g_x - a_Ox) + (omega_y^2 + omega_z^2) X`
//! (`dot omega x r` has no axial part). So the axial inertial load stores
//! the potential `U_2 = 1/2 int N (v'^2 + w'^2) dx` (seed eq. 5) with
//!
//! ```text
//! N(x) = (omega_y^2 + omega_z^2) N_W(x) + (g_x - a_Ox) N_A(x)
//! N_W  = rhoA (R (l - x) + (l^2 - x^2)/2) + M (l + R)     (= the seed's G, eq. 6)
//! N_A  = rhoA (l - x) + M
//! ```
//!
//! For a spin `Omega` about `z` this is exactly `Omega^2 G(x)`.
//!
//! ## Kept and dropped terms
//!
//! The deflections are small: the equations are kept to first order in
//! `(v, w)` and their rates, the rigid-body loads exactly.
//!
//! * **Kept (both models)**: elastic stiffness; the transverse components
//!   of `f` to first order: the rigid loads `g_y - a_Oy`, `-(dot omega_z + omega_x omega_y) X`
//!   and `g_z - a_Oz`, `(dot omega_y - omega_x omega_z) X` (base linear
//!   acceleration, gravity, Euler load of the angular acceleration); the
//!   centrifugal softening `(omega_x^2 + omega_z^2) v`, `(omega_x^2 + omega_y^2) w`
//!   (the seed's `rhoA Omega^2 u`, eq. 8, and `M Omega^2 u(l)`, eq. 9d);
//!   the cross terms `(dot omega_x - omega_y omega_z) w` in `y` and
//!   `-(dot omega_x + omega_y omega_z) v` in `z`; and the Coriolis force
//!   `-2 omega x r'`, whose transverse part is `2 omega_x (w', -v')`.
//! * **Kept (Stiffened only)**: `U_2` with `N` from the *current* motion.
//!   This term is the same order as the softening (both `Omega^2 u`):
//!   dropping it, as the conventional [`Model::Linear`] does, is what makes
//!   the in-plane model diverge for `eta > omega_1(0)` (seed, section 1).
//! * **Dropped (Linear and Stiffened)**: the axial Coriolis force of the foreshortening
//!   (`2 omega x s' e_x`, quadratic in the rates), the transverse part of
//!   `omega x (omega x s e_x)` and `dot omega x s e_x` (second order),
//!   changes of `N` due to the deflection itself, the axial inertia of
//!   the foreshortening, axial elasticity, rotary and shear inertia of
//!   the cross section, and the tip mass' rotary inertia (Euler-Bernoulli).
//! * **Kept (SecondOrder only)**: everything that Stiffened drops of the
//!   exact inextensible kinematics, with the axial displacement `-s` of
//!   (K1) in the kinematics and `s' = 1 - sqrt(1 - v'^2 - w'^2)` not
//!   truncated ([`second_order`], S1-S6): the Coriolis force of the foreshortening
//!   and on it, the rigid (Euler, centrifugal, base-acceleration, gravity)
//!   loads on the foreshortened shape, the deflection-dependent axial load
//!   (`N` from the actual, not the undeformed, configuration), the axial
//!   inertia `s''` (the mass matrix `M_s + int u u^T dm`, `u = ds/dq`,
//!   stays positive definite), and the exact inextensible foreshortening
//!   and curvature (every order in the slope; slopes reaching a vertical
//!   tangent are refused); with
//!   [`FlexBeamBuilder::ea_ratio`] also axial elasticity (S7, [`axial`]:
//!   axial shapes, the stretch's Coriolis coupling, the loads on the
//!   stretched position, and the bending law of the reference, the rate of
//!   turn of the tangent `(v'/(1 + u_e'))'`, in place of `v''`, whose
//!   curvature term stays the S6 quartic in the stretched slope). Still
//!   dropped: axial elasticity unless `ea_ratio` is set
//!   (inextensible: no axial modes), rotary and shear inertia, torsion (for `EI_y != EI_z` bent
//!   in both planes the curvature term is the twist-free symmetric form).
//!   The reaction ([`FlexBeam::reaction`]) stays first order. Measured
//!   against the geometrically exact reference (`flexhub-reference`):
//!   the Kane peaks agree to a few `1e-6` relative where Stiffened is
//!   `1e-3` off (`tests/second_order.rs`); the drooping blade's in-plane
//!   peak (slopes near 0.3) to below `2e-4` where Stiffened is `0.46` off
//!   (`flexhub-reference/tests/droop.rs`; the quartic truncation of the
//!   kinematics left `4e-3`).

//! ## Equations of motion
//!
//! Hamilton's principle (seed eq. 7) with `v = sum phi_k(x/l) q_yk`,
//! `w = sum phi_k(x/l) q_zk` (same shapes in both planes, [`basis`]) gives
//! with `q = [q_y; q_z]`
//!
//! ```text
//! diag(M, M) q'' + C q' + K_eff q = F                                                    (K4)
//! C     = 2 omega_x [ 0  -M ;  M  0 ]
//! K_eff = [ K_y + S - (omega_x^2 + omega_z^2) M    -(dot omega_x - omega_y omega_z) M ;
//!           (dot omega_x + omega_y omega_z) M      K_z + S - (omega_x^2 + omega_y^2) M ]
//! S     = (omega_y^2 + omega_z^2) G_W + (g_x - a_Ox) G_A     (Stiffened; 0 for Linear)
//! F     = [ (g_y - a_Oy) p0 - (dot omega_z + omega_x omega_y) p1 ;
//!           (g_z - a_Oz) p0 + (dot omega_y - omega_x omega_z) p1 ]
//! ```
//!
//! with the matrices of [`matrices`] (all computed once per beam).
//!
//! **Reduction to the seed.** For `omega = (0, 0, Omega)` constant,
//! `a_O = g = 0`: the planes decouple, `C = 0`, and the in-plane block is
//! `M q_y'' + (K_y + Omega^2 G_W - Omega^2 M) q_y = 0`, which is the
//! Galerkin form of seed eq. (8) `EI u'''' - Omega^2 (G u')' - rhoA Omega^2 u + rhoA u_tt = 0`
//! with the natural boundary condition (9d) (the tip-mass terms are the
//! `M phi(1) phi(1)` part of `M` and the `M (1 + alpha)` part of `G_W`);
//! (9a-b) are built into the basis and (9c-d) are natural. Out-of-plane
//! the softening term is absent (`omega_x = omega_y = 0`), as in
//! `MODEL.md`. A spin about the beam's own axis (`omega = omega_x e_x`)
//! gives `N = 0`: no stiffening, only softening and gyroscopic coupling
//! (tested: the frequencies are `|omega_k -+ omega_x|`).
//!
//! ## Bases and their convergence
//!
//! With the static basis the Stiffened frequencies converge to the exact
//! ones from above (Rayleigh-Ritz) at an algebraic rate; with the rotating
//! basis the discrete frequencies are exact at the design `eta` (the
//! basis functions are then the eigenfunctions) and converge from above
//! elsewhere. Measured rates are in the crate's `tests/convergence.rs`
//! and in the README note.
#![deny(missing_docs)]

pub mod axial;
pub mod basis;
mod beam;
mod builder;
pub mod campbell;
pub mod centreline;
pub mod coupling;
pub mod damping;
pub mod eigen;
mod error;
pub mod integrate;
mod linalg;
pub mod matrices;
pub mod motion;
mod refresh;
pub mod scene;
pub mod scene_error;
pub mod second_modal;
pub mod second_order;
pub mod second_step;
pub mod section;
pub(crate) mod section_basis;
pub use section_basis::SectionModeShapes;
pub mod spin;
pub mod spinup;
pub use flexhub_check::toml_location;

pub use axial::{Extensible, DEFAULT_AXIAL_MODES};
pub use basis::{Basis, ModalBasis, ShapeFunctions, ShapeSource};
pub use beam::{BeamState, FlexBeam, Reaction};
pub use builder::{BeamParameters, FlexBeamBuilder, Model};
pub use centreline::{CentrelineTable, MAX_CENTRELINE_SEGMENTS};
pub use coupling::ElasticMomenta;
pub use damping::GAME_DAMPING_RATIO;
pub use eigen::{modal_eigen, modal_eigen_section, ModalEigen, ModalRequest};
pub use error::BeamError;
pub use flexhub_check::{ParamError, Reason};
pub use flexhub_exact::{Plane, Section, SectionBeam};
pub use integrate::{AlphaParameters, Integrator, STATE_LIMIT};
pub use linalg::solve_in_place;
pub use motion::BaseMotion;
/// The nalgebra version of this crate's API (its vectors and matrices),
/// re-exported so that a user needs no version of their own.
pub use nalgebra;
pub use scene::{BeamTable, Scene, SceneBeam, SceneSpinup, SpinupTable};
pub use scene_error::SceneError;
pub use second_order::SecondOrderTerms;
pub use second_step::{SECOND_ORDER_MAX_ITERATIONS, SECOND_ORDER_TOLERANCE};
pub use section::SectionBuilder;
pub use spin::{rotating_gravity, SpinProfile, UserSpin};
pub use spinup::{
    check_step_budget, peak_tip_inplane, spinup, spinup_extensible, spinup_in_basis, spinup_observed,
    spinup_of, spinup_with, substeps, SpinUpClock, SpinUpRow, SPINUP_MAX_STEPS, SPINUP_OUTPUT_INTERVAL,
};

/// Largest number of modes per plane a basis may have.
pub const MAX_BASIS: usize = 64;

/// Tip deflection over length past which a state is refused
/// ([`BeamError::DeflectionOutOfRange`] in the spin-up drivers; the rapier
/// hook's `LargeDeflection` on any host): a tip displaced sideways by more
/// than the beam's length is no deflected inextensible beam at all.
pub const DEFLECTION_HARD_LIMIT: f64 = 1.0;
