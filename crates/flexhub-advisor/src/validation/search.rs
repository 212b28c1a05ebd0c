//! The cheapest adequate model, found by simulating the candidates: every
//! family the advisor weighs (Linear on the static basis unless it diverges
//! in-plane inside the range, Stiffened on the static basis, on each
//! rotating design point and on the enriched basis, SecondOrder on the
//! static and the enriched basis for midpoint hosts), `n = 1, 2, ...` (each built as
//! [`crate::Advice::build_beam`] builds the chosen one), each measured exactly as the chosen model is
//! (simulated free vibration for frequency scenes, the time-domain tip
//! against the reference for tip scenes), at the costs of the same
//! [`StepCosts`] tables. Frequency scenes skip SecondOrder: linearised
//! about the straight beam it *is* Stiffened (beam crate, tested there)
//! at a higher cost per step, so it is never the cheapest adequate for a
//! small-vibration frequency (and a free vibration large enough to show
//! its nonlinearity would not measure the linear frequency the scene asks
//! for). Candidates are simulated in increasing cost (ties in
//! family order), so the first that meets the tolerance is the cheapest,
//! and in each family that is the first `n` that meets it. Candidates
//! costing more than `bound` (the chosen model's cost when it met the
//! tolerance) are not simulated: the chosen model is then the cheapest.

use super::frequency::frequency_error;
use super::tip::ReferenceTips;
use crate::advice::Choice;
use crate::build::beam_for;
use crate::candidates::Family;
use crate::cost::StepCosts;
use crate::predict::{exact_omegas, MAX_MODES};
use crate::request::{AdviceRequest, Quantity};
use crate::scene::AdviceScene;
use crate::AdviceError;
use flexhub_beam::{FlexBeam, Model, Plane};

/// The search's answer.
#[derive(Debug, Clone, PartialEq)]
pub struct Cheapest {
    /// The cheapest configuration that met the tolerance in simulation.
    pub choice: Choice,
    /// Its cost \[ns/step\].
    pub cost_ns: f64,
    /// Its simulated error.
    pub error: f64,
    /// Candidates simulated.
    pub simulated: usize,
}

/// The families the advisor weighs in `scene` for `req` (its own rule:
/// Linear unless it diverges in-plane inside the range).
fn families(scene: &AdviceScene, req: &AdviceRequest) -> Result<Vec<Family>, AdviceError> {
    let onset = exact_omegas(scene, Plane::InPlane, 0.0, 1)?[0];
    let diverges = req.planes.planes().contains(&Plane::InPlane) && scene.motion.max_spin_rate >= onset;
    Ok(crate::advise::families(scene, req.allowed, diverges)
        .into_iter()
        .filter(|f| req.quantity == Quantity::TipDeflection || f.model != Model::SecondOrder)
        .collect())
}

/// The cheapest configuration whose simulated error meets the tolerance
/// (`None` if none does within `bound`); `reference` is the tip scene's
/// reference run (required for [`Quantity::TipDeflection`]).
///
/// # Errors
/// Basis construction and exact-solver errors.
pub fn cheapest_by_simulation(
    scene: &AdviceScene,
    req: &AdviceRequest,
    reference: Option<&ReferenceTips>,
    bound: f64,
) -> Result<Option<Cheapest>, AdviceError> {
    let l = scene.beam.length;
    let error_of = |beam: &mut FlexBeam| -> Result<f64, AdviceError> {
        match (req.quantity, reference) {
            (Quantity::Frequency, _) => frequency_error(beam, scene, req),
            (Quantity::TipDeflection, Some(r)) => Ok(r.beam_error(beam, req, l)),
            (Quantity::TipDeflection, None) => Ok(f64::INFINITY),
        }
    };
    if req.allowed.rigid && req.quantity == Quantity::TipDeflection {
        if let Some(r) = reference {
            let error = r.rigid_error(req, l);
            if error <= req.tolerance {
                return Ok(Some(Cheapest { choice: Choice::Rigid, cost_ns: 0.0, error, simulated: 1 }));
            }
        }
    }
    let cost = StepCosts::default();
    let families = families(scene, req)?;
    // (cost, family index, n), in increasing cost, ties in family order.
    let mut queue: Vec<(f64, usize, usize)> = Vec::new();
    for (f, family) in families.iter().enumerate() {
        for n in 1..=MAX_MODES {
            let ns = cost.ns(family.model, n);
            if ns <= bound {
                queue.push((ns, f, n));
            }
        }
    }
    queue.sort_by(|a, b| a.0.total_cmp(&b.0).then(a.1.cmp(&b.1)));
    let mut simulated = 0;
    for (ns, f, n) in queue {
        let choice = families[f].choice(n);
        // Built as the advisor's choice would be (`Advice::build_beam`): what a user gets.
        let Some(mut beam) = beam_for(&choice, scene)? else { continue };
        simulated += 1;
        let error = error_of(&mut beam)?;
        if error <= req.tolerance {
            return Ok(Some(Cheapest { choice, cost_ns: ns, error, simulated }));
        }
    }
    Ok(None)
}
