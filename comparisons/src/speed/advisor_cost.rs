//! The advisor's step-cost model against this run's timings: the
//! standalone modal beam's step, timed by the same code as the rest of
//! section 4 ([`time_steps`], thread CPU time), beside
//! [`flexhub_advisor::cost::StepCost`]'s prediction; `timing_advisor_cost.csv`.
//!
//! The advisor's table (`MEASURED_STEP_NS`) is copied from this
//! measurement; the verdict says whether this run still agrees with it
//! within [`COST_AGREEMENT`].

use super::measure::Speed;
use crate::cells::Num;
use crate::common::{time_interleaved, Timing};
use crate::families::{kane_scene, Family, FamilyResult, ModalBeam, SpinCase, Stepper};
use crate::output::Report;
use crate::ReportError;
use flexhub_advisor::cost::{StepCost, StepCosts};
use flexhub_beam::{Model, Plane};
use serde::Serialize;
use std::fmt::Write as _;

/// Modes per plane timed (the advisor's table's).
const MODES: [usize; 5] = [1, 2, 4, 8, 16];

/// Step of the timed beam \[s\] (the cost of one implicit step does not
/// depend on it).
const DT: f64 = 1e-3;

/// Spin of the timed beam, as `eta`: below the Linear model's in-plane
/// onset (3.516), so both models step; the cost does not depend on it.
const ETA: f64 = 1.0;

/// The advisor's cost model agrees with a run when every predicted step
/// cost, divided by the run's median predicted/measured ratio (the
/// machine's speed that day), is within this factor of the measured
/// median: the advisor ranks models whose costs differ by at least 2x (n
/// doubles), so a factor below sqrt(2) cannot reorder two of them.
pub const COST_AGREEMENT: f64 = std::f64::consts::SQRT_2;

/// One timed model and mode count.
#[derive(Serialize)]
struct CostRow {
    model: &'static str,
    n: usize,
    measured_ns_median: Num,
    measured_ns_min: Num,
    measured_ns_max: Num,
    spread: Num,
    advisor_ns: Num,
    advisor_over_measured: Num,
    refit_ns: Num,
}

/// Times the Stiffened, Linear and SecondOrder beams at each of [`MODES`], writes the
/// CSV and returns the paragraph for the section's README.
///
/// # Errors
/// The CSV could not be written.
pub(super) fn write(report: &Report, sp: &Speed) -> Result<String, ReportError> {
    let (min_seconds, reps) = (sp.min_seconds, sp.reps);
    let advisor = StepCosts::default();
    let case = SpinCase::nondimensional(&kane_scene()?, Plane::InPlane, ETA, 0.0, 0.0);
    let settings: Vec<(Model, usize)> = [Model::Stiffened, Model::Linear, Model::SecondOrder]
        .into_iter()
        .flat_map(|m| MODES.map(|n| (m, n)))
        .collect();
    let beams: Vec<ModalBeam> = settings.iter().map(|&(m, n)| ModalBeam::new(m, n).dt(DT)).collect();
    let built: Vec<FamilyResult<Stepper<'_>>> = beams.iter().map(|b| b.stepper(&case)).collect();
    let mut steppers: Vec<Stepper<'_>> = Vec::new();
    let mut index: Vec<Option<usize>> = Vec::new();
    for s in built {
        index.push(s.ok().map(|s| {
            steppers.push(s);
            steppers.len() - 1
        }));
    }
    let timings = time_interleaved(&mut steppers, min_seconds, reps);
    let measured: Vec<(Model, usize, Option<Timing>)> = settings
        .iter()
        .zip(&index)
        .map(|(&(m, n), i)| (m, n, i.and_then(|i| timings[i].as_ref().ok().copied())))
        .collect();
    let table = |which: Model| -> Vec<(usize, f64)> {
        measured.iter().filter(|m| m.0 == which).filter_map(|&(_, n, t)| Some((n, 1e9 * t?.median))).collect()
    };
    let stiffened = table(Model::Stiffened);
    let second = table(Model::SecondOrder);
    let refit = (stiffened.len() >= 3 && second.len() >= 3)
        .then(|| StepCosts { stiffened: StepCost::fit(&stiffened), second_order: StepCost::fit(&second) });
    let predict = |c: &StepCosts, model: Model, n: usize| c.ns(model, n);
    let rows: Vec<CostRow> = measured
        .iter()
        .map(|&(model, n, t)| {
            let t = t.unwrap_or(Timing::NONE);
            let a = predict(&advisor, model, n);
            CostRow {
                model: match model {
                    Model::Linear => "linear",
                    Model::SecondOrder => "second-order",
                    _ => "stiffened",
                },
                n,
                measured_ns_median: Num(1e9 * t.median),
                measured_ns_min: Num(1e9 * t.min),
                measured_ns_max: Num(1e9 * t.max),
                spread: Num(t.spread()),
                advisor_ns: Num(a),
                advisor_over_measured: Num(a / (1e9 * t.median)),
                refit_ns: Num(refit.map_or(f64::NAN, |c| predict(&c, model, n))),
            }
        })
        .collect();
    report.rows("timing_advisor_cost.csv", &rows)?;
    // The machine's speed today scales every cost alike; the advisor
    // ranks by ratios, so the criterion is on the ratios after dividing
    // out the run's median scale.
    let mut ratios: Vec<f64> =
        rows.iter().map(|r| r.advisor_over_measured.0).filter(|x| x.is_finite() && *x > 0.0).collect();
    ratios.sort_by(f64::total_cmp);
    let scale = ratios.get(ratios.len() / 2).copied().unwrap_or(f64::NAN);
    let worst = ratios.iter().map(|x| (x / scale).max(scale / x)).fold(0.0, f64::max);
    let agrees = ratios.len() == rows.len() && worst <= COST_AGREEMENT;
    let mut md = String::from("**The advisor's cost model against this run** (`timing_advisor_cost.csv`): ");
    let _ = write!(
        md,
        "the standalone beam's step (the Kane beam at eta = {ETA}, static basis, implicit midpoint, dt = {DT} s), \
         Stiffened, Linear and SecondOrder at n = {MODES:?}, timed in {} interleaved rounds (so that a change of the machine's \
         load falls on all fifteen alike), beside `flexhub_advisor::cost::StepCosts`' prediction (fitted to such a \
         run). Predicted/measured is {scale:.2} at the median (this machine today against the table's run) and \
         within {worst:.2}x of that everywhere: the model's relative costs **{}** with this run (criterion: \
         within {COST_AGREEMENT:.3}x, below which two models whose costs differ by a doubling of n cannot swap; the \
         advisor ranks by these ratios). `refit_ns` is the same model fitted to this run's Stiffened and SecondOrder timings.\n\n",
        reps,
        if agrees { "agree" } else { "do not agree" }
    );
    Ok(md)
}
