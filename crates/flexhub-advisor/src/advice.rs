//! The advisor's answer: the chosen configuration, every candidate it
//! weighed, the roles of the chosen model's modes and the reasons.

use crate::predict::Role;
use crate::request::AdviceRequest;
use crate::scene::Host;
use flexhub_beam::{Basis, Model, Plane, SceneBeam};

/// A model configuration.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Choice {
    /// A rigid beam: no beam degree of freedom.
    Rigid,
    /// [`Model::Linear`] with `n` static modes per plane.
    Linear {
        /// Modes per plane.
        n: usize,
    },
    /// [`Model::Stiffened`] with `n` modes per plane of `basis`.
    Stiffened {
        /// Modes per plane.
        n: usize,
        /// The basis.
        basis: Basis,
    },
    /// [`Model::SecondOrder`] (inextensible, implicit midpoint) with `n`
    /// modes per plane of `basis` (static or enriched).
    SecondOrder {
        /// Modes per plane.
        n: usize,
        /// The basis.
        basis: Basis,
    },
}

impl Choice {
    /// Modes per plane (0 for rigid).
    #[must_use]
    pub fn modes(&self) -> usize {
        match *self {
            Choice::Rigid => 0,
            Choice::Linear { n } | Choice::Stiffened { n, .. } | Choice::SecondOrder { n, .. } => n,
        }
    }

    /// The beam model (`None` for rigid).
    #[must_use]
    pub fn model(&self) -> Option<Model> {
        match self {
            Choice::Rigid => None,
            Choice::Linear { .. } => Some(Model::Linear),
            Choice::Stiffened { .. } => Some(Model::Stiffened),
            Choice::SecondOrder { .. } => Some(Model::SecondOrder),
        }
    }

    /// The basis (`None` for rigid).
    #[must_use]
    pub fn basis(&self) -> Option<Basis> {
        match *self {
            Choice::Rigid => None,
            Choice::Linear { .. } => Some(Basis::Static),
            Choice::Stiffened { basis, .. } | Choice::SecondOrder { basis, .. } => Some(basis),
        }
    }
}

impl std::fmt::Display for Choice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        match *self {
            Choice::Rigid => write!(f, "rigid"),
            Choice::Linear { n } => write!(f, "Linear, n = {n}, static basis"),
            Choice::Stiffened { n, basis } => write!(f, "Stiffened, n = {n}, {}", basis_text(basis)),
            Choice::SecondOrder { n, basis } => write!(f, "SecondOrder, n = {n}, {}", basis_text(basis)),
        }
    }
}

/// A basis as the advice prints it.
pub(crate) fn basis_text(basis: Basis) -> String {
    match basis {
        Basis::Rotating { design_eta } => format!("rotating basis at eta_d = {design_eta:.4}"),
        Basis::Enriched => "enriched basis".into(),
        _ => "static basis".into(),
    }
}

/// One candidate the advisor weighed.
#[derive(Debug, Clone, PartialEq)]
pub struct Candidate {
    /// The configuration.
    pub choice: Choice,
    /// Predicted error (the bound the decision uses), relative.
    pub predicted_error: f64,
    /// Signed estimate at the worst point (modal and time errors combined with signs).
    pub predicted_signed: f64,
    /// Modal (spatial / model) part at the worst point.
    pub modal_error: f64,
    /// Integrator part at the worst point.
    pub time_error: f64,
    /// Quasi-static truncation part (tip quantity) at the worst point.
    pub quasi_static_error: f64,
    /// Model-error floor (tip quantity): the quasi-static effect of the
    /// terms the model drops, at the worst spin (`crate::floor`, F1/F2; 0
    /// for frequencies and rigid).
    pub model_floor: f64,
    /// Was the modal part extrapolated past n = 8, and with which order.
    pub extrapolation_order: Option<f64>,
    /// Where the worst error sits.
    pub worst_plane: Option<Plane>,
    /// Spin of the worst error \[rad/s\].
    pub worst_spin: f64,
    /// Predicted cost per step \[ns\].
    pub cost_ns: f64,
    /// Why it is excluded, if it is (divergence, not allowed).
    pub excluded: Option<String>,
}

/// Advice on one mode of the chosen model.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct ModeAdvice {
    /// Bending plane.
    pub plane: Plane,
    /// Mode number (1-based).
    pub index: usize,
    /// The chosen model's discrete frequency at the fastest spin \[rad/s\]
    /// (0 for a mode the model makes divergent).
    pub omega: f64,
    /// The exact frequency of the same mode at that spin \[rad/s\]
    /// (`flexhub-exact`: the uniform beam's, or the section table's), for
    /// comparison: a model's higher modes can lie far above it.
    pub exact_omega: f64,
    /// `omega dt` \[-\].
    pub omega_dt: f64,
    /// Integrator phase error at this mode, relative.
    pub phase_error: f64,
    /// Dynamic or quasi-static.
    pub role: Role,
}

/// The advisor's answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Advice {
    /// The chosen configuration.
    pub choice: Choice,
    /// The request it answers.
    pub request: AdviceRequest,
    /// Predicted error of the chosen model (bound), relative.
    pub predicted_error: f64,
    /// The chosen candidate's full prediction.
    pub candidate: Candidate,
    /// Predicted cost per step \[ns\].
    pub predicted_cost_ns: f64,
    /// The ladder's top rung, the geometrically exact reference beam: its
    /// cost per step \[ns\] ([`crate::cost::REFERENCE_STEP_NS`]). Reported,
    /// never chosen: it is the truth the validation measures against, not
    /// a real-time model.
    pub reference_cost_ns: f64,
    /// Roles of the chosen model's modes at the host's `dt` (both planes of interest).
    pub modes: Vec<ModeAdvice>,
    /// The prediction is an upper estimate (pre-asymptotic extrapolation
    /// or modal and time errors of opposite sign): the chosen model may be
    /// more accurate than needed.
    pub conservative: bool,
    /// One line per decision.
    pub reasons: Vec<String>,
    /// Every candidate weighed (for the report).
    pub candidates: Vec<Candidate>,
    /// The scene's beam (a table's span averages, see [`crate::AdviceScene::beam`]).
    pub beam: SceneBeam,
    /// The scene's section table, if it has one: the chosen model is built on it
    /// ([`Advice::section_builder`], [`Advice::build_beam`]).
    pub section: Option<flexhub_exact::SectionBeam>,
    /// The scene's host stepping.
    pub host: Host,
}

impl Advice {
    /// Modes to integrate in time, per plane: `(plane, mode numbers)`.
    #[must_use]
    pub fn dynamic_modes(&self, plane: Plane) -> Vec<usize> {
        self.modes.iter().filter(|m| m.plane == plane && m.role == Role::Dynamic).map(|m| m.index).collect()
    }
}

impl std::fmt::Display for Advice {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        writeln!(f, "choice: {}", self.choice)?;
        writeln!(
            f,
            "predicted error: {:.3e} (tolerance {:.1e}{})",
            self.predicted_error,
            self.request.tolerance,
            if self.conservative { ", upper estimate" } else { "" }
        )?;
        writeln!(f, "predicted cost: {:.0} ns per step", self.predicted_cost_ns)?;
        writeln!(
            f,
            "reference (geometrically exact, the truth, not for real time): {:.0} ns per step",
            self.reference_cost_ns
        )?;
        if !self.modes.is_empty() {
            writeln!(
                f,
                "modes of the chosen model at the scene's fastest spin: the model's frequency omega, the \
                 exact one beside it, omega dt and the phase error at the host's dt, and the mode's role"
            )?;
        }
        for m in &self.modes {
            writeln!(
                f,
                "mode {:?} {}: omega = {:.4} rad/s (exact {:.4} rad/s, {:+.2} %), omega dt = {:.3}, phase \
                 error {:.2e}: {:?}",
                m.plane,
                m.index,
                m.omega,
                m.exact_omega,
                100.0 * (m.omega / m.exact_omega - 1.0),
                m.omega_dt,
                m.phase_error,
                m.role
            )?;
        }
        for r in &self.reasons {
            writeln!(f, "- {r}")?;
        }
        Ok(())
    }
}
