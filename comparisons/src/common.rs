//! Helpers shared by the model sections: progress bars, timing, the
//! machine description, errors against the exact solution.

use crate::families::{FamilyError, FamilyResult, Stepper};
use crate::ReportOptions;
use indicatif::{ProgressBar, ProgressStyle};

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

/// The largest run-to-run spread `(max - min) / median` a reported timing
/// may have (issue 15): a setting whose repetitions spread more is timed
/// again with twice the steps per repetition, up to [`RETIMES`] times.
pub const MAX_SPREAD: f64 = 0.4;

/// How many times a setting is re-timed with longer repetitions before
/// its timing is reported with the spread it has.
pub const RETIMES: usize = 4;

/// Thread CPU seconds since an arbitrary start (`CLOCK_THREAD_CPUTIME_ID`
/// through the `cpu-time` crate): time this thread ran, not the wall
/// clock, so other processes on a loaded machine do not count.
fn thread_seconds() -> FamilyResult<f64> {
    cpu_time::ThreadTime::try_now()
        .map(|t| t.as_duration().as_secs_f64())
        .map_err(|_| FamilyError::Unsupported("this platform gives no thread CPU clock"))
}

/// Thread CPU seconds of `steps` calls of `step`.
fn run(step: &mut dyn FnMut() -> FamilyResult<()>, steps: usize) -> FamilyResult<f64> {
    let start = thread_seconds()?;
    for _ in 0..steps {
        step()?;
    }
    Ok(thread_seconds()? - start)
}

/// Thread CPU seconds per call of `step`: the step count is doubled from
/// `min_steps` until one repetition lasts at least `min_seconds` (these
/// calibration runs are the warm-up), then `reps` repetitions of that
/// count are timed; while their spread exceeds [`MAX_SPREAD`] the count
/// is doubled and all `reps` are timed again (at most [`RETIMES`] times).
/// Returns the per-step timing and the step count of a repetition.
///
/// # Errors
/// The first step error; [`FamilyError::Unsupported`] without a thread clock.
pub fn time_steps(
    step: &mut dyn FnMut() -> FamilyResult<()>,
    min_steps: usize,
    min_seconds: f64,
    reps: usize,
) -> FamilyResult<(Timing, usize)> {
    const MAX_STEPS: usize = 1 << 26;
    let mut steps = min_steps.max(1);
    while run(step, steps)? < min_seconds && steps < MAX_STEPS {
        steps *= 2;
    }
    let mut retimes = 0;
    loop {
        let samples =
            (0..reps.max(1)).map(|_| run(step, steps).map(|t| t / steps as f64)).collect::<Result<_, _>>()?;
        let timing = Timing::of(samples);
        if timing.spread() <= MAX_SPREAD || retimes == RETIMES || steps >= MAX_STEPS {
            return Ok((timing, steps));
        }
        retimes += 1;
        steps *= 2;
    }
}

/// Thread CPU seconds per step of each of `steppers`, measured in
/// interleaved rounds so that a slow change of the machine's load (which
/// thread CPU time still feels, through shared caches and cores) falls on
/// every setting alike: each stepper's step count is calibrated as in
/// [`time_steps`], then `reps` rounds time every stepper once in turn;
/// while some stepper's spread exceeds [`MAX_SPREAD`], its step count is
/// doubled and all rounds are timed again (at most [`RETIMES`] times).
/// Ratios between the steppers are what this measures best.
///
/// # Errors
/// Per stepper, its first step error; [`FamilyError::Unsupported`]
/// without a thread clock.
pub fn time_interleaved(
    steppers: &mut [Stepper<'_>],
    min_seconds: f64,
    reps: usize,
) -> Vec<FamilyResult<Timing>> {
    let mut steps: Vec<FamilyResult<usize>> =
        steppers.iter_mut().map(|s| time_steps(&mut **s, 100, min_seconds, 1).map(|(_, n)| n)).collect();
    let mut retimes = 0;
    loop {
        let mut samples: Vec<FamilyResult<Vec<f64>>> = steps.iter().map(|_| Ok(Vec::new())).collect();
        for _ in 0..reps.max(1) {
            for ((step, n), acc) in steppers.iter_mut().zip(&steps).zip(&mut samples) {
                let (Ok(n), Ok(v)) = (n, acc.as_mut()) else { continue };
                match run(&mut **step, *n) {
                    Ok(t) => v.push(t / *n as f64),
                    Err(e) => *acc = Err(e),
                }
            }
        }
        let timings: Vec<FamilyResult<Timing>> =
            steps.iter().zip(samples).map(|(n, v)| n.clone().and_then(|_| v.map(Timing::of))).collect();
        let wide = |t: &FamilyResult<Timing>| t.as_ref().is_ok_and(|t| t.spread() > MAX_SPREAD);
        if retimes == RETIMES || !timings.iter().any(wide) {
            return timings;
        }
        for (n, t) in steps.iter_mut().zip(&timings) {
            if let (Ok(n), true) = (n.as_mut(), wide(t)) {
                *n *= 2;
            }
        }
        retimes += 1;
    }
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
         build profile: {profile}; timings are thread CPU time (`CLOCK_THREAD_CPUTIME_ID`) on one thread"
    )
}
