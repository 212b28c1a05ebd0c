//! Time-step stability of the spinning chain, per integrator.
//!
//! # Criterion
//! A time step `dt` is *stable* for a chain spinning steadily at `eta` when
//! the linearised one-step map of MuJoCo's integrator about the steady
//! spin, i.e. the chain block of `mjd_transitionFD` (centred, `eps = 1e-6`,
//! hub rows and columns removed because the hub's motion is prescribed,
//! exactly as in [`crate::frequencies`]), has spectral radius
//! `rho <= 1 + RADIUS_TOL` ([`RADIUS_TOL`] = `1e-6`, the finite-difference
//! noise level of `A`). The largest stable `dt` is found by geometric
//! bracketing from the analytic estimate and bisection to a relative width
//! of `BISECT_REL` (`1e-4`).
//!
//! At the Euler/implicit boundary an eigenvalue pair leaves the unit circle
//! through `-1` and `rho - 1` grows like `sqrt(dt - dt*)`, so the tolerance
//! moves the limit only by `O(RADIUS_TOL^2)`: the limit is sharp.
//!
//! # Strict limit and blow-up boundary
//! MuJoCo 2.2.2's RK4 under spin has a second, weak instability (measured,
//! `tests/stability.rs`): at `eta = 10` in plane the chain map's spectral
//! radius is `1 + C dt^2` for *every* `dt` (`rho - 1 = 8.6e-8, 8.6e-6,
//! 5.2e-5` at `0.01, 0.1, 0.25` of Euler's limit, `N = 20`), i.e. a
//! spurious growth rate `(rho - 1) / dt` proportional to `dt`: a first-order
//! error of the integration of the spinning chain, not a step-size
//! threshold. Euler and implicit show nothing of the kind (`rho - 1 <
//! 1e-10`), nor does RK4 at rest. The strict criterion turns this into
//! the step at which the growth reaches `RADIUS_TOL` per step; the loose
//! [`BLOWUP_TOL`] (`1e-2` per step) instead finds the sharp boundary where an
//! eigenvalue leaves the unit circle at `y = omega dt = 2 sqrt 2` (RK4's
//! `|R(iy)|` crosses 1 with slope `2.5` there, so the loose tolerance moves
//! that boundary by 0.14 %). For Euler and implicit the two coincide.
//!
//! # Cross-check by simulation
//! [`stability_analysis`] then simulates the chain from steady spin plus a
//! small deterministic perturbation of every chain joint velocity
//! (amplitude `1e-6` rad per time unit, all modes excited) for
//! [`CHECK_STEPS`] steps, with the hub servo of [`crate::drive`], at
//! `(1 - CHECK_MARGIN) dt*`: MuJoCo must raise no warning and the largest
//! joint angle of the last quarter of the run must stay within
//! [`CHECK_GROWTH`] times that of the first quarter. It also runs the same
//! test at `(1 + CHECK_MARGIN) dt*` and records whether it failed there
//! (it does for a sharp boundary: a per-step growth of `1.3` at 1 % above
//! the Euler limit makes `1e6` within 60 steps).
//!
//! # Analytic estimates
//! The highest chain frequency is the zig-zag mode of links turning
//! alternately about their centres ([`flexhub_chain::ChainSpec::omega_max_estimate`]):
//! each joint spring `EI / h` sees twice the link angle, so
//! `omega_zz^2 = 4 (EI / h) / I` with the link's transverse inertia
//! `I = rhoA h (h^2 + 3 r^2) / 12` (`r` the section radius), i.e.
//! `sqrt(48) N^2` nondimensionally when `r << h`. The `3 r^2` term matters
//! at large `N` (`3 r^2 / h^2 = 2.7 %` at `N = 95` with the default
//! `r = 1e-3 l`, lowering `omega` by 1.35 %); `omega_max_estimate` (which
//! sets the default time step and so the golden models) omits it, the
//! estimate here keeps it.
//! Spin adds the geometric stiffness of the centrifugal tension: a rigid
//! link of length `h` under tension `T` rotated by `phi` shortens the chain
//! by `h phi^2 / 2`, so the zig-zag gains `T h` of stiffness against
//! the inertia `I`: `+ T h / I ~ 12 T / (rhoA h^2)`, evaluated with the
//! root tension `T0 = rhoA Omega^2 ((R + l)^2 - R^2) / 2 + M Omega^2 (R + l)`
//! (nondimensionally `+ 6 eta^2 N^2` for `R = M = 0`). Out of plane the
//! link's own rotary inertia adds `Omega^2` (the tilted link's axial inertia
//! drops); in plane it adds nothing (the in-plane `-eta^2` softening acts
//! on translations, and the zig-zag's link centres do not move).
//!
//! Per integrator, on `M q'' + K q = 0`, mode by mode with `y = omega dt`:
//! * semi-implicit Euler: `cos theta = 1 - y^2 / 2`, stable for `y <= 2`;
//! * implicit (2.2.2: implicit in *velocity-dependent* forces only,
//!   positions still updated with the new velocity): the chain has no
//!   damping and, about the straight steady spin, no gyroscopic coupling
//!   (see [`crate::frequencies`]), so it reduces to Euler: `y <= 2`;
//! * RK4: `R(iy) = 1 - y^2/2 + y^4/24 + i (y - y^3/6)`,
//!   `|R|^2 = 1 - y^6/72 + y^8/576`, stable for `y <= 2 sqrt 2`.
//!
//! [`analytic_limit`] is that bound over `omega_max` above. The finite
//! chain's highest mode lies below the infinite chain's band edge: near the
//! edge (wavenumber `pi - e`) the dispersion relation gives
//! `omega / omega_zz = 1 - e^2 / 2 + O(e^4)`, and the quantised `e` of an
//! `N`-link chain is about `pi / N`. So the measured limit exceeds the
//! estimate by a relative `~ pi^2 / (2 N^2)` (5 % at `N = 10`, 0.05 % at
//! `N = 95`); `tests/stability.rs` checks this bound.

use nalgebra::Complex;

use crate::drive::HubDrive;
use crate::engine::{Data, Integrator, Model, ObjKind};
use crate::frequencies::chain_step_eigenvalues;
use crate::{ChainModel, MujocoError};
use flexhub_beam::SpinProfile;
use flexhub_check::ParamError;

/// Allowed excess of the step map's spectral radius over 1.
pub const RADIUS_TOL: f64 = 1e-6;
/// Loose tolerance that locates the blow-up boundary (module docs).
pub const BLOWUP_TOL: f64 = 1e-2;
/// Relative width at which the bisection stops.
const BISECT_REL: f64 = 1e-4;
/// Steps of the simulated cross-check.
pub const CHECK_STEPS: usize = 1000;
/// Relative distance from the limit at which the cross-check runs.
pub const CHECK_MARGIN: f64 = 0.01;
/// Largest amplitude growth the cross-check accepts: a stable run near the
/// limit grows transiently by up to `~ 1 / sqrt(1 - (y / 2)^2)`-like factors
/// (semi-implicit Euler's invariant ellipse degenerates as `y -> 2`: 17.5
/// at `y = 1.98`), an unstable one by `> 1e6` (from `1e-8` rad to the
/// nonlinear saturation near `1e-2` rad, or a MuJoCo warning).
pub const CHECK_GROWTH: f64 = 100.0;

/// Everything [`stability_analysis`] measured.
#[derive(Debug, Clone, PartialEq)]
pub struct StabilityLimit {
    /// Integrator.
    pub integrator: Integrator,
    /// Largest stable time step by the spectral-radius criterion \[s\].
    pub dt: f64,
    /// [`analytic_limit`] \[s\].
    pub dt_analytic: f64,
    /// Spectral radius at `dt`.
    pub radius: f64,
    /// Spectral radius at the smallest unstable step found.
    pub radius_above: f64,
    /// Joint-angle growth of the run at `(1 - CHECK_MARGIN) dt`.
    pub growth_below: f64,
    /// Whether the run at `(1 + CHECK_MARGIN) dt` failed the check
    /// (a MuJoCo warning or growth above [`CHECK_GROWTH`]).
    pub unstable_above: bool,
}

/// Estimated highest angular frequency of the chain spinning at the
/// nondimensional rate `eta` \[rad/s\] (module docs).
pub fn omega_max_spinning(spec: &ChainModel, eta: f64) -> f64 {
    let w = eta / spec.time_scale();
    let h = spec.link_length();
    let (r, l) = (spec.hub_radius, spec.length);
    let t0 = spec.rho_a * w * w * ((r + l).powi(2) - r * r) / 2.0 + spec.tip_mass * w * w * (r + l);
    let rot = spec.section_inertia(h)[1];
    let mut w2 = (4.0 * spec.ei / h + t0 * h) / rot;
    if spec.plane == flexhub_exact::Plane::OutOfPlane {
        w2 += w * w;
    }
    w2.sqrt()
}

/// Analytic stability limit \[s\]: `2 / omega_max` for Euler and implicit,
/// `2 sqrt(2) / omega_max` for RK4, `omega_max` from
/// [`omega_max_spinning`].
pub fn analytic_limit(spec: &ChainModel, eta: f64, integrator: Integrator) -> f64 {
    let y = match integrator {
        Integrator::Euler | Integrator::Implicit => 2.0,
        Integrator::Rk4 => 2.0 * std::f64::consts::SQRT_2,
    };
    y / omega_max_spinning(spec, eta)
}

fn check_eta(eta: f64) -> Result<(), MujocoError> {
    flexhub_check::non_negative("eta", eta)?;
    Ok(())
}

/// Spectral radius of the chain's linearised one-step map at steady spin
/// `eta` (nondimensional), for the spec's own time step and integrator.
///
/// # Errors
/// Invalid `eta` or spec, load errors, [`MujocoError::Unstable`] if a
/// finite-difference step made MuJoCo warn.
pub fn step_map_radius(spec: &ChainModel, eta: f64) -> Result<f64, MujocoError> {
    check_eta(eta)?;
    let model = Model::from_xml_str(&spec.to_mjcf()?)?;
    radius_of(&model, spec, eta / spec.time_scale())
}

fn radius_of(model: &Model, spec: &ChainModel, omega: f64) -> Result<f64, MujocoError> {
    let eig: Vec<Complex<f64>> = chain_step_eigenvalues(model, spec, omega)?;
    Ok(eig.iter().map(|z| z.norm()).fold(0.0, f64::max))
}

/// Largest stable time step \[s\] of `spec` spinning at `eta` with
/// `integrator` (the spec's own integrator and time step are ignored),
/// by the spectral-radius criterion, cross-checked by simulation (module
/// docs).
///
/// # Errors
/// As [`stability_analysis`].
pub fn stability_limit(spec: &ChainModel, eta: f64, integrator: Integrator) -> Result<f64, MujocoError> {
    stability_analysis(spec, eta, integrator, RADIUS_TOL).map(|s| s.dt)
}

/// [`stability_limit`] with the evidence, for a chosen tolerance on the
/// spectral radius (`rho <= 1 + radius_tol`): [`RADIUS_TOL`] for the strict
/// limit, [`BLOWUP_TOL`] for the blow-up boundary (module docs).
///
/// # Errors
/// Invalid `eta`, `radius_tol` or spec; load errors;
/// [`MujocoError::NoStabilityLimit`] if no stable step is found down to
/// `1e-3` of the analytic estimate or no unstable one up to `1e3` times it;
/// [`MujocoError::StabilityCrossCheck`] if the simulated run just below the
/// limit raises a warning or grows.
pub fn stability_analysis(
    spec: &ChainModel,
    eta: f64,
    integrator: Integrator,
    radius_tol: f64,
) -> Result<StabilityLimit, MujocoError> {
    check_eta(eta)?;
    if !(radius_tol.is_finite() && radius_tol > 0.0 && radius_tol < 1.0) {
        return Err(ParamError::rule("radius_tol", radius_tol, "must be in (0, 1)").into());
    }
    spec.validate()?;
    let spec = spec.clone().with_integrator(integrator);
    let omega = eta / spec.time_scale();
    let dt_analytic = analytic_limit(&spec, eta, integrator);
    let mut model = Model::from_xml_str(&spec.to_mjcf()?)?;
    let mut radius_at = |dt: f64| -> Result<f64, MujocoError> {
        model.set_timestep(dt)?;
        match radius_of(&model, &spec, omega) {
            // A warning inside the finite differences is an unstable step.
            Err(MujocoError::Unstable { .. }) => Ok(f64::INFINITY),
            other => other,
        }
    };
    let stable = |r: f64| r <= 1.0 + radius_tol;
    let grow = 1.25;
    let (mut lo, mut hi, mut r_lo, mut r_hi);
    let r0 = radius_at(dt_analytic)?;
    if stable(r0) {
        (lo, r_lo) = (dt_analytic, r0);
        loop {
            let dt = lo * grow;
            if dt > 1e3 * dt_analytic {
                return Err(MujocoError::NoStabilityLimit { integrator, dt });
            }
            let r = radius_at(dt)?;
            if stable(r) {
                (lo, r_lo) = (dt, r);
            } else {
                (hi, r_hi) = (dt, r);
                break;
            }
        }
    } else {
        (hi, r_hi) = (dt_analytic, r0);
        loop {
            let dt = hi / grow;
            if dt < 1e-3 * dt_analytic {
                return Err(MujocoError::NoStabilityLimit { integrator, dt });
            }
            let r = radius_at(dt)?;
            if stable(r) {
                (lo, r_lo) = (dt, r);
                break;
            }
            (hi, r_hi) = (dt, r);
        }
    }
    while hi - lo > BISECT_REL * lo {
        let mid = 0.5 * (lo + hi);
        let r = radius_at(mid)?;
        if stable(r) {
            (lo, r_lo) = (mid, r);
        } else {
            (hi, r_hi) = (mid, r);
        }
    }
    let below = (1.0 - CHECK_MARGIN) * lo;
    let growth_below = match perturbed_run(&spec, eta, below, CHECK_STEPS) {
        Ok(g) if g <= CHECK_GROWTH => g,
        Ok(g) => return Err(MujocoError::StabilityCrossCheck { dt: below, growth: g }),
        Err(MujocoError::Unstable { .. }) => {
            return Err(MujocoError::StabilityCrossCheck { dt: below, growth: f64::INFINITY })
        }
        Err(e) => return Err(e),
    };
    let unstable_above = match perturbed_run(&spec, eta, (1.0 + CHECK_MARGIN) * lo, CHECK_STEPS) {
        Ok(g) => g > CHECK_GROWTH,
        Err(MujocoError::Unstable { .. }) => true,
        Err(e) => return Err(e),
    };
    Ok(StabilityLimit {
        integrator,
        dt: lo,
        dt_analytic,
        radius: r_lo,
        radius_above: r_hi,
        growth_below,
        unstable_above,
    })
}

/// Simulate `spec` (its integrator) with time step `dt` from steady spin
/// `eta` plus a small deterministic perturbation of every chain joint
/// velocity, for `steps` steps; return the growth: the largest amplitude
/// `max_k max(|q_k|, |v_k| T)` (`T` the time scale) over the run over its
/// initial value.
///
/// # Errors
/// Invalid input, load errors, [`MujocoError::Unstable`] when MuJoCo warns
/// (the run is void).
pub fn perturbed_run(spec: &ChainModel, eta: f64, dt: f64, steps: usize) -> Result<f64, MujocoError> {
    check_eta(eta)?;
    if steps < 4 {
        return Err(ParamError::rule("steps", steps as f64, "need at least 4").into());
    }
    let spec = spec.clone().with_timestep(dt)?;
    let scale = spec.time_scale();
    let model = Model::from_xml_str(&spec.to_mjcf()?)?;
    let mut data = Data::new(&model);
    let mut drive = HubDrive::new(&model, &spec, SpinProfile::Constant { omega: eta / scale })?;
    drive.place(&mut data);
    let joints: Vec<(usize, usize)> = (0..spec.links)
        .map(|k| {
            let j = model.id(ObjKind::Joint, &format!("j{k}"))?;
            Ok((model.joint_qpos(j), model.joint_dof(j)))
        })
        .collect::<Result<_, MujocoError>>()?;
    // Deterministic pseudo-random signs and sizes (an LCG) so that every
    // mode, the zig-zag included, is excited.
    let mut seed: u64 = 0x2545_f491_4f6c_dd1d;
    for &(_, dof) in &joints {
        seed = seed.wrapping_mul(6_364_136_223_846_793_005).wrapping_add(1_442_695_040_888_963_407);
        let u = (seed >> 11) as f64 / (1u64 << 53) as f64 - 0.5;
        data.qvel_mut()[dof] = 2e-6 * u / scale;
    }
    data.forward()?;
    // Amplitude: largest joint angle or joint velocity times the time
    // scale T. Every chain mode has omega T >= 1 (the lowest is 3.5 at
    // rest, above 1 for the specs used here), so a mode's angle amplitude
    // is at most its velocity amplitude times T and a bounded run keeps
    // this measure bounded whatever dt is.
    let amplitude = |d: &Data<'_>| {
        let (q, v) = (d.qpos(), d.qvel());
        joints.iter().map(|&(a, b)| q[a].abs().max(v[b].abs() * scale)).fold(0.0, f64::max)
    };
    let a0 = amplitude(&data);
    let mut peak = a0;
    for _ in 0..steps {
        drive.step(&mut data)?;
        let a = amplitude(&data);
        if !a.is_finite() {
            return Ok(f64::INFINITY);
        }
        peak = peak.max(a);
    }
    Ok(peak / a0)
}
