//! The converged peak of every family of the Kane spin-up and its gap to
//! the reference beam (`spinup_converged.csv`): each family's studies
//! extrapolated with their measured order, the space knob at the study's
//! step plus the step's own correction, and a verdict computed from the
//! gaps and the error estimates.

use super::ConvergenceRow;
use crate::cells::{Num, Value};
use crate::common::sci;
use crate::output::md_row;
use serde::Serialize;
use std::fmt::Write as _;

/// How one family's converged peak is formed from its studies (the knob
/// names of `settings::spinup_convergence`).
struct Recipe {
    family: &'static str,
    /// The space study, run at one step `dt_0`.
    space: &'static str,
    /// Whether the space knob doubles from point to point (links, elements:
    /// Richardson applies); the modal beam's `n` does not, and converges
    /// faster than any power: its last value stands, its last change as the error.
    doubling: bool,
    /// The step study (halving `dt` at one space setting of the space study).
    time: Option<&'static str>,
}

/// The Stiffened beam, and the same beam with its dropped terms added back.
const STIFFENED: &str = "Stiffened modal beam";
const SECOND_ORDER: &str = "SecondOrder modal beam";
/// The share of the Stiffened gap the second-order model must close, at
/// every spin rate, for the gap to be named as the dropped terms' share.
pub const EXPLAINED_SHARE: f64 = 0.9;

const RECIPES: [Recipe; 5] = [
    Recipe { family: STIFFENED, space: "n", doubling: false, time: Some("dt") },
    Recipe {
        family: SECOND_ORDER,
        space: "n (second order)",
        doubling: false,
        time: Some("dt (second order)"),
    },
    Recipe { family: "MuJoCo chain", space: "N (MuJoCo)", doubling: true, time: None },
    Recipe { family: "rapier chain", space: "N (rapier)", doubling: true, time: None },
    Recipe { family: "reference beam", space: "N (reference)", doubling: true, time: Some("dt (reference)") },
];

/// The family every gap is measured against.
const TRUTH: &str = "reference beam";

/// Two values agree when their gap is at most this many times the sum of
/// their error estimates.
pub const AGREEMENT_FACTOR: f64 = 2.0;

/// A limit and its error estimate.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Limit {
    /// The extrapolated value.
    pub value: f64,
    /// Its error estimate (absolute).
    pub error: f64,
    /// The observed order of the last three points (`None` when it cannot be measured).
    pub order: Option<f64>,
}

/// Richardson extrapolation of a sequence whose knob doubles (or halves)
/// from point to point, with the order measured from its last three points:
/// `r = d_1/d_2` of the last two changes, `p = log2 r`, limit `v_3 + d_2/(r - 1)`.
/// The error estimate is the change of that limit between the last two
/// triples when there are four points or more, else the correction
/// `|d_2/(r - 1)|` itself; a sequence that does not converge monotonically
/// (`r <= 1`) keeps its last value with its last change as the error.
#[must_use]
pub fn richardson(values: &[f64]) -> Option<Limit> {
    let triple = |v: &[f64]| -> Option<(f64, f64, Option<f64>)> {
        let (d1, d2) = (v[1] - v[0], v[2] - v[1]);
        if d2 == 0.0 {
            return Some((v[2], 0.0, None));
        }
        let r = d1 / d2;
        (r > 1.0).then(|| (v[2] + d2 / (r - 1.0), (d2 / (r - 1.0)).abs(), Some(r.log2())))
    };
    let n = values.len();
    if n < 3 {
        return None;
    }
    match triple(&values[n - 3..]) {
        Some((value, correction, order)) => {
            let error = if n >= 4 {
                triple(&values[n - 4..n - 1]).map_or(correction, |(earlier, _, _)| (value - earlier).abs())
            } else {
                correction
            };
            Some(Limit { value, error, order })
        }
        None => {
            Some(Limit { value: values[n - 1], error: (values[n - 1] - values[n - 2]).abs(), order: None })
        }
    }
}

/// Whether two limits agree: `|a - b| <= AGREEMENT_FACTOR (e_a + e_b)`.
#[must_use]
pub fn agree(a: &Limit, b: &Limit) -> bool {
    (a.value - b.value).abs() <= AGREEMENT_FACTOR * (a.error + b.error)
}

/// One family's converged peak at one `Omega_s` (`spinup_converged.csv`).
#[derive(Debug, Clone, Serialize)]
pub(super) struct ConvergedRow {
    pub omega_s: Num,
    pub family: &'static str,
    /// How the limit was formed.
    pub how: String,
    pub peak_tip: Value,
    pub error_estimate: Value,
    pub order_space: Value,
    pub order_time: Value,
    pub gap_to_reference: Value,
    pub relative_gap: Value,
    /// `agrees`, `differs` (criterion [`agree`]), or `n/a`.
    pub verdict: String,
}

/// The peaks of one study at one `Omega_s`, in order, with their settings.
fn study<'a>(rows: &'a [ConvergenceRow], knob: &str, omega_s: f64) -> Vec<&'a ConvergenceRow> {
    rows.iter().filter(|r| r.knob == knob && r.omega_s.0 == omega_s).collect()
}

fn peaks(rows: &[&ConvergenceRow]) -> Option<Vec<f64>> {
    rows.iter().map(|r| r.peak_tip.num()).collect()
}

/// One family's limit at one `Omega_s` and how it was formed.
fn limit(recipe: &Recipe, rows: &[ConvergenceRow], omega_s: f64) -> Option<(Limit, Option<f64>, String)> {
    let space = study(rows, recipe.space, omega_s);
    let values = peaks(&space)?;
    let (mut lim, mut how) = if recipe.doubling {
        (richardson(&values)?, format!("{} extrapolated from {}", recipe.space, space.len()))
    } else {
        let n = values.len();
        let last = *values.last()?;
        let error = (last - *values.get(n.checked_sub(2)?)?).abs();
        (
            Limit { value: last, error, order: None },
            format!("last {} ({})", recipe.space, space.last()?.setting),
        )
    };
    let mut order_time = None;
    if let Some(knob) = recipe.time {
        let time = study(rows, knob, omega_s);
        let t = richardson(&peaks(&time)?)?;
        // The step study's setting, at the space study's step.
        let label = &time.first()?.setting;
        let at = space.iter().find(|r| &r.setting == label)?.peak_tip.num()?;
        lim.value += t.value - at;
        lim.error += t.error;
        order_time = t.order;
        let _ = write!(how, ", plus the step correction {} of {}", sci(t.value - at), time.first()?.setting);
    }
    Some((lim, order_time, how))
}

/// The converged rows for every `Omega_s`.
pub(super) fn converged_rows(rows: &[ConvergenceRow], omegas: &[f64]) -> Vec<ConvergedRow> {
    let mut out = Vec::new();
    for &omega_s in omegas {
        let truth =
            RECIPES.iter().find(|r| r.family == TRUTH).and_then(|r| limit(r, rows, omega_s)).map(|t| t.0);
        for recipe in &RECIPES {
            let Some((lim, order_time, how)) = limit(recipe, rows, omega_s) else {
                out.push(ConvergedRow {
                    omega_s: Num(omega_s),
                    family: recipe.family,
                    how: "not enough converging points".into(),
                    peak_tip: Value::or_na(None),
                    error_estimate: Value::or_na(None),
                    order_space: Value::or_na(None),
                    order_time: Value::or_na(None),
                    gap_to_reference: Value::or_na(None),
                    relative_gap: Value::or_na(None),
                    verdict: "n/a".into(),
                });
                continue;
            };
            let gap = truth.filter(|_| recipe.family != TRUTH).map(|t| (lim.value - t.value, t));
            out.push(ConvergedRow {
                omega_s: Num(omega_s),
                family: recipe.family,
                how,
                peak_tip: Value::Num(lim.value),
                error_estimate: Value::Num(lim.error),
                order_space: Value::or_na(lim.order),
                order_time: Value::or_na(order_time),
                gap_to_reference: Value::or_na(gap.map(|g| g.0)),
                relative_gap: Value::or_na(gap.map(|(g, t)| g / t.value.abs())),
                verdict: gap.map_or("n/a".into(), |(_, t)| {
                    (if agree(&lim, &t) { "agrees" } else { "differs" }).into()
                }),
            });
        }
    }
    out
}

/// The section's text: the table and the sentences its data support.
pub(super) fn converged_text(rows: &[ConvergedRow]) -> String {
    let mut md = format!(
        "**Converged peaks and their gaps** (`spinup_converged.csv`): each family's convergence study \
         extrapolated to its limit (Richardson with the order measured from its last three points; the \
         modal beam's n converges faster than any power, so its last value stands with its last change as \
         the error), plus the step correction where the family has a step study. Gaps are to the \
         geometrically exact reference beam (`flexhub-reference`, ANCF cable elements, EA l^2/EI = 1e7). \
         Criterion: two limits *agree* when their gap is at most {AGREEMENT_FACTOR} times the sum of their \
         error estimates.\n\n\
         | Omega_s | family | converged peak [m] | error estimate | order (space / dt) | gap to reference | relative gap | verdict |\n\
         |---|---|---|---|---|---|---|---|\n"
    );
    let cell = |v: &Value, f: &dyn Fn(f64) -> String| v.num().map_or("n/a".into(), f);
    let order = |x: f64| format!("{x:.2}");
    for r in rows {
        let orders = format!("{} / {}", cell(&r.order_space, &order), cell(&r.order_time, &order));
        md_row(
            &mut md,
            &[
                r.omega_s.0.to_string(),
                r.family.to_string(),
                cell(&r.peak_tip, &|x| format!("{x:.8}")),
                cell(&r.error_estimate, &sci),
                orders,
                cell(&r.gap_to_reference, &sci),
                cell(&r.relative_gap, &sci),
                r.verdict.clone(),
            ],
        );
    }
    md.push('\n');
    md.push_str(&gap_sentence(rows));
    md
}

/// What the Stiffened beam's gaps say, computed: their size against the
/// error estimates, whether they grow with the spin rate, and how much of
/// each the second-order model (the dropped terms added back) closes.
fn gap_sentence(rows: &[ConvergedRow]) -> String {
    let of = |family: &str| -> Vec<&ConvergedRow> { rows.iter().filter(|r| r.family == family).collect() };
    let gap = |r: &ConvergedRow| {
        Some((r.omega_s.0, r.relative_gap.num()?, r.gap_to_reference.num()? / r.error_estimate.num()?))
    };
    let gaps: Vec<(f64, f64, f64)> = of(STIFFENED).into_iter().filter_map(gap).collect();
    if gaps.is_empty() {
        return "No converged gap of the Stiffened beam in this run.\n\n".into();
    }
    let listed: Vec<String> = gaps.iter().map(|(w, g, _)| format!("{} at Omega_s = {w}", sci(*g))).collect();
    let grows = gaps.windows(2).all(|w| w[1].1.abs() > w[0].1.abs());
    let least = gaps.iter().map(|g| g.2.abs()).fold(f64::INFINITY, f64::min);
    let agreeing: Vec<&str> = ["MuJoCo chain", "rapier chain", SECOND_ORDER]
        .into_iter()
        .filter(|f| {
            let v = of(f);
            !v.is_empty() && v.iter().all(|r| r.verdict == "agrees")
        })
        .collect();
    let second: Vec<(f64, f64, f64)> = of(SECOND_ORDER).into_iter().filter_map(gap).collect();
    let closed: Vec<(f64, f64, f64)> = gaps
        .iter()
        .filter_map(|&(w, g, _)| second.iter().find(|s| s.0 == w).map(|s| (w, s.1, 1.0 - s.1 / g)))
        .collect();
    let explained = closed.len() == gaps.len() && closed.iter().all(|c| c.2 >= EXPLAINED_SHARE);
    let closes: Vec<String> = closed
        .iter()
        .map(|(w, g, share)| format!("{} ({:.1} % closed) at Omega_s = {w}", sci(*g), 100.0 * share))
        .collect();
    let verdict = if explained {
        format!(
            "Confirmed (criterion: at least {:.0} % of the gap closed at every spin rate): the Stiffened beam's gap is \
             the share of the terms it drops.",
            100.0 * EXPLAINED_SHARE
        )
    } else {
        format!(
            "Not confirmed (criterion: at least {:.0} % of the gap closed at every spin rate): the dropped terms do \
             not account for the whole gap in this run.",
            100.0 * EXPLAINED_SHARE
        )
    };
    format!(
        "The Stiffened beam's relative gap to the reference is {}; the smallest is {least:.0} times the beam's \
         own error estimate, and it {} with the spin rate. Families that agree with the reference at every spin \
         rate: {}. The chains and the reference keep every term of the rotating beam; the Stiffened model keeps \
         the geometric stiffness to first order and drops the foreshortening's axial Coriolis force and inertia, \
         the rigid loads on the foreshortened shape, the deflection-dependent axial load and the exact \
         foreshortening and curvature beyond their quadratics (crate docs of `flexhub-beam`, \"Kept and dropped \
         terms\"). The second-order model (`Model::SecondOrder`) adds exactly those terms back; its relative gap \
         is {}. {verdict} (What each term does alone: `cargo test --release -p flexhub-beam --test second_order -- --ignored`.)\n\n",
        listed.join(", "),
        if grows { "grows" } else { "does not grow monotonically" },
        if agreeing.is_empty() { "none".into() } else { agreeing.join(", ") },
        if closes.is_empty() { "not measured in this run".into() } else { closes.join(", ") },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn richardson_recovers_a_power_law() {
        // v(h) = 1 + h^4 at h = 1/8, 1/16, 1/32, 1/64.
        let v: Vec<f64> = [8.0, 16.0, 32.0, 64.0].iter().map(|n: &f64| 1.0 + n.powi(-4)).collect();
        let l = richardson(&v).unwrap();
        assert!((l.value - 1.0).abs() < 1e-12, "{l:?}");
        assert!((l.order.unwrap() - 4.0).abs() < 1e-9);
    }

    #[test]
    fn agreement_follows_its_criterion() {
        let a = Limit { value: 1.0, error: 1e-3, order: None };
        let near = Limit { value: 1.0 + 3.9e-3, error: 1e-3, order: None };
        let far = Limit { value: 1.0 + 4.1e-3, error: 1e-3, order: None };
        assert!(agree(&a, &near));
        assert!(!agree(&a, &far));
    }

    #[test]
    fn a_sequence_that_does_not_converge_keeps_its_last_value() {
        let l = richardson(&[1.0, 2.0, 1.5]).unwrap();
        assert_eq!(l.value, 1.5);
        assert_eq!(l.error, 0.5);
    }
}
