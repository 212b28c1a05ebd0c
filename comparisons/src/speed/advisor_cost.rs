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
use crate::common::{time_steps, Timing};
use crate::families::{kane_scene, Family, ModalBeam, SpinCase};
use crate::output::Report;
use crate::ReportError;
use flexhub_advisor::cost::StepCost;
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
/// cost is within this factor of the measured median: the advisor ranks
/// models whose costs differ by at least 2x (n doubles), so a factor
/// below sqrt(2) cannot reorder two of them.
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

/// Times the Stiffened and Linear beams at each of [`MODES`], writes the
/// CSV and returns the paragraph for the section's README.
///
/// # Errors
/// The CSV could not be written.
pub(super) fn write(report: &Report, sp: &Speed) -> Result<String, ReportError> {
    let (min_seconds, reps) = (sp.min_seconds, sp.reps);
    let advisor = StepCost::default();
    let case = SpinCase::nondimensional(&kane_scene()?, Plane::InPlane, ETA, 0.0, 0.0);
    let mut measured: Vec<(Model, usize, Option<Timing>)> = Vec::new();
    for model in [Model::Stiffened, Model::Linear] {
        for n in MODES {
            let beam = ModalBeam::new(model, n).dt(DT);
            let t = beam.stepper(&case).and_then(|mut step| time_steps(&mut *step, 100, min_seconds, reps));
            measured.push((model, n, t.ok().map(|(t, _)| t)));
        }
    }
    let table = |which: Model| -> Vec<(usize, f64)> {
        measured.iter().filter(|m| m.0 == which).filter_map(|&(_, n, t)| Some((n, 1e9 * t?.median))).collect()
    };
    let (stiffened, linear) = (table(Model::Stiffened), table(Model::Linear));
    let refit = (stiffened.len() >= 3 && linear.len() >= 3).then(|| StepCost::fit(&stiffened, &linear));
    let predict = |c: &StepCost, model: Model, n: usize| match model {
        Model::Linear => c.linear_ns(n),
        _ => c.stiffened_ns(n),
    };
    let rows: Vec<CostRow> = measured
        .iter()
        .map(|&(model, n, t)| {
            let t = t.unwrap_or(Timing::NONE);
            let a = predict(&advisor, model, n);
            CostRow {
                model: if model == Model::Linear { "linear" } else { "stiffened" },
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
    let worst = rows
        .iter()
        .map(|r| r.advisor_over_measured.0.max(1.0 / r.advisor_over_measured.0))
        .fold(f64::NAN, |a: f64, b| if b.is_nan() || a > b { a } else { b });
    let agrees = rows.iter().all(|r| {
        let x = r.advisor_over_measured.0;
        x.is_finite() && (1.0 / COST_AGREEMENT..=COST_AGREEMENT).contains(&x)
    });
    let mut md = String::from("**The advisor's cost model against this run** (`timing_advisor_cost.csv`): ");
    let _ = write!(
        md,
        "the standalone beam's step (the Kane beam at eta = {ETA}, static basis, implicit midpoint, dt = {DT} s), timed \
         as above, at n = {MODES:?}, \
         Stiffened and Linear, beside `flexhub_advisor::cost::StepCost`'s prediction (fitted to such a run). The \
         worst predicted/measured ratio either way is {worst:.2}: the model **{}** with this run (criterion: every \
         ratio within {COST_AGREEMENT:.3}x, below which two models whose costs differ by a doubling of n cannot \
         swap). `refit_ns` is the same model fitted to this run's timings.\n\n",
        if agrees { "agrees" } else { "does not agree" }
    );
    Ok(md)
}
