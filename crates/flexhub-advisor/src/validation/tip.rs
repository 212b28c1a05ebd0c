//! Tip scenes measured in the time domain: the modal beam a user gets,
//! stepped at the host `dt`, against a converged run of the geometrically
//! exact reference beam (`flexhub-reference`) of the same motion.
//!
//! * The motion ([`TipMotion`]): the Kane spin-up from rest to the
//!   envelope's fastest spin whose peak angular acceleration is the
//!   envelope's largest, `Omega_s = max_spin_rate`,
//!   `T_s = 2 Omega_s / max_angular_acceleration` (the peak of
//!   `(Omega_s / T_s)(1 - cos(2 pi t / T_s))`), run to `T_s`; a scene
//!   without angular acceleration holds its fastest spin for
//!   [`HOLD_TIME`]. Gravity, when the scene has it, points along `-z`, the
//!   spin axis: an out-of-plane load, constant in the rotating frame. Both
//!   beams start at rest in their own static equilibrium at `Omega(0)`
//!   (gravity is not a step load).
//! * The error: the largest `|tip_model - tip_reference| / l` over the
//!   planes of interest (in-plane `y`, out-of-plane `z`, in the rotating
//!   frame) at every sample of the comparison grid ([`Grid`]: every
//!   `k` host steps, `k dt >= 0.01 s`) where `Omega(t) >= min_spin_rate`.
//! * The reference: [`REFERENCE_ELEMENTS`] cubic ANCF elements (on a
//!   section table, its `rhoA(x)` and both `EI(x)` columns,
//!   `flexhub_reference::ReferenceRun::with_section`; a uniform beam with
//!   `ei != ei_out` bends likewise on the reference's section frame),
//!   `K = EA l^2 / EI =` [`REFERENCE_EA_RATIO`], steps of at most
//!   [`REFERENCE_STEP`] dividing the grid spacing. Its own error is
//!   estimated per scene by Richardson with the measured orders
//!   (`flexhub-reference` README: 4 in the elements, 2 in the step): the
//!   same run with half the elements and with twice the step,
//!   `max |y_N - y_N/2| / 15 + max |y_h - y_2h| / 3` (relative to `l`),
//!   refined per scene (elements or step, whichever part is larger) until
//!   it is at most [`REFERENCE_SHARE`] of the tolerance.

use crate::predict::{parameters, plane_stiffness};
use crate::request::AdviceRequest;
use crate::scene::AdviceScene;
use crate::AdviceError;
use flexhub_beam::{BaseMotion, FlexBeam, Model, Plane, SpinProfile};
use flexhub_reference::spinup::drive_at;
use flexhub_reference::statics::steady_state;
use flexhub_reference::{ReferenceBeam, ReferenceRun};
use nalgebra::{DVector, Vector3};

/// Elements of the reference mesh.
pub const REFERENCE_ELEMENTS: usize = 16;
/// `K = EA l^2 / EI` of the reference (the inextensible limit to about
/// `1e-7` at the Kane spin, `flexhub-reference` README).
pub const REFERENCE_EA_RATIO: f64 = 1e7;
/// Most elements the refinement may reach.
pub const MAX_REFERENCE_ELEMENTS: usize = 32;
/// Largest (first) reference time step \[s\].
pub const REFERENCE_STEP: f64 = 2.5e-3;
/// Smallest reference time step the refinement may reach \[s\].
pub const MIN_REFERENCE_STEP: f64 = 2.5e-3 / 8.0;
/// The reference's error estimate must be at most this share of the tolerance.
pub const REFERENCE_SHARE: f64 = 1e-2;
/// Duration of a scene without angular acceleration (held at its fastest spin) \[s\].
pub const HOLD_TIME: f64 = 2.0;
/// Smallest spacing of the comparison grid \[s\].
pub const GRID_SPACING: f64 = 0.01;

/// The simulated motion of a tip scene.
#[derive(Debug, Clone)]
pub struct TipMotion {
    /// The hub's spin.
    pub profile: SpinProfile,
    /// Gravity magnitude along `-z` \[m/s^2\].
    pub gravity: f64,
    /// Duration \[s\].
    pub t_end: f64,
    /// Spins below this are outside the accuracy range \[rad/s\].
    pub min_spin_rate: f64,
}

impl TipMotion {
    /// The motion of `scene` (module docs).
    #[must_use]
    pub fn of(scene: &AdviceScene) -> Self {
        let m = &scene.motion;
        let (profile, t_end) = if m.max_angular_acceleration > 0.0 && m.max_spin_rate > 0.0 {
            let t_s = 2.0 * m.max_spin_rate / m.max_angular_acceleration;
            (SpinProfile::KaneSpinUp { omega_s: m.max_spin_rate, t_s }, t_s)
        } else {
            (SpinProfile::Constant { omega: m.max_spin_rate }, HOLD_TIME)
        };
        Self { profile, gravity: m.gravity, t_end, min_spin_rate: m.min_spin_rate }
    }

    /// The base motion of the modal beam at `t` \[s\].
    fn base(&self, t: f64) -> BaseMotion {
        self.profile.motion(t).with_gravity(Vector3::new(0.0, 0.0, -self.gravity))
    }
}

/// The comparison grid: `samples` samples (the first at `t = 0`) every
/// `every` host steps of `dt`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Grid {
    /// Host step \[s\].
    pub dt: f64,
    /// Host steps per sample.
    pub every: usize,
    /// Number of samples.
    pub samples: usize,
}

impl Grid {
    /// The grid of a host step `dt` over `t_end` \[s\].
    #[must_use]
    pub fn new(dt: f64, t_end: f64) -> Self {
        let every = ((GRID_SPACING / dt) * (1.0 - 1e-12)).ceil().max(1.0) as usize;
        let spacing = every as f64 * dt;
        let samples = (t_end / spacing * (1.0 + 1e-12)).floor() as usize + 1;
        Self { dt, every, samples }
    }

    /// Time of sample `i` \[s\].
    #[must_use]
    pub fn time(&self, i: usize) -> f64 {
        (i * self.every) as f64 * self.dt
    }
}

/// Tip deflections `[in-plane y, out-of-plane z]` \[m\] at the grid's samples.
pub type Tips = Vec<[f64; 2]>;

/// The modal beam's static equilibrium at spin `omega` under gravity:
/// `K_eff q = F` per plane (in-plane: no load at rest; out-of-plane: gravity).
fn modal_equilibrium(beam: &FlexBeam, motion: &TipMotion, omega: f64) -> Option<DVector<f64>> {
    let n = beam.modes();
    let mut q = DVector::zeros(2 * n);
    let k = plane_stiffness(beam, Plane::OutOfPlane, omega);
    let f = &beam.matrices().load_uniform * -motion.gravity;
    let x = ((&k + k.transpose()) * 0.5).cholesky()?.solve(&f);
    q.rows_mut(n, n).copy_from(&x);
    Some(q)
}

/// The modal beam's tips on `grid` under `motion`, from its equilibrium at
/// `Omega(0)` (SecondOrder: its own steady state, a Newton solve).
///
/// # Errors
/// The beam's step errors (a Linear beam diverging, a singular step).
pub fn modal_tips(beam: &mut FlexBeam, motion: &TipMotion, grid: &Grid) -> Result<Tips, AdviceError> {
    let q = if beam.model() == Model::SecondOrder {
        // Its own (nonlinear) equilibrium, as the reference starts in its own.
        beam.second_order_steady_state(&motion.base(0.0))?
    } else {
        modal_equilibrium(beam, motion, motion.profile.rate(0.0))
            .ok_or(flexhub_beam::BeamError::Singular { what: "static equilibrium at the start" })?
    };
    let n2 = q.len();
    beam.set_state(0.0, q, DVector::zeros(n2), &motion.base(0.0))?;
    let mut out = Vec::with_capacity(grid.samples);
    let tip = |b: &FlexBeam| {
        let [_, y, z] = b.tip_deflection();
        [y, z]
    };
    out.push(tip(beam));
    for _ in 1..grid.samples {
        // The beam's clock sums dt: a drift of about 1e-12 s over the run.
        for _ in 0..grid.every {
            beam.step_with(grid.dt, |t| motion.base(t))?;
        }
        out.push(tip(beam));
    }
    Ok(out)
}

/// Largest `|a - b| / l` over the planes of `req` at the samples of
/// `grid` where the spin is inside the range (infinite for a NaN or a
/// length mismatch).
fn tip_error(motion: &TipMotion, grid: &Grid, a: &Tips, b: &Tips, req: &AdviceRequest, l: f64) -> f64 {
    if a.len() != b.len() {
        return f64::INFINITY;
    }
    let mut worst = 0.0_f64;
    for (i, (a, b)) in a.iter().zip(b).enumerate() {
        if motion.profile.rate(grid.time(i)) < motion.min_spin_rate * (1.0 - 1e-12) {
            continue;
        }
        for &plane in req.planes.planes() {
            let k = usize::from(plane == Plane::OutOfPlane);
            let e = (a[k] - b[k]).abs() / l;
            worst = worst.max(if e.is_nan() { f64::INFINITY } else { e });
        }
    }
    worst
}

/// One reference run: `elements` elements, `per_sample` steps per sample.
fn reference_run(
    scene: &AdviceScene,
    motion: &TipMotion,
    grid: &Grid,
    elements: usize,
    per_sample: usize,
) -> Result<Tips, AdviceError> {
    let g = [0.0, 0.0, -motion.gravity];
    let beam =
        ReferenceBeam::new(parameters(scene)).elements(elements).ea_ratio(REFERENCE_EA_RATIO).gravity(g);
    let mut run = match &scene.section {
        // The table's rhoA(x) and both EI(x) columns: flap out of the plane
        // of rotation, edge in it (the reference's section frame, its T3b).
        Some(section) => ReferenceRun::with_section(&beam, section.section())?,
        None => ReferenceRun::new(&beam)?,
    };
    let start = drive_at(&motion.profile, g, 0.0)?;
    run.state.d = steady_state(run.mesh(), start.omega, start.gravity)?;
    let spacing = grid.every as f64 * grid.dt;
    let h = spacing / per_sample as f64;
    let tip = |r: &ReferenceRun| {
        let t = r.mesh().tip_index();
        [r.state.d[t + 1], r.state.d[t + 2]]
    };
    let mut out = Vec::with_capacity(grid.samples);
    out.push(tip(&run));
    for i in 1..grid.samples {
        for s in 0..per_sample {
            let t0 = (i - 1) as f64 * spacing + s as f64 * h;
            run.state.t = t0;
            let drive = drive_at(&motion.profile, g, t0 + 0.5 * h)?;
            run.step(h, &drive)?;
        }
        out.push(tip(&run));
    }
    Ok(out)
}

/// The converged reference of a tip scene and its error estimate.
#[derive(Debug, Clone)]
pub struct ReferenceTips {
    /// The motion.
    pub motion: TipMotion,
    /// The comparison grid.
    pub grid: Grid,
    /// Tips of the finest run.
    pub tips: Tips,
    /// Richardson error estimate of `tips` in the planes of interest, relative to `l` (module docs).
    pub error: f64,
    /// Its mesh part, `max |y_N - y_N/2| / 15`.
    pub mesh_error: f64,
    /// Its time-step part, `max |y_h - y_2h| / 3`.
    pub step_error: f64,
    /// Elements of the finest run.
    pub elements: usize,
    /// Its time step \[s\].
    pub step: f64,
}

impl ReferenceTips {
    /// Runs the reference of `scene`, refining until its error estimate is
    /// at most [`REFERENCE_SHARE`] of the tolerance or the refinement
    /// budget ([`MAX_REFERENCE_ELEMENTS`], [`MIN_REFERENCE_STEP`]) is spent:
    /// each round runs the mesh and the step of the current estimate, then
    /// halves whichever of its two parts is larger.
    ///
    /// # Errors
    /// The reference beam's errors (a Newton solve that fails, a bad
    /// parameter).
    pub fn new(scene: &AdviceScene, req: &AdviceRequest) -> Result<Self, AdviceError> {
        let motion = TipMotion::of(scene);
        let grid = Grid::new(scene.host.dt, motion.t_end);
        let spacing = grid.every as f64 * grid.dt;
        let l = scene.beam.length;
        // An even number of steps per sample, so that twice the step divides the spacing.
        let mut per = 2 * ((spacing / REFERENCE_STEP * (1.0 - 1e-12)).ceil().max(1.0) as usize).div_ceil(2);
        let mut elements = REFERENCE_ELEMENTS;
        let run = |n, per| reference_run(scene, &motion, &grid, n, per);
        let mut fine = run(elements, per)?;
        let mut coarse_mesh = run(elements / 2, per)?;
        let mut coarse_step = run(elements, per / 2)?;
        let error_between = |a: &Tips, b: &Tips| tip_error(&motion, &grid, a, b, req, l);
        loop {
            let mesh_error = error_between(&fine, &coarse_mesh) / 15.0;
            let step_error = error_between(&fine, &coarse_step) / 3.0;
            let done = mesh_error + step_error <= REFERENCE_SHARE * req.tolerance;
            let refine_mesh = mesh_error > step_error && 2 * elements <= MAX_REFERENCE_ELEMENTS;
            let refine_step =
                !refine_mesh && spacing / (2 * per) as f64 >= MIN_REFERENCE_STEP * (1.0 - 1e-12);
            if done || !(refine_mesh || refine_step) {
                let error = mesh_error + step_error;
                return Ok(Self {
                    motion,
                    grid,
                    tips: fine,
                    error,
                    mesh_error,
                    step_error,
                    elements,
                    step: spacing / per as f64,
                });
            }
            if refine_mesh {
                elements *= 2;
                coarse_mesh = std::mem::replace(&mut fine, run(elements, per)?);
                coarse_step = run(elements, per / 2)?;
            } else {
                per *= 2;
                coarse_step = std::mem::replace(&mut fine, run(elements, per)?);
                coarse_mesh = run(elements / 2, per)?;
            }
        }
    }

    /// Largest `|tips - reference| / l` over the planes of interest at the
    /// samples inside the spin range.
    #[must_use]
    pub fn error_of(&self, tips: &Tips, req: &AdviceRequest, l: f64) -> f64 {
        tip_error(&self.motion, &self.grid, tips, &self.tips, req, l)
    }

    /// The error of a modal beam stepped through this scene; infinite if it
    /// cannot be stepped (a diverging Linear beam, a singular step).
    #[must_use]
    pub fn beam_error(&self, beam: &mut FlexBeam, req: &AdviceRequest, l: f64) -> f64 {
        match modal_tips(beam, &self.motion, &self.grid) {
            Ok(t) => self.error_of(&t, req, l),
            Err(_) => f64::INFINITY,
        }
    }

    /// The error of a rigid beam (no deflection at all).
    #[must_use]
    pub fn rigid_error(&self, req: &AdviceRequest, l: f64) -> f64 {
        self.error_of(&vec![[0.0, 0.0]; self.tips.len()], req, l)
    }
}
