//! Section 4: speed against accuracy at `eta = 10`, in-plane: for every
//! knob setting, the error of the simulated `omega_1`, `omega_2` against
//! the exact ones, and the CPU time per simulated second; the Pareto front.
//!
//! Errors are deterministic (`speed_accuracy.csv`); timings are not and
//! live only in `timing_speed*.csv` and the README text.

use crate::common::{machine, progress, rel_err, sci, time_steps, Timing};
use crate::family::{fmt_dt, settings, SpinCase};
use crate::output::{num, Report};
use crate::plot::{lines, Scale, Series};
use crate::spinup::kane_scene;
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
    sim: [Result<(f64, f64), String>; 2],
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
            let eig = s
                .frequencies(Plane::InPlane, 0.0, 0.0, &[ETA], 2)
                .pop()
                .and_then(Result::ok)
                .unwrap_or_default();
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
    let mut timings: Vec<Result<(Timing, usize), String>> = Vec::new();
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
         speed-tuned basis can do). Command: `flexhub report{}` (section 4). \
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
    let any = cheapest(&|_| true);
    let stat = cheapest(&|i| grid[i].knobs().contains("basis=static"));
    let _ = writeln!(
        md,
        "**Headline: cheapest modal-beam setting with <= {} % error on both omega_1 and omega_2**: {}. \
         In the static basis (no knowledge of the spin rate): {}.\n",
        100.0 * TARGET,
        any.map_or("none in the grid".into(), describe),
        stat.map_or("none in the grid".into(), describe)
    );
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
