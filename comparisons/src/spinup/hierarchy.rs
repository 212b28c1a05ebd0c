//! The model hierarchy on the Kane spin-up (issue 16 item 5): every rung of
//! the ladder (rigid, Linear, Stiffened, second order, the geometrically
//! exact reference, and the link chains beside them) with its peak error
//! against the converged reference and its cost, and for each error level
//! the cheapest rung that stays below it at every spin rate.
//!
//! The truth is the reference family's converged peak of
//! [`super::converged`] (Richardson in elements plus its step correction);
//! a setting's error bound is `|peak - truth| / |truth|` plus the truth's own
//! relative error estimate. The cost is thread CPU seconds per simulated
//! second of the bare step loop at the constant final spin `Omega_s = 6`
//! rad/s ([`time_interleaved`]: every rung timed in the same rounds); the
//! Linear model diverges there and is timed at [`LINEAR_TIMING_SPIN`] (its
//! step costs the same at any spin: constant matrices).

use super::converged::ConvergedRow;
use super::{ConvergenceRow, PeakRow, OMEGA_S};
use crate::cells::{Num, Value};
use crate::common::{sci, time_interleaved, Timing, MAX_SPREAD};
use crate::families::{Family, SpinCase, Stepper};
use crate::output::Report;
use crate::ReportError;
use flexhub_beam::{Plane, Scene};
use serde::Serialize;
use std::fmt::Write as _;

/// A convergence study of the section: its knob and settings, coarse to fine.
type Study = (&'static str, Vec<Box<dyn Family>>);

/// The error levels of the validity statement.
pub const LEVELS: [f64; 3] = [1e-2, 1e-3, 1e-4];
/// The spin at which every rung but Linear is timed \[rad/s\].
pub const TIMING_SPIN: f64 = 6.0;
/// The spin at which the Linear model is timed \[rad/s\] (below its divergence).
pub const LINEAR_TIMING_SPIN: f64 = 2.0;

/// The studies of the section that are rungs, with the rung's name.
const RUNGS: [(&str, &str); 7] = [
    ("n", "Stiffened"),
    ("n (enriched)", "Stiffened"),
    ("n (second order)", "second order"),
    ("n (second order, enriched)", "second order"),
    ("N (reference)", "reference"),
    ("N (MuJoCo)", "MuJoCo chain"),
    ("N (rapier)", "rapier chain"),
];

/// One setting at one spin rate (`hierarchy_kane.csv`).
#[derive(Serialize)]
pub(super) struct HierarchyRow {
    pub omega_s: Num,
    rung: &'static str,
    pub setting: String,
    pub knobs: String,
    peak_tip: Value,
    /// `|peak - truth| / |truth|` plus the truth's relative error estimate.
    pub error_bound: Value,
}

/// Every setting's cost row and timing, in the table's order.
pub(super) type Costs = Vec<(CostRow, Option<Timing>)>;

/// The timing of the setting `(setting, knobs)`, if it was timed.
pub(super) fn cost_of(costs: &Costs, setting: &str, knobs: &str) -> Option<Timing> {
    costs.iter().find(|(c, _)| c.setting == setting && c.knobs == knobs).and_then(|(_, t)| *t)
}

/// [`cost_of`]'s median CPU s per simulated s as a cell (`-` when not timed).
pub(super) fn cost_cell(costs: &Costs, setting: &str, knobs: &str) -> String {
    cost_of(costs, setting, knobs).map_or_else(|| "-".into(), |t| sci(t.median))
}

/// One setting's cost (`timing_hierarchy.csv`).
#[derive(Serialize)]
pub(super) struct CostRow {
    rung: &'static str,
    pub setting: String,
    pub knobs: String,
    spin: Num,
    cpu_s_per_sim_s: Value,
    min: Value,
    max: Value,
    spread: Value,
}

/// The rungs' settings: `(rung, setting)` from the curves (Linear) and studies.
fn settings<'a>(curves: &'a [Box<dyn Family>], studies: &'a [Study]) -> Vec<(&'static str, &'a dyn Family)> {
    let mut out: Vec<(&'static str, &dyn Family)> = curves
        .iter()
        .filter(|c| c.family() == "modal beam" && c.label().starts_with("Linear"))
        .map(|c| ("Linear", c.as_ref()))
        .collect();
    for (knob, rung) in RUNGS {
        if let Some((_, list)) = studies.iter().find(|(k, _)| *k == knob) {
            out.extend(list.iter().map(|s| (rung, s.as_ref())));
        }
    }
    out
}

/// The truth at `omega_s`: the reference's converged peak and its relative error.
fn truth(limits: &[ConvergedRow], omega_s: f64) -> Option<(f64, f64)> {
    let r = limits.iter().find(|r| r.omega_s.0 == omega_s && r.family == "reference beam")?;
    let (v, e) = (r.peak_tip.num()?, r.error_estimate.num()?);
    Some((v, e / v.abs()))
}

/// Every rung's error at every spin rate.
pub(super) fn rows(
    curves: &[Box<dyn Family>],
    studies: &[Study],
    peaks: &[PeakRow],
    conv: &[ConvergenceRow],
    limits: &[ConvergedRow],
) -> Vec<HierarchyRow> {
    let mut rows = Vec::new();
    for omega_s in OMEGA_S {
        let Some((truth, rel)) = truth(limits, omega_s) else { continue };
        let bound = |p: f64| (p - truth).abs() / truth.abs() + rel;
        rows.push(HierarchyRow {
            omega_s: Num(omega_s),
            rung: "rigid",
            setting: "rigid".into(),
            knobs: String::new(),
            peak_tip: Value::Num(0.0),
            error_bound: Value::Num(bound(0.0)),
        });
        for (rung, s) in settings(curves, studies) {
            let (label, knobs) = (s.label(), s.knobs());
            let peak = peaks
                .iter()
                .find(|p| p.omega_s.0 == omega_s && p.knobs == knobs && p.setting == label)
                .map(|p| p.peak_tip.clone())
                .or_else(|| {
                    conv.iter()
                        .find(|c| c.omega_s.0 == omega_s && c.knobs == knobs && c.setting == label)
                        .map(|c| c.peak_tip.clone())
                })
                .unwrap_or(Value::or_na(None));
            let error_bound = Value::or_na(peak.num().map(bound));
            rows.push(HierarchyRow {
                omega_s: Num(omega_s),
                rung,
                setting: label,
                knobs,
                peak_tip: peak,
                error_bound,
            });
        }
    }
    rows
}

/// Times every rung's settings in interleaved rounds; rows and timings in order.
fn costs(base: &Scene, curves: &[Box<dyn Family>], studies: &[Study], quick: bool) -> Costs {
    let (min_seconds, reps) = if quick { (0.005, 3) } else { (0.02, 7) };
    let list = settings(curves, studies);
    let case = |rung: &str| {
        let omega = if rung == "Linear" { LINEAR_TIMING_SPIN } else { TIMING_SPIN };
        SpinCase { beam: base.beam, omega, plane: Plane::InPlane }
    };
    let mut steppers: Vec<Stepper<'_>> = Vec::new();
    let mut index = Vec::new();
    for &(rung, s) in &list {
        index.push(s.stepper(&case(rung)).ok().map(|st| {
            steppers.push(st);
            steppers.len() - 1
        }));
    }
    let timings = time_interleaved(&mut steppers, min_seconds, reps);
    list.iter()
        .zip(index)
        .map(|(&(rung, s), i)| {
            let t = i.and_then(|i| timings[i].as_ref().ok().copied()).map(|t| t.per(s.dt()));
            let cell = |f: fn(&Timing) -> f64| Value::or(t.as_ref().map(f), "not timed");
            let row = CostRow {
                rung,
                setting: s.label(),
                knobs: s.knobs(),
                spin: Num(case(rung).omega),
                cpu_s_per_sim_s: cell(|t| t.median),
                min: cell(|t| t.min),
                max: cell(|t| t.max),
                spread: cell(Timing::spread),
            };
            (row, t)
        })
        .collect()
}

/// The cheapest setting whose error bound is below `level` at every spin
/// rate: `(setting, cost)`; settings without a timing are not candidates.
/// The cheapest timed setting whose error bound stays below `level` at
/// every spin, its timing, and the other such settings whose timings
/// overlap it (`min <=` its `max`): as cheap within the measurement spread.
fn cheapest<'a>(
    rows: &'a [HierarchyRow],
    costs: &'a Costs,
    level: f64,
) -> Option<(&'a str, Timing, Vec<&'a str>)> {
    let mut good: Vec<(&str, Timing)> = costs
        .iter()
        .filter_map(|(c, t)| Some((c, (*t)?)))
        .filter(|(c, _)| {
            let mine: Vec<&HierarchyRow> =
                rows.iter().filter(|r| r.knobs == c.knobs && r.setting == c.setting).collect();
            mine.len() == OMEGA_S.len()
                && mine.iter().all(|r| r.error_bound.num().is_some_and(|e| e <= level))
        })
        .map(|(c, t)| (c.setting.as_str(), t))
        .collect();
    good.sort_by(|a, b| a.1.median.total_cmp(&b.1.median));
    let (first, timing) = *good.first()?;
    let ties = good[1..].iter().filter(|(_, t)| t.min <= timing.max).map(|(s, _)| *s).collect();
    Some((first, timing, ties))
}

/// A setting whose error bound is below a finer setting's of its study.
#[derive(Debug, Clone, PartialEq)]
struct NonMonotone {
    setting: String,
    knobs: String,
    /// Per spin where it happens: `(omega_s, own bound, finer setting, its bound)`,
    /// the finer setting the one with the largest bound.
    at: Vec<(f64, f64, String, f64)>,
}

/// The settings of the hierarchy's studies whose error bound at some spin
/// is below that of a finer setting (larger `n` or `N`) of the same study
/// by more than the smallest bound at that spin (every bound contains the
/// truth's own error estimate, so smaller differences are not resolved):
/// the error is not monotone in `n`, and such a setting meets a level
/// partly by its truncation error cancelling the model's own.
fn non_monotone(rows: &[HierarchyRow], studies: &[(&str, Vec<(String, String)>)]) -> Vec<NonMonotone> {
    let bound = |w: f64, label: &str, knobs: &str| {
        rows.iter()
            .find(|r| r.omega_s.0 == w && r.setting == label && r.knobs == knobs)
            .and_then(|r| r.error_bound.num())
    };
    let mut out = Vec::new();
    for (_, list) in studies {
        for (i, (label, knobs)) in list.iter().enumerate() {
            let mut at = Vec::new();
            for w in OMEGA_S {
                let resolution = rows
                    .iter()
                    .filter(|r| r.omega_s.0 == w)
                    .filter_map(|r| r.error_bound.num())
                    .fold(f64::INFINITY, f64::min);
                let Some(own) = bound(w, label, knobs) else { continue };
                let worst_finer = list[i + 1..]
                    .iter()
                    .filter_map(|(l, k)| Some((l, bound(w, l, k)?)))
                    .max_by(|a, b| a.1.total_cmp(&b.1));
                if let Some((finer, e)) = worst_finer {
                    if e - own > resolution {
                        at.push((w, own, finer.clone(), e));
                    }
                }
            }
            if !at.is_empty() {
                out.push(NonMonotone { setting: label.clone(), knobs: knobs.clone(), at });
            }
        }
    }
    out
}

/// The text of [`non_monotone`]'s settings (empty if none).
fn non_monotone_text(list: &[NonMonotone]) -> String {
    if list.is_empty() {
        return String::new();
    }
    let items: Vec<String> = list
        .iter()
        .map(|m| {
            let at: Vec<String> =
                m.at.iter()
                    .map(|(w, own, finer, e)| {
                        format!("{} against {finer}'s {} at Omega_s = {w}", sci(*own), sci(*e))
                    })
                    .collect();
            format!("{} ({})", m.setting, at.join(", "))
        })
        .collect();
    format!(
        " Not monotone in n or N (a pick marked *non-monotone* is one of these; a bound below a finer setting's of the same study at \
         the same spin by more than the smallest bound there, so the coarse setting meets a level partly by its \
         truncation error cancelling the model's own, and need not on another case): {}.",
        items.join("; ")
    )
}

/// Writes `hierarchy_kane.csv` and `timing_hierarchy.csv`; returns the
/// text and the costs.
///
/// # Errors
/// A CSV could not be written.
pub(super) fn write(
    report: &Report,
    base: &Scene,
    curves: &[Box<dyn Family>],
    studies: &[Study],
    rows: &[HierarchyRow],
    quick: bool,
) -> Result<(String, Costs), ReportError> {
    let costs = costs(base, curves, studies, quick);
    report.rows("hierarchy_kane.csv", rows)?;
    let cost_rows: Vec<&CostRow> = costs.iter().map(|(c, _)| c).collect();
    report.rows("timing_hierarchy.csv", &cost_rows)?;
    let mut md = format!(
        "**The model hierarchy on this case** (`hierarchy_kane.csv`, `timing_hierarchy.csv`): each rung's peak \
         error bound, `|peak - truth| / |truth|` plus the truth's own relative error estimate, with the \
         reference's converged peak above as the truth, and its cost, thread CPU seconds per simulated second \
         of the bare step loop at the constant spin {TIMING_SPIN} rad/s (the Linear model, which diverges there, \
         at {LINEAR_TIMING_SPIN} rad/s: its matrices do not depend on the spin), every setting timed in the \
         same interleaved rounds (median, spread `(max - min)/median`, bound {:.0} %):\n\n\
         | rung | setting | err Omega_s = 4 | err 6 | err 10 | CPU s / sim s | spread |\n|---|---|---|---|---|---|---|\n",
        100.0 * MAX_SPREAD
    );
    let mut names: Vec<(&str, &str, &str)> = Vec::new();
    for r in rows {
        if !names.iter().any(|n| n.1 == r.setting && n.2 == r.knobs) {
            names.push((r.rung, &r.setting, &r.knobs));
        }
    }
    for (rung, setting, knobs) in names {
        let errs: Vec<String> = OMEGA_S
            .iter()
            .map(|&w| {
                rows.iter()
                    .find(|r| r.omega_s.0 == w && r.setting == setting && r.knobs == knobs)
                    .and_then(|r| r.error_bound.num())
                    .map_or("n/a".into(), sci)
            })
            .collect();
        let cost = cost_of(&costs, setting, knobs);
        let (median, spread) = cost.map_or(("-".into(), "-".into()), |t| {
            let over = if t.spread() > MAX_SPREAD { " (above the bound)" } else { "" };
            (sci(t.median), format!("{:.0} %{over}", 100.0 * t.spread()))
        });
        let _ = writeln!(md, "| {rung} | {setting} | {} | {median} | {spread} |", errs.join(" | "));
    }
    let timed: Vec<Timing> = costs.iter().filter_map(|(_, t)| *t).collect();
    let over = timed.iter().filter(|t| t.spread() > MAX_SPREAD).count();
    let _ = write!(
        md,
        "\n{over} of the {} timed settings spread more than the {:.0} % bound after re-timing (marked): their \
         costs are known only to that spread. The costs compare within this table (one interleaved run); the \
         other sections time other loops, so the same step costs differently there.\n\n\
         Cheapest setting whose error bound stays below each level at all three spin rates (computed from the \
         table; with the settings whose timings overlap it, as cheap within the spread):",
        timed.len(),
        100.0 * MAX_SPREAD
    );
    let study_names: Vec<(&str, Vec<(String, String)>)> = studies
        .iter()
        .filter(|(k, _)| RUNGS.iter().any(|(r, _)| r == k))
        .map(|(k, list)| (*k, list.iter().map(|s| (s.label(), s.knobs())).collect()))
        .collect();
    let odd = non_monotone(rows, &study_names);
    let mark = |s: &str| {
        if odd.iter().any(|m| m.setting == s) {
            format!("{s} (*non-monotone*)")
        } else {
            s.to_string()
        }
    };
    for level in LEVELS {
        let pick =
            cheapest(rows, &costs, level).map_or("none of the timed settings".into(), |(s, t, ties)| {
                let ties: Vec<String> = ties.iter().map(|t| mark(t)).collect();
                let ties =
                    if ties.is_empty() { String::new() } else { format!("; as cheap: {}", ties.join(", ")) };
                format!("{} ({} CPU s / sim s{ties})", mark(s), sci(t.median))
            });
        let _ = write!(md, " {level:e}: {pick};");
    }
    md.pop();
    md.push('.');
    md.push_str(&non_monotone_text(&odd));
    md.push_str("\n\n");
    Ok((md, costs))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn row(w: f64, setting: &str, e: f64) -> HierarchyRow {
        HierarchyRow {
            omega_s: Num(w),
            rung: "Stiffened",
            setting: setting.into(),
            knobs: setting.into(),
            peak_tip: Value::Num(0.0),
            error_bound: Value::Num(e),
        }
    }

    /// The full report's Stiffened static study (U3 L13): n = 2 beats the
    /// finer n = 4 and 8 at every spin, n = 4 beats n = 8 by more than the
    /// smallest bound; the monotone study beside it is not listed, nor a
    /// difference below the resolution (the smallest bound at that spin).
    #[test]
    fn lists_the_settings_whose_error_is_not_monotone_in_n() {
        let mut rows = Vec::new();
        for w in OMEGA_S {
            rows.push(row(w, "ref", 2e-7));
            for (n, e) in [
                ("n=1", 6.4e-3),
                ("n=2", 1.69e-4),
                ("n=4", 5.30e-4),
                ("n=8", 5.60e-4),
                ("n=12", 5.60e-4 + 1e-7),
            ] {
                rows.push(row(w, n, e));
            }
            for (n, e) in [("m=1", 5.8e-3), ("m=2", 7.5e-4), ("m=4", 3.1e-6)] {
                rows.push(row(w, n, e));
            }
        }
        let names = |v: &[&str]| v.iter().map(|s| (s.to_string(), s.to_string())).collect::<Vec<_>>();
        let studies =
            [("n", names(&["n=1", "n=2", "n=4", "n=8", "n=12"])), ("m", names(&["m=1", "m=2", "m=4"]))];
        let odd = non_monotone(&rows, &studies);
        let settings: Vec<&str> = odd.iter().map(|m| m.setting.as_str()).collect();
        assert_eq!(settings, ["n=2", "n=4"], "{odd:?}");
        assert_eq!(odd[0].at.len(), OMEGA_S.len());
        assert_eq!(odd[0].at[0].2, "n=12", "the finer setting with the largest bound");
        assert!(
            non_monotone_text(&odd).contains("n=2 (1.69e-4 against n=12's"),
            "{}",
            non_monotone_text(&odd)
        );
        assert!(non_monotone_text(&[]).is_empty());
    }
}
