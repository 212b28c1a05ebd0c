//! The validation set: the advisor on varied scenes, its chosen model
//! *simulated* in the time domain against independent references, and the
//! cheapest adequate configuration found by simulating the candidates.
//!
//! * Frequency scenes ([`frequency`]): the chosen beam (built by
//!   [`Advice::build_beam`], i.e. what a user gets) vibrating freely at the
//!   host `dt`, its frequency read from the simulated motion, against
//!   `flexhub-exact`.
//! * Tip scenes ([`tip`]): the chosen beam stepped at the host `dt`
//!   through a spin-up inside the motion envelope (gravity, tip mass, hub
//!   radius as the scene has them), its tip against a converged run of the
//!   geometrically exact reference beam (`flexhub-reference`) of the same
//!   motion, with the reference's own error estimate.
//! * The cheapest adequate model ([`search`]): every candidate family,
//!   `n` from 1 up, simulated the same way, in increasing cost.
//!
//! Nothing here calls the advisor's predictors: the measured errors and
//! the cheapest model come from simulations only.

pub mod frequency;
mod scenes;
pub mod search;
pub mod tables;
pub mod tip;

pub use frequency::{simulated_frequency, MEASURED_SPINS};

use crate::advice::{Advice, Choice};
use crate::request::{AdviceRequest, Quantity};
use crate::scene::AdviceScene;
use crate::{advise, AdviceError};
use scenes::{label_of, request_of, scene_of, specs, Spec};
use search::cheapest_by_simulation;
use tip::ReferenceTips;

/// One validation scene's outcome.
#[derive(Debug, Clone, PartialEq)]
pub struct ValidationRow {
    /// Short description of the scene.
    pub label: String,
    /// Quantity of interest.
    pub quantity: Quantity,
    /// Tolerance.
    pub tolerance: f64,
    /// Largest in-plane `eta` of the scene.
    pub eta_max: f64,
    /// `alpha = R / l`.
    pub alpha: f64,
    /// `mu = M / (rhoA l)`.
    pub mu: f64,
    /// Gravity \[m/s^2\].
    pub gravity: f64,
    /// Host time step \[s\].
    pub dt: f64,
    /// The advisor's choice.
    pub choice: Choice,
    /// Its description.
    pub choice_text: String,
    /// The advisor's predicted error of its choice (its bound: modal,
    /// time-step and, for tip scenes, the dynamic/quasi-static budget).
    pub predicted_error: f64,
    /// Simulated error of the chosen model against the reference.
    pub measured_error: f64,
    /// `predicted_error / measured_error`.
    pub ratio: f64,
    /// The advisor flagged its prediction as an upper estimate.
    pub conservative: bool,
    /// Error estimate of the reference itself (tip: Richardson in elements
    /// and step; frequency: the exact solver's 1e-10).
    pub reference_error: f64,
    /// Tip scenes: largest reference tip deflection over the length (NaN for frequency scenes).
    pub peak_tip_over_l: f64,
    /// Chosen model's predicted cost \[ns/step\].
    pub chosen_cost_ns: f64,
    /// Cheapest configuration that met the tolerance in simulation.
    pub cheapest: Choice,
    /// Its cost \[ns/step\] (NaN if nothing met the tolerance).
    pub cheapest_cost_ns: f64,
    /// Its simulated error.
    pub cheapest_error: f64,
    /// Candidates the search simulated.
    pub simulated_candidates: usize,
    /// The advice itself.
    pub advice: Advice,
}

/// Accuracy of the exact frequencies (flexhub-exact README): the
/// frequency scenes' reference error.
pub const EXACT_ACCURACY: f64 = 1e-10;

/// Largest factor between predicted and measured error (either way) for
/// the verdict "agree".
pub const AGREEMENT_FACTOR: f64 = 2.0;

impl ValidationRow {
    /// Header of the Markdown table [`ValidationRow::markdown_row`] fills.
    pub const MARKDOWN_HEADER: &'static str =
        "| scene | choice | predicted | measured | ratio | conservative | reference error | cost ns | cheapest | cost ns |\n\
         |---|---|---|---|---|---|---|---|---|---|";

    /// The row in the Markdown table of [`ValidationRow::MARKDOWN_HEADER`]
    /// (as the `validation_table` example prints it).
    #[must_use]
    pub fn markdown_row(&self) -> String {
        format!(
            "| {} | {} | {:.2e} | {:.2e} | {:.2} | {} | {:.1e} | {:.0} | {} | {:.0} |",
            self.label,
            self.choice_text,
            self.predicted_error,
            self.measured_error,
            self.ratio,
            self.conservative,
            self.reference_error,
            self.chosen_cost_ns,
            self.cheapest,
            self.cheapest_cost_ns
        )
    }

    /// How far the prediction is off, either way: `max(ratio, 1 / ratio)` (>= 1).
    #[must_use]
    pub fn ratio_factor(&self) -> f64 {
        self.ratio.max(1.0 / self.ratio)
    }

    /// Verdict "choice adequate": the simulated error of the chosen model
    /// is within the tolerance, after the reference's own error estimate:
    /// `measured + reference_error <= tolerance`.
    #[must_use]
    pub fn adequate(&self) -> bool {
        self.measured_error + self.reference_error <= self.tolerance
    }

    /// Verdict "agree": predicted and measured error within
    /// [`AGREEMENT_FACTOR`] of each other, either way.
    #[must_use]
    pub fn agrees(&self) -> bool {
        self.ratio_factor() <= AGREEMENT_FACTOR
    }

    /// Verdict "cheapest": the chosen cost is at most the cheapest
    /// simulated-adequate cost (to round-off).
    #[must_use]
    pub fn cheapest_chosen(&self) -> bool {
        self.chosen_cost_ns <= self.cheapest_cost_ns * (1.0 + 1e-12)
    }
}

fn row(s: &Spec) -> Result<ValidationRow, AdviceError> {
    let mut row = evaluate(label_of(s), &scene_of(s), &request_of(s))?;
    // The spec's own values (the report prints them as written).
    (row.tolerance, row.eta_max, row.alpha, row.mu, row.gravity, row.dt) =
        (s.tol, s.eta_max, s.alpha, s.mu, s.gravity, s.dt);
    Ok(row)
}

/// Advises on `scene`, simulates the choice against its reference and
/// searches the cheapest adequate configuration by simulation.
pub(crate) fn evaluate(
    label: String,
    scene: &AdviceScene,
    request: &AdviceRequest,
) -> Result<ValidationRow, AdviceError> {
    let req = *request;
    let advice = advise(scene, &req)?;
    let l = scene.beam.length;
    let mut beam = advice.build_beam()?;
    let (reference, measured, reference_error, peak) = match req.quantity {
        Quantity::Frequency => {
            let measured = match beam.as_mut() {
                None => 1.0,
                Some(b) => frequency::frequency_error(b, scene, &req)?,
            };
            (None, measured, EXACT_ACCURACY, f64::NAN)
        }
        Quantity::TipDeflection => {
            let r = ReferenceTips::new(scene, &req)?;
            let measured = beam.as_mut().map_or_else(|| r.rigid_error(&req, l), |b| r.beam_error(b, &req, l));
            let peak = r.tips.iter().map(|t| t[0].abs().max(t[1].abs())).fold(0.0, f64::max) / l;
            let e = r.error;
            (Some(r), measured, e, peak)
        }
    };
    // The chosen model bounds the search when it met the tolerance.
    let bound = if measured <= req.tolerance { advice.predicted_cost_ns } else { f64::INFINITY };
    let found = cheapest_by_simulation(scene, &req, reference.as_ref(), bound)?;
    let (cheapest, cheapest_cost_ns, cheapest_error, simulated) = match found {
        Some(c) => (c.choice, c.cost_ns, c.error, c.simulated),
        None if measured <= req.tolerance => (advice.choice, advice.predicted_cost_ns, measured, 0),
        None => (advice.choice, f64::NAN, f64::NAN, 0),
    };
    Ok(ValidationRow {
        label,
        quantity: req.quantity,
        tolerance: req.tolerance,
        eta_max: scene.motion.max_spin_rate * scene.time_scale(flexhub_beam::Plane::InPlane),
        alpha: scene.alpha(),
        mu: scene.mu(),
        gravity: scene.motion.gravity,
        dt: scene.host.dt,
        choice: advice.choice,
        choice_text: advice.choice.to_string(),
        predicted_error: advice.predicted_error,
        measured_error: measured,
        ratio: advice.predicted_error / measured,
        conservative: advice.conservative,
        reference_error,
        peak_tip_over_l: peak,
        chosen_cost_ns: advice.predicted_cost_ns,
        cheapest,
        cheapest_cost_ns,
        cheapest_error,
        simulated_candidates: simulated,
        advice,
    })
}

/// Which validation scenes to run.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum ValidationScope {
    /// The quick subset (both quantities): the quick report and `cargo test`.
    Quick,
    /// Every scene: the full report.
    Full,
}

/// The validation scenes of `scope`: label, scene and request (nothing is run).
#[must_use]
pub fn validation_scenes(scope: ValidationScope) -> Vec<(String, crate::AdviceScene, crate::AdviceRequest)> {
    selected(scope).iter().map(|s| (label_of(s), scene_of(s), request_of(s))).collect()
}

fn selected(scope: ValidationScope) -> Vec<Spec> {
    specs().into_iter().filter(|s| scope == ValidationScope::Full || s.quick).collect()
}

/// Runs the advisor on the validation scenes of `scope` (the full set:
/// spin rates across `eta` 0..100, hub radii, tip masses, gravity, game
/// and report steps including 1/60 s and 1/240 s, both integrators,
/// tolerances 1e-1..1e-5, both quantities), simulates each choice against
/// its reference and searches the cheapest adequate configuration by
/// simulation. Uses two threads. Rows come back in scene order.
///
/// # Errors
/// The first scene the advisor, a simulation or a reference fails on.
pub fn validation_set(scope: ValidationScope) -> Result<Vec<ValidationRow>, AdviceError> {
    in_parallel(&selected(scope), row).into_iter().collect()
}

/// `f` of every item on two threads, in item order.
pub(crate) fn in_parallel<T: Sync, R: Send>(items: &[T], f: impl Fn(&T) -> R + Sync) -> Vec<R> {
    let threads = 2;
    let mut slots: Vec<Option<R>> = (0..items.len()).map(|_| None).collect();
    std::thread::scope(|s| {
        let chunks: Vec<_> = (0..threads)
            .map(|t| {
                let f = &f;
                s.spawn(move || {
                    (t..items.len()).step_by(threads).map(|i| (i, f(&items[i]))).collect::<Vec<_>>()
                })
            })
            .collect();
        for c in chunks {
            for (i, r) in c.join().expect("validation worker panicked") {
                slots[i] = Some(r);
            }
        }
    });
    slots.into_iter().map(|r| r.expect("every scene ran")).collect()
}
