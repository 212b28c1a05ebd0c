//! The advisor's validation: predicted vs measured error over the
//! advisor's validation scenes, and the chosen cost vs the cheapest
//! configuration that actually met the tolerance (brute force).

use crate::output::{num, Report};
use crate::plot::{lines, Scale, Series};
use crate::ReportError;
use std::fmt::Write as _;

pub fn write(report: &mut Report) -> Result<(), ReportError> {
    let rows = flexhub_advisor::validation_set()
        .map_err(|e| ReportError::Model { what: "advisor validation".into(), reason: e.to_string() })?;
    let mut csv = Vec::new();
    let mut worst: f64 = 1.0;
    let mut within = 0;
    let mut cheapest = 0;
    for r in &rows {
        let ratio = r.predicted_error / r.measured_error;
        worst = worst.max(ratio.max(1.0 / ratio));
        if r.measured_error <= r.tolerance {
            within += 1;
        }
        if r.chosen_cost_ns <= r.cheapest_cost_ns * (1.0 + 1e-12) {
            cheapest += 1;
        }
        csv.push(vec![
            r.label.clone(),
            format!("{:?}", r.quantity),
            num(r.tolerance),
            num(r.eta_max),
            num(r.alpha),
            num(r.mu),
            num(r.dt),
            r.choice_text.clone(),
            num(r.predicted_error),
            num(r.measured_error),
            num(ratio),
            r.conservative.to_string(),
            num(r.chosen_cost_ns),
            num(r.cheapest_cost_ns),
        ]);
    }
    report.csv(
        "advisor_validation.csv",
        &[
            "scene",
            "quantity",
            "tolerance",
            "eta_max",
            "alpha",
            "mu",
            "dt",
            "choice",
            "predicted_error",
            "measured_error",
            "predicted_over_measured",
            "conservative",
            "chosen_cost_ns",
            "cheapest_cost_ns",
        ],
        &csv,
    )?;
    let points: Vec<(f64, f64)> = rows.iter().map(|r| (r.measured_error, r.predicted_error)).collect();
    let lo = points.iter().map(|p| p.0.min(p.1)).fold(f64::INFINITY, f64::min);
    let hi = points.iter().map(|p| p.0.max(p.1)).fold(0.0_f64, f64::max);
    let series = vec![
        Series { label: "scenes (measured, predicted)".into(), points: points.clone() },
        Series { label: "predicted = measured".into(), points: vec![(lo, lo), (hi, hi)] },
        Series { label: "factor 2 above".into(), points: vec![(lo, 2.0 * lo), (hi, 2.0 * hi)] },
        Series { label: "factor 2 below".into(), points: vec![(lo, 0.5 * lo), (hi, 0.5 * hi)] },
    ];
    // Scatter: the first series is drawn as a sorted line with markers.
    let mut sorted = series;
    sorted[0].points.sort_by(|a, b| a.0.total_cmp(&b.0));
    lines(
        &report.path("advisor_validation.svg"),
        "Advisor: predicted vs measured error",
        ("measured error", Scale::Log),
        ("predicted error", Scale::Log),
        &sorted,
    )?;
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
