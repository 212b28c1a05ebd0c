//! Beams whose section varies along the span: a [`FlexBeam`] built from a
//! [`SectionBeam`] (the section table of [`flexhub_exact::Section`] with
//! length, hub radius and tip mass).
//!
//! ## What is built
//!
//! The matrices of [`crate::matrices`] with `rhoA(x)` and both `EI(x)`
//! inside the integrals (the in-plane `K_y` from the table's `edge`
//! column, the out-of-plane `K_z` from `flap`; the tension weights
//! `N_W(x) = int_x^l rhoA(s) (R + s) ds + M_tip (R + l)` and
//! `N_A(x) = int_x^l rhoA ds + M_tip` from the table's mass), each summed
//! piece by piece between the table's stations so that its kinks are
//! respected ([`flexhub_exact::Section::integrate`]).
//!
//! ## Basis
//!
//! The table's own shapes, computed for the table itself
//! (`section_basis`: a Rayleigh-Ritz model on piecewise
//! polynomials whose pieces are the table's, `C^1`, clamped, with exact
//! integrals; its low frequencies are the exact solver's to 1e-9 relative
//! on the NREL 5 MW blade, `tests/section.rs`):
//!
//! * [`Basis::Static`]: the table's non-rotating modes (with its hub
//!   radius and tip mass in the tension).
//! * [`Basis::Rotating`]: the table's modes at the design spin
//!   `Omega_d = eta_d sqrt(EI / (rhoA l^4))` with the span averages of
//!   [`SectionBuilder::parameters`] ([`SectionBuilder::rotating_basis_at`]
//!   takes the spin itself): the eigenvectors of `K + Omega_d^2 G_W` with
//!   the centrifugal tension of the table's own mass.
//! * [`Basis::Enriched`]: the table's first `ceil(n/2)` static modes and
//!   the static responses `K^-1 G_W phi_j` of the table to the centrifugal
//!   load on the first `floor(n/2)` of them, as the space's own modes (as
//!   for a uniform beam, [`crate::basis`]; the gravity load has no
//!   correction here either).
//! * [`Basis::Polynomial`] is refused ([`BeamError::SectionUnsupported`]):
//!   it is for a finite EA, which a table does not take.
//!
//! When the planes are proportional (flap-to-edge ratio `r` constant along
//! the span) the static and enriched shapes are the in-plane problem's,
//! as a uniform beam's: at rest they are the modes of both planes. At a
//! design spin `Omega_d` the flap modes are the edge modes at
//! `Omega_d / sqrt(r)`, so the rotating basis shares the in-plane modes
//! only when `r = 1`; otherwise it splits as below, and holds the first
//! `n/2` modes of each plane exactly at its design spin (a uniform beam's
//! rotating basis is its in-plane modes at `eta_d`, [`crate::Basis`]).
//! When the planes differ, the first `ceil(n/2)` shapes come
//! from the in-plane problem and the other `floor(n/2)` from the
//! out-of-plane one (each plane's modes, or its enriched space), made
//! mass-orthonormal and rotated onto their space's in-plane modes: a
//! shared basis then holds the first `n/2` modes of each plane, where the
//! in-plane modes alone left the flap frequencies of the NREL 5 MW blade
//! 1e-3 off at n = 8.
//!
//! Measured on the NREL 5 MW blade (`tests/section.rs`, modes 1-3 in both
//! planes): at rest the static basis has the exact frequencies of the
//! modes it holds to 6e-11 from n = 4 on; at the rated 12.1 rpm its
//! in-plane mode 1 is 1.1e-6 off at n = 4, 3.6e-8 at n = 8 and 2.9e-10 at
//! n = 16 (observed order 4.9), the enriched basis's 9.6e-10 and 9.2e-13
//! at n = 4 and 8, and the rotating basis at 12.1 rpm is exact there. The
//! uniform cantilever's modes that stood in for the table's until session
//! 12 were 4.3e-3, 4.3e-3 and 3.9e-4 off at n = 4, 8, 16. A uniform table
//! reproduces the uniform beam's bases (its Ritz source: the same space,
//! the same frequencies at rest to round-off; `tests/section.rs`).
//!
//! Cost: the model has `2 + B` functions per piece, `B = max(4, ...)`
//! bubbles (at least `n + 24` functions in all): 288 on the NREL blade's
//! 48 pieces, whose dense eigen-solves make a build of the blade take
//! 117 ms at n = 4 and 128 ms at n = 8 (criterion bench
//! `section_build_nrel5mw` of `benches/build.rs`, 2026-12-24, on a machine
//! shared by four agents); a build is once per beam, not per step. A
//! table of more than 64 pieces keeps 64 of them, at its largest kinks
//! (`section_basis` docs, "Dense tables"), so the model never exceeds 384
//! functions: a 20001-station table builds (it asked for 115 GB before
//! session 14), in a time linear in the station count (the integrals
//! still visit every station; `tests/section_dense.rs`).
//!
//! ## Models
//!
//! [`Model::Linear`], [`Model::Stiffened`] and [`Model::SecondOrder`]:
//! the second-order terms (S1-S6 of [`crate::second_order`]) take the
//! table's `rhoA(x)`, its `EI(x)` per plane and its tension tails at
//! every quadrature node (a uniform table reproduces the uniform beam to
//! round-off, and a tapered one follows the reference beam on the same
//! table: `tests/section_second_order.rs`). A finite EA
//! ([`crate::FlexBeamBuilder::ea_ratio`]) is not available for a table.
//!
//! ## Two planes
//!
//! A uniform beam's `K_z` is `EI_z / EI_y` times its `K_y`; a table whose
//! flap-to-edge ratio varies along the span has no such factor, so the two
//! planes have different natural modes. The Linear model's divergence
//! check then solves the coupled `2n` symmetric problem instead of `n`
//! 2x2 blocks, and modal damping is defined in each plane's own natural
//! modes ([`crate::damping`]).
//!
//! [`FlexBeam::parameters`] of such a beam holds span averages: `rho_a` the
//! mean mass per length, `ei` and `ei_out` the mean edge and flap
//! stiffness (the matrices use the table itself).
//!
//! ```
//! use flexhub_beam::{Model, Plane, SectionBuilder};
//! use flexhub_exact::{Section, SectionBeam};
//! let section = Section::new(vec![0.0, 1.0], vec![2.0, 1.0], vec![800.0, 100.0], vec![800.0, 100.0])?;
//! let link = SectionBeam::new(section, 1.0, 0.1, 0.0)?;
//! let beam = SectionBuilder::new(&link).modes(6).model(Model::Stiffened).build()?;
//! let omega = beam.plane_eigenvalues(Plane::OutOfPlane, &flexhub_beam::BaseMotion::spin_z(0.0, 0.0))?[0].sqrt();
//! let exact = link.frequencies_hz(Plane::OutOfPlane, 0.0, 1)?[0] * std::f64::consts::TAU;
//! // The table's own first mode is in the basis: its frequency to the model's
//! // floor (1e-9), above the exact one to the exact solver's 1e-10.
//! assert!((omega / exact - 1.0).abs() < 1e-9);
//! # Ok::<(), Box<dyn std::error::Error>>(())
//! ```

use crate::basis::{Basis, Shapes};
use crate::builder::{BeamParameters, Model};
use crate::integrate::Integrator;
use crate::matrices::BeamMatrices;
use crate::motion::Coefficients;
use crate::section_basis::{TableModel, TableShapes};
use crate::{BeamError, FlexBeam};
use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::{Plane, SectionBeam};
use nalgebra::DMatrix;

/// Relative spread of the flap-to-edge stiffness ratio along the span
/// under which the two planes are treated as proportional (`K_z = r K_y`
/// to this relative accuracy, far below any modelling error).
const PROPORTIONAL: f64 = 1e-12;

/// The section of a beam built from a table, and, when its planes are not
/// proportional, their separate natural frequencies.
#[derive(Debug, Clone)]
pub(crate) struct SectionData {
    pub beam: SectionBeam,
    pub planes: Option<GeneralPlanes>,
    /// The beam's shapes, the table's own ([`crate::section_basis`]).
    pub shapes: TableShapes,
    /// Whether the shapes are one plane's modes shared by both (else half
    /// come from each plane, module docs "Basis").
    pub shared: bool,
}

/// `L^{-1} K L^{-T}` of each plane (`M = L L^T`): the mass-normalised
/// stiffness of planes that do not share their natural modes.
#[derive(Debug, Clone)]
pub(crate) struct GeneralPlanes {
    whitened: [DMatrix<f64>; 2],
    /// Lowest eigenvalue of each plane's `K x = lambda M x` \[1/s^2\].
    lowest: [f64; 2],
}

impl GeneralPlanes {
    fn new(m: &BeamMatrices) -> Result<Self, BeamError> {
        let chol = m.mass.clone().cholesky().ok_or(BeamError::Singular { what: "modal mass matrix" })?;
        let whiten = |k: &DMatrix<f64>| {
            let mut x = k.clone();
            chol.l_dirty().solve_lower_triangular_mut(&mut x);
            let mut y = x.transpose();
            chol.l_dirty().solve_lower_triangular_mut(&mut y);
            (&y + y.transpose()) * 0.5
        };
        let whitened = [whiten(&m.stiffness_y), whiten(&m.stiffness_z)];
        let low = |a: &DMatrix<f64>| a.symmetric_eigenvalues().min();
        let lowest = [low(&whitened[0]), low(&whitened[1])];
        Ok(Self { whitened, lowest })
    }

    /// Eigenvalues of the symmetric part of the Linear model's mass-normalised
    /// rotating-frame stiffness `[A_y - c_yy I, b I; b I, A_z - c_zz I]`.
    pub(crate) fn linear_stiffness_eigenvalues(&self, c: &Coefficients, b: f64) -> Vec<f64> {
        let n = self.whitened[0].nrows();
        let mut k = DMatrix::zeros(2 * n, 2 * n);
        k.view_mut((0, 0), (n, n)).copy_from(&self.whitened[0]);
        k.view_mut((n, n), (n, n)).copy_from(&self.whitened[1]);
        for i in 0..n {
            k[(i, i)] -= c.soft_yy;
            k[(n + i, n + i)] -= c.soft_zz;
            k[(i, n + i)] = b;
            k[(n + i, i)] = b;
        }
        k.symmetric_eigenvalues().iter().copied().collect()
    }

    /// The lower of the two planes' lowest eigenvalues \[1/s^2\].
    pub(crate) fn lowest(&self) -> f64 {
        self.lowest[0].min(self.lowest[1])
    }
}

/// Builder of a [`FlexBeam`] from a section table (module docs): 4 static
/// modes, [`Model::Stiffened`], [`Integrator::ImplicitMidpoint`], no damping.
#[derive(Debug, Clone)]
#[must_use]
pub struct SectionBuilder {
    beam: SectionBeam,
    modes: usize,
    basis: Basis,
    model: Model,
    integrator: Integrator,
    allow_divergence: bool,
    damping: f64,
}

impl SectionBuilder {
    /// A builder for `beam` with the defaults of the type docs.
    pub fn new(beam: &SectionBeam) -> Self {
        Self {
            beam: beam.clone(),
            modes: 4,
            basis: Basis::Static,
            model: Model::Stiffened,
            integrator: Integrator::ImplicitMidpoint,
            allow_divergence: false,
            damping: 0.0,
        }
    }
    flexhub_check::setters! {
        /// Number of assumed modes per bending plane (default 4).
        modes: usize => modes;
        /// Basis (default [`Basis::Static`]; the table's own, module docs).
        basis: Basis => basis;
        /// Model (default [`Model::Stiffened`]).
        model: Model => model;
        /// Time integrator (default [`Integrator::ImplicitMidpoint`]).
        integrator: Integrator => integrator;
        /// As [`crate::FlexBeamBuilder::allow_divergence`].
        allow_divergence: bool => allow_divergence;
        /// Modal damping ratio of every mode (as [`crate::FlexBeamBuilder::damping`];
        /// refused for a table whose planes are not proportional).
        damping: f64 => damping;
    }

    /// Rotating basis designed for the spin rate `omega` \[rad/s\]: the
    /// table's own modes at that spin ([`Basis::Rotating`] with the `eta_d`
    /// of the span averages, [`SectionBuilder::parameters`]).
    pub fn rotating_basis_at(mut self, omega: f64) -> Self {
        let p = self.parameters();
        self.basis = Basis::Rotating { design_eta: omega * (p.rho_a * p.length.powi(4) / p.ei).sqrt() };
        self
    }

    /// The span averages of the table as uniform parameters (module docs):
    /// the built beam's [`FlexBeam::parameters`], whose `rho_a` and in-plane
    /// `ei` convert a [`Basis::Rotating`]'s `eta_d` to its design spin.
    #[must_use]
    pub fn parameters(&self) -> BeamParameters {
        let s = self.beam.section();
        let rule = GaussLegendre::new(1);
        let mut mean = [0.0; 3];
        s.integrate(0.0, 1.0, &rule, |x, w| {
            mean[0] += w * s.mass_at(x);
            mean[1] += w * s.stiffness_at(Plane::InPlane, x);
            mean[2] += w * s.stiffness_at(Plane::OutOfPlane, x);
        });
        BeamParameters {
            length: self.beam.length(),
            rho_a: mean[0],
            ei: mean[1],
            ei_out: mean[2],
            tip_mass: self.beam.tip_mass(),
            hub_radius: self.beam.hub_radius(),
        }
    }

    /// Whether the flap-to-edge ratio is constant along the span, and
    /// whether it is 1 there too.
    fn proportional(&self) -> (bool, bool) {
        let s = self.beam.section();
        let (flap, edge) = (s.stiffness(Plane::OutOfPlane), s.stiffness(Plane::InPlane));
        let r0 = flap[0] / edge[0];
        let constant = flap.iter().zip(edge).all(|(f, e)| (f / e - r0).abs() <= PROPORTIONAL * r0);
        (constant, constant && (r0 - 1.0).abs() <= PROPORTIONAL)
    }

    /// Builds the shapes, the matrices and the beam.
    ///
    /// # Errors
    /// [`BeamError::SectionUnsupported`] for
    /// [`Basis::Polynomial`]; [`BeamError::InvalidCount`] for
    /// `modes` outside `1..=64`; [`BeamError::InvalidParameter`] for a bad
    /// damping ratio or integrator; [`BeamError::Singular`] as
    /// [`FlexBeam::from_basis`].
    pub fn build(self) -> Result<FlexBeam, BeamError> {
        let p = self.parameters();
        p.validate()?;
        if self.modes == 0 || self.modes > crate::MAX_BASIS {
            return Err(BeamError::InvalidCount {
                name: "modes",
                value: self.modes,
                reason: "must be in 1..=64",
            });
        }
        flexhub_check::non_negative("design_eta", self.basis.design_eta())?;
        let spin_per_eta = (p.ei / (p.rho_a * p.length.powi(4))).sqrt();
        let model = TableModel::new(&self.beam, self.modes, self.basis.design_eta() * spin_per_eta);
        let (proportional, equal) = self.proportional();
        // Proportional planes `K_z = r K_y` share their modes at rest, but at
        // a spin `Omega` the flap modes are the edge modes at `Omega / sqrt(r)`:
        // a rotating basis shares one plane's modes only when `r = 1`.
        let shared = proportional && (equal || !matches!(self.basis, Basis::Rotating { .. }));
        let shapes = model.shapes(self.basis, self.modes, spin_per_eta, shared)?;
        let matrices = model.matrices.project(&shapes.coefficients);
        let planes = if proportional { None } else { Some(GeneralPlanes::new(&matrices)?) };
        let mut beam =
            FlexBeam::from_matrices(p, self.basis, (p.alpha(), p.mu()), matrices, self.integrator)?;
        beam.model = self.model;
        beam.allow_divergence = self.allow_divergence;
        beam.section = Some(Box::new(SectionData { beam: self.beam, planes, shapes, shared }));
        if self.model == Model::SecondOrder {
            beam.build_second_order(None)?;
        }
        if self.damping != 0.0 {
            beam.set_modal_damping(&vec![self.damping; self.modes])?;
        }
        Ok(beam)
    }
}

impl FlexBeam {
    /// The section table the beam was built from ([`SectionBuilder`]), if any.
    #[must_use]
    pub fn section(&self) -> Option<&SectionBeam> {
        self.section.as_ref().map(|s| &s.beam)
    }

    /// How many of `plane`'s modes the basis is built to hold: all `n` when
    /// its shapes serve both planes (a uniform beam; a table whose planes
    /// share their modes), else the first `ceil(n/2)` in-plane and
    /// `floor(n/2)` out-of-plane modes ([`crate::section`], "Basis"; of the
    /// static and rotating bases: an enriched space holds about half). Modes
    /// above it still come out of the eigen-analysis, but far less accurate
    /// (the NREL 5 MW blade's flap mode 3 at n = 4: 17 % high).
    #[must_use]
    pub fn modes_held(&self, plane: Plane) -> usize {
        let n = self.modes();
        match &self.section {
            Some(s) if !s.shared => match plane {
                Plane::InPlane => n.div_ceil(2),
                Plane::OutOfPlane => n / 2,
            },
            _ => n,
        }
    }

    /// The mass-normalised stiffness of the two planes when they are not
    /// proportional (a section beam whose flap-to-edge ratio varies).
    pub(crate) fn general_planes(&self) -> Option<&GeneralPlanes> {
        self.section.as_ref().and_then(|s| s.planes.as_ref())
    }

    /// The beam's shapes: a table's own ([`crate::section_basis`]) or
    /// those of its basis for its `alpha`, `mu`.
    pub(crate) fn own_shapes(&self) -> Result<Shapes, BeamError> {
        if let Some(s) = &self.section {
            return Ok(Shapes::Table(Box::new(s.shapes.clone())));
        }
        let (alpha, mu) = self.shape_ratios;
        Ok(Shapes::new(self.basis, self.modes(), alpha, mu)?.0)
    }
}
