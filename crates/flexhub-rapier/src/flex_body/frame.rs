//! Attachment frames built from a rotation axis: the base frame of a
//! beam (module docs, "Frames": beam along `+x`, spin axis `z`) from the
//! hub's axis and the direction the beam points in.

use super::FlexBodyError;
use crate::convert::vec_in;
use crate::rapier::math::{Pose, Real, Rotation, Vector};
use nalgebra::{Matrix3, Rotation3, UnitQuaternion, Vector3};

/// The body-local attachment frame of a beam whose base `z` is `axis`
/// (the hub's rotation axis), whose length points along the part of
/// `radial` normal to `axis`, and whose base origin is `origin` (on the
/// axis): `x = normalize(radial - (radial . z) z)`, `y = z x x`. Works
/// for Y-up and Z-up rotors alike: `frame_about(Vector::Y, Vector::X, ..)`
/// is the Y-up blade along `+x`, `frame_about(Vector::Z, Vector::X, ..)`
/// the identity.
///
/// ```
/// use flexhub_rapier::flex_body::frame_about;
/// use flexhub_rapier::rapier::prelude::*;
/// // A Y-up rotor: blade along +x, spinning about +y.
/// let frame = frame_about(Vector::Y, Vector::X, Vector::ZERO)?;
/// assert!((frame.rotation * Vector::Z - Vector::Y).length() < 1e-6);
/// assert!((frame.rotation * Vector::X - Vector::X).length() < 1e-6);
/// // A radial direction along the axis has no direction normal to it.
/// assert!(frame_about(Vector::Y, Vector::Y, Vector::ZERO).is_err());
/// # Ok::<(), flexhub_rapier::FlexBodyError>(())
/// ```
///
/// # Errors
/// [`FlexBodyError::DegenerateFrame`] if `axis` or `radial` is zero or not
/// finite, or `radial` is parallel to `axis` (its normal part below `1e-6`
/// of its length); [`FlexBodyError::NonFiniteFrame`] for a non-finite `origin`.
pub fn frame_about(axis: Vector, radial: Vector, origin: Vector) -> Result<Pose, FlexBodyError> {
    let (a, r) = (vec_in(axis), vec_in(radial));
    for (name, value) in [("origin.x", origin.x), ("origin.y", origin.y), ("origin.z", origin.z)] {
        if !value.is_finite() {
            return Err(FlexBodyError::NonFiniteFrame { name, value: f64::from(value) });
        }
    }
    let finite = |v: &Vector3<f64>| v.iter().all(|x| x.is_finite());
    if !finite(&a) || a.norm() == 0.0 || !a.norm().is_normal() {
        return Err(FlexBodyError::DegenerateFrame { what: "the axis is zero or not finite" });
    }
    if !finite(&r) || r.norm() == 0.0 || !r.norm().is_normal() {
        return Err(FlexBodyError::DegenerateFrame { what: "the radial direction is zero or not finite" });
    }
    let z = a / a.norm();
    let normal = r - z * r.dot(&z);
    if normal.norm() <= 1e-6 * r.norm() {
        return Err(FlexBodyError::DegenerateFrame { what: "the radial direction is parallel to the axis" });
    }
    let x = normal / normal.norm();
    let y = z.cross(&x);
    let rot =
        UnitQuaternion::from_rotation_matrix(&Rotation3::from_matrix_unchecked(Matrix3::from_columns(&[
            x, y, z,
        ])));
    let q = rot.quaternion();
    let rotation = Rotation::from_xyzw(q.i as Real, q.j as Real, q.k as Real, q.w as Real).normalize();
    Ok(Pose::from_parts(origin, rotation))
}

/// `blades` attachment frames about `axis` at `origin`, evenly spaced
/// (`2 pi / blades` apart) from the first one along `radial`: the frames
/// of a rotor's blades in one call ([`frame_about`] for each).
///
/// ```
/// use flexhub_rapier::flex_body::rotor_frames;
/// use flexhub_rapier::rapier::prelude::*;
/// let frames = rotor_frames(Vector::Y, Vector::X, Vector::ZERO, 2)?;
/// assert!((frames[1].rotation * Vector::X + Vector::X).length() < 1e-6); // the second blade along -x
/// # Ok::<(), flexhub_rapier::FlexBodyError>(())
/// ```
///
/// # Errors
/// As [`frame_about`]; [`FlexBodyError::InvalidCount`] for `blades == 0`.
pub fn rotor_frames(
    axis: Vector,
    radial: Vector,
    origin: Vector,
    blades: usize,
) -> Result<Vec<Pose>, FlexBodyError> {
    if blades == 0 {
        return Err(FlexBodyError::InvalidCount { name: "blades", value: 0, reason: "must be at least 1" });
    }
    let first = frame_about(axis, radial, origin)?;
    Ok((0..blades)
        .map(|k| {
            let turn = Rotation::from_axis_angle(
                Vector::Z,
                (2.0 * std::f64::consts::PI * k as f64 / blades as f64) as Real,
            );
            Pose::from_parts(origin, first.rotation * turn)
        })
        .collect())
}
