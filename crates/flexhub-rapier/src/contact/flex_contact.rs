//! One contact of the last contact step.

use super::FlexBodyLocation;
use crate::rapier::geometry::ColliderHandle;
use nalgebra::Vector3;

/// One contact of the last [`FlexContactSet::step`](crate::FlexContactSet::step).
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlexContact {
    /// The contact point `P` on the beam.
    pub location: FlexBodyLocation,
    /// The other collider.
    pub collider: ColliderHandle,
    /// Unit normal, world: the direction of the force on the beam.
    pub normal: Vector3<f64>,
    /// Penetration depth \[m\].
    pub depth: f64,
    /// Normal force on the beam (the other body gets the opposite) \[N\], `> 0`.
    pub force: f64,
    /// Penalty stiffness used \[N/m\].
    pub stiffness: f64,
    /// Penalty damping used \[N s/m\].
    pub damping: f64,
    /// Effective mass `m_eff` of the contact (C2) \[kg\].
    pub effective_mass: f64,
    /// `omega_c dt = dt sqrt(N k / m_eff)`: stable below 2 \[-\].
    pub frequency_ratio: f64,
}

impl FlexContact {
    /// Force vector on the beam, world \[N\].
    #[must_use]
    pub fn force_vector(&self) -> Vector3<f64> {
        self.normal * self.force
    }
    /// Energy stored in the penalty spring, `1/2 k delta^2` \[J\].
    #[must_use]
    pub fn potential_energy(&self) -> f64 {
        0.5 * self.stiffness * self.depth * self.depth
    }
}
