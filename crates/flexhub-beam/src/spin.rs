//! The hub's prescribed spin about the base `z` axis: one profile type for
//! every backend (the modal beam's base motion, the MuJoCo hub servo, the
//! rapier chain's kinematic hub, the hooked beam's kinematic host).
//!
//! ```
//! use flexhub_beam::SpinProfile;
//!
//! let kane = SpinProfile::KANE; // Omega_s = 6 rad/s reached in T_s = 15 s
//! assert_eq!(kane.rate(15.0), 6.0);
//! assert_eq!(kane.acceleration(20.0), 0.0);
//! // After the spin-up the hub has turned Omega_s T_s / 2 plus Omega_s (t - T_s).
//! assert!((kane.angle(20.0) - (45.0 + 30.0)).abs() < 1e-12);
//!
//! // Any other history: angle, rate and acceleration as closed forms.
//! let wobble = SpinProfile::user(|t| 1.0 - t.cos(), |t| t.sin(), |t| t.cos());
//! assert_eq!(wobble.rate(0.0), 0.0);
//! ```

use std::f64::consts::PI;
use std::fmt;
use std::sync::Arc;

use crate::motion::BaseMotion;
use flexhub_check::{finite, positive, ParamError};

/// A scalar function of time `t` \[s\], shared by clones of a profile.
type TimeFunction = Arc<dyn Fn(f64) -> f64 + Send + Sync>;

/// Hub spin history about the base `z` axis: angle `theta(t)` \[rad\],
/// rate `Omega(t)` \[rad/s\] and acceleration `dOmega/dt` \[rad/s^2\],
/// all in closed form.
#[derive(Clone)]
pub enum SpinProfile {
    /// `Omega(t) = omega` for all `t`, `theta = omega t`.
    Constant {
        /// Spin rate \[rad/s\].
        omega: f64,
    },
    /// The Kane, Ryan & Banerjee (1987) spin-up:
    ///
    /// ```text
    /// Omega(t) = (Omega_s / T_s) (t - (T_s / 2 pi) sin(2 pi t / T_s))      t < T_s
    ///          = Omega_s                                                   t >= T_s
    /// theta(t) = (Omega_s / T_s) (t^2/2 + (T_s / 2 pi)^2 (cos(2 pi t / T_s) - 1))
    ///          = Omega_s T_s / 2 + Omega_s (t - T_s)                        t >= T_s
    /// ```
    KaneSpinUp {
        /// Final rate `Omega_s` \[rad/s\].
        omega_s: f64,
        /// Spin-up time `T_s` \[s\].
        t_s: f64,
    },
    /// A user's history, built by [`SpinProfile::user`].
    User(UserSpin),
}

/// A user-supplied spin history (see [`SpinProfile::user`]).
#[derive(Clone)]
pub struct UserSpin {
    angle: TimeFunction,
    rate: TimeFunction,
    acceleration: TimeFunction,
}

impl fmt::Debug for SpinProfile {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        match self {
            Self::Constant { omega } => f.debug_struct("Constant").field("omega", omega).finish(),
            Self::KaneSpinUp { omega_s, t_s } => {
                f.debug_struct("KaneSpinUp").field("omega_s", omega_s).field("t_s", t_s).finish()
            }
            Self::User(_) => f.write_str("User(..)"),
        }
    }
}

impl fmt::Debug for UserSpin {
    fn fmt(&self, f: &mut fmt::Formatter<'_>) -> fmt::Result {
        f.write_str("UserSpin(..)")
    }
}

impl SpinProfile {
    /// Kane et al.'s manoeuvre as used throughout the workspace:
    /// `Omega_s = 6 rad/s` reached in `T_s = 15 s`.
    pub const KANE: SpinProfile = SpinProfile::KaneSpinUp { omega_s: 6.0, t_s: 15.0 };

    /// A user's history from its angle \[rad\], rate \[rad/s\] and
    /// acceleration \[rad/s^2\] as functions of `t` \[s\]. They should be
    /// consistent (`rate = d angle / dt`, `acceleration = d rate / dt`):
    /// the rapier chain follows the angle, the modal beam the rate and
    /// acceleration.
    #[must_use]
    pub fn user(
        angle: impl Fn(f64) -> f64 + Send + Sync + 'static,
        rate: impl Fn(f64) -> f64 + Send + Sync + 'static,
        acceleration: impl Fn(f64) -> f64 + Send + Sync + 'static,
    ) -> Self {
        Self::User(UserSpin {
            angle: Arc::new(angle),
            rate: Arc::new(rate),
            acceleration: Arc::new(acceleration),
        })
    }

    /// Checks the parameters: a finite `omega` / `omega_s`, a finite and
    /// positive `t_s` (a user profile is not checked here; its values are,
    /// by whoever consumes them, e.g. [`BaseMotion::validate`]).
    ///
    /// # Errors
    /// A [`ParamError`] naming `omega`, `omega_s` or `t_s`.
    pub fn validate(&self) -> Result<(), ParamError> {
        match *self {
            Self::Constant { omega } => {
                finite("omega", omega)?;
            }
            Self::KaneSpinUp { omega_s, t_s } => {
                finite("omega_s", omega_s)?;
                positive("t_s", t_s)?;
            }
            Self::User(_) => {}
        }
        Ok(())
    }

    /// Hub angle `theta(t) = int_0^t Omega` \[rad\].
    #[must_use]
    pub fn angle(&self, t: f64) -> f64 {
        match self {
            &Self::Constant { omega } => omega * t,
            &Self::KaneSpinUp { omega_s, t_s } => {
                if t < t_s {
                    let c = t_s / (2.0 * PI);
                    omega_s / t_s * (t * t / 2.0 + c * c * ((t / c).cos() - 1.0))
                } else {
                    omega_s * t_s / 2.0 + omega_s * (t - t_s)
                }
            }
            Self::User(u) => (u.angle)(t),
        }
    }

    /// Hub rate `Omega(t)` \[rad/s\].
    #[must_use]
    pub fn rate(&self, t: f64) -> f64 {
        match self {
            &Self::Constant { omega } => omega,
            &Self::KaneSpinUp { omega_s, t_s } => {
                if t >= t_s {
                    omega_s
                } else {
                    let phase = 2.0 * PI * t / t_s;
                    omega_s / t_s * (t - t_s / (2.0 * PI) * phase.sin())
                }
            }
            Self::User(u) => (u.rate)(t),
        }
    }

    /// Hub angular acceleration `dOmega/dt` \[rad/s^2\]:
    /// `(Omega_s / T_s) (1 - cos(2 pi t / T_s))` during the Kane spin-up.
    #[must_use]
    pub fn acceleration(&self, t: f64) -> f64 {
        match self {
            Self::Constant { .. } => 0.0,
            &Self::KaneSpinUp { omega_s, t_s } => {
                if t >= t_s {
                    0.0
                } else {
                    let phase = 2.0 * PI * t / t_s;
                    omega_s / t_s * (1.0 - phase.cos())
                }
            }
            Self::User(u) => (u.acceleration)(t),
        }
    }

    /// The base motion at `t` \[s\]: spin about `z` at [`Self::rate`] with
    /// [`Self::acceleration`] ([`BaseMotion::spin_z`]).
    #[must_use]
    pub fn motion(&self, t: f64) -> BaseMotion {
        BaseMotion::spin_z(self.rate(t), self.acceleration(t))
    }

    /// [`Self::motion`] under gravity `g` \[m/s^2\] given in the inertial
    /// frame (the hub's `z` axis is the spin axis), turned into the hub
    /// frame at [`Self::angle`] ([`rotating_gravity`]). Without gravity it
    /// is [`Self::motion`], the angle unused.
    #[must_use]
    pub fn motion_under(&self, g: [f64; 3], t: f64) -> BaseMotion {
        if g == [0.0; 3] {
            return self.motion(t);
        }
        let [x, y, z] = rotating_gravity(g, self.angle(t));
        self.motion(t).with_gravity(nalgebra::Vector3::new(x, y, z))
    }
}

/// Gravity `g` given in the inertial frame, seen in the frame turned by
/// `theta` \[rad\] about `z`: `R_z(-theta) g`.
#[must_use]
pub fn rotating_gravity(g: [f64; 3], theta: f64) -> [f64; 3] {
    let (s, c) = theta.sin_cos();
    [c * g[0] + s * g[1], -s * g[0] + c * g[1], g[2]]
}

#[cfg(test)]
mod tests {
    use super::*;

    /// Central differences of step `h` have error `h^2 / 6 |f'''|`; with
    /// `|f'''| <= (2 pi / T_s)^2 Omega_s / T_s ~ 0.07` and rounding
    /// `eps |f| / h`, `h = 1e-5` leaves `< 1e-9` for the rate and `< 1e-8`
    /// for the acceleration (one more derivative, `|f''''| ~ 0.03`).
    #[test]
    fn gravity_turns_with_the_hub() {
        let g = rotating_gravity([1.0, 0.0, -9.81], PI / 2.0);
        assert!((g[0]).abs() < 1e-15 && (g[1] + 1.0).abs() < 1e-15 && g[2] == -9.81);
        let m = SpinProfile::Constant { omega: 1.0 }.motion_under([1.0, 0.0, 0.0], PI / 2.0);
        assert!(m.gravity[0].abs() < 1e-15 && (m.gravity[1] + 1.0).abs() < 1e-15);
    }

    #[test]
    fn kane_profile_is_consistent() {
        let p = SpinProfile::KANE;
        assert!((p.rate(15.0 - 1e-12) - 6.0).abs() < 1e-9);
        assert!((p.angle(15.0 - 1e-12) - p.angle(15.0)).abs() < 1e-9);
        for t in [0.5, 3.0, 7.5, 14.0, 16.0] {
            let h = 1e-5;
            let dth = (p.angle(t + h) - p.angle(t - h)) / (2.0 * h);
            let dw = (p.rate(t + h) - p.rate(t - h)) / (2.0 * h);
            assert!((dth - p.rate(t)).abs() < 1e-8, "{t}");
            assert!((dw - p.acceleration(t)).abs() < 1e-7, "{t}");
        }
    }

    #[test]
    fn constant_and_user_profiles() {
        let c = SpinProfile::Constant { omega: 2.5 };
        assert_eq!((c.angle(2.0), c.rate(7.0), c.acceleration(1.0)), (5.0, 2.5, 0.0));
        let u = SpinProfile::user(|t| t * t, |t| 2.0 * t, |_| 2.0);
        assert_eq!((u.angle(3.0), u.rate(3.0), u.acceleration(3.0)), (9.0, 6.0, 2.0));
        assert_eq!(u.motion(3.0), BaseMotion::spin_z(6.0, 2.0));
        assert!(u.validate().is_ok());
    }

    #[test]
    fn bad_parameters_are_named() {
        let name = |p: SpinProfile| p.validate().unwrap_err().name;
        assert_eq!(name(SpinProfile::Constant { omega: f64::NAN }), "omega");
        assert_eq!(name(SpinProfile::KaneSpinUp { omega_s: f64::INFINITY, t_s: 1.0 }), "omega_s");
        assert_eq!(name(SpinProfile::KaneSpinUp { omega_s: 1.0, t_s: 0.0 }), "t_s");
    }
}
