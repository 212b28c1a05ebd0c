//! Prescribed motion of the base frame, in base-frame components.
//!
//! The beam is clamped at `(R, 0, 0)` of its base frame and points along
//! the base `x` axis; `y` is the in-plane (chordwise, "direction of
//! rotation" for a spin about `+z`) and `z` the out-of-plane (flapwise)
//! deflection direction.

use nalgebra::Vector3;

/// The base frame's motion at one instant, all vectors in base-frame
/// components.
#[derive(Debug, Clone, Copy, PartialEq, Default)]
pub struct BaseMotion {
    /// Angular velocity `omega` of the base frame \[rad/s\].
    pub angular_velocity: Vector3<f64>,
    /// Angular acceleration `d omega / dt` of the base frame \[rad/s^2\].
    pub angular_acceleration: Vector3<f64>,
    /// Absolute acceleration `a_O` of the base frame's origin \[m/s^2\].
    pub linear_acceleration: Vector3<f64>,
    /// Gravitational acceleration `g` \[m/s^2\].
    pub gravity: Vector3<f64>,
}

impl BaseMotion {
    /// Spin about the base `z` axis (perpendicular to the beam) at
    /// `omega` \[rad/s\] with angular acceleration `omega_dot` \[rad/s^2\]:
    /// the seed's setting (in-plane = `y`).
    #[must_use]
    pub fn spin_z(omega: f64, omega_dot: f64) -> Self {
        Self {
            angular_velocity: Vector3::new(0.0, 0.0, omega),
            angular_acceleration: Vector3::new(0.0, 0.0, omega_dot),
            ..Self::default()
        }
    }

    /// Constant angular velocity `omega` \[rad/s\] about any axis.
    #[must_use]
    pub fn constant_spin(omega: Vector3<f64>) -> Self {
        Self { angular_velocity: omega, ..Self::default() }
    }

    /// Returns the motion with gravity `g` \[m/s^2\] (base-frame components).
    #[must_use]
    pub fn with_gravity(self, g: Vector3<f64>) -> Self {
        Self { gravity: g, ..self }
    }

    /// Checks that every component is finite.
    ///
    /// # Errors
    /// [`crate::BeamError::InvalidParameter`] naming the first non-finite
    /// field (`angular_velocity`, `angular_acceleration`,
    /// `linear_acceleration`, `gravity`).
    pub fn validate(&self) -> Result<(), crate::BeamError> {
        use flexhub_check::all_finite;
        all_finite("angular_velocity", &self.angular_velocity)?;
        all_finite("angular_acceleration", &self.angular_acceleration)?;
        all_finite("linear_acceleration", &self.linear_acceleration)?;
        Ok(all_finite("gravity", &self.gravity)?)
    }

    /// The coefficients of the linearised loads (crate docs, "Equations
    /// of motion").
    pub(crate) fn coefficients(&self) -> Coefficients {
        let w = self.angular_velocity;
        let a = self.angular_acceleration;
        let f = self.gravity - self.linear_acceleration;
        Coefficients {
            spin_tension: w.y * w.y + w.z * w.z,
            axial_force: f.x,
            soft_yy: w.x * w.x + w.z * w.z,
            soft_zz: w.x * w.x + w.y * w.y,
            couple_yz: a.x - w.y * w.z,
            couple_zy: -(a.x + w.y * w.z),
            gyro: 2.0 * w.x,
            uniform_y: f.y,
            uniform_z: f.z,
            moment_y: -(a.z + w.x * w.y),
            moment_z: a.y - w.x * w.z,
        }
    }
}

/// Scalar coefficients multiplying the precomputed matrices.
#[derive(Debug, Clone, Copy)]
pub(crate) struct Coefficients {
    /// `omega_y^2 + omega_z^2`, multiplies `G_W` \[1/s^2\].
    pub spin_tension: f64,
    /// `g_x - a_Ox`, multiplies `G_A` \[m/s^2\].
    pub axial_force: f64,
    /// `omega_x^2 + omega_z^2`: in-plane softening, multiplies `-M`.
    pub soft_yy: f64,
    /// `omega_x^2 + omega_y^2`: out-of-plane softening, multiplies `-M`.
    pub soft_zz: f64,
    /// `dot omega_x - omega_y omega_z`: `y` load per unit `w`, multiplies `M`.
    pub couple_yz: f64,
    /// `-(dot omega_x + omega_y omega_z)`: `z` load per unit `v`, multiplies `M`.
    pub couple_zy: f64,
    /// `2 omega_x`: gyroscopic (Coriolis) coefficient.
    pub gyro: f64,
    /// `g_y - a_Oy`, multiplies `p0`.
    pub uniform_y: f64,
    /// `g_z - a_Oz`, multiplies `p0`.
    pub uniform_z: f64,
    /// `-(dot omega_z + omega_x omega_y)`, multiplies `p1`.
    pub moment_y: f64,
    /// `dot omega_y - omega_x omega_z`, multiplies `p1`.
    pub moment_z: f64,
}
