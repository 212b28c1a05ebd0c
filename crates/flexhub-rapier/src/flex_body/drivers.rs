//! Drivers that run the seed's experiments *through the hook*: the Kane
//! spin-up on a kinematic hub, and free-vibration frequencies at constant
//! spin.

use super::{FlexBodyError, FlexBodySet};
use crate::rapier::dynamics::RigidBodyBuilder;
use crate::rapier::math::{Pose, Real, Rotation, Vector};
use crate::rapier::pipeline::PhysicsWorld;
use flexhub_beam::ParamError;
use flexhub_beam::{
    BaseMotion, FlexBeamBuilder, Integrator, Model, Plane, Scene, SpinUpProfile, SpinupRow, SPINUP_MAX_STEPS,
    SPINUP_OUTPUT_INTERVAL,
};
use nalgebra::DVector;

use flexhub_check::{non_negative, positive};

/// Hub angle `theta(t) = int_0^t Omega` of the Kane spin-up profile \[rad\]:
/// `(Omega_s / T_s) (t^2/2 + (T_s / 2 pi)^2 (cos(2 pi t / T_s) - 1))` for
/// `t < T_s`, then `Omega_s T_s / 2 + Omega_s (t - T_s)`.
#[must_use]
pub fn spinup_angle(profile: &SpinUpProfile, t: f64) -> f64 {
    let (ws, ts) = (profile.omega_s, profile.t_s);
    if t >= ts {
        0.5 * ws * ts + ws * (t - ts)
    } else {
        let c = ts / (2.0 * std::f64::consts::PI);
        ws / ts * (0.5 * t * t + c * c * ((t / c).cos() - 1.0))
    }
}

fn spin_pose(theta: f64) -> Pose {
    Pose::from_rotation(Rotation::from_axis_angle(Vector::Z, theta as Real))
}

/// The scene's spin-up through the hook: a position-based kinematic hub
/// follows `theta(t)` about world `z`, the beam (static basis, `modes` per
/// plane, implicit midpoint) is attached at the hub's origin and
/// prescribed the same `Omega(t)`; rows every 0.01 s as
/// [`flexhub_beam::spinup`] (same step rule: `dt` if it divides 0.01 s,
/// else the largest `0.01 / k <= dt`), and identical to it to round-off.
///
/// # Errors
/// [`FlexBodyError::InvalidParameter`] for a bad `dt` or `t_end`, or a run of
/// more than [`SPINUP_MAX_STEPS`] steps; beam errors.
pub fn hook_spinup(
    scene: &Scene,
    model: Model,
    dt: f64,
    t_end: f64,
    modes: usize,
) -> Result<Vec<SpinupRow>, FlexBodyError> {
    positive("dt", dt)?;
    non_negative("t_end", t_end)?;
    let beam =
        scene.beam_builder().modes(modes).model(model).integrator(Integrator::ImplicitMidpoint).build()?;
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let hub = world.insert_body(RigidBodyBuilder::kinematic_position_based());
    let mut beams = FlexBodySet::new();
    let handle = beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders)?;
    let profile = scene.profile();
    beams.prescribe(handle, &world.bodies, move |t| profile.motion(t))?;
    // Step and row counts in f64 first: a tiny `dt` or a huge `t_end`
    // must be refused, not loop for ever or overflow the row count.
    let sub_f = ((SPINUP_OUTPUT_INTERVAL / dt) * (1.0 - 1e-12)).ceil().max(1.0);
    let rows_f = (t_end / SPINUP_OUTPUT_INTERVAL + 1e-9).floor() + 1.0;
    if sub_f * (rows_f - 1.0) > SPINUP_MAX_STEPS as f64 {
        return Err(FlexBodyError::InvalidParameter(ParamError::rule(
            if sub_f > SPINUP_MAX_STEPS as f64 { "dt" } else { "t_end" },
            if sub_f > SPINUP_MAX_STEPS as f64 { dt } else { t_end },
            "the run would take more than SPINUP_MAX_STEPS = 1e8 steps",
        )));
    }
    let (sub, rows) = (sub_f as usize, rows_f as usize);
    let h = SPINUP_OUTPUT_INTERVAL / sub as f64;
    world.integration_parameters.dt = h as Real;
    let mut out = Vec::with_capacity(rows);
    for r in 0..rows {
        if r > 0 {
            for s in 0..sub {
                let t0 = (r - 1) as f64 * SPINUP_OUTPUT_INTERVAL + s as f64 * h;
                beams.set_time(handle, t0)?;
                world.bodies[hub].set_next_kinematic_position(spin_pose(spinup_angle(&profile, t0 + h)));
                beams.step(h, world.gravity, &mut world.bodies)?;
                world.step();
            }
        }
        let [axial, inplane, _] = beams[handle].beam().tip_deflection();
        out.push(SpinupRow { t: r as f64 * SPINUP_OUTPUT_INTERVAL, tip_inplane: inplane, tip_axial: axial });
    }
    Ok(out)
}

/// Nondimensional free-vibration frequencies of a hooked beam at constant spin.
#[derive(Debug, Clone, PartialEq)]
pub struct HookFrequencies {
    /// Rotation parameter `eta = Omega sqrt(rhoA l^4 / EI)` \[-\].
    pub eta: f64,
    /// The bending plane.
    pub plane: Plane,
    /// `omega_k sqrt(rhoA l^4 / EI)` estimated from the simulated free
    /// vibration through the hook, `k = 1..` \[-\].
    pub omega: Vec<f64>,
    /// The same beam's modal eigenvalues `sqrt(s_k)` (nondimensional), for comparison \[-\].
    pub model_omega: Vec<f64>,
}

/// Steps per period of the mode being measured.
const STEPS_PER_PERIOD: usize = 64;
/// Periods simulated per mode.
const PERIODS: usize = 32;

/// Free vibration of the beam of `builder` (implicit midpoint, its modes
/// and basis) hooked to a kinematic hub spinning at the constant
/// `eta` about `z`, for the first `count` modes of `plane`.
///
/// **Estimator.** Mode `k` is excited alone (initial `q` along the
/// mode's eigenvector at that spin, zero rate), the hub and beam are
/// stepped through the hook and rapier for 32 periods at 64 steps per
/// period, and the mass-projected modal coordinate `x_k^T M q(t)` is
/// recorded. The discrete frequency `omega_d` is `pi` times the number of
/// zero-crossing intervals over their span (crossings by linear
/// interpolation), and the implicit midpoint rule's exactly known
/// dispersion `omega_d h = 2 atan(omega h / 2)` is inverted. For a
/// linear system at constant spin the recorded sequence is an exact
/// sampled sinusoid, so the only error is the crossing interpolation:
/// `O((omega h)^3)` per crossing at inflection points, below `1e-6`
/// relative over the 64 crossings (measured: 5.8e-8 for every mode, eta 0-10, both planes, against the eigenvalues:
/// `model_omega`).
///
/// # Errors
/// [`FlexBodyError::InvalidParameter`] for a negative or non-finite `eta`,
/// `count` of 0 or above the beam's modes, or a mode that is not a
/// vibration (divergence); beam errors.
pub fn hook_frequencies(
    builder: FlexBeamBuilder,
    plane: Plane,
    eta: f64,
    count: usize,
) -> Result<HookFrequencies, FlexBodyError> {
    non_negative("eta", eta)?;
    let probe = builder.integrator(Integrator::ImplicitMidpoint).build()?;
    let n = probe.modes();
    if count == 0 || count > n {
        return Err(FlexBodyError::InvalidParameter(ParamError::rule(
            "count",
            count as f64,
            "must be between 1 and the number of modes",
        )));
    }
    let scale = probe.parameters().time_scale();
    let spin = eta / scale;
    let motion = BaseMotion::spin_z(spin, 0.0);
    let (eig, vectors) = probe.plane_modes(plane, &motion)?;
    let off = if plane == Plane::InPlane { 0 } else { n };
    let mass = probe.matrices().mass.clone();
    let length = probe.parameters().length;
    let (mut omega, mut model_omega) = (Vec::with_capacity(count), Vec::with_capacity(count));
    for (k, &s_k) in eig.iter().enumerate().take(count) {
        if s_k.is_nan() || s_k <= 0.0 {
            return Err(FlexBodyError::InvalidParameter(ParamError::rule(
                "mode eigenvalue",
                s_k,
                "not a vibration at this spin (divergence)",
            )));
        }
        let wk = s_k.sqrt();
        model_omega.push(wk * scale);
        let x = vectors.column(k).into_owned();
        let mut beam = builder.integrator(Integrator::ImplicitMidpoint).build()?;
        let mut q = DVector::zeros(2 * n);
        q.rows_mut(off, n).copy_from(&(&x * (1e-3 * length / x.amax())));
        beam.set_state(0.0, q, DVector::zeros(2 * n), &motion)?;
        let mut world = PhysicsWorld::new();
        world.gravity = Vector::ZERO;
        let h = 2.0 * std::f64::consts::PI / wk / STEPS_PER_PERIOD as f64;
        world.integration_parameters.dt = h as Real;
        let hub = world.insert_body(RigidBodyBuilder::kinematic_position_based());
        let mut beams = FlexBodySet::new();
        let handle = beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders)?;
        beams.prescribe(handle, &world.bodies, move |_| motion)?;
        let steps = STEPS_PER_PERIOD * PERIODS;
        let mx = &mass * &x;
        let mut samples = Vec::with_capacity(steps + 1);
        samples.push(mx.dot(&beams[handle].beam().state().q.rows(off, n)));
        for s in 0..steps {
            beams.set_time(handle, s as f64 * h)?;
            world.bodies[hub].set_next_kinematic_position(spin_pose(spin * (s + 1) as f64 * h));
            beams.step(h, world.gravity, &mut world.bodies)?;
            world.step();
            samples.push(mx.dot(&beams[handle].beam().state().q.rows(off, n)));
        }
        let wd = crossing_frequency(&samples, h).ok_or(FlexBodyError::InvalidParameter(ParamError::rule(
            "free vibration",
            f64::NAN,
            "fewer than two zero crossings",
        )))?;
        omega.push(2.0 / h * (0.5 * wd * h).tan() * scale);
    }
    Ok(HookFrequencies { eta, plane, omega, model_omega })
}

/// Angular frequency \[rad/s\] of a sampled oscillation from its zero
/// crossings (linear interpolation), `None` with fewer than two.
fn crossing_frequency(y: &[f64], h: f64) -> Option<f64> {
    let mut crossings = Vec::new();
    for (i, w) in y.windows(2).enumerate() {
        if (w[0] < 0.0) != (w[1] < 0.0) && w[0] != w[1] {
            crossings.push(h * (i as f64 + w[0] / (w[0] - w[1])));
        }
    }
    let (first, last) = (*crossings.first()?, *crossings.last()?);
    (crossings.len() >= 2 && last > first)
        .then(|| std::f64::consts::PI * (crossings.len() - 1) as f64 / (last - first))
}
