//! Conversions between rapier's `Real` types and the f64 nalgebra types
//! the beam works in (public for crates built on the plugin, such as
//! `flexhub-scene`).

use crate::rapier::dynamics::RigidBody;
use crate::rapier::math::{Pose, Real, Vector};
use nalgebra::{Isometry3, Matrix3, Quaternion, Translation3, UnitQuaternion, Vector3};

/// rapier vector -> nalgebra f64 vector.
pub fn vec_in(v: Vector) -> Vector3<f64> {
    Vector3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z))
}

/// nalgebra f64 vector -> rapier vector (rounded to `Real`).
pub fn vec_out(v: &Vector3<f64>) -> Vector {
    Vector::new(v.x as Real, v.y as Real, v.z as Real)
}

/// A body's rotation, f64 (renormalised).
pub fn rb_rotation(rb: &RigidBody) -> UnitQuaternion<f64> {
    iso(rb.position()).rotation
}

/// rapier pose -> nalgebra f64 isometry (quaternion renormalised in f64).
#[must_use]
pub fn iso(p: &Pose) -> Isometry3<f64> {
    let q = p.rotation;
    let rot = UnitQuaternion::from_quaternion(Quaternion::new(
        f64::from(q.w),
        f64::from(q.x),
        f64::from(q.y),
        f64::from(q.z),
    ));
    Isometry3::from_parts(Translation3::from(vec_in(p.translation)), rot)
}

/// World inertia tensor about the centre of mass, f64 \[kg m^2\].
pub fn world_inertia(rb: &RigidBody) -> Matrix3<f64> {
    let local = rb.mass_properties().local_mprops.reconstruct_inertia_matrix();
    let m = Matrix3::from_fn(|i, k| f64::from(local.col(k)[i]));
    let r = rb_rotation(rb).to_rotation_matrix();
    r.matrix() * m * r.matrix().transpose()
}
