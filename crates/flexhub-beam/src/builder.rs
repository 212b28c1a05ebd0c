//! The beam's parameters, the floating-frame model choice and the
//! builder of a [`FlexBeam`].

use crate::axial::Extensible;
use crate::basis::{Basis, ModalBasis};
use crate::integrate::Integrator;
use crate::{BeamError, FlexBeam};
use flexhub_check::{check_all, ParamError, Rule};

/// Which floating-frame model to use.
#[derive(Debug, Clone, Copy, PartialEq, Eq, Default, Hash)]
pub enum Model {
    /// Conventional floating-frame model: every inertial term of the
    /// deflection, no geometric stiffness. Diverges in-plane above the
    /// first non-rotating frequency.
    Linear,
    /// [`Model::Linear`] plus the geometric stiffness of the axial
    /// inertial load (seed eqs. 5-6).
    #[default]
    Stiffened,
    /// [`Model::Stiffened`] plus everything of the exact inextensible
    /// kinematics it drops, from the second order in the deflection on:
    /// the foreshortening's axial displacement with its inertia and
    /// Coriolis force, the rigid loads on the foreshortened shape, the
    /// deflection-dependent axial load, and the exact (not truncated)
    /// inextensible foreshortening and curvature (crate docs, "Kept and
    /// dropped terms"; [`crate::second_order`]). The equations are cubic
    /// in `q` and beyond; the step is the energy-consistent midpoint rule
    /// solved by Newton's method ([`crate::second_step`]). Implicit
    /// midpoint only; linearised about the straight beam it is
    /// [`Model::Stiffened`] (eigen-analysis).
    SecondOrder,
}

flexhub_check::from_words! {
    Model, "model":
    ["linear"] => Model::Linear,
    ["stiffened"] => Model::Stiffened,
    ["second-order", "nonlinear"] => Model::SecondOrder,
}

/// Physical parameters of a beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BeamParameters {
    /// Length `l` \[m\].
    pub length: f64,
    /// Mass per unit length `rhoA` \[kg/m\].
    pub rho_a: f64,
    /// In-plane (`y`) bending stiffness `EI` \[N m^2\].
    pub ei: f64,
    /// Out-of-plane (`z`) bending stiffness \[N m^2\].
    pub ei_out: f64,
    /// Tip point mass `M` \[kg\].
    pub tip_mass: f64,
    /// Clamp offset `R` along the base `x` axis \[m\].
    pub hub_radius: f64,
}

impl BeamParameters {
    /// `alpha = R / l` \[-\].
    #[must_use]
    pub fn alpha(&self) -> f64 {
        self.hub_radius / self.length
    }
    /// `mu = M / (rhoA l)` \[-\].
    #[must_use]
    pub fn mu(&self) -> f64 {
        self.tip_mass / (self.rho_a * self.length)
    }
    /// Time scale `sqrt(rhoA l^4 / EI)` of the in-plane bending \[s\].
    #[must_use]
    pub fn time_scale(&self) -> f64 {
        (self.rho_a * self.length.powi(4) / self.ei).sqrt()
    }

    /// Checks every parameter: `length`, `rho_a`, `ei`, `ei_out` finite
    /// and positive, `tip_mass`, `hub_radius` finite and non-negative.
    ///
    /// # Errors
    /// [`ParamError`] naming the first bad parameter.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_all(&[
            ("length", self.length, Rule::Positive),
            ("rho_a", self.rho_a, Rule::Positive),
            ("ei", self.ei, Rule::Positive),
            ("ei_out", self.ei_out, Rule::Positive),
            ("tip_mass", self.tip_mass, Rule::NonNegative),
            ("hub_radius", self.hub_radius, Rule::NonNegative),
        ])
    }

    /// A builder for a beam with these parameters (modes, basis, model
    /// and damping at their defaults).
    pub fn builder(&self) -> FlexBeamBuilder {
        FlexBeamBuilder::new(self.length, self.rho_a, self.ei)
            .ei_out(self.ei_out)
            .tip_mass(self.tip_mass)
            .hub_radius(self.hub_radius)
    }
}

/// Builder of a [`FlexBeam`] (rapier style: defaults, chained setters,
/// validation in [`FlexBeamBuilder::build`]).
#[derive(Debug, Clone, Copy, PartialEq)]
#[must_use]
pub struct FlexBeamBuilder {
    params: BeamParameters,
    modes: usize,
    basis: Basis,
    basis_omega: Option<f64>,
    model: Model,
    integrator: Integrator,
    allow_divergence: bool,
    /// Modal damping ratio of every mode \[-\].
    damping: f64,
    /// `K = EA l^2 / EI` of an extensible [`Model::SecondOrder`] beam (`None`: inextensible).
    ea_ratio: Option<f64>,
    /// Axial shapes of an extensible beam.
    axial_modes: usize,
}

impl FlexBeamBuilder {
    /// A beam of `length` \[m\], mass per length `rho_a` \[kg/m\] and bending
    /// stiffness `ei` \[N m^2\] in both planes; no tip mass, no hub offset,
    /// 4 static modes, [`Model::Stiffened`], [`Integrator::ImplicitMidpoint`].
    pub fn new(length: f64, rho_a: f64, ei: f64) -> Self {
        Self {
            params: BeamParameters { length, rho_a, ei, ei_out: ei, tip_mass: 0.0, hub_radius: 0.0 },
            modes: 4,
            basis: Basis::Static,
            basis_omega: None,
            model: Model::Stiffened,
            integrator: Integrator::ImplicitMidpoint,
            allow_divergence: false,
            damping: 0.0,
            ea_ratio: None,
            axial_modes: crate::axial::DEFAULT_AXIAL_MODES,
        }
    }
    flexhub_check::setters! {
        /// Out-of-plane (`z`) bending stiffness \[N m^2\] (default: `ei`).
        ei_out: f64 => params.ei_out;
        /// Tip point mass \[kg\] (default 0).
        tip_mass: f64 => params.tip_mass;
        /// Clamp offset `R` from the base origin along the base `x` axis \[m\] (default 0).
        hub_radius: f64 => params.hub_radius;
        /// Number of assumed modes per bending plane (default 4).
        modes: usize => modes;
        /// Model (default [`Model::Stiffened`]).
        model: Model => model;
        /// Time integrator (default [`Integrator::ImplicitMidpoint`]).
        integrator: Integrator => integrator;
        /// Lets a [`Model::Linear`] beam step under a base motion that makes it
        /// diverge (default `false`: such a step is refused with
        /// [`BeamError::LinearDivergence`]; see [`FlexBeam::set_allow_divergence`]).
        allow_divergence: bool => allow_divergence;
        /// Modal damping ratio `zeta` of every natural bending mode (default 0:
        /// undamped; [`crate::GAME_DAMPING_RATIO`] for games). Mode `i` of
        /// the non-rotating beam decays as `exp(-zeta omega_i t)`; per-mode
        /// ratios: [`FlexBeam::set_modal_damping`]; the matrices: [`crate::damping`].
        damping: f64 => damping;
    }
    /// Finite axial stiffness `K = EA l^2 / EI` (`EI` in-plane) of a
    /// [`Model::SecondOrder`] beam: axial shapes and the stretch's
    /// couplings ([`crate::axial`], term S7 of [`crate::second_order`]).
    /// Default: unset, the inextensible model. Refused by
    /// [`FlexBeamBuilder::build`] for the other models.
    pub fn ea_ratio(mut self, ea_ratio: f64) -> Self {
        self.ea_ratio = Some(ea_ratio);
        self
    }
    /// Number of axial shapes of an extensible beam (default
    /// [`crate::axial::DEFAULT_AXIAL_MODES`]; used only with
    /// [`FlexBeamBuilder::ea_ratio`]).
    pub fn axial_modes(mut self, modes: usize) -> Self {
        self.axial_modes = modes;
        self
    }
    /// Basis (default [`Basis::Static`]).
    pub fn basis(mut self, basis: Basis) -> Self {
        self.basis = basis;
        self.basis_omega = None;
        self
    }
    /// Rotating basis designed for the spin rate `omega` \[rad/s\]
    /// (converted to `eta_d` with the in-plane `EI` at build time).
    pub fn rotating_basis_at(mut self, omega: f64) -> Self {
        self.basis_omega = Some(omega);
        self
    }

    /// Validates the parameters, builds the basis and the matrices.
    ///
    /// # Errors
    /// [`BeamError::InvalidParameter`] naming the first non-finite,
    /// negative or (where required) zero parameter, also a bad `ea_ratio`
    /// or one set for a model other than [`Model::SecondOrder`];
    /// [`BeamError::InvalidCount`] for `modes = 0` or `axial_modes` out of
    /// `1..=`[`crate::axial::MAX_AXIAL_MODES`]; errors of the basis construction.
    pub fn build(self) -> Result<FlexBeam, BeamError> {
        let p = self.params;
        p.validate()?;
        self.integrator.validate()?;
        if let (Model::SecondOrder, Integrator::GeneralizedAlpha { rho_inf }) = (self.model, self.integrator)
        {
            return Err(ParamError::rule(
                "rho_inf",
                rho_inf,
                "the SecondOrder model steps with the implicit midpoint rule only",
            )
            .into());
        }
        let extensible = self.ea_ratio.map(|k| Extensible { ea_ratio: k, modes: self.axial_modes });
        if let Some(e) = extensible {
            e.validate()?;
            if self.model != Model::SecondOrder {
                return Err(ParamError::rule(
                    "ea_ratio",
                    e.ea_ratio,
                    "a finite axial stiffness is modelled by Model::SecondOrder only",
                )
                .into());
            }
        }
        let basis = match self.basis_omega {
            Some(w) => Basis::Rotating {
                design_eta: flexhub_check::finite("omega_design", w)?.abs() * p.time_scale(),
            },
            None => self.basis,
        };
        let modal = ModalBasis::new(basis, self.modes, p.alpha(), p.mu())?;
        // An extensible beam's second-order tables are built once, with its
        // axial shapes (from_basis would build the inextensible ones first).
        let first = if extensible.is_some() { Model::Stiffened } else { self.model };
        let mut beam = FlexBeam::from_basis(p, &modal, first, self.integrator)?;
        if extensible.is_some() {
            beam.model = Model::SecondOrder;
            beam.build_second_order(extensible)?;
        }
        beam.allow_divergence = self.allow_divergence;
        if self.damping != 0.0 {
            beam.set_modal_damping(&vec![self.damping; self.modes])?;
        }
        Ok(beam)
    }
}
