//! The step of a beam on a kinematic or fixed host: one-way coupling,
//! the base motion read from the body (or prescribed), the beam advanced
//! by its own integrator.

use super::{FlexBody, FlexBodyError};
use crate::convert::{iso, vec_in};
use crate::rapier::dynamics::{RigidBody, RigidBodyType};
use flexhub_beam::BaseMotion;
use flexhub_beam::ParamError;
use nalgebra::Vector3;

impl FlexBody {
    /// One step of a beam on a kinematic or fixed host (module docs).
    pub(super) fn step_prescribed(
        &mut self,
        rb: &RigidBody,
        h: f64,
        g: Vector3<f64>,
    ) -> Result<(), FlexBodyError> {
        let now = iso(rb.position()) * self.frame;
        let (omega_w, origin_velocity) = if rb.body_type() == RigidBodyType::KinematicPositionBased {
            let next = iso(rb.next_position()) * self.frame;
            let rel = next.rotation * now.rotation.inverse();
            (rel.scaled_axis() / h, (next.translation.vector - now.translation.vector) / h)
        } else {
            let c = vec_in(rb.center_of_mass());
            let w = vec_in(rb.angvel());
            (w, vec_in(rb.linvel()) + w.cross(&(now.translation.vector - c)))
        };
        if !(omega_w.iter().chain(origin_velocity.iter()).all(|x| x.is_finite())) {
            return Err(FlexBodyError::InvalidParameter(ParamError::rule(
                "host motion",
                f64::NAN,
                "kinematic pose or velocity is not finite",
            )));
        }
        match &self.prescribed {
            Some(f) => self.beam.step_with(h, f)?,
            None => {
                let (dw, a_o) = self.last_rates.map_or((Vector3::zeros(), Vector3::zeros()), |(w0, v0)| {
                    ((omega_w - w0) / h, (origin_velocity - v0) / h)
                });
                let r = now.rotation.inverse();
                let motion = BaseMotion {
                    angular_velocity: r * omega_w,
                    angular_acceleration: r * dw,
                    linear_acceleration: r * a_o,
                    gravity: r * g,
                };
                self.beam.step(h, &motion)?;
            }
        }
        self.last_rates = Some((omega_w, origin_velocity));
        Ok(())
    }
}
