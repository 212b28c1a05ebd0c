//! The spin-up experiment: its sub-step rule, its clock and its rows,
//! shared by every backend (modal beam, hooked beam, rapier and MuJoCo
//! chains), and the modal beam's own spin-up driver.
//!
//! Every backend reports one [`SpinUpRow`] per [`SPINUP_OUTPUT_INTERVAL`]
//! and steps with the largest `h = 0.01 s / k <= dt` ([`substeps`]), so
//! rows of different models line up sample for sample.
//!
//! ```
//! use flexhub_beam::{spinup, Model, Scene};
//!
//! let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml"))?;
//! let rows = spinup(&scene, Model::Stiffened, 1e-3, 0.1, 2)?;
//! assert_eq!(rows.len(), 11);
//! assert!((rows[10].t - 0.1).abs() < 1e-15);
//! # Ok::<(), flexhub_beam::BeamError>(())
//! ```

use serde::Serialize;

use crate::integrate::Integrator;
use crate::scene::Scene;
use crate::BeamError;
use crate::{Basis, FlexBeam, Model, SpinProfile};
use flexhub_check::{non_negative, positive, ParamError};

/// Interval between output rows of a spin-up \[s\].
pub const SPINUP_OUTPUT_INTERVAL: f64 = 0.01;

/// Most time steps one run may take (about a minute of stepping a 4-mode
/// beam): a spin-up of any backend, and `flexhub simulate`'s scenes
/// (`flexhub_scene`); longer requests are refused, not run ([`check_step_budget`]).
pub const SPINUP_MAX_STEPS: u64 = 100_000_000;

/// The one step budget of a run of `intervals` output intervals of
/// `steps_per_interval` steps each, both whole numbers as `f64` (so a
/// tiny `dt` or a huge `t_end` is refused before any count overflows).
///
/// # Errors
/// [`ParamError`] naming `dt` (with `dt`) if one interval alone takes more
/// than [`SPINUP_MAX_STEPS`], else `t_end` (with `t_end`) if the run does.
///
/// ```
/// use flexhub_beam::check_step_budget;
/// assert!(check_step_budget(10.0, 100.0, (1e-3, 1.0)).is_ok());
/// assert!(check_step_budget(1e7, 1e3, (1e-9, 10.0)).is_err());
/// ```
pub fn check_step_budget(
    steps_per_interval: f64,
    intervals: f64,
    (dt, t_end): (f64, f64),
) -> Result<(), ParamError> {
    let max = SPINUP_MAX_STEPS as f64;
    if steps_per_interval * intervals > max {
        let (name, value) = if steps_per_interval > max { ("dt", dt) } else { ("t_end", t_end) };
        return Err(ParamError::rule(
            name,
            value,
            "the run would take more than SPINUP_MAX_STEPS = 1e8 steps",
        ));
    }
    Ok(())
}

/// One output row of a spin-up, whichever model produced it.
#[derive(Debug, Clone, Copy, PartialEq, Serialize)]
pub struct SpinUpRow {
    /// Time \[s\].
    pub t: f64,
    /// Tip deflection in the rotating frame, in the direction of rotation \[m\].
    pub tip_inplane: f64,
    /// Axial tip displacement (foreshortening), positive outward \[m\].
    pub tip_axial: f64,
    /// Tip deflection normal to the plane of rotation (along the spin
    /// axis) \[m\]; 0 for the planar link chains, which have no such
    /// freedom (they refuse a scene with gravity).
    pub tip_outofplane: f64,
}

/// The peak of a spin-up as the report takes it: the `tip_inplane` of the
/// row of largest magnitude (0 for no rows) \[m\].
///
/// ```
/// use flexhub_beam::{peak_tip_inplane, SpinUpRow};
/// let row = |tip_inplane| SpinUpRow { t: 0.0, tip_inplane, tip_axial: 0.0, tip_outofplane: 0.0 };
/// assert_eq!(peak_tip_inplane(&[row(0.1), row(-0.3), row(0.2)]), -0.3);
/// ```
#[must_use]
pub fn peak_tip_inplane(rows: &[SpinUpRow]) -> f64 {
    rows.iter().map(|r| r.tip_inplane).fold(0.0, |a: f64, b| if b.abs() > a.abs() { b } else { a })
}

/// The sub-step rule: the number `k >= 1` of equal steps per output
/// interval, the smallest with `interval / k <= dt`, i.e. the step
/// `interval / k` is the largest divisor of the interval not above `dt`.
///
/// A `dt` that divides the interval to round-off (`0.01 / 3` for
/// `interval = 0.01`) gives exactly that divisor: the quotient is shrunk by
/// a relative `1e-12` before rounding up, so `interval / dt = 3.0000000000000004`
/// counts as 3. `dt >= interval` gives 1. The result is a whole number as
/// `f64`, unbounded (a tiny `dt` gives a huge count: compare it with a step
/// budget before converting); a non-positive or NaN `dt` is the caller's
/// to refuse (it gives infinity or 1).
///
/// ```
/// use flexhub_beam::substeps;
///
/// assert_eq!(substeps(0.01, 1e-3), 10.0);
/// assert_eq!(substeps(0.01, 0.01 / 3.0), 3.0);
/// assert_eq!(substeps(0.01, 0.004), 3.0); // 0.01 / 3 <= 0.004 < 0.01 / 2
/// assert_eq!(substeps(0.01, 1.0), 1.0);
/// ```
#[must_use]
pub fn substeps(interval: f64, dt: f64) -> f64 {
    ((interval / dt) * (1.0 - 1e-12)).ceil().max(1.0)
}

/// The time grid of one spin-up run: `rows` rows every
/// [`SPINUP_OUTPUT_INTERVAL`] from `t = 0`, each after `substeps` steps of `h`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SpinUpClock {
    /// Steps per output interval ([`substeps`]).
    pub substeps: usize,
    /// Output rows, the first at `t = 0`.
    pub rows: usize,
    /// Step \[s\]: `SPINUP_OUTPUT_INTERVAL / substeps`.
    pub h: f64,
}

impl SpinUpClock {
    /// The grid for a requested step `dt` \[s\] up to `t_end` \[s\] (rows at
    /// every whole interval up to `t_end`, to a relative `1e-9`).
    ///
    /// # Errors
    /// A [`ParamError`] for a non-finite or non-positive `dt`, a negative
    /// or non-finite `t_end`, or a run of more than [`SPINUP_MAX_STEPS`]
    /// steps (naming `dt` if one interval alone needs more, else `t_end`).
    pub fn new(dt: f64, t_end: f64) -> Result<Self, ParamError> {
        positive("dt", dt)?;
        non_negative("t_end", t_end)?;
        // Step and row counts in f64 first: a tiny `dt` or a huge `t_end`
        // must be refused, not loop for ever or overflow the row count.
        let sub = substeps(SPINUP_OUTPUT_INTERVAL, dt);
        let rows = (t_end / SPINUP_OUTPUT_INTERVAL + 1e-9).floor() + 1.0;
        check_step_budget(sub, rows - 1.0, (dt, t_end))?;
        let (substeps, rows) = (sub as usize, rows as usize);
        Ok(Self { substeps, rows, h: SPINUP_OUTPUT_INTERVAL / substeps as f64 })
    }

    /// Start time of step `s` (`0..substeps`) of the interval ending at row
    /// `r >= 1` \[s\], computed afresh (no drift from summing `h`).
    #[must_use]
    pub fn step_start(&self, r: usize, s: usize) -> f64 {
        (r - 1) as f64 * SPINUP_OUTPUT_INTERVAL + s as f64 * self.h
    }

    /// Runs the grid on `state`: `sample` gives `(tip_inplane, tip_axial, tip_outofplane)`
    /// at `t = 0` and after every interval, `step(state, t0)` takes one step
    /// of [`Self::h`] from `t0` ([`Self::step_start`]).
    ///
    /// # Errors
    /// The first error of `step` or `sample`.
    pub fn run<S, E>(
        &self,
        state: &mut S,
        mut step: impl FnMut(&mut S, f64) -> Result<(), E>,
        mut sample: impl FnMut(&mut S) -> Result<(f64, f64, f64), E>,
    ) -> Result<Vec<SpinUpRow>, E> {
        let mut out = Vec::with_capacity(self.rows);
        for r in 0..self.rows {
            if r > 0 {
                for s in 0..self.substeps {
                    step(state, self.step_start(r, s))?;
                }
            }
            let (tip_inplane, tip_axial, tip_outofplane) = sample(state)?;
            let t = r as f64 * SPINUP_OUTPUT_INTERVAL;
            out.push(SpinUpRow { t, tip_inplane, tip_axial, tip_outofplane });
        }
        Ok(out)
    }
}

/// Simulates the scene's spin-up with `model`, `modes` static modes per
/// plane and the implicit midpoint rule, returning one row per 0.01 s
/// from `t = 0` to `t_end` (the scene's `omega_s` is used; set
/// `scene.spinup.omega_s` to override it), stepping by [`SpinUpClock`].
///
/// This driver shows the Linear model's divergence on purpose: it builds
/// the beam with [`crate::FlexBeamBuilder::allow_divergence`]`(true)`.
///
/// # Errors
/// [`BeamError::InvalidParameter`] for a bad `dt` or `t_end` (as
/// [`SpinUpClock::new`]) or a bad scene value (the scene's fields are
/// public: they are checked again); [`BeamError::InvalidCount`] for
/// `modes = 0`; step errors (a Linear run long enough to overflow `f64`).
pub fn spinup(
    scene: &Scene,
    model: Model,
    dt: f64,
    t_end: f64,
    modes: usize,
) -> Result<Vec<SpinUpRow>, BeamError> {
    spinup_observed(scene, model, dt, t_end, modes, |_| Ok(()))
}

/// [`spinup`] in the assumed modes `basis` instead of the static ones
/// (e.g. [`Basis::Enriched`]).
///
/// # Errors
/// As [`spinup`], and the basis' construction errors.
pub fn spinup_in_basis(
    scene: &Scene,
    model: Model,
    basis: Basis,
    dt: f64,
    t_end: f64,
    modes: usize,
) -> Result<Vec<SpinUpRow>, BeamError> {
    let builder = scene.beam_builder().modes(modes).model(model).basis(basis);
    spinup_built(scene, builder, dt, t_end, &mut |_| Ok(()))
}

/// [`spinup`], showing the beam to `observe` at every output row (the
/// first at `t = 0`): what a caller draws or records beyond the tip
/// (the deformed centreline of [`FlexBeam::centreline`], the modal state).
///
/// # Errors
/// As [`spinup`], and the first error `observe` returns.
pub fn spinup_observed(
    scene: &Scene,
    model: Model,
    dt: f64,
    t_end: f64,
    modes: usize,
    mut observe: impl FnMut(&FlexBeam) -> Result<(), BeamError>,
) -> Result<Vec<SpinUpRow>, BeamError> {
    spinup_built(scene, scene.beam_builder().modes(modes).model(model), dt, t_end, &mut observe)
}

/// [`spinup`] of the extensible [`Model::SecondOrder`] beam with
/// `K = ea_ratio` and the default axial modes
/// ([`crate::FlexBeamBuilder::ea_ratio`]; the stretch starts at rest).
///
/// # Errors
/// As [`spinup`], and a bad `ea_ratio` ([`crate::Extensible::validate`]).
pub fn spinup_extensible(
    scene: &Scene,
    dt: f64,
    t_end: f64,
    modes: usize,
    ea_ratio: f64,
) -> Result<Vec<SpinUpRow>, BeamError> {
    let builder = scene.beam_builder().modes(modes).model(Model::SecondOrder).ea_ratio(ea_ratio);
    spinup_built(scene, builder, dt, t_end, &mut |_| Ok(()))
}

/// [`spinup`] of the beam `builder` builds, with its model, basis, modes
/// and axial stiffness (the scene's beam is [`Scene::beam_builder`]'s
/// start), stepped by the implicit midpoint rule with divergence allowed:
/// what [`spinup_in_basis`] and [`spinup_extensible`] do for one option
/// each, for any combination (an extensible beam on [`Basis::Polynomial`],
/// say).
///
/// # Errors
/// As [`spinup`], and the builder's errors.
pub fn spinup_with(
    scene: &Scene,
    builder: crate::FlexBeamBuilder,
    dt: f64,
    t_end: f64,
) -> Result<Vec<SpinUpRow>, BeamError> {
    spinup_built(scene, builder, dt, t_end, &mut |_| Ok(()))
}

/// The spin-up of the beam `builder` builds (implicit midpoint, divergence allowed).
fn spinup_built(
    scene: &Scene,
    builder: crate::FlexBeamBuilder,
    dt: f64,
    t_end: f64,
    observe: &mut impl FnMut(&FlexBeam) -> Result<(), BeamError>,
) -> Result<Vec<SpinUpRow>, BeamError> {
    positive("dt", dt)?;
    non_negative("t_end", t_end)?;
    let profile = scene.profile();
    profile.validate()?;
    check_range(scene)?;
    let clock = SpinUpClock::new(dt, t_end)?;
    let beam = builder.integrator(Integrator::ImplicitMidpoint).allow_divergence(true).build()?;
    run_beam(beam, &profile, scene.spinup.gravity, clock, observe)
}

/// A built beam's spin-up from its current state (straight and at rest
/// when just built) under `profile` and `gravity` \[m/s^2\] in the
/// inertial frame ([`SpinProfile::motion_under`]), with its own model,
/// basis and integrator, on the shared clock: what [`spinup`] does for a
/// scene, for any beam (a [`crate::SectionBuilder`] table's, say).
///
/// # Errors
/// As [`SpinUpClock::new`] and the profile's check, and a step's error.
pub fn spinup_of(
    beam: FlexBeam,
    profile: &SpinProfile,
    gravity: [f64; 3],
    dt: f64,
    t_end: f64,
) -> Result<Vec<SpinUpRow>, BeamError> {
    profile.validate()?;
    run_beam(beam, profile, gravity, SpinUpClock::new(dt, t_end)?, &mut |_| Ok(()))
}

/// Refuses a scene outside the range the models are validated in (that
/// of the exact solver they are checked against, [`flexhub_exact::MAX_ETA`],
/// [`flexhub_exact::MAX_ALPHA`], [`flexhub_exact::MAX_MU`]): the final
/// spin's `eta`, the hub ratio `alpha` and the tip-mass ratio `mu`.
fn check_range(scene: &Scene) -> Result<(), BeamError> {
    let p = &scene.beam;
    let eta = scene.spinup.omega_s.abs() * p.time_scale();
    let checks = [
        (
            "omega_s",
            scene.spinup.omega_s,
            eta,
            flexhub_exact::MAX_ETA,
            "gives a final spin eta above 1000, past the range the models are checked in",
        ),
        (
            "hub_radius",
            p.hub_radius,
            p.alpha(),
            flexhub_exact::MAX_ALPHA,
            "gives alpha = R / l above 10, past the range the models are checked in",
        ),
        (
            "tip_mass",
            p.tip_mass,
            p.mu(),
            flexhub_exact::MAX_MU,
            "gives mu = M / (rhoA l) above 100, past the range the models are checked in",
        ),
    ];
    for (name, value, ratio, max, what) in checks {
        if ratio > max {
            return Err(ParamError::rule(name, value, what).into());
        }
    }
    Ok(())
}

fn run_beam(
    mut beam: FlexBeam,
    profile: &SpinProfile,
    g: [f64; 3],
    clock: SpinUpClock,
    observe: &mut impl FnMut(&FlexBeam) -> Result<(), BeamError>,
) -> Result<Vec<SpinUpRow>, BeamError> {
    clock.run(
        &mut beam,
        |beam, t0| {
            beam.state.time = t0;
            beam.step_with(clock.h, |t| profile.motion_under(g, t))
        },
        |beam| {
            observe(beam)?;
            let [axial, inplane, outofplane] = beam.tip_deflection();
            // (the Linear model's divergence is this driver's demonstration)
            let ratio = inplane.hypot(outofplane) / beam.parameters().length;
            if beam.model() != Model::Linear && (ratio.is_nan() || ratio > crate::DEFLECTION_HARD_LIMIT) {
                let time = beam.state().time;
                return Err(BeamError::DeflectionOutOfRange {
                    time,
                    ratio,
                    limit: crate::DEFLECTION_HARD_LIMIT,
                });
            }
            Ok((inplane, axial, outofplane))
        },
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn substeps_edge_cases() {
        // Every exact divisor 0.01 / k is kept, for k up to 10^4.
        for k in 1..=10_000u32 {
            assert_eq!(substeps(0.01, 0.01 / f64::from(k)), f64::from(k), "k = {k}");
        }
        // Just below a divisor (by more than the 1e-12 allowance) rounds down to the next one.
        assert_eq!(substeps(0.01, 0.005 * (1.0 - 1e-9)), 3.0);
        // At or above the interval: one step of the interval.
        assert_eq!(substeps(0.01, 0.01), 1.0);
        assert_eq!(substeps(0.01, 1e300), 1.0);
        // Tiny steps: a huge count, left to the caller's budget.
        assert!(substeps(0.01, 1e-300) > 1e297);
        assert_eq!(substeps(0.01, 5e-324), f64::INFINITY);
    }

    #[test]
    fn the_clock_counts_rows_and_refuses_absurd_runs() {
        let c = SpinUpClock::new(1e-3, 20.0).unwrap();
        assert_eq!((c.substeps, c.rows), (10, 2001));
        assert_eq!(SpinUpClock::new(0.004, 0.0).unwrap().rows, 1);
        let name = |dt, t_end| SpinUpClock::new(dt, t_end).unwrap_err().name;
        assert_eq!(name(0.0, 1.0), "dt");
        assert_eq!(name(f64::NAN, 1.0), "dt");
        assert_eq!(name(1e-3, -1.0), "t_end");
        assert_eq!(name(1e-300, 0.02), "dt");
        assert_eq!(name(1e-3, 1e12), "t_end");
    }
}
