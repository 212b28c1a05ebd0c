//! Section 4: speed against accuracy at `eta = 10`, in-plane: for every
//! knob setting, the error of the simulated `omega_1`, `omega_2` against
//! the exact ones, and the CPU time per simulated second; the Pareto front.
//!
//! Errors are deterministic (`speed_accuracy.csv`); timings are not and
//! live only in `timing_speed*.csv` and the README text.

use crate::common::{machine, progress, rel_err, sci, time_steps, Timing};
use crate::families::{fmt_dt, kane_scene, settings, FamilyError, ModeQuery, SpinCase};
use crate::output::{num, Report};
use crate::plot::{lines, Scale, Series};
use crate::{ReportError, ReportOptions};
use flexhub_exact::{frequencies, Plane, Problem};
use rayon::prelude::*;
use std::fmt::Write as _;

/// The test point: in-plane, `eta = 10`, `alpha = mu = 0`.
const ETA: f64 = 10.0;
/// Accuracy target of the headline \[-\].
const TARGET: f64 = 1e-3;

/// Accuracy of one setting.
struct Accuracy {
    /// Simulated `omega_k` \[rad/s\] or the reason there is none.
    sim: [Result<(f64, f64), FamilyError>; 2],
    /// Relative errors of the simulated frequencies.
    err: [f64; 2],
    /// Relative errors of the semi-discrete model (eigen-analysis, no time error).
    eigen_err: [f64; 2],
}

impl Accuracy {
    /// `max(|err_1|, |err_2|)`, NaN when either is missing.
    fn worst(&self) -> f64 {
        if self.err.iter().any(|e| e.is_nan()) {
            f64::NAN
        } else {
            self.err[0].abs().max(self.err[1].abs())
        }
    }
}

pub fn write(report: &mut Report, options: &ReportOptions) -> Result<(), ReportError> {
    let scene = kane_scene()?;
    let case = SpinCase::nondimensional(&scene, Plane::InPlane, ETA, 0.0, 0.0);
    let t = case.time_scale();
    let ex = frequencies(&Problem::new(Plane::InPlane, ETA, 0.0, 0.0)?, 2)?;
    let exact = [ex.omega[0] / t, ex.omega[1] / t];
    let grid = settings::speed_grid(options.quick, ETA);
    let max_steps = if options.quick { 20_000 } else { 200_000 };

    // Accuracy, in parallel (deterministic).
    let bar = progress(options, grid.len(), "4 speed: accuracy");
    let acc: Vec<Accuracy> = grid
        .par_iter()
        .map(|s| {
            let sim = [1, 2].map(|k| s.free_vibration(&case, k, max_steps).map(|m| (m.omega, m.sigma)));
            let err = [0, 1].map(|k| rel_err(sim[k].as_ref().ok().map(|m| m.0), Some(exact[k])));
            let eig =
                s.frequencies_at(&ModeQuery { plane: Plane::InPlane, alpha: 0.0, mu: 0.0, modes: 2 }, ETA);
            let eig = eig.unwrap_or_default();
            let eigen_err = [0, 1].map(|k| rel_err(eig.get(k).map(|m| m.omega), Some(ex.omega[k])));
            bar.inc(1);
            Accuracy { sim, err, eigen_err }
        })
        .collect();
    bar.finish_and_clear();
    let mut rows = Vec::new();
    for (s, a) in grid.iter().zip(&acc) {
        let mut row = vec![s.family().into(), s.label(), s.knobs(), fmt_dt(s.dt())];
        for k in 0..2 {
            match &a.sim[k] {
                Ok((w, sg)) => {
                    row.push(num(*w));
                    row.push(num(*sg));
                }
                Err(e) => {
                    row.push(format!("n/a: {e}"));
                    row.push("n/a".into());
                }
            }
            row.push(num(a.err[k]));
            row.push(num(a.eigen_err[k]));
        }
        rows.push(row);
    }
    report.csv(
        "speed_accuracy.csv",
        &[
            "family",
            "setting",
            "knobs",
            "dt",
            "omega1_sim",
            "sigma1_sim",
            "rel_err_omega1",
            "rel_err_omega1_space_only",
            "omega2_sim",
            "sigma2_sim",
            "rel_err_omega2",
            "rel_err_omega2_space_only",
        ],
        &rows,
    )?;

    // Timings, serial (one thread, nothing else of ours running).
    let machine = machine();
    let reps = if options.quick { 3 } else { 7 };
    let min_seconds = if options.quick { 0.005 } else { 0.02 };
    let bar = progress(options, grid.len(), "4 speed: timing");
    let mut timings: Vec<Result<(Timing, usize), FamilyError>> = Vec::new();
    for s in &grid {
        timings.push(s.stepper(&case).and_then(|mut step| time_steps(&mut *step, 100, min_seconds, reps)));
        bar.inc(1);
    }
    bar.finish_and_clear();
    // CPU s per simulated s = s per step / dt.
    let cost: Vec<Option<Timing>> = grid
        .iter()
        .zip(&timings)
        .map(|(s, t)| {
            t.as_ref().ok().map(|(t, _)| Timing {
                median: t.median / s.dt(),
                min: t.min / s.dt(),
                max: t.max / s.dt(),
            })
        })
        .collect();
    let mut trows = Vec::new();
    for ((s, a), (c, t)) in grid.iter().zip(&acc).zip(cost.iter().zip(&timings)) {
        let (steps, per_step) = match t {
            Ok((t, steps)) => (steps.to_string(), num(t.median)),
            Err(e) => (format!("error: {e}"), "n/a".into()),
        };
        trows.push(vec![
            s.family().into(),
            s.label(),
            s.knobs(),
            fmt_dt(s.dt()),
            steps,
            reps.to_string(),
            per_step,
            c.map_or("n/a".into(), |c| num(c.median)),
            c.map_or("n/a".into(), |c| num(c.min)),
            c.map_or("n/a".into(), |c| num(c.max)),
            c.map_or("n/a".into(), |c| num(c.spread())),
            num(a.err[0]),
            num(a.err[1]),
        ]);
    }
    report.csv(
        "timing_speed.csv",
        &[
            "family",
            "setting",
            "knobs",
            "dt",
            "steps_per_rep",
            "reps",
            "s_per_step_median",
            "cpu_s_per_sim_s_median",
            "cpu_s_per_sim_s_min",
            "cpu_s_per_sim_s_max",
            "spread",
            "rel_err_omega1",
            "rel_err_omega2",
        ],
        &trows,
    )?;

    // Pareto front on (cost, worst error).
    let mut cand: Vec<usize> =
        (0..grid.len()).filter(|&i| cost[i].is_some() && acc[i].worst().is_finite()).collect();
    cand.sort_by(|&a, &b| {
        let (ca, cb) = (cost[a].map_or(0.0, |c| c.median), cost[b].map_or(0.0, |c| c.median));
        ca.total_cmp(&cb).then(acc[a].worst().total_cmp(&acc[b].worst()))
    });
    // A setting joins the front if it beats every cheaper one by more than 1 % in error.
    let pareto = |keep: &dyn Fn(usize) -> bool| {
        let mut front = Vec::new();
        let mut best = f64::INFINITY;
        for &i in cand.iter().filter(|&&i| keep(i)) {
            if acc[i].worst() < 0.99 * best {
                best = acc[i].worst();
                front.push(i);
            }
        }
        front
    };
    let front = pareto(&|_| true);
    let front_static = pareto(&|i| grid[i].knobs().contains("basis=static"));
    let prow = |i: usize| {
        vec![
            grid[i].family().into(),
            grid[i].label(),
            grid[i].knobs(),
            num(cost[i].map_or(f64::NAN, |c| c.median)),
            num(acc[i].err[0]),
            num(acc[i].err[1]),
        ]
    };
    report.csv(
        "timing_speed_pareto.csv",
        &[
            "front",
            "family",
            "setting",
            "knobs",
            "cpu_s_per_sim_s_median",
            "rel_err_omega1",
            "rel_err_omega2",
        ],
        &[("all", &front), ("static basis", &front_static)]
            .iter()
            .flat_map(|(name, f)| {
                f.iter().map(move |&i| {
                    let mut r = vec![name.to_string()];
                    r.extend(prow(i));
                    r
                })
            })
            .collect::<Vec<_>>(),
    )?;

    // Plots: worst error against cost, one curve per (integrator, basis, n) tracing dt.
    let mut groups: Vec<(String, String, Vec<usize>)> = Vec::new();
    for (i, s) in grid.iter().enumerate() {
        let (label, integ) = (s.label(), integrator_of(&s.knobs()));
        match groups.iter_mut().find(|g| g.0 == label && g.1 == integ) {
            Some(g) => g.2.push(i),
            None => groups.push((label, integ, vec![i])),
        }
    }
    let front_series = Series {
        label: "Pareto front".into(),
        points: front.iter().map(|&i| (cost[i].map_or(f64::NAN, |c| c.median), acc[i].worst())).collect(),
    };
    for (file, title, pick) in [
        ("speed_midpoint.svg", "implicit midpoint", "midpoint"),
        ("speed_genalpha.svg", "generalized-alpha (rho_inf = 0.6)", "gen-alpha"),
    ] {
        let mut series: Vec<Series> = groups
            .iter()
            .filter(|(_, integ, _)| integ.starts_with(pick))
            .map(|(label, _, idx)| {
                let mut pts: Vec<(f64, f64)> =
                    idx.iter().filter_map(|&i| Some((cost[i]?.median, acc[i].worst()))).collect();
                pts.sort_by(|a, b| a.0.total_cmp(&b.0));
                Series { label: label.clone(), points: pts }
            })
            .filter(|s| s.points.iter().any(|p| p.1.is_finite()))
            .collect();
        series.push(Series { label: front_series.label.clone(), points: front_series.points.clone() });
        lines(
            &report.path(file),
            &format!("eta = 10 in-plane, {title}: error vs cost (each curve: dt from 1/60 to 1e-4)"),
            ("CPU s per simulated s", Scale::Log),
            ("max(|err omega_1|, |err omega_2|)", Scale::Log),
            &series,
        )?;
    }

    // README.
    let mut md = String::new();
    md.push_str("## 4. Speed against accuracy (eta = 10, in-plane)\n\n");
    let _ = writeln!(
        md,
        "The Kane beam of `models/kane.toml` spinning at constant Omega = {:.4} rad/s (eta = {ETA}, alpha = mu = 0); \
         exact in-plane omega_1 = {:.6} rad/s, omega_2 = {:.6} rad/s. For each setting of the knobs (modes n, \
         step dt, integrator, basis) the error comes from a **simulated free vibration**: the beam starts in the \
         discrete model's k-th mode, is stepped at constant spin for about one radian of that mode's phase \
         (at least 200 steps, at most {max_steps}), and the one-step map of the modal coordinate is fitted \
         (its eigenvalue `lambda` gives omega = arg(lambda)/dt and the growth ln|lambda|/dt); this measures \
         the space error of the n-mode model and the time error of the integrator together \
         (`rel_err_omega*_space_only` in the CSV is the eigen-analysis of the semi-discrete model alone). Cost: \
         wall-clock seconds of the bare step loop per simulated second, {reps} repetitions of a step count \
         calibrated (by doubling, which doubles as the warm-up) to last at least {} ms; median and spread \
         `(max - min)/median`. The rotating basis \
         is designed at this very eta, so it is exact in space by construction (an upper bound on what a \
         speed-tuned basis can do). The link chains: the MuJoCo chain's error is that of its linearised \
         step map at steady spin (`mjd_transitionFD`; omega = arg(lambda)/dt of mode k, which is what its \
         simulation does in the linear range, Euler's phase error included; `rel_err_omega*_space_only` is the \
         chain's own frequency without it); the rapier chain's is a matrix-pencil fit of a simulated free \
         vibration (omega = Im s; the `space_only` column is the estimator's |s|, which includes the time error \
         as well). Their knobs are the links N (MuJoCo also its step, as a fraction of semi-implicit Euler's \
         limit 2/omega_max, and its integrator). The rapier-hooked beam is the modal beam (static or rotating \
         basis, implicit midpoint) attached through `flexhub_rapier::flex_body` to a kinematic rapier hub, each step \
         the hook's step then rapier's (`PhysicsWorld::step` of the one-body world): its error is the \
         standalone beam's, its cost what a game pays for it. Command: `flexhub report{}` (section 4). \
         Data: `speed_accuracy.csv` (deterministic), `timing_speed.csv`, `timing_speed_pareto.csv`.\n",
        case.omega,
        exact[0],
        exact[1],
        1e3 * min_seconds,
        if options.quick { " --quick" } else { "" }
    );
    let _ = writeln!(md, "**Machine**: {machine}.\n");
    let _ = writeln!(md, "![error vs cost, midpoint](speed_midpoint.svg) ![error vs cost, generalized-alpha](speed_genalpha.svg)\n");
    let cheapest = |pred: &dyn Fn(usize) -> bool| {
        cand.iter()
            .copied()
            .filter(|&i| acc[i].worst() <= TARGET && pred(i))
            .min_by(|&a, &b| cost[a].map_or(0.0, |c| c.median).total_cmp(&cost[b].map_or(0.0, |c| c.median)))
    };
    let describe = |i: usize| {
        let c = cost[i].map_or(Timing { median: f64::NAN, min: f64::NAN, max: f64::NAN }, |c| c);
        format!(
            "{} with {} at dt = {}: {} CPU s per simulated s (spread {:.0} %), errors {} / {}",
            grid[i].label(),
            integrator_of(&grid[i].knobs()),
            fmt_dt(grid[i].dt()),
            sci(c.median),
            100.0 * c.spread(),
            sci(acc[i].err[0]),
            sci(acc[i].err[1])
        )
    };
    let modal = |i: usize| grid[i].family() == "modal beam";
    let any = cheapest(&|i| modal(i));
    let stat = cheapest(&|i| modal(i) && grid[i].knobs().contains("basis=static"));
    let _ = writeln!(
        md,
        "**Headline: cheapest modal-beam setting with <= {} % error on both omega_1 and omega_2**: {}. \
         In the static basis (no knowledge of the spin rate): {}.\n",
        100.0 * TARGET,
        any.map_or("none in the grid".into(), describe),
        stat.map_or("none in the grid".into(), describe)
    );
    md.push_str(&chains_headline(report, &grid, &acc, &cost, any, stat, &machine)?);
    for (title, f) in [
        ("**Pareto front** (`timing_speed_pareto.csv`; each setting is cheaper than every more accurate one)", &front),
        ("**Pareto front of the static basis** (the basis that knows nothing of the spin rate)", &front_static),
    ] {
        let _ = writeln!(md, "{title}:\n");
        md.push_str("| setting | integrator | dt | CPU s / sim s | spread | err omega_1 | err omega_2 |\n|---|---|---|---|---|---|---|\n");
        for &i in f {
            let c = cost[i].map_or(f64::NAN, |c| c.median);
            let _ = writeln!(
                md,
                "| {} | {} | {} | {} | {:.0} % | {} | {} |",
                grid[i].label(),
                integrator_of(&grid[i].knobs()),
                fmt_dt(grid[i].dt()),
                sci(c),
                100.0 * cost[i].map_or(f64::NAN, |c| c.spread()),
                sci(acc[i].err[0]),
                sci(acc[i].err[1])
            );
        }
        md.push('\n');
    }
    let spreads: Vec<f64> = cost.iter().flatten().map(Timing::spread).collect();
    let mut sorted = spreads.clone();
    sorted.sort_by(f64::total_cmp);
    if !sorted.is_empty() {
        let _ = writeln!(
            md,
            "Run-to-run spread over all {} timed settings: median {:.0} %, worst {:.0} %. n = 1 has no omega_2 \
             and is left out of the front and the plots (its omega_1 error is in the CSV).\n",
            sorted.len(),
            100.0 * sorted[sorted.len() / 2],
            100.0 * sorted[sorted.len() - 1]
        );
    }
    report.md(&md);
    Ok(())
}

/// The `integrator=` value of a knob string.
fn integrator_of(knobs: &str) -> String {
    knobs.split(';').find_map(|kv| kv.strip_prefix("integrator=")).unwrap_or("").to_string()
}

/// `links=` value of a knob string.
fn links_of(knobs: &str) -> Option<usize> {
    knobs.split(';').find_map(|kv| kv.strip_prefix("links=")).and_then(|v| v.parse().ok())
}

/// A knob string without its `links=` entry: the settings of one N-sequence.
fn without_links(knobs: &str) -> String {
    knobs.split(';').filter(|kv| !kv.starts_with("links=")).collect::<Vec<_>>().join(";")
}

/// Where an N-sequence would reach the target, from its two finest members.
struct Extrapolation {
    /// The sequence (family and knobs without N).
    group: String,
    /// The two finest N measured.
    n: [usize; 2],
    /// Observed orders p of the error of omega_1, omega_2 (e ~ N^-p).
    order: [f64; 2],
    /// N where max(|err_1|, |err_2|) = TARGET.
    n_target: f64,
    /// Observed cost exponent q (cost ~ N^q) and the cost extrapolated to `n_target`.
    cost_exponent: f64,
    cost: f64,
}

fn extrapolate(
    grid: &[Box<dyn crate::families::Family>],
    acc: &[Accuracy],
    cost: &[Option<Timing>],
    family: &str,
) -> Option<Extrapolation> {
    let mut groups: Vec<(String, Vec<(usize, usize)>)> = Vec::new();
    for (i, s) in grid.iter().enumerate() {
        if s.family() != family || !acc[i].worst().is_finite() || cost[i].is_none() {
            continue;
        }
        let Some(n) = links_of(&s.knobs()) else { continue };
        let g = without_links(&s.knobs());
        match groups.iter_mut().find(|x| x.0 == g) {
            Some(x) => x.1.push((n, i)),
            None => groups.push((g, vec![(n, i)])),
        }
    }
    groups
        .into_iter()
        .filter_map(|(group, mut members)| {
            members.sort_unstable();
            let [(n1, i1), (n2, i2)] = members.get(members.len().checked_sub(2)?..)?.try_into().ok()?;
            let ratio = n2 as f64 / n1 as f64;
            let order = [0, 1].map(|k| (acc[i1].err[k].abs() / acc[i2].err[k].abs()).ln() / ratio.ln());
            let n_target = (0..2)
                .map(|k| n2 as f64 * (acc[i2].err[k].abs() / TARGET).max(1.0).powf(1.0 / order[k]))
                .fold(0.0, f64::max);
            let (c1, c2) = (cost[i1]?.median, cost[i2]?.median);
            let q = (c2 / c1).ln() / ratio.ln();
            let c = c2 * (n_target / n2 as f64).powf(q);
            (order.iter().all(|p| p.is_finite() && *p > 0.0) && c.is_finite()).then_some(Extrapolation {
                group,
                n: [n1, n2],
                order,
                n_target,
                cost_exponent: q,
                cost: c,
            })
        })
        .min_by(|a, b| a.cost.total_cmp(&b.cost))
}

/// The headline: CPU time to reach `TARGET` on omega_1 and omega_2,
/// cheapest MuJoCo chain / cheapest rapier chain / flexhub, with the
/// extrapolation for a family that does not reach it in the grid.
fn chains_headline(
    report: &mut Report,
    grid: &[Box<dyn crate::families::Family>],
    acc: &[Accuracy],
    cost: &[Option<Timing>],
    flexhub_any: Option<usize>,
    flexhub_static: Option<usize>,
    machine: &str,
) -> Result<String, ReportError> {
    let mut md = String::new();
    let reach = |family: &str| {
        (0..grid.len())
            .filter(|&i| grid[i].family() == family && cost[i].is_some() && acc[i].worst() <= TARGET)
            .min_by(|&a, &b| cost[a].map_or(0.0, |c| c.median).total_cmp(&cost[b].map_or(0.0, |c| c.median)))
    };
    // Plot: each chain N-sequence, error against cost.
    let mut series: Vec<Series> = Vec::new();
    let mut seen: Vec<String> = Vec::new();
    for (i, s) in grid.iter().enumerate() {
        if !s.family().ends_with("chain") {
            continue;
        }
        let g = format!("{}: {}", s.family(), without_links(&s.knobs()));
        if seen.contains(&g) {
            continue;
        }
        seen.push(g.clone());
        let mut pts: Vec<(f64, f64)> = (i..grid.len())
            .filter(|&j| {
                grid[j].family() == s.family() && without_links(&grid[j].knobs()) == without_links(&s.knobs())
            })
            .filter_map(|j| Some((cost[j]?.median, acc[j].worst())))
            .filter(|p| p.1.is_finite())
            .collect();
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        series.push(Series { label: g, points: pts });
    }
    let modal_static: Vec<(f64, f64)> = {
        let mut v: Vec<(f64, f64)> = (0..grid.len())
            .filter(|&i| grid[i].family() == "modal beam" && grid[i].knobs().contains("basis=static"))
            .filter_map(|i| Some((cost[i]?.median, acc[i].worst())))
            .filter(|p| p.1.is_finite())
            .collect();
        v.sort_by(|a, b| a.0.total_cmp(&b.0));
        let mut best = f64::INFINITY;
        v.retain(|p| {
            let keep = p.1 < 0.99 * best;
            if keep {
                best = p.1;
            }
            keep
        });
        v
    };
    series.push(Series { label: "modal beam, static basis: Pareto front".into(), points: modal_static });
    lines(
        &report.path("speed_chains.svg"),
        "eta = 10 in-plane, link chains: error vs cost (each curve: links N)",
        ("CPU s per simulated s", Scale::Log),
        ("max(|err omega_1|, |err omega_2|)", Scale::Log),
        &series,
    )?;

    let _ = writeln!(
        md,
        "**Headline: CPU time to reach <= {} % error on omega_1 and omega_2** (eta = 10, in-plane; CPU seconds \
         per simulated second of the cheapest setting that reaches it; all measured in this run; {machine}):\n",
        100.0 * TARGET
    );
    md.push_str("| family | cheapest setting | N | CPU s / sim s (median) | min - max over reps | err omega_1 | err omega_2 | ratio to flexhub (median) | ratio range |\n|---|---|---|---|---|---|---|---|---|\n");
    let mut rows = Vec::new();
    let base = flexhub_any.and_then(|i| cost[i]);
    let base_static = flexhub_static.and_then(|i| cost[i]);
    let mut ratios: Vec<(String, f64)> = Vec::new();
    let mut notes = String::new();
    for family in ["MuJoCo chain", "rapier chain", "rapier-hooked beam", "modal beam"] {
        let shown = if family == "modal beam" { "flexhub (modal beam)" } else { family };
        let best = if family == "modal beam" { flexhub_any } else { reach(family) };
        match (best, base) {
            (Some(i), Some(b)) => {
                let c = cost[i].unwrap_or(Timing { median: f64::NAN, min: f64::NAN, max: f64::NAN });
                let r = c.median / b.median;
                ratios.push((shown.to_string(), r));
                let _ = writeln!(
                    md,
                    "| {shown} | {} | {} | {} | {} - {} | {} | {} | {:.3} | {:.3} - {:.3} |",
                    grid[i].label(),
                    links_of(&grid[i].knobs()).map_or("-".into(), |n| n.to_string()),
                    sci(c.median),
                    sci(c.min),
                    sci(c.max),
                    sci(acc[i].err[0]),
                    sci(acc[i].err[1]),
                    r,
                    c.min / b.max,
                    c.max / b.min
                );
                rows.push(vec![
                    family.into(),
                    "measured".into(),
                    grid[i].label(),
                    grid[i].knobs(),
                    num(c.median),
                    num(c.min),
                    num(c.max),
                    num(acc[i].err[0]),
                    num(acc[i].err[1]),
                    num(r),
                ]);
            }
            (None, Some(b)) => match extrapolate(grid, acc, cost, family) {
                Some(x) => {
                    let r = x.cost / b.median;
                    ratios.push((format!("{shown} (extrapolated)"), r));
                    let limit = if family == "MuJoCo chain" && x.n_target > flexhub_mujoco::MAX_LINKS as f64 {
                        format!(
                            " — beyond MuJoCo 2.2.2's nesting limit of {} links, so not reachable at all",
                            flexhub_mujoco::MAX_LINKS
                        )
                    } else {
                        String::new()
                    };
                    let _ = writeln!(
                        md,
                        "| {shown} | none in the grid; extrapolated ({}) | {:.0} | {} (extrapolated) | | | | {:.3} | |",
                        x.group,
                        x.n_target,
                        sci(x.cost),
                        r
                    );
                    let _ = writeln!(
                        notes,
                        "* {shown}: no setting tried reaches {} %. From the two finest chains of the sequence `{}` \
                         (N = {} and {}), the observed orders of the omega_1 and omega_2 errors are p = {:.2} and \
                         {:.2} (the 1/N^2 of the discretisation); extrapolating e(N) = e({}) ({}/N)^p, the target \
                         needs N = {:.0}{limit}; the step cost grows as N^{:.2} between the two (per simulated \
                         second), giving {} CPU s per simulated second there.",
                        100.0 * TARGET,
                        x.group,
                        x.n[0],
                        x.n[1],
                        x.order[0],
                        x.order[1],
                        x.n[1],
                        x.n[1],
                        x.n_target,
                        x.cost_exponent,
                        sci(x.cost)
                    );
                    rows.push(vec![
                        family.into(),
                        "extrapolated".into(),
                        x.group.clone(),
                        format!(
                            "N={:.1};p1={:.3};p2={:.3};q={:.3}",
                            x.n_target, x.order[0], x.order[1], x.cost_exponent
                        ),
                        num(x.cost),
                        "n/a".into(),
                        "n/a".into(),
                        num(TARGET),
                        num(TARGET),
                        num(r),
                    ]);
                }
                None => {
                    let _ = writeln!(
                        md,
                        "| {shown} | none in the grid, no N-sequence to extrapolate | | | | | | | |"
                    );
                }
            },
            _ => {
                let _ =
                    writeln!(md, "| {shown} | n/a (no flexhub setting reaches the target) | | | | | | | |");
            }
        }
    }
    let _ = writeln!(md, "\n{notes}");
    let rt = |x: f64| if x >= 100.0 { format!("{x:.0}") } else { format!("{x:.3}") };
    if ratios.len() == 4 {
        let _ = writeln!(
            md,
            "**Ratio MuJoCo chain : rapier chain : flexhub beam through the rapier hook : flexhub = {} : {} : {} : 1** \
             (CPU time per simulated second at <= {} % on both frequencies; flexhub = {}).{}\n",
            rt(ratios[0].1),
            rt(ratios[1].1),
            rt(ratios[2].1),
            100.0 * TARGET,
            flexhub_any.map_or(String::new(), |i| grid[i].label()),
            match (flexhub_static, base_static, base) {
                (Some(i), Some(bs), Some(b)) => format!(
                    " Against flexhub's cheapest static-basis setting ({}, which needs no knowledge of the spin \
                     rate): {} : {} : {} : 1.",
                    grid[i].label(),
                    rt(ratios[0].1 * b.median / bs.median),
                    rt(ratios[1].1 * b.median / bs.median),
                    rt(ratios[2].1 * b.median / bs.median)
                ),
                _ => String::new(),
            }
        );
    }
    let _ = writeln!(md, "![link chains: error vs cost](speed_chains.svg)\n");
    report.csv(
        "timing_headline.csv",
        &[
            "family",
            "status",
            "setting",
            "knobs",
            "cpu_s_per_sim_s_median",
            "cpu_s_per_sim_s_min",
            "cpu_s_per_sim_s_max",
            "rel_err_omega1",
            "rel_err_omega2",
            "ratio_to_flexhub",
        ],
        &rows,
    )?;
    Ok(md)
}
