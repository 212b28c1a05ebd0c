//! The tables of section 5: every run (`extremes.csv`), the cost
//! (`timing_extremes.csv`) and the cases beyond the exact solver's range
//! (`extremes_out_of_range.csv`).

use super::grid::Extremes;
use super::Verdict;
use crate::cells::{Num, SettingCells, Value};
use crate::common::{rel_err, sci, time_steps};
use crate::families::{fmt_dt, settings, FamilyResult, Measured, ModeQuery};
use crate::output::num;
use flexhub_exact::{frequencies, Plane, Problem};
use serde::Serialize;
use std::fmt::Write as _;

/// Beyond the validated range of flexhub-exact: `(eta, alpha, mu)`.
const OUT_OF_RANGE: [(f64, f64, f64); 3] = [(2000.0, 0.0, 0.0), (10.0, 20.0, 0.0), (10.0, 0.0, 200.0)];

/// One run (`extremes.csv`).
#[derive(Serialize)]
struct RunRow {
    eta: Num,
    mu: Num,
    alpha: Num,
    setting: SettingCells,
    dt: String,
    /// The exact `omega_1`, or the exact solver's error.
    exact_omega1: Value,
    exact_omega2: Value,
    eigen_omega1: Value,
    eigen_sigma1: Value,
    eigen_rel_err1: Num,
    eigen_omega2: Value,
    eigen_sigma2: Value,
    eigen_rel_err2: Num,
    sim_omega1_rad_s: Value,
    sim_sigma1_per_s: Value,
    sim_rel_err1: Value,
    sim_steps1: usize,
    sim_omega2_rad_s: Value,
    sim_sigma2_per_s: Value,
    sim_rel_err2: Value,
    sim_steps2: usize,
    verdict: &'static str,
    reason: String,
}

/// The cost of one setting at one step (`timing_extremes.csv`).
#[derive(Serialize)]
struct TimingRow {
    setting: SettingCells,
    dt: String,
    s_per_step_median: Num,
    cpu_s_per_sim_s_median: Num,
    cpu_s_per_sim_s_min: Num,
    cpu_s_per_sim_s_max: Num,
    spread: Num,
}

/// One setting on one case beyond the exact solver's range
/// (`extremes_out_of_range.csv`).
#[derive(Serialize)]
struct OutOfRangeRow {
    eta: Num,
    mu: Num,
    alpha: Num,
    exact: String,
    setting: SettingCells,
    eigen_omega1_omega2: String,
}

/// The cells of a simulated mode: `omega`, `sigma`, relative error, steps.
fn sim_cells(sim: &FamilyResult<Measured>, err: impl Fn(&Measured) -> f64) -> (Value, Value, Value, usize) {
    match sim {
        Ok(m) => (Value::Num(m.omega), Value::Num(m.sigma), Value::Num(err(m)), m.steps),
        Err(_) => (Value::or_na(None), Value::or_na(None), Value::or_na(None), 0),
    }
}

impl Extremes {
    /// The eigen cells of mode `k` of setting `s` on case `c`: `omega`,
    /// `sigma`, and the relative error when the mode does not grow (the
    /// rapier estimate carries the implicit springs' damping, sigma < 0).
    fn eigen_cells(&self, c: usize, s: usize, k: usize) -> (Value, Value, Num) {
        let m = self.eigen_mode(c, s, k);
        let stable = m.is_some_and(|m| m.sigma <= 0.0);
        let err = if stable { rel_err(m.map(|m| m.omega), self.exact_omega(c, k)) } else { f64::NAN };
        (Value::or_na(m.map(|m| m.omega)), Value::or_na(m.map(|m| m.sigma)), Num(err))
    }

    fn run_row(&self, j: usize) -> RunRow {
        let (c, d, s) = self.jobs[j];
        let (eta, mu, alpha) = self.cases[c];
        let v = &self.verdicts[j];
        let exact_omega1 = match &self.exact[c] {
            Ok(e) => Value::Num(e[0]),
            Err(e) => Value::Text(format!("error: {e}")),
        };
        let sim_err = |k: usize| {
            move |m: &Measured| {
                let exact = self.exact_omega(c, k);
                if *v == Verdict::Stable {
                    rel_err(Some(m.omega * self.t_scale), exact)
                } else {
                    f64::NAN
                }
            }
        };
        let (eigen_omega1, eigen_sigma1, eigen_rel_err1) = self.eigen_cells(c, s, 0);
        let (eigen_omega2, eigen_sigma2, eigen_rel_err2) = self.eigen_cells(c, s, 1);
        let (sim_omega1_rad_s, sim_sigma1_per_s, sim_rel_err1, sim_steps1) =
            sim_cells(&self.sims[j][0], sim_err(0));
        let (sim_omega2_rad_s, sim_sigma2_per_s, sim_rel_err2, sim_steps2) =
            sim_cells(&self.sims[j][1], sim_err(1));
        RunRow {
            eta: Num(eta),
            mu: Num(mu),
            alpha: Num(alpha),
            setting: SettingCells::of(self.setting(d, s).as_ref()),
            dt: fmt_dt(self.dts[d]),
            exact_omega1,
            exact_omega2: Value::or_na(self.exact_omega(c, 1)),
            eigen_omega1,
            eigen_sigma1,
            eigen_rel_err1,
            eigen_omega2,
            eigen_sigma2,
            eigen_rel_err2,
            sim_omega1_rad_s,
            sim_sigma1_per_s,
            sim_rel_err1,
            sim_steps1,
            sim_omega2_rad_s,
            sim_sigma2_per_s,
            sim_rel_err2,
            sim_steps2,
            verdict: v.name(),
            reason: if let Verdict::Error(e) = v { e.clone() } else { String::new() },
        }
    }

    /// `extremes.csv`: every run, deterministic.
    pub fn run_rows(&self) -> Vec<impl serde::Serialize> {
        (0..self.jobs.len()).map(|j| self.run_row(j)).collect()
    }

    /// Times each setting at each step on the probe (the step does not
    /// depend on eta, alpha, mu: same matrix sizes): `timing_extremes.csv`,
    /// and the cost list of the README.
    pub fn timing_rows(&self) -> (Vec<impl serde::Serialize>, String) {
        let reps = 3;
        let min_seconds = if self.quick { 0.005 } else { 0.02 };
        let (mut rows, mut md) = (Vec::new(), String::new());
        for (s, name) in self.names.iter().enumerate() {
            let mut parts = Vec::new();
            for (d, &dt) in self.dts.iter().enumerate() {
                let setting = self.setting(d, s);
                let t = setting
                    .stepper(&self.probe)
                    .and_then(|mut st| time_steps(&mut *st, 100, min_seconds, reps));
                match t {
                    Ok((t, _)) => {
                        let c = t.per(dt);
                        parts.push(format!("{} s at dt = {}", sci(c.median), fmt_dt(dt)));
                        rows.push(TimingRow {
                            setting: SettingCells::of(setting.as_ref()),
                            dt: fmt_dt(dt),
                            s_per_step_median: Num(t.median),
                            cpu_s_per_sim_s_median: Num(c.median),
                            cpu_s_per_sim_s_min: Num(c.min),
                            cpu_s_per_sim_s_max: Num(c.max),
                            spread: Num(c.spread()),
                        });
                    }
                    Err(e) => parts.push(format!("error {e} at dt = {}", fmt_dt(dt))),
                }
            }
            let _ = writeln!(md, "{name}: {}.\n", parts.join(", "));
        }
        (rows, md)
    }
}

/// Beyond the validated range: what the exact solver says, and each
/// setting's own answer (`extremes_out_of_range.csv`, and the README's table rows).
pub(super) fn out_of_range() -> (Vec<impl serde::Serialize>, String) {
    let (mut rows, mut md) = (Vec::new(), String::new());
    for &(eta, alpha, mu) in &OUT_OF_RANGE {
        let ex = Problem::new(Plane::InPlane, eta, alpha, mu).and_then(|p| frequencies(&p, 2));
        let ex_text = match &ex {
            Ok(s) => format!("{} / {}", num(s.omega[0]), num(s.omega[1])),
            Err(e) => format!("error: {e}"),
        };
        for s in settings::extremes(1e-3) {
            let eig = s.frequencies_at(&ModeQuery { plane: Plane::InPlane, alpha, mu, modes: 2 }, eta);
            let eig_text = match &eig {
                Ok(v) => v
                    .iter()
                    .map(|m| if m.sigma > 0.0 { format!("sigma = {}", num(m.sigma)) } else { num(m.omega) })
                    .collect::<Vec<_>>()
                    .join(" / "),
                Err(e) => format!("error: {e}"),
            };
            let _ = writeln!(md, "| {eta} | {mu} | {alpha} | {ex_text} | {} | {eig_text} |", s.label());
            rows.push(OutOfRangeRow {
                eta: Num(eta),
                mu: Num(mu),
                alpha: Num(alpha),
                exact: ex_text.clone(),
                setting: SettingCells::of(s.as_ref()),
                eigen_omega1_omega2: eig_text,
            });
        }
    }
    (rows, md)
}
