//! The advisor's validation: predicted vs simulated error over the
//! advisor's validation scenes (the quick subset in `--quick`), and the
//! chosen cost vs the cheapest configuration that met the tolerance in
//! simulation.

use crate::cells::{Num, Value};
use crate::output::Report;
use crate::plot::{Axes, Scale, Series};
use crate::ReportError;
use flexhub_advisor::validation::tip::{REFERENCE_ELEMENTS, REFERENCE_SHARE, REFERENCE_STEP};
use flexhub_advisor::validation::{AGREEMENT_FACTOR, MEASURED_SPINS};
use flexhub_advisor::{Choice, Quantity, ValidationRow, ValidationScope};
use serde::Serialize;
use std::fmt::Write as _;

/// A verdict word.
fn word(yes: bool) -> &'static str {
    if yes {
        "yes"
    } else {
        "no"
    }
}

/// One validation scene (`advisor_validation.csv`).
#[derive(Serialize)]
struct AdvisorRow {
    scene: String,
    quantity: String,
    tolerance: Num,
    eta_max: Num,
    alpha: Num,
    mu: Num,
    gravity: Num,
    dt: Num,
    choice: String,
    predicted_error: Num,
    measured_error: Num,
    predicted_over_measured: Num,
    conservative: bool,
    reference_error: Num,
    peak_tip_over_l: Value,
    adequate: &'static str,
    agree: &'static str,
    cheapest: &'static str,
    chosen_cost_ns: Num,
    cheapest_choice: String,
    cheapest_cost_ns: Value,
    cheapest_error: Value,
}

impl AdvisorRow {
    fn of(r: &ValidationRow) -> Self {
        let finite = |x: f64| Value::or_na(x.is_finite().then_some(x));
        Self {
            scene: r.label.clone(),
            quantity: format!("{:?}", r.quantity),
            tolerance: Num(r.tolerance),
            eta_max: Num(r.eta_max),
            alpha: Num(r.alpha),
            mu: Num(r.mu),
            gravity: Num(r.gravity),
            dt: Num(r.dt),
            choice: r.choice_text.clone(),
            predicted_error: Num(r.predicted_error),
            measured_error: Num(r.measured_error),
            predicted_over_measured: Num(r.ratio),
            conservative: r.conservative,
            reference_error: Num(r.reference_error),
            peak_tip_over_l: finite(r.peak_tip_over_l),
            adequate: word(r.adequate()),
            agree: word(r.agrees()),
            cheapest: word(r.cheapest_chosen()),
            chosen_cost_ns: Num(r.chosen_cost_ns),
            cheapest_choice: r.cheapest.to_string(),
            cheapest_cost_ns: finite(r.cheapest_cost_ns),
            cheapest_error: finite(r.cheapest_error),
        }
    }
}

/// Labels of the rows failing `test`, or "none".
fn listed(rows: &[ValidationRow], test: impl Fn(&ValidationRow) -> bool) -> String {
    let v: Vec<String> = rows.iter().filter(|r| test(r)).map(|r| format!("`{}`", r.label)).collect();
    if v.is_empty() {
        "none".into()
    } else {
        v.join(", ")
    }
}

/// What the scenes span, from the rows: eta, steps, tolerances, and how
/// many have gravity, a tip mass, a hub radius, 1/60 s, 1/240 s, generalized-alpha.
fn coverage(rows: &[ValidationRow]) -> String {
    let range = |f: fn(&ValidationRow) -> f64| {
        let lo = rows.iter().map(f).fold(f64::INFINITY, f64::min);
        let hi = rows.iter().map(f).fold(0.0_f64, f64::max);
        (lo, hi)
    };
    let count = |f: &dyn Fn(&ValidationRow) -> bool| rows.iter().filter(|r| f(r)).count();
    let (e0, e1) = range(|r| r.eta_max);
    let (d0, d1) = range(|r| r.dt);
    let (t0, t1) = range(|r| r.tolerance);
    format!(
        "largest eta {e0}..{e1}, host steps {d0:.1e}..{d1:.1e} s, tolerances {t0:.0e}..{t1:.0e}; {} with gravity, \
         {} with a tip mass, {} with a hub radius, {} at 1/60 s, {} at 1/240 s, {} with generalized-alpha",
        count(&|r| r.gravity > 0.0),
        count(&|r| r.mu > 0.0),
        count(&|r| r.alpha > 0.0),
        count(&|r| r.dt == 1.0 / 60.0),
        count(&|r| r.dt == 1.0 / 240.0),
        count(&|r| matches!(r.advice.host.integrator, flexhub_beam::Integrator::GeneralizedAlpha { .. })),
    )
}

fn plot(report: &Report, rows: &[ValidationRow]) -> Result<(), ReportError> {
    let points = |q: Quantity| -> Vec<(f64, f64)> {
        rows.iter().filter(|r| r.quantity == q).map(|r| (r.measured_error, r.predicted_error)).collect()
    };
    let all: Vec<(f64, f64)> = rows.iter().map(|r| (r.measured_error, r.predicted_error)).collect();
    let lo = all.iter().map(|p| p.0.min(p.1)).fold(f64::INFINITY, f64::min);
    let hi = all.iter().map(|p| p.0.max(p.1)).fold(0.0_f64, f64::max);
    let f = AGREEMENT_FACTOR;
    let series = vec![
        Series { label: "frequency scenes".into(), points: points(Quantity::Frequency), scatter: true },
        Series { label: "tip scenes".into(), points: points(Quantity::TipDeflection), scatter: true },
        Series { label: "predicted = measured".into(), points: vec![(lo, lo), (hi, hi)], scatter: false },
        Series {
            label: format!("factor {f} above"),
            points: vec![(lo, f * lo), (hi, f * hi)],
            scatter: false,
        },
        Series {
            label: format!("factor {f} below"),
            points: vec![(lo, lo / f), (hi, hi / f)],
            scatter: false,
        },
    ];
    let axes = Axes { x: ("simulated error", Scale::Log), y: ("predicted error", Scale::Log) };
    axes.draw(&report.path("advisor_validation.svg"), "Advisor: predicted vs simulated error", &series)
}

pub fn write(report: &mut Report) -> Result<(), ReportError> {
    let scope = if report.quick { ValidationScope::Quick } else { ValidationScope::Full };
    let rows = flexhub_advisor::validation_set(scope)?;
    let csv: Vec<AdvisorRow> = rows.iter().map(AdvisorRow::of).collect();
    report.rows("advisor_validation.csv", &csv)?;
    plot(report, &rows)?;
    let count = |f: fn(&ValidationRow) -> bool| rows.iter().filter(|r| f(r)).count();
    let of = |q: Quantity| rows.iter().filter(|r| r.quantity == q).count();
    let (n, n_freq, n_tip) = (rows.len(), of(Quantity::Frequency), of(Quantity::TipDeflection));
    let worst = rows.iter().map(ValidationRow::ratio_factor).fold(1.0_f64, f64::max);
    let ref_share = rows.iter().map(|r| r.reference_error / r.tolerance).fold(0.0_f64, f64::max);
    let peak = rows.iter().map(|r| r.peak_tip_over_l).filter(|p| p.is_finite()).fold(0.0_f64, f64::max);
    let tips = || rows.iter().filter(|r| r.quantity == Quantity::TipDeflection);
    let ref_within = tips().filter(|r| r.reference_error <= REFERENCE_SHARE * r.tolerance).count();
    // The share of the terms the chosen model drops: (delta/l)^3 of the
    // length for the first-order models, (delta/l)^5 for SecondOrder.
    let order = |r: &ValidationRow| if matches!(r.choice, Choice::SecondOrder { .. }) { 5 } else { 3 };
    let small = tips().filter(|r| r.peak_tip_over_l.powi(order(r)) <= 0.1 * r.tolerance).count();
    let second = tips().filter(|r| order(r) == 5).count();
    let mut md = String::new();
    md.push_str("## Advisor validation\n\n");
    let _ = writeln!(
        md,
        "`flexhub advise SCENE.toml [--tolerance REL] [--quantity freq|tip]` picks the cheapest model meeting a \
         tolerance (crate `flexhub-advisor`). Its validation {} simulates the chosen model -- the beam \
         `Advice::build_beam` gives a user, stepped at the host dt -- on {n} scenes ({n_freq} frequency, \
         {n_tip} tip; {}) against independent references, never the advisor's own \
         predictors: frequency scenes read the frequency of a simulated free vibration at {MEASURED_SPINS} spins over the \
         range and compare it with flexhub-exact; tip scenes step the beam through a Kane spin-up inside the \
         motion envelope (gravity along the spin axis, from static equilibrium) and compare its tip, sample by \
         sample, with the geometrically exact reference beam (flexhub-reference, {REFERENCE_ELEMENTS} elements \
         and steps of {REFERENCE_STEP} s or less, refined per scene until its Richardson error estimate in \
         elements (order 4) and step (order 2) is at most {REFERENCE_SHARE} of the tolerance or the budget is \
         spent; within that share on {ref_within} of {n_tip} tip scenes, largest estimate {ref_share:.2e} of the \
         tolerance). The cheapest adequate model is found \
         the same way: every family the advisor weighs, n from 1 up, simulated in increasing cost of the same \
         step-cost table, the first that meets the tolerance.\n",
        if report.quick { "(quick subset; the full report runs every scene)" } else { "(full set)" },
        coverage(&rows)
    );
    let _ = writeln!(
        md,
        "Verdicts (`advisor_validation.csv`), computed per scene: *adequate* = simulated error plus the \
         reference's error estimate <= tolerance: {} of {n} (not adequate: {}); *agree* = predicted and \
         simulated error within a factor {AGREEMENT_FACTOR} either way: {} of {n} (worst factor {worst:.2}; \
         predictions below half the simulated error: {}); *cheapest* = chosen cost <= the cheapest simulated \
         adequate cost: {} of {n} (not cheapest: {}).\n",
        count(ValidationRow::adequate),
        listed(&rows, |r| !r.adequate()),
        count(ValidationRow::agrees),
        listed(&rows, |r| r.ratio < 1.0 / AGREEMENT_FACTOR),
        count(ValidationRow::cheapest_chosen),
        listed(&rows, |r| !r.cheapest_chosen()),
    );
    let _ = writeln!(
        md,
        "Linear and Stiffened are first order in the deflection, SecondOrder second order; the geometrically \
         exact reference keeps the terms they drop, whose share of the length grows like (delta/l)^3 and \
         (delta/l)^5. The tip scenes are chosen in each chosen model's range: the largest reference tip \
         deflection over the length (`peak_tip_over_l`, at most {peak:.3} here) has that power at most a tenth \
         of the tolerance on {small} of {n_tip} tip scenes ({second} of them SecondOrder choices, below \
         Stiffened's floor). The advisor's tip predictions are validated in that range only.\n"
    );
    md.push_str("![Advisor: predicted vs simulated error](advisor_validation.svg)\n\n");
    report.md(&md);
    Ok(())
}
