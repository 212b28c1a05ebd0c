//! Natural frequencies of a chain at constant spin, two independent ways.
//!
//! Both measure the *discrete* step map `x_n -> x_{n+1}` of MuJoCo's
//! integrator, whose oscillatory eigenvalues are `exp(+- i theta)` with
//! `theta` the phase advance per step, and convert `theta` to an angular
//! frequency with the integrator's own dispersion relation:
//!
//! * semi-implicit Euler (`v' = v + dt a(q, v)`, `q' = q + dt v'`) applied to
//!   `M q'' + K q = 0` has the map `[[1 - dt^2 w^2, dt], [-dt w^2, 1]]` per
//!   mode, so `cos theta = 1 - w^2 dt^2 / 2`, i.e. exactly
//!   `w = (2 / dt) sin(theta / 2)`. The linearised chain about steady spin
//!   has this form: its gyroscopic matrix vanishes because every
//!   `d r / d q_i` of the straight chain is parallel (all lateral), so
//!   `d r/d q_i x d r/d q_j = 0`. The time-step error is removed, not just
//!   made small (checked in `tests/linearise_vs_fit.rs`).
//! * RK4 and implicit: `w = theta / dt`, with the integrators' own
//!   `O(dt^4)` resp. `O(dt)` phase errors left in.
//!
//! [`Method::Linearise`]: `mjd_transitionFD` (centred, `eps = 1e-6`) at the
//! steady-spin state gives `A`; the hub's two rows and columns are dropped
//! (the hub's motion is prescribed), and the eigenvalues of the remaining
//! `2N x 2N` block are computed with nalgebra. An eigenvalue of modulus
//! above `1 + 1e-6` is an unstable map and an error.
//!
//! [`Method::Fit`]: free vibration. From steady spin, an impulse on the last
//! link (tip deflection amplitude about `1e-5 l`, far in the linear range)
//! starts a free vibration that runs for `duration` nondimensional time
//! units; the linearised tip deflection `sum_k q_k (l - x_k)` is recorded
//! every step, Hann-windowed and its spectrum (zero-padded FFT, rustfft)
//! scanned for peaks, each refined by golden-section maximisation of the
//! windowed DTFT. Bin width `2 pi / T` (`0.079` for the default `T = 80`);
//! after refinement the error is set by leakage from other peaks, which a
//! Hann window keeps below `~1e-6` relative for the modes requested here.

use std::f64::consts::PI;

use nalgebra::DMatrix;
use rustfft::{num_complex::Complex, FftPlanner};

use crate::drive::HubDrive;
use crate::engine::{Data, Integrator, Model, ObjKind};
use crate::{ChainModel, MujocoError};
use flexhub_beam::SpinProfile;
use flexhub_chain::{BeamReference, ChainGeometry, ChainMode, StepMap};
use flexhub_check::{non_negative, positive, ParamError};

/// How to get frequencies out of MuJoCo.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum Method {
    /// Eigenvalues of the finite-difference transition matrix.
    Linearise,
    /// Spectrum of a simulated free vibration lasting `duration`
    /// nondimensional time units.
    Fit {
        /// Record length in units of `sqrt(rhoA l^4 / EI)`.
        duration: f64,
    },
}

impl Method {
    /// Free-vibration fit with the default record length (80).
    pub const FIT: Method = Method::Fit { duration: 80.0 };
}

/// Most steps a free-vibration fit records (its signal is held in memory,
/// 8 bytes a step); a longer request is refused as an absurd time step.
pub const MAX_FIT_STEPS: u64 = 10_000_000;

/// Schur iterations allowed per matrix row before giving up.
const SCHUR_MAX_ITER_PER_ROW: usize = 100;

/// Centred finite-difference step for `mjd_transitionFD`.
const FD_EPS: f64 = 1e-6;
/// Allowed excess of the spectral radius over 1 (finite-difference noise).
const RADIUS_TOL: f64 = 1e-6;

/// The lowest `modes` natural frequencies of `spec` spinning at the
/// nondimensional rate `eta`, nondimensional (units of
/// `sqrt(EI / (rhoA l^4))`), ascending.
///
/// # Errors
/// Invalid `eta`/`modes`, load errors, [`MujocoError::Unstable`] /
/// [`MujocoError::UnstableStepMap`] when the time step is too large,
/// [`MujocoError::MissingModes`] when fewer modes are found.
pub fn chain_frequencies(
    spec: &ChainModel,
    eta: f64,
    modes: usize,
    method: Method,
) -> Result<Vec<f64>, MujocoError> {
    non_negative("eta", eta)?;
    if modes == 0 || modes > spec.links {
        return Err(ParamError::rule("modes", modes as f64, "must be in 1..=links").into());
    }
    let Method::Fit { duration } = method else {
        return Ok(chain_modes(spec, eta, modes)?.iter().map(|m| m.omega).collect());
    };
    positive("duration", duration)?;
    let scale = spec.time_scale();
    let model = Model::from_xml_str(&spec.to_mjcf()?)?;
    let theta = step_phases_fitted(&model, spec, eta / scale, duration * scale, modes)?;
    if theta.len() < modes {
        return Err(MujocoError::MissingModes { found: theta.len(), wanted: modes, method: "fit" });
    }
    let dt = model.timestep();
    Ok(theta.iter().take(modes).map(|&th| phase_to_omega(th, dt, spec.options.integrator) * scale).collect())
}

/// Modes `1..=modes` of `spec` spinning at the nondimensional rate `eta`
/// by linearisation ([`Method::Linearise`]), each identified by its shape
/// against the beam of `spec` with the rule the rapier chain uses
/// ([`flexhub_chain::BeamReference`]: the transition matrix's chain block
/// is a one-step [`StepMap`], whose eigenvectors' link angles are
/// compared with the beam's exact shapes, or a section table's own, in
/// the beam's mass metric). Nondimensional: `omega` is the chain's
/// frequency from the phase per step by the integrator's dispersion
/// relation ([`phase_to_omega`]: semi-implicit Euler's time error
/// removed), `omega_damped` the phase per step over `dt` (what a run
/// oscillates at), `sigma` the map's growth rate.
///
/// # Errors
/// Invalid `eta`/`modes`, load errors, [`MujocoError::UnstableStepMap`]
/// when the time step is too large, [`MujocoError::Chain`] for a beam the
/// exact solver refuses or a mode not identified
/// ([`flexhub_chain::ChainError::ModeNotIdentified`]).
pub fn chain_modes(spec: &ChainModel, eta: f64, modes: usize) -> Result<Vec<ChainMode>, MujocoError> {
    non_negative("eta", eta)?;
    if modes == 0 || modes > spec.links {
        return Err(ParamError::rule("modes", modes as f64, "must be in 1..=links").into());
    }
    let reference = BeamReference::of_spec(spec, eta, modes)?;
    let scale = spec.time_scale();
    let model = Model::from_xml_str(&spec.to_mjcf()?)?;
    let a = chain_step_map(&model, spec, eta / scale)?;
    let radius = step_eigenvalues(&a)?.iter().map(|z| z.norm()).fold(0.0, f64::max);
    if radius > 1.0 + RADIUS_TOL {
        return Err(MujocoError::UnstableStepMap { spectral_radius: radius, dt: model.timestep() });
    }
    // The map in nondimensional time: angles unchanged, rates times T.
    let n = spec.links;
    let dt = model.timestep() / scale;
    let columns: Vec<Vec<f64>> = (0..2 * n)
        .map(|j| {
            let col = if j < n { 1.0 } else { 1.0 / scale };
            (0..2 * n).map(|i| a[(i, j)] * col * if i < n { 1.0 } else { scale }).collect()
        })
        .collect();
    let map = StepMap::from_columns(&columns, dt, 1)?;
    let mut found = reference.identify(&map, &ChainGeometry::of_spec(spec), modes)?;
    for m in &mut found {
        m.omega = phase_to_omega(m.omega_damped * dt, dt, spec.options.integrator);
    }
    Ok(found)
}

/// Angular frequency \[rad/s\] from the phase advance per step `theta`.
pub fn phase_to_omega(theta: f64, dt: f64, integrator: Integrator) -> f64 {
    match integrator {
        Integrator::Euler => 2.0 * (theta / 2.0).sin() / dt,
        Integrator::Rk4 | Integrator::Implicit => theta / dt,
    }
}

pub(crate) fn steady_state<'m>(
    model: &'m Model,
    spec: &ChainModel,
    omega: f64,
) -> Result<(Data<'m>, HubDrive), MujocoError> {
    let mut data = Data::new(model);
    let drive = HubDrive::new(model, spec, SpinProfile::Constant { omega })?;
    drive.place(&mut data);
    data.forward()?;
    Ok((data, drive))
}

/// The chain block (hub's position and velocity rows and columns removed)
/// of `mjd_transitionFD` (centred, `eps = 1e-6`) at steady spin `omega`
/// \[rad/s\], for the time step and integrator in `model`: the one-step
/// map on `(hinge angles, hinge rates)`, root first.
fn chain_step_map(model: &Model, spec: &ChainModel, omega: f64) -> Result<DMatrix<f64>, MujocoError> {
    let (mut data, drive) = steady_state(model, spec, omega)?;
    let a = data.transition_matrix(FD_EPS, true)?;
    let nv = model.nv();
    let hub = drive.dof();
    let keep: Vec<usize> = (0..2 * nv).filter(|&i| i != hub && i != nv + hub).collect();
    Ok(DMatrix::from_fn(keep.len(), keep.len(), |i, j| a[(keep[i], keep[j])]))
}

/// Eigenvalues of the chain block of the transition matrix
/// ([`chain_step_map`]).
pub(crate) fn chain_step_eigenvalues(
    model: &Model,
    spec: &ChainModel,
    omega: f64,
) -> Result<Vec<Complex<f64>>, MujocoError> {
    step_eigenvalues(&chain_step_map(model, spec, omega)?)
}

/// Eigenvalues of a step map by a bounded Schur iteration: nalgebra's
/// default (`complex_eigenvalues`) iterates without limit and can hang on
/// a near-identity map (absurdly small dt); give up with a typed error
/// instead.
fn step_eigenvalues(chain: &DMatrix<f64>) -> Result<Vec<Complex<f64>>, MujocoError> {
    let n = chain.nrows();
    let schur = chain
        .clone()
        .try_schur(f64::EPSILON, SCHUR_MAX_ITER_PER_ROW * n.max(1))
        .ok_or(MujocoError::EigenSolver { size: n })?;
    Ok(schur.complex_eigenvalues().iter().copied().collect())
}

/// Phase advances per step of the lowest `modes` spectral peaks of a
/// simulated free vibration of `duration` \[s\].
fn step_phases_fitted(
    model: &Model,
    spec: &ChainModel,
    omega: f64,
    duration: f64,
    modes: usize,
) -> Result<Vec<f64>, MujocoError> {
    let (mut data, mut drive) = steady_state(model, spec, omega)?;
    let dt = model.timestep();
    let n = duration / dt;
    if n > MAX_FIT_STEPS as f64 {
        return Err(ParamError::rule("duration / timestep", n, "more steps than MAX_FIT_STEPS (1e7)").into());
    }
    let n = n.round() as usize;
    let last = model.id(ObjKind::Body, &format!("link{}", spec.links - 1))?;
    // Lever arm of joint k to the tip [m]; the signal is the linearised
    // tip deflection relative to the hub.
    let joints: Vec<(usize, f64)> = (0..spec.links)
        .map(|k| {
            let j = model.id(ObjKind::Joint, &format!("j{k}"))?;
            Ok((model.joint_qpos(j), spec.length - k as f64 * spec.link_length()))
        })
        .collect::<Result<_, MujocoError>>()?;
    // Impulse P on the last link for one step; P = 1e-5 rhoA l^2 / T
    // (T the time scale) gives a tip amplitude of order 1e-5 l.
    let p = 1e-5 * spec.rho_a * spec.length * spec.length / spec.time_scale();
    let dir = match spec.plane {
        flexhub_exact::Plane::InPlane => 1,    // world y (hub angle 0 at t = 0)
        flexhub_exact::Plane::OutOfPlane => 2, // world z
    };
    data.xfrc_applied_mut()[6 * last + dir] = p / dt;
    let mut signal = Vec::with_capacity(n);
    for i in 0..n {
        drive.step(&mut data)?;
        if i == 0 {
            data.xfrc_applied_mut()[6 * last + dir] = 0.0;
        }
        let q = data.qpos();
        signal.push(joints.iter().map(|&(a, lever)| q[a] * lever).sum::<f64>());
    }
    Ok(spectral_peaks(&signal, modes))
}

/// The lowest `count` spectral peaks of `x` (sampled once per step), as
/// phase advances per sample in `(0, pi)`.
fn spectral_peaks(x: &[f64], count: usize) -> Vec<f64> {
    let n = x.len();
    if n < 16 {
        return Vec::new();
    }
    let mean = x.iter().sum::<f64>() / n as f64;
    let w: Vec<f64> = x
        .iter()
        .enumerate()
        .map(|(i, &v)| (v - mean) * (0.5 - 0.5 * (2.0 * PI * i as f64 / (n - 1) as f64).cos()))
        .collect();
    let pad = 4;
    let len = (n * pad).next_power_of_two();
    let mut buf: Vec<Complex<f64>> = w.iter().map(|&v| Complex::new(v, 0.0)).collect();
    buf.resize(len, Complex::new(0.0, 0.0));
    FftPlanner::new().plan_fft_forward(len).process(&mut buf);
    let mag: Vec<f64> = buf[..len / 2].iter().map(|z| z.norm()).collect();
    let peak = mag.iter().copied().fold(0.0, f64::max);
    // A Hann main lobe is +-2 bins of the unpadded record wide and its
    // sidelobes fall monotonically, so a true peak is the maximum over
    // +-4 unpadded bins; sidelobes never are.
    let half = 4 * len / n + 1;
    let bin = 2.0 * PI / len as f64;
    let mut out = Vec::new();
    for k in 1..mag.len().saturating_sub(1) {
        if mag[k] < 1e-6 * peak {
            continue;
        }
        let lo = k.saturating_sub(half);
        let hi = (k + half).min(mag.len() - 1);
        if (lo..=hi).all(|j| j == k || mag[j] < mag[k]) {
            out.push(refine(&w, (k as f64 - 1.0) * bin, (k as f64 + 1.0) * bin));
            if out.len() == count {
                break;
            }
        }
    }
    out
}

/// `|sum_i w_i exp(-i theta i)|`, the windowed DTFT magnitude.
fn dtft(w: &[f64], theta: f64) -> f64 {
    let (s, c) = theta.sin_cos();
    let rot = Complex::new(c, -s);
    let mut z = Complex::new(1.0, 0.0);
    let mut acc = Complex::new(0.0, 0.0);
    for (i, &v) in w.iter().enumerate() {
        acc += z * v;
        z *= rot;
        if i % 1024 == 1023 {
            // Re-anchor the phasor to stop round-off drift.
            let (s, c) = (theta * (i + 1) as f64).sin_cos();
            z = Complex::new(c, -s);
        }
    }
    acc.norm()
}

/// Golden-section maximisation of the DTFT on `[a, b]`.
fn refine(w: &[f64], mut a: f64, mut b: f64) -> f64 {
    let g = (5f64.sqrt() - 1.0) / 2.0;
    let mut c = b - g * (b - a);
    let mut d = a + g * (b - a);
    let (mut fc, mut fd) = (dtft(w, c), dtft(w, d));
    for _ in 0..60 {
        if fc > fd {
            b = d;
            d = c;
            fd = fc;
            c = b - g * (b - a);
            fc = dtft(w, c);
        } else {
            a = c;
            c = d;
            fc = fd;
            d = a + g * (b - a);
            fd = dtft(w, d);
        }
    }
    (a + b) / 2.0
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn peaks_of_two_tones() {
        let (t1, t2) = (0.0123, 0.0789);
        let x: Vec<f64> =
            (0..20000).map(|i| (t1 * i as f64).sin() + 0.05 * (t2 * i as f64 + 0.3).cos()).collect();
        let p = spectral_peaks(&x, 2);
        assert_eq!(p.len(), 2);
        assert!((p[0] / t1 - 1.0).abs() < 1e-5, "{p:?}");
        assert!((p[1] / t2 - 1.0).abs() < 1e-5, "{p:?}");
    }

    #[test]
    fn euler_dispersion_inverts() {
        let (w, dt) = (3.0, 0.1);
        let theta = (1.0 - w * w * dt * dt / 2.0f64).acos();
        assert!((phase_to_omega(theta, dt, Integrator::Euler) - w).abs() < 1e-12);
    }
}
