//! Frequency scenes measured in the time domain: the beam is set
//! vibrating in each mode of interest at [`MEASURED_SPINS`] spins evenly
//! over the range, stepped by its own integrator at the host `dt`, and its
//! frequency is read off the phase of the mode's state
//! ([`simulated_frequency`]); the error is that against `flexhub-exact`.

use crate::predict::exact_omegas;
use crate::request::AdviceRequest;
use crate::scene::AdviceScene;
use crate::AdviceError;
use flexhub_beam::{BaseMotion, FlexBeam, Plane};
use nalgebra::DVector;

/// Spins the measurement samples, evenly over the range (the prediction
/// uses [`crate::advise::PREDICTION_SPINS`] = 9; these are those and the eight between).
pub const MEASURED_SPINS: usize = 17;

/// Frequency \[rad/s\] of mode `j` of `plane` as the integrator steps it
/// (simulated free vibration at constant spin `omega`): the phase of the
/// mode's state `(c, -c'/omega_j)` (modal coordinate and rate) unwrapped
/// step by step, averaged over the run after a short start (where
/// generalized-alpha's spurious root dies out). For the midpoint rule the
/// state turns by exactly `2 atan(omega_j h / 2)` per step (the energy is a
/// quadratic invariant), so this reads the discrete frequency to round-off.
///
/// # Errors
/// The beam's eigen-analysis and step errors.
pub fn simulated_frequency(
    beam: &mut FlexBeam,
    plane: Plane,
    omega: f64,
    j: usize,
    dt: f64,
) -> Result<f64, AdviceError> {
    let motion = BaseMotion::spin_z(omega, 0.0);
    let (s, x) = beam.plane_modes(plane, &motion)?;
    let wj = s[j].max(0.0).sqrt();
    let n = beam.modes();
    let off = if plane == Plane::InPlane { 0 } else { n };
    let mut q = DVector::zeros(2 * n);
    for i in 0..n {
        q[off + i] = x[(i, j)];
    }
    beam.set_state(0.0, q, DVector::zeros(2 * n), &motion)?;
    let mx = &beam.matrices().mass * x.column(j);
    let phase = |b: &FlexBeam| -> f64 {
        let c = mx.dot(&b.state().q.rows(off, n));
        let v = mx.dot(&b.state().v.rows(off, n));
        (-v / wj).atan2(c)
    };
    // About 2 periods of the discrete motion, at least 64 and at most 4000 steps.
    let steps = ((4.0 * std::f64::consts::PI / (wj * dt)).ceil() as usize).clamp(64, 4000);
    let skip = 16;
    let (mut total, mut last) = (0.0, 0.0);
    for i in 0..skip + steps {
        beam.step(dt, &motion)?;
        let p = phase(beam);
        if i >= skip {
            let mut d = p - last;
            while d > std::f64::consts::PI {
                d -= 2.0 * std::f64::consts::PI;
            }
            while d <= -std::f64::consts::PI {
                d += 2.0 * std::f64::consts::PI;
            }
            total += d;
        }
        last = p;
    }
    Ok(total / (steps as f64 * dt))
}

/// Largest relative error of the simulated frequencies of `beam` (the
/// request's modes and planes, [`MEASURED_SPINS`] spins) against the exact
/// ones; infinite if the beam has fewer modes than asked, diverges or
/// cannot be stepped.
///
/// # Errors
/// The exact solver's errors.
pub fn frequency_error(
    beam: &mut FlexBeam,
    scene: &AdviceScene,
    req: &AdviceRequest,
) -> Result<f64, AdviceError> {
    if beam.modes() < req.modes {
        return Ok(f64::INFINITY);
    }
    let mut worst = 0.0_f64;
    for &plane in req.planes.planes() {
        for &w in &crate::advise::spin_samples(scene, MEASURED_SPINS) {
            let exact = exact_omegas(scene, plane, w, req.modes)?;
            for (j, e) in exact.iter().enumerate() {
                let e = match simulated_frequency(beam, plane, w, j, scene.host.dt) {
                    Ok(sim) if sim.is_finite() && sim > 0.0 => (sim / e - 1.0).abs(),
                    _ => f64::INFINITY,
                };
                worst = worst.max(e);
            }
        }
    }
    Ok(worst)
}
