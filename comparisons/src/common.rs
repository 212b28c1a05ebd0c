//! Helpers shared by the model sections: progress bars, timing, the
//! machine description, errors against the exact solution.

use crate::families::FamilyResult;
use crate::ReportOptions;
use indicatif::{ProgressBar, ProgressStyle};
use std::time::Instant;

/// A progress bar on stderr, hidden unless `options.progress`.
pub fn progress(options: &ReportOptions, len: usize, what: &str) -> ProgressBar {
    if !options.progress {
        return ProgressBar::hidden();
    }
    let bar = ProgressBar::new(len as u64);
    if let Ok(style) = ProgressStyle::with_template("{msg:>28} [{bar:40}] {pos}/{len} {elapsed}") {
        bar.set_style(style.progress_chars("=> "));
    }
    bar.set_message(what.to_string());
    bar
}

/// Relative error `(model - exact) / exact` (`NaN` if either is missing).
#[must_use]
pub fn rel_err(model: Option<f64>, exact: Option<f64>) -> f64 {
    match (model, exact) {
        (Some(m), Some(e)) if e != 0.0 => (m - e) / e,
        _ => f64::NAN,
    }
}

/// A number for a table: 3 significant digits, `n/a` for NaN.
#[must_use]
pub fn sci(x: f64) -> String {
    if x.is_nan() {
        "n/a".into()
    } else if x == 0.0 {
        "0".into()
    } else {
        format!("{x:.2e}")
    }
}

/// Median and spread of repeated timings.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Timing {
    /// Median \[s\].
    pub median: f64,
    /// Fastest repetition \[s\].
    pub min: f64,
    /// Slowest repetition \[s\].
    pub max: f64,
}

impl Timing {
    /// Summary of `samples` (non-empty).
    #[must_use]
    pub fn of(mut samples: Vec<f64>) -> Self {
        samples.sort_by(f64::total_cmp);
        let k = samples.len();
        let median = if k % 2 == 1 { samples[k / 2] } else { 0.5 * (samples[k / 2 - 1] + samples[k / 2]) };
        Self { median, min: samples[0], max: samples[k - 1] }
    }

    /// The timing divided by `dt`: seconds per step become CPU seconds per
    /// simulated second.
    #[must_use]
    pub fn per(self, dt: f64) -> Self {
        Self { median: self.median / dt, min: self.min / dt, max: self.max / dt }
    }

    /// Nothing measured (every field `NaN`).
    pub const NONE: Self = Self { median: f64::NAN, min: f64::NAN, max: f64::NAN };

    /// Run-to-run spread `(max - min) / median`.
    #[must_use]
    pub fn spread(&self) -> f64 {
        (self.max - self.min) / self.median
    }
}

/// Wall-clock seconds per call of `step`: the step count is doubled from
/// `min_steps` until one repetition lasts at least `min_seconds` (these
/// calibration runs are the warm-up), then `reps` repetitions of that
/// count are timed on this thread. Returns the per-step timing and the
/// step count of a repetition.
///
/// # Errors
/// The first step error.
pub fn time_steps(
    step: &mut dyn FnMut() -> FamilyResult<()>,
    min_steps: usize,
    min_seconds: f64,
    reps: usize,
) -> FamilyResult<(Timing, usize)> {
    let mut steps = min_steps.max(1);
    loop {
        let t = Instant::now();
        for _ in 0..steps {
            step()?;
        }
        if t.elapsed().as_secs_f64() >= min_seconds || steps >= 1 << 26 {
            break;
        }
        steps *= 2;
    }
    let mut samples = Vec::with_capacity(reps);
    for _ in 0..reps {
        let t = Instant::now();
        for _ in 0..steps {
            step()?;
        }
        samples.push(t.elapsed().as_secs_f64() / steps as f64);
    }
    Ok((Timing::of(samples), steps))
}

/// One line describing the machine and build: CPU model, logical CPUs,
/// load average at the time, build profile.
#[must_use]
pub fn machine() -> String {
    let cpu = std::fs::read_to_string("/proc/cpuinfo")
        .ok()
        .and_then(|t| {
            t.lines()
                .find(|l| l.starts_with("model name"))
                .and_then(|l| l.split_once(':'))
                .map(|(_, v)| v.trim().to_string())
        })
        .unwrap_or_else(|| "unknown CPU".into());
    let nproc = std::thread::available_parallelism().map_or(0, std::num::NonZeroUsize::get);
    let load = std::fs::read_to_string("/proc/loadavg")
        .ok()
        .map(|t| t.split_whitespace().take(3).collect::<Vec<_>>().join(" "))
        .unwrap_or_else(|| "unknown".into());
    let profile = if cfg!(debug_assertions) { "debug (debug assertions on)" } else { "release (optimised)" };
    format!(
        "{cpu}, {nproc} logical CPUs (nproc), load average {load} at the start of the timings; \
         build profile: {profile}; timings by `std::time::Instant` on one thread"
    )
}
