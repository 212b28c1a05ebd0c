//! The hierarchy at the extremes (issue 16 item 5): the Kane spin-up with
//! a heavy tip mass, a large hub radius and a fast spin, every rung's
//! in-plane peak against the reference beam's converged one.
//!
//! The truth of each scene is the reference beam's in-plane peak,
//! Richardson-extrapolated in elements plus the step correction, with its
//! error estimate (the drooping scenes' construction, [`super::validity`]);
//! a setting's error bound is `|peak - truth| / |truth|` plus the truth's
//! relative error estimate. Gravity is off: the out-of-plane peak is zero.

use super::hierarchy::{cost_cell, Costs, LEVELS};
use super::peak;
use super::validity::{bound, reference_runs, rungs, truth_of, TRUTH_KNOBS};
use crate::cells::{Num, Value};
use crate::common::{progress, sci};
use crate::families::{fmt_dt, Family, FamilyError, ReferenceFamily};
use crate::output::{md_row, Report};
use crate::{ReportError, ReportOptions};
use flexhub_beam::Scene;
use rayon::prelude::*;
use serde::Serialize;

/// The extreme scenes: `(name, alpha, mu, Omega_s)`, with `alpha` the hub
/// radius over the length and `mu` the tip mass over the beam's mass, on
/// the Kane beam and profile.
pub const SCENES: [(&str, f64, f64, f64); 3] =
    [("heavy tip", 0.0, 1.0, 6.0), ("large hub", 1.0, 0.0, 6.0), ("fast spin", 0.0, 0.0, 20.0)];

/// The scene `(alpha, mu, omega_s)` on `base`'s beam and profile.
fn scene(base: &Scene, alpha: f64, mu: f64, omega_s: f64) -> Scene {
    let mut s = base.with_omega_s(omega_s);
    s.beam.hub_radius = alpha * s.beam.length;
    s.beam.tip_mass = mu * s.beam.rho_a * s.beam.length;
    s.spinup.gravity = [0.0; 3];
    s
}

/// One setting on one extreme scene (`extremes_spinup.csv`); the truth's
/// row has setting `truth` and its relative error estimate as the bound.
#[derive(Serialize)]
struct ExtremeRow {
    scene: String,
    alpha: Num,
    mu: Num,
    omega_s: Num,
    eta: Num,
    setting: String,
    knobs: String,
    peak_inplane: Value,
    error_bound: Value,
}

/// Runs every scene's settings and reference runs (in parallel, in order).
fn measure(base: &Scene, options: &ReportOptions) -> Vec<ExtremeRow> {
    let settings = rungs();
    let (space, time) = reference_runs(options.quick);
    let mut jobs: Vec<(usize, &dyn Family)> = Vec::new();
    for k in 0..SCENES.len() {
        jobs.extend(settings.iter().map(|s| (k, s.as_ref())));
        jobs.extend(space.iter().chain(&time).map(|s| (k, s as &dyn Family)));
    }
    let length = base.beam.length;
    let bar = progress(options, jobs.len(), "3 extreme spin-ups");
    let runs: Vec<Result<f64, FamilyError>> = jobs
        .par_iter()
        .map(|&(k, f)| {
            let (_, alpha, mu, w) = SCENES[k];
            let r = f.spinup(&scene(base, alpha, mu, w)).map(|rows| peak(&rows, length).value);
            bar.inc(1);
            r
        })
        .collect();
    bar.finish_and_clear();
    let per_scene = settings.len() + space.len() + time.len();
    let mut rows = Vec::new();
    for (k, chunk) in runs.chunks(per_scene).enumerate() {
        let (name, alpha, mu, w) = SCENES[k];
        let eta = w * base.beam.time_scale();
        let (modal, refs) = chunk.split_at(settings.len());
        let values: Vec<Option<f64>> = refs.iter().map(|r| r.as_ref().ok().copied()).collect();
        let truth = truth_of(&values[..space.len()], &values[space.len()..]);
        let row = |setting: String, knobs: String, p: Option<f64>, bound: Option<f64>| ExtremeRow {
            scene: name.into(),
            alpha: Num(alpha),
            mu: Num(mu),
            omega_s: Num(w),
            eta: Num(eta),
            setting,
            knobs,
            peak_inplane: Value::or(p, "error"),
            error_bound: Value::or_na(bound),
        };
        let t = truth.map(|t| t.value);
        let rel = truth.map(|t| t.error / t.value.abs());
        rows.push(row("truth".into(), TRUTH_KNOBS.into(), t, rel));
        for (f, r) in space.iter().chain(&time).zip(refs) {
            rows.push(row(f.label(), f.knobs(), r.as_ref().ok().copied(), None));
        }
        rows.push(row("rigid".into(), String::new(), Some(0.0), truth.map(|t| bound(&t, 0.0))));
        for (f, r) in settings.iter().zip(modal) {
            let p = r.as_ref().ok().copied();
            rows.push(row(f.label(), f.knobs(), p, truth.zip(p).map(|(t, p)| bound(&t, p))));
        }
    }
    rows
}

/// The Markdown table: every rung's bound on each scene, its cost, and
/// the scenes where it is below each level.
fn table(rows: &[ExtremeRow], costs: &Costs) -> String {
    let heads: Vec<String> =
        SCENES.iter().map(|(n, a, m, w)| format!("{n} (alpha {a}, mu {m}, Omega_s {w})")).collect();
    let mut md = format!(
        "| setting | {} | below 1e-2 / 1e-3 / 1e-4 on | CPU s / sim s (hierarchy) |\n|---|{}---|---|\n",
        heads.join(" | "),
        "---|".repeat(SCENES.len())
    );
    let mut names: Vec<(&str, &str)> = Vec::new();
    for r in rows.iter().filter(|r| r.error_bound.num().is_some() && r.setting != "truth") {
        if !names.iter().any(|n| n.0 == r.setting && n.1 == r.knobs) {
            names.push((&r.setting, &r.knobs));
        }
    }
    for (setting, knobs) in names {
        let at =
            |name: &str| rows.iter().find(|r| r.scene == name && r.setting == setting && r.knobs == knobs);
        let bounds: Vec<Option<f64>> =
            SCENES.iter().map(|s| at(s.0).and_then(|r| r.error_bound.num())).collect();
        let mut cells = vec![setting.to_string()];
        cells.extend(bounds.iter().map(|b| b.map_or("n/a".into(), sci)));
        let below: Vec<String> = LEVELS
            .iter()
            .map(|&l| bounds.iter().filter(|b| b.is_some_and(|b| b < l)).count().to_string())
            .collect();
        cells.push(format!("{} of {} scenes", below.join(" / "), SCENES.len()));
        let cost = cost_cell(costs, setting, knobs);
        cells.push(cost);
        md_row(&mut md, &cells);
    }
    md
}

/// Runs the extreme scenes, writes `extremes_spinup.csv` and returns the text.
///
/// # Errors
/// The CSV could not be written.
pub(super) fn write(
    report: &Report,
    base: &Scene,
    options: &ReportOptions,
    costs: &Costs,
) -> Result<String, ReportError> {
    let rows = measure(base, options);
    report.rows("extremes_spinup.csv", &rows)?;
    let (space, time) = reference_runs(options.quick);
    let names = |v: &[ReferenceFamily]| {
        v.iter().map(|f| format!("{} at {}", f.label(), fmt_dt(f.dt))).collect::<Vec<_>>().join(", ")
    };
    let truths: Vec<String> = SCENES
        .iter()
        .map(|s| {
            rows.iter()
                .find(|r| r.scene == s.0 && r.setting == "truth")
                .and_then(|r| r.peak_inplane.num().zip(r.error_bound.num()))
                .map_or(format!("{}: no converged truth", s.0), |(v, e)| {
                    format!("{}: {v:.9} m +- {}", s.0, sci(e))
                })
        })
        .collect();
    let mut md = format!(
        "**The hierarchy at the extremes** (`extremes_spinup.csv`): the Kane spin-up with a heavy tip mass \
         (as heavy as the beam), a hub radius as long as the beam, and a fast spin (eta = {:.1}), no gravity. \
         Truth: the reference beam's in-plane peak, Richardson in elements ({}) plus the step correction \
         ({}), with its relative error estimate ({}). A setting's error bound is `|peak - truth| / |truth|` \
         plus that estimate; the costs are the hierarchy table's.\n\n",
        SCENES[2].3 * base.beam.time_scale(),
        names(&space),
        names(&time),
        truths.join("; "),
    );
    md.push_str(&table(&rows, costs));
    md.push('\n');
    Ok(md)
}
