//! How far rounding alone moves the momenta of a host and its beams:
//! rapier's storage of the host's state in `Real` and the free step's
//! acceptance at its residual's round-off floor; the one bound the
//! conservation tests use ([`storage_drift_bound`]).

use super::free_step::ROUND_OFF_FLOOR;
use crate::convert::{vec_in, world_inertia};
use crate::rapier::dynamics::RigidBody;
use crate::rapier::math::Real;

/// The sizes of a body's motion that set its rounding drift (take the
/// largest over the run: [`MotionScales::max`]).
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct MotionScales {
    /// Mass, beams folded in \[kg\].
    pub mass: f64,
    /// Largest principal moment of inertia about the centre of mass \[kg m^2\].
    pub inertia: f64,
    /// `|omega|` \[rad/s\].
    pub rate: f64,
    /// `|v|` of the centre of mass \[m/s\].
    pub speed: f64,
    /// `|c|`, the centre of mass's distance from the world origin \[m\].
    pub distance: f64,
}

impl MotionScales {
    /// The scales of `rb` now (rapier's mass properties, the undeformed
    /// beams folded in).
    #[must_use]
    pub fn of(rb: &RigidBody) -> Self {
        let inertia = world_inertia(rb).symmetric_eigenvalues().max();
        Self {
            mass: f64::from(rb.mass()),
            inertia,
            rate: vec_in(rb.angvel()).norm(),
            speed: vec_in(rb.linvel()).norm(),
            distance: vec_in(rb.center_of_mass()).norm(),
        }
    }

    /// The larger of each scale.
    #[must_use]
    pub fn max(self, other: Self) -> Self {
        Self {
            mass: self.mass.max(other.mass),
            inertia: self.inertia.max(other.inertia),
            rate: self.rate.max(other.rate),
            speed: self.speed.max(other.speed),
            distance: self.distance.max(other.distance),
        }
    }
}

/// Bounds on the drift of a momentum from rounding alone, absolute.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct DriftBound {
    /// Linear momentum \[kg m/s\].
    pub linear: f64,
    /// Angular momentum about the world origin \[kg m^2/s\].
    pub angular: f64,
}

/// Standard deviations the bound allows ([`storage_drift_bound`]): a 3-vector random walk leaves
/// `4 sigma` with probability below `1e-8`, and its largest excursion
/// over the run at most twice as often (reflection principle).
const SIGMAS: f64 = 4.0;

/// The drift of the total linear and angular momentum (about the world
/// origin) of a dynamic host and its beams after `steps` steps of
/// `substeps` solver substeps each, from rounding alone: rapier's storage
/// of the host's state in `Real` (`f32` by default), and the free step's
/// Newton, which may accept a step whose corrections stall at the
/// residual's round-off floor (the beams' state and the coupled step are
/// `f64`). With `f32` the first dominates; with `f64` (feature `f64`)
/// rapier's storage is 2^29 times finer and the second does.
///
/// Derivation (unit roundoff `u = Real::EPSILON / 2`; a stored value is
/// off by at most `u |x_i|` per component, so `|dx| <= u |x|`):
///
/// * **Position, systematic.** Each substep rapier adds `v h / s` to the
///   centre of mass, and each step converts between the body's origin and
///   its centre of mass twice: `s + 2` roundings at `|c|` per step. With
///   nothing acting the velocity, hence the increment, is the same `Real`
///   every step, so each rounding errs the same way and the errors add up
///   linearly (not as a random walk): after `N` steps `|dc| <= N (s + 2) u |c|`,
///   and the moment `c x P` moves by `m |v|` times that. (Measured on
///   `models/scenes/satellite_free.toml`: the angular drift grows in
///   proportion to time, 5.7e-6, 1.1e-5, 2.3e-5, 4.4e-5 of `|L|` after
///   1.25, 2.5, 5 and 10 s; with the bus at rest it stays below 2.6e-6.)
/// * **Velocities and orientation, a random walk.** The angular and
///   linear velocity are stored once per step (the coupled step's
///   write-back), `|I d omega| <= I_max u |omega|`, `m |c x dv| <= m |c| u |v|`
///   and `|dP| <= m u |v|`; each substep rapier turns the orientation by
///   its linearised update `(1 + omega h/2) q` and normalises it, four
///   roundings per component (three sums, the normalisation), a turn
///   `theta = 2 dq` with `E |theta|^2 <= 16 u^2 / 3` that moves `I(R) omega`
///   by at most `2 I_max |omega| |theta|`. These change from step to step
///   as the body turns; taken as independent and uniform
///   (`E |dx|^2 <= u^2 |x|^2 / 3`), per step `E |dL|^2 <= (u^2 / 3)
///   (I_max^2 |omega|^2 (1 + 64 s) + m^2 |c|^2 |v|^2)` and
///   `E |dP|^2 <= (u^2 / 3) m^2 |v|^2`, and after `N` steps the bound is
///   4 standard deviations, `4 sqrt(N) sigma`.
///
/// * **The free step's acceptance, a random walk.** Its Newton accepts a
///   host velocity whose last correction, in the velocity scale
///   `S = |v| + |omega| l + (|P_t| + |P_e|) / m + (|L_t| + |L_r| + |L_e|) / (m l)`
///   (`l = sqrt(tr I / m)`; target, rigid and elastic momenta), is at most
///   `F S` with `F` the round-off floor it accepts a stalled correction at
///   (`1e-9`; a converged one is below `16 eps_64`). A stalled correction
///   is the residual's noise, `J dx`, and the accepted iterate's residual,
///   the momentum the step leaves unbalanced, is noise of the same size,
///   at most `2 |J dx|` (the factor for the correction that need not
///   halve). `J` is the balance's Jacobian: `m` and the inertia about the
///   world origin `I + m |c|^2`, coupled by `m |c|`, the elastic part's
///   derivatives at most the rigid beams' (Bessel: a factor 2) and the
///   beams' first moment, at most `sqrt(m I_max)`. With
///   `sqrt(I_max / m) <= l <= sqrt(3 I_max / m)`, the elastic momenta at
///   most the rigid ones (`|P_e| <= m |v|`, `|L_e| <= L_r = I_max |omega| + m |c| |v|`)
///   and the targets at most twice them,
///   `S <= 4 |v| + |omega| sqrt(3 I_max / m) + 4 L_r / sqrt(I_max m)`, and
///   per step, with `x = F S`, `|dP| <= 2 (2 m + sqrt(m I_max) / l) x <= 6 m x`
///   and `|dL| <= 2 (2 (I_max + m |c|^2) / l + m |c| + sqrt(m I_max)) x`,
///   taken as the standard deviation of independent steps: `4 sqrt(N)` times that
///   (measured on the 419 kg ball of `tests/hook_free_light.rs` with `f64`:
///   7.2e-10 kg m^2/s in 600 steps, where the storage part alone gives
///   5.3e-11). Spin-axis hosts converge to `16 eps_64`; the term
///   over-bounds them.
///
/// The bound is the sum of the parts. The scales are worst cases
/// (largest moment, errors aligned), so it is an upper bound.
///
/// ```
/// use flexhub_rapier::flex_body::{storage_drift_bound, MotionScales};
/// let scales = MotionScales { mass: 160.0, inertia: 155.0, rate: 0.5, speed: 0.11, distance: 2.3 };
/// let bound = storage_drift_bound(2000, 4, &scales);
/// // f32 (default): about 4.1e-2 kg m^2/s on the 159 kg m^2/s of the satellite scene
/// // (3.7e-2 from rapier's storage) and 8.4e-4 kg m/s (1.1e-4 from the storage).
/// assert!(bound.angular < 5e-2 && bound.linear < 1e-3);
/// ```
#[must_use]
pub fn storage_drift_bound(steps: u64, substeps: usize, scales: &MotionScales) -> DriftBound {
    let u = f64::from(Real::EPSILON) / 2.0;
    let s = substeps.max(1) as f64;
    let MotionScales { mass, inertia, rate, speed, distance } = *scales;
    let spin = inertia * rate;
    let moment = mass * distance * speed;
    let per_step_angular = u / 3f64.sqrt() * (spin * spin * (1.0 + 64.0 * s) + moment * moment).sqrt();
    let per_step_linear = u / 3f64.sqrt() * mass * speed;
    let walk = SIGMAS * (steps as f64).sqrt();
    let systematic = steps as f64 * (s + 2.0) * u * moment;
    let (newton_linear, newton_angular) = newton_floor_per_step(scales);
    DriftBound {
        linear: walk * (per_step_linear + newton_linear),
        angular: systematic + walk * (per_step_angular + newton_angular),
    }
}

/// The momenta one free step may leave unbalanced when its Newton accepts
/// a correction stalled at [`ROUND_OFF_FLOOR`] (`(linear, angular)`; the
/// derivation in [`storage_drift_bound`]).
fn newton_floor_per_step(scales: &MotionScales) -> (f64, f64) {
    let MotionScales { mass, inertia, rate, speed, distance } = *scales;
    if !(mass > 0.0 && inertia > 0.0) {
        return (0.0, 0.0);
    }
    let ell = (inertia / mass).sqrt();
    let rigid = inertia * rate + mass * distance * speed;
    let scale = 4.0 * speed + rate * (3.0 * inertia / mass).sqrt() + 4.0 * rigid / (mass * ell);
    let x = ROUND_OFF_FLOOR * scale;
    let angular = 2.0
        * (2.0 * (inertia + mass * distance * distance) / ell + mass * distance + (mass * inertia).sqrt());
    (6.0 * mass * x, angular * x)
}
