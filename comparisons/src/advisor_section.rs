//! The advisor's validation: predicted vs measured error over the
//! advisor's validation scenes, and the chosen cost vs the cheapest
//! configuration that actually met the tolerance (brute force).

use crate::cells::Num;
use crate::output::Report;
use crate::plot::{Axes, Scale, Series};
use crate::ReportError;
use flexhub_advisor::ValidationRow;
use serde::Serialize;
use std::fmt::Write as _;

/// One validation scene (`advisor_validation.csv`).
#[derive(Serialize)]
struct AdvisorRow {
    scene: String,
    quantity: String,
    tolerance: Num,
    eta_max: Num,
    alpha: Num,
    mu: Num,
    dt: Num,
    choice: String,
    predicted_error: Num,
    measured_error: Num,
    predicted_over_measured: Num,
    conservative: bool,
    chosen_cost_ns: Num,
    cheapest_cost_ns: Num,
}

impl AdvisorRow {
    fn of(r: &ValidationRow) -> Self {
        Self {
            scene: r.label.clone(),
            quantity: format!("{:?}", r.quantity),
            tolerance: Num(r.tolerance),
            eta_max: Num(r.eta_max),
            alpha: Num(r.alpha),
            mu: Num(r.mu),
            dt: Num(r.dt),
            choice: r.choice_text.clone(),
            predicted_error: Num(r.predicted_error),
            measured_error: Num(r.measured_error),
            predicted_over_measured: Num(r.predicted_error / r.measured_error),
            conservative: r.conservative,
            chosen_cost_ns: Num(r.chosen_cost_ns),
            cheapest_cost_ns: Num(r.cheapest_cost_ns),
        }
    }
}

pub fn write(report: &mut Report) -> Result<(), ReportError> {
    let rows = flexhub_advisor::validation_set()?;
    let csv: Vec<AdvisorRow> = rows.iter().map(AdvisorRow::of).collect();
    let worst = csv.iter().map(|r| r.predicted_over_measured.0).fold(1.0_f64, |w, q| w.max(q.max(1.0 / q)));
    let within = rows.iter().filter(|r| r.measured_error <= r.tolerance).count();
    let cheapest = rows.iter().filter(|r| r.chosen_cost_ns <= r.cheapest_cost_ns * (1.0 + 1e-12)).count();
    report.rows("advisor_validation.csv", &csv)?;
    let points: Vec<(f64, f64)> = rows.iter().map(|r| (r.measured_error, r.predicted_error)).collect();
    let lo = points.iter().map(|p| p.0.min(p.1)).fold(f64::INFINITY, f64::min);
    let hi = points.iter().map(|p| p.0.max(p.1)).fold(0.0_f64, f64::max);
    let series = vec![
        Series { label: "scenes (measured, predicted)".into(), points: points.clone(), scatter: true },
        Series { label: "predicted = measured".into(), points: vec![(lo, lo), (hi, hi)], scatter: false },
        Series {
            label: "factor 2 above".into(),
            points: vec![(lo, 2.0 * lo), (hi, 2.0 * hi)],
            scatter: false,
        },
        Series {
            label: "factor 2 below".into(),
            points: vec![(lo, 0.5 * lo), (hi, 0.5 * hi)],
            scatter: false,
        },
    ];
    let axes = Axes { x: ("measured error", Scale::Log), y: ("predicted error", Scale::Log) };
    axes.draw(&report.path("advisor_validation.svg"), "Advisor: predicted vs measured error", &series)?;
    let mut md = String::new();
    md.push_str("## Advisor validation\n\n");
    let _ = writeln!(
        md,
        "`flexhub advise SCENE.toml [--tolerance REL] [--quantity freq|tip]` picks the cheapest model meeting a \
         tolerance (crate `flexhub-advisor`). Over its {} validation scenes (eta 0-100, tip masses, hub radii, \
         game and report steps, tolerances 1e-1..1e-5): the chosen model met the tolerance in {within} of {}, \
         the worst predicted/measured ratio (either way) is {worst:.2}, and the chosen cost equals the cheapest \
         configuration that actually met the tolerance (brute force over models, bases, n <= 16) in {cheapest} \
         of {} (`advisor_validation.csv`; the others are flagged conservative n > 8 extrapolations). Measured \
         error: the chosen beam's frequency error against flexhub-exact from a simulated free vibration with \
         its own integrator; for tip scenes only the quasi-static part is measured.\n",
        rows.len(),
        rows.len(),
        rows.len()
    );
    md.push_str("![Advisor: predicted vs measured error](advisor_validation.svg)\n\n");
    report.md(&md);
    Ok(())
}
