//! # flexhub-reference
//!
//! The project's own time-domain truth: a geometrically exact beam on a
//! spinning hub, built from 3D ANCF cable elements (nodal positions and
//! slopes, cubic Hermite interpolation, constant mass matrix), with finite
//! axial stiffness `EA = K EI / l^2` approaching the inextensible beam as
//! `K` grows, a tip mass, a hub radius, gravity, and an exactly
//! energy-conserving implicit integrator solved by Newton's method.
//!
//! It is slow next to the modal beams (a band solve of `6 N` unknowns per
//! Newton iteration) and keeps every term of the rotating-frame dynamics:
//! large rotations, foreshortening and its Coriolis force, the axial load
//! that follows the deflection, and axial elasticity.
//!
//! ```
//! use flexhub_beam::Scene;
//! use flexhub_reference::ReferenceBeam;
//!
//! // The Kane, Ryan & Banerjee spin-up, first 0.2 s, 4 elements.
//! let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml"))?;
//! let rows = ReferenceBeam::new(scene.beam).elements(4).spinup(&scene.profile(), 1e-3, 0.2)?;
//! assert_eq!(rows.len(), 21);
//! assert!(rows[20].tip_inplane < 0.0 && rows[20].tip_axial <= 0.0);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! Small vibrations about the steady spin, nondimensional as
//! `flexhub-exact` ([`modal()`]):
//!
//! ```
//! use flexhub_exact::{frequencies, Plane, Problem};
//! use flexhub_reference::modal;
//!
//! let problem = Problem::new(Plane::InPlane, 5.0, 0.5, 0.2)?;
//! let reference = modal(&problem, 16, 1e9, 2)?;
//! let exact = frequencies(&problem, 2)?;
//! // 16 cubic elements: 1e-6 relative (h^4, tests/modal_vs_exact.rs).
//! assert!((reference[0].omega / exact.omega[0] - 1.0).abs() < 1e-5);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```
//!
//! ## Measured
//!
//! - Frequencies about the steady spin converge to flexhub-exact at order
//!   4 in the elements (observed 3.7-4.0 over 6 cases x 2 planes x 2 modes,
//!   `tests/modal_vs_exact.rs`); in-plane the finite-`EA` shift falls like
//!   `1/K` (`-9.84e-4` at `K = 1e5`, eta = 10) and is that of an
//!   independent extensible beam with the same bending law to `<= 1e-6`
//!   at `K = 1e3..1e5`, and that of the extensible second-order model of
//!   `flexhub-beam` (the same law) to `<= 9.2e-7` (`tests/axial_shift.rs`).
//! - Kane peak tip deflection (`K = 1e7`, `tests/kane_convergence.rs`,
//!   `--ignored`): order 4.0 in the elements (N = 16, 32, 64), 2.0 in the
//!   time step; converged -0.40010324, -0.57375129, -0.85786514 m at
//!   `Omega_s` = 4, 6, 10 rad/s, Richardson error 4.9e-8, 5.5e-8, 2.2e-8 m;
//!   at N = 64, `K = 1e7` to `1e9` moves the `Omega_s = 6` peak by 7.1e-7 m.
//! - The Jacobi integral at constant spin is conserved to 5e-12 J of
//!   7200 J over 3000 steps (`tests/energy.rs`).
//!
//! - Two bending stiffnesses (T3b, `tests/anisotropic_modal.rs`): the
//!   frequencies in both planes converge to flexhub-exact's at order 4
//!   (observed 3.5-4.0 for uniform beams with flap / edge = 4 and 0.25 at
//!   eta = 0, 5, 20; 2.9 at the out-of-plane eta of 40, as the isotropic
//!   beam there; 4.0 for the tapered link; 2.9-4.0 for the NREL 5 MW
//!   blade, with its stations unresolved); a spin-up under gravity out of
//!   the plane of rotation converges at order 4.0 / 4.5 (in-plane /
//!   out-of-plane tip) in the elements and like `1/GJ` in the torsional
//!   stiffness; the Jacobi integral is conserved to the Newton residuals
//!   (`tests/anisotropic_spinup.rs`).
//! - With a section table ([`modal_section`], `tests/modal_sections.rs`):
//!   a closed-form taper converges at order 4 in the elements (N = 8, 16,
//!   32); the NREL 5 MW blade, whose 49 stations the elements do not
//!   resolve at these N, at a lower order (printed by the test), the
//!   Richardson estimate within a factor 3 of the error at N = 16.
//!
//! ## Kept and left out
//!
//! Kept: everything in the equations of [`theory`] (T1-T9, T3b). Two
//! bending stiffnesses (`ei != ei_out`, or a section table's flap and
//! edge columns, [`ReferenceRun::with_section`], [`modal_beam`]) bend on a
//! section frame with a roll unknown per node (T3b); assumed there: no
//! structural twist, principal axes flap/edge at the root, a large
//! torsional stiffness ([`DEFAULT_GJ_RATIO`]) for the twist-free section,
//! no rotary inertia of the roll. Left out: shear, torsion of an
//! isotropic beam (not excited: no torque about the beam's axis);
//! [`modal_section`] and [`ReferenceRun::with_table`] still bend with one
//! column of a table, that of their plane (exact for that planar problem);
//! base motions other than a spin about `z` (the equations are written in
//! the frame of that spin); a torque-driven hub.
//!
//! ## Stages
//!
//! `element` (one element's shapes and matrices) -> `mesh` (assembly,
//! axial energy; `frame` the two-stiffness law, T3b, differentiated by
//! `jet`) -> `step` (the integrator, the Jacobi integral) and
//! `statics` (the steady spin) -> `spinup` ([`ReferenceBeam::spinup`]) and
//! `modal` ([`modal()`]); `band` is the band LU both Newton solves use.
#![deny(missing_docs)]

pub mod band;
mod beam;
pub mod curvature;
pub mod element;
mod error;
pub mod frame;
pub mod jet;
pub mod mesh;
pub mod modal;
pub mod spinup;
pub mod statics;
pub mod step;

pub mod theory {
    #![doc = include_str!("theory.md")]
}

pub use beam::{
    ReferenceBeam, DEFAULT_EA_RATIO, DEFAULT_ELEMENTS, DEFAULT_GJ_RATIO, EA_RATIO_RANGE, GJ_RATIO_RANGE,
    MAX_EA_RATIO_TIMES_ELEMENTS_SQUARED, MAX_ELEMENTS,
};
pub use error::ReferenceError;
pub use modal::{modal, modal_beam, modal_section, ReferenceMode};
pub use spinup::ReferenceRun;
pub use step::{jacobi_integral, Drive, State, StepInfo};
