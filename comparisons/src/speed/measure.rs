//! What section 4 measures: every setting's accuracy (deterministic, in
//! parallel) and cost (timed, serially), and their rows.

use super::{integrator_of, ETA, TARGET};
use crate::cells::{Num, SettingCells, Value};
use crate::common::{machine, progress, rel_err, sci, time_steps, Timing};
use crate::families::{fmt_dt, kane_scene, settings, Family, FamilyResult, ModeQuery, SpinCase};
use crate::{ReportError, ReportOptions};
use flexhub_exact::{frequencies, Plane, Problem};
use rayon::prelude::*;
use serde::Serialize;

/// Accuracy of one setting.
pub(super) struct Accuracy {
    /// Simulated `omega_k`, `sigma_k` \[rad/s\] or the reason there is none.
    pub sim: [FamilyResult<(f64, f64)>; 2],
    /// Relative errors of the simulated frequencies.
    pub err: [f64; 2],
    /// Relative errors of the semi-discrete model (eigen-analysis, no time error).
    pub eigen_err: [f64; 2],
}

impl Accuracy {
    /// `max(|err_1|, |err_2|)`, NaN when either is missing.
    pub fn worst(&self) -> f64 {
        if self.err.iter().any(|e| e.is_nan()) {
            f64::NAN
        } else {
            self.err[0].abs().max(self.err[1].abs())
        }
    }
}

/// Everything section 4 measured, per setting of the grid.
pub(super) struct Speed {
    pub grid: Vec<Box<dyn Family>>,
    /// The test point.
    pub case: SpinCase,
    /// Exact `omega_1, omega_2` \[rad/s\].
    pub exact: [f64; 2],
    pub acc: Vec<Accuracy>,
    /// Seconds per step and steps per repetition, or the step's error.
    pub timings: Vec<FamilyResult<(Timing, usize)>>,
    /// CPU seconds per simulated second.
    pub cost: Vec<Option<Timing>>,
    /// [`machine`]'s description.
    pub machine: String,
    pub reps: usize,
    pub min_seconds: f64,
    pub max_steps: usize,
}

/// One setting's accuracy (`speed_accuracy.csv`).
#[derive(Serialize)]
struct AccuracyRow {
    setting: SettingCells,
    dt: String,
    omega1_sim: Value,
    sigma1_sim: Value,
    rel_err_omega1: Num,
    rel_err_omega1_space_only: Num,
    omega2_sim: Value,
    sigma2_sim: Value,
    rel_err_omega2: Num,
    rel_err_omega2_space_only: Num,
}

/// One setting's cost (`timing_speed.csv`).
#[derive(Serialize)]
struct TimingRow {
    setting: SettingCells,
    dt: String,
    steps_per_rep: String,
    reps: usize,
    s_per_step_median: Value,
    cpu_s_per_sim_s_median: Value,
    cpu_s_per_sim_s_min: Value,
    cpu_s_per_sim_s_max: Value,
    spread: Value,
    rel_err_omega1: Num,
    rel_err_omega2: Num,
}

impl Speed {
    /// Accuracy in parallel (deterministic), then timings on one thread.
    pub fn measure(options: &ReportOptions) -> Result<Self, ReportError> {
        let scene = kane_scene()?;
        let case = SpinCase::nondimensional(&scene, Plane::InPlane, ETA, 0.0, 0.0);
        let t = case.time_scale();
        let ex = frequencies(&Problem::new(Plane::InPlane, ETA, 0.0, 0.0)?, 2)?;
        let grid = settings::speed_grid(options.quick, ETA);
        let max_steps = if options.quick { 20_000 } else { 200_000 };
        let bar = progress(options, grid.len(), "4 speed: accuracy");
        let query = ModeQuery { plane: Plane::InPlane, alpha: 0.0, mu: 0.0, modes: 2 };
        let exact = [ex.omega[0] / t, ex.omega[1] / t];
        let acc: Vec<Accuracy> = grid
            .par_iter()
            .map(|s| {
                let sim = [1, 2].map(|k| s.free_vibration(&case, k, max_steps).map(|m| (m.omega, m.sigma)));
                let err = [0, 1].map(|k| rel_err(sim[k].as_ref().ok().map(|m| m.0), Some(exact[k])));
                let eig = s.frequencies_at(&query, ETA).unwrap_or_default();
                let eigen_err = [0, 1].map(|k| rel_err(eig.get(k).map(|m| m.omega), Some(ex.omega[k])));
                bar.inc(1);
                Accuracy { sim, err, eigen_err }
            })
            .collect();
        bar.finish_and_clear();
        // Timings, serial (one thread, nothing else of ours running).
        let machine = machine();
        let reps = if options.quick { 3 } else { 7 };
        let min_seconds = if options.quick { 0.005 } else { 0.02 };
        let bar = progress(options, grid.len(), "4 speed: timing");
        let mut timings = Vec::new();
        for s in &grid {
            timings
                .push(s.stepper(&case).and_then(|mut step| time_steps(&mut *step, 100, min_seconds, reps)));
            bar.inc(1);
        }
        bar.finish_and_clear();
        // CPU s per simulated s = s per step / dt.
        let cost =
            grid.iter().zip(&timings).map(|(s, t)| t.as_ref().ok().map(|(t, _)| t.per(s.dt()))).collect();
        Ok(Self { grid, case, exact, acc, timings, cost, machine, reps, min_seconds, max_steps })
    }

    fn accuracy_row(&self, i: usize) -> AccuracyRow {
        let (s, a) = (&self.grid[i], &self.acc[i]);
        let sim = |k: usize| match &a.sim[k] {
            Ok((w, sg)) => (Value::Num(*w), Value::Num(*sg)),
            Err(e) => (Value::Text(format!("n/a: {e}")), Value::or_na(None)),
        };
        let ((omega1_sim, sigma1_sim), (omega2_sim, sigma2_sim)) = (sim(0), sim(1));
        AccuracyRow {
            setting: SettingCells::of(s.as_ref()),
            dt: fmt_dt(s.dt()),
            omega1_sim,
            sigma1_sim,
            rel_err_omega1: Num(a.err[0]),
            rel_err_omega1_space_only: Num(a.eigen_err[0]),
            omega2_sim,
            sigma2_sim,
            rel_err_omega2: Num(a.err[1]),
            rel_err_omega2_space_only: Num(a.eigen_err[1]),
        }
    }

    /// `speed_accuracy.csv`.
    pub fn accuracy_rows(&self) -> Vec<impl Serialize> {
        (0..self.grid.len()).map(|i| self.accuracy_row(i)).collect()
    }

    /// `timing_speed.csv`.
    pub fn timing_rows(&self) -> Vec<impl Serialize> {
        let cell = |i: usize, f: &dyn Fn(&Timing) -> f64| Value::or_na(self.cost[i].as_ref().map(f));
        (0..self.grid.len())
            .map(|i| {
                let (steps_per_rep, s_per_step_median) = match &self.timings[i] {
                    Ok((t, steps)) => (steps.to_string(), Value::Num(t.median)),
                    Err(e) => (format!("error: {e}"), Value::or_na(None)),
                };
                TimingRow {
                    setting: SettingCells::of(self.grid[i].as_ref()),
                    dt: fmt_dt(self.grid[i].dt()),
                    steps_per_rep,
                    reps: self.reps,
                    s_per_step_median,
                    cpu_s_per_sim_s_median: cell(i, &|c| c.median),
                    cpu_s_per_sim_s_min: cell(i, &|c| c.min),
                    cpu_s_per_sim_s_max: cell(i, &|c| c.max),
                    spread: cell(i, &Timing::spread),
                    rel_err_omega1: Num(self.acc[i].err[0]),
                    rel_err_omega2: Num(self.acc[i].err[1]),
                }
            })
            .collect()
    }

    /// Median CPU s per simulated s of setting `i` (`NaN` if untimed).
    pub fn median(&self, i: usize) -> f64 {
        self.cost[i].map_or(f64::NAN, |c| c.median)
    }

    /// Setting `i` is a standalone modal beam.
    pub fn is_modal(&self, i: usize) -> bool {
        self.grid[i].family() == "modal beam"
    }

    /// Setting `i` uses the static basis.
    pub fn is_static(&self, i: usize) -> bool {
        self.grid[i].knobs().contains("basis=static")
    }

    /// The timed setting with the least cost among those within
    /// [`TARGET`] on both frequencies that pass `keep`.
    pub fn cheapest(&self, keep: &dyn Fn(usize) -> bool) -> Option<usize> {
        (0..self.grid.len())
            .filter(|&i| self.cost[i].is_some() && self.acc[i].worst() <= TARGET && keep(i))
            .min_by(|&a, &b| self.median(a).total_cmp(&self.median(b)))
    }

    /// One sentence on setting `i`: label, integrator, step, cost, errors.
    pub fn describe(&self, i: usize) -> String {
        let c = self.cost[i].unwrap_or(Timing::NONE);
        format!(
            "{} with {} at dt = {}: {} CPU s per simulated s (spread {:.0} %), errors {} / {}",
            self.grid[i].label(),
            integrator_of(&self.grid[i].knobs()),
            fmt_dt(self.grid[i].dt()),
            sci(c.median),
            100.0 * c.spread(),
            sci(self.acc[i].err[0]),
            sci(self.acc[i].err[1])
        )
    }

    /// The section's opening paragraphs: what is measured and how.
    pub fn intro(&self, options: &ReportOptions) -> String {
        let mut md = String::from("## 4. Speed against accuracy (eta = 10, in-plane)\n\n");
        md.push_str(&format!(
            "The Kane beam of `models/kane.toml` spinning at constant Omega = {:.4} rad/s (eta = {ETA}, alpha = mu = 0); \
             exact in-plane omega_1 = {:.6} rad/s, omega_2 = {:.6} rad/s. For each setting of the knobs (modes n, \
             step dt, integrator, basis) the error comes from a **simulated free vibration**: the beam starts in the \
             discrete model's k-th mode, is stepped at constant spin for about one radian of that mode's phase \
             (at least 200 steps, at most {}), and the one-step map of the modal coordinate is fitted \
             (its eigenvalue `lambda` gives omega = arg(lambda)/dt and the growth ln|lambda|/dt); this measures \
             the space error of the n-mode model and the time error of the integrator together \
             (`rel_err_omega*_space_only` in the CSV is the eigen-analysis of the semi-discrete model alone). Cost: \
             thread CPU seconds (`CLOCK_THREAD_CPUTIME_ID`, so other processes on the machine do not count) of \
             the bare step loop per simulated second, {} repetitions of a step count calibrated (by doubling, \
             which doubles as the warm-up) to last at least {} ms; median and spread `(max - min)/median`; a \
             setting whose spread exceeds {:.0} % is timed again with twice the steps, at most {} times. The \
             rotating basis \
             is designed at this very eta, so it is exact in space by construction (an upper bound on what a \
             speed-tuned basis can do). The link chains: the MuJoCo chain's error is that of its linearised \
             step map at steady spin (`mjd_transitionFD`; omega = arg(lambda)/dt of mode k, which is what its \
             simulation does in the linear range, Euler's phase error included; `rel_err_omega*_space_only` is the \
             chain's own frequency without it); the rapier chain's is its step map linearised at steady spin, \
             each mode identified by its shape (omega = Im s; the `space_only` column is |s|, which includes the \
             time error as well). Their knobs are the links N (MuJoCo also its step, as a fraction of semi-implicit Euler's \
             limit 2/omega_max, and its integrator). The rapier-hooked beam is the modal beam (static or rotating \
             basis, implicit midpoint) attached through `flexhub_rapier::flex_body` to a kinematic rapier hub, each step \
             the hook's step then rapier's (`PhysicsWorld::step` of the one-body world): its error is the \
             standalone beam's, its cost what a game pays for it. Command: `flexhub report{}` (section 4). \
             Data: `speed_accuracy.csv` (deterministic), `timing_speed.csv`, `timing_speed_pareto.csv`.\n\n",
            self.case.omega,
            self.exact[0],
            self.exact[1],
            self.max_steps,
            self.reps,
            1e3 * self.min_seconds,
            100.0 * crate::common::MAX_SPREAD,
            crate::common::RETIMES,
            if options.quick { " --quick" } else { "" }
        ));
        md.push_str(&format!("**Machine**: {}.\n\n", self.machine));
        md.push_str(
            "![error vs cost, midpoint](speed_midpoint.svg) ![error vs cost, generalized-alpha](speed_genalpha.svg)\n\n",
        );
        md
    }

    /// The run-to-run spread over every timed setting.
    pub fn spread_text(&self) -> String {
        let mut sorted: Vec<f64> = self.cost.iter().flatten().map(Timing::spread).collect();
        sorted.sort_by(f64::total_cmp);
        if sorted.is_empty() {
            return String::new();
        }
        let over = sorted.iter().filter(|&&x| x > crate::common::MAX_SPREAD).count();
        format!(
            "Run-to-run spread over all {} timed settings: median {:.0} %, worst {:.0} %; {over} of them above \
             the {:.0} % bound after re-timing. n = 1 has no omega_2 and is left out of the front and the \
             plots (its omega_1 error is in the CSV).\n\n",
            sorted.len(),
            100.0 * sorted[sorted.len() / 2],
            100.0 * sorted[sorted.len() - 1],
            100.0 * crate::common::MAX_SPREAD,
        )
    }
}
