//! A `[[joint]]` must hold its bodies where the scene puts them: its two
//! anchors at one point of the world, and (revolute, fixed) the bodies
//! turned alike where the joint keeps their relative rotation, since the
//! scene gives one `axis` in both bodies' frames and no frame rotation.
//! A joint that is not assembled at `t = 0` is snapped together by
//! rapier's first steps, which takes energy and momentum from the scene
//! (U4, issue 14: a forgotten `anchor1` lost 75 % of the energy in one
//! row, and the error that followed blamed the step length).
//!
//! The tolerances are the rounding of what rapier stores, in `f32`:
//! each body's position and rotation and each anchor is rounded to
//! `eps32 / 2` of its size, so the two world points of a joint that the
//! scene assembles exactly differ by at most about `2 eps32` times the sum
//! of the four lengths, and two world axes by about `2 eps32` rad; the
//! checks allow twice that.

use crate::tables::{refused, JointKind, JointTable};
use ::nalgebra::{Point3, Vector3};
use flexhub_beam::SceneError;
use flexhub_rapier::convert::iso;
use flexhub_rapier::rapier::prelude::*;

/// Rounding of rapier's `f32` storage.
const EPS32: f64 = f32::EPSILON as f64;

/// The located refusal of a joint whose anchors (or, for a revolute or a
/// fixed joint, whose bodies' rotations) disagree at the start.
pub(crate) fn check_assembled(
    text: &str,
    j: &JointTable,
    world: &PhysicsWorld,
    (b1, b2): (RigidBodyHandle, RigidBodyHandle),
    (a1, a2): (Vector3<f64>, Vector3<f64>),
) -> Result<(), SceneError> {
    let (Some(r1), Some(r2)) = (world.bodies.get(b1), world.bodies.get(b2)) else { return Ok(()) };
    let (p1, p2) = (iso(r1.position()), iso(r2.position()));
    let (w1, w2) = (p1 * Point3::from(a1), p2 * Point3::from(a2));
    let gap = (w1 - w2).norm();
    let scale = p1.translation.vector.norm() + p2.translation.vector.norm() + a1.norm() + a2.norm();
    if gap > 4.0 * EPS32 * scale {
        let (fix1, fix2) = (p1.inverse() * w2, p2.inverse() * w1);
        let (n1, n2) = (j.body1.get_ref(), j.body2.get_ref());
        let message = format!(
            "the joint's anchors are {gap:.3e} m apart at the start (`anchor1` of `{n1}` at {} in the world, \
             `anchor2` of `{n2}` at {}), and rapier would snap the bodies together in its first steps; set \
             `anchor1` to {} (`anchor2`'s point in `{n1}`'s frame), or `anchor2` to {} (`anchor1`'s point in \
             `{n2}`'s frame), or move the bodies",
            fmt(&w1.coords),
            fmt(&w2.coords),
            fmt(&fix1.coords),
            fmt(&fix2.coords),
        );
        return Err(match (&j.anchor2, &j.anchor1) {
            (Some(a), _) => refused(text, "joint.anchor2", a, message),
            (None, Some(a)) => refused(text, "joint.anchor1", a, message),
            (None, None) => refused(text, "joint.body2", &j.body2, message),
        });
    }
    let relative = (p1.rotation.inverse() * p2.rotation).angle();
    match j.kind {
        JointKind::Revolute => {
            let Some(axis) = &j.axis else { return Ok(()) };
            let a = Vector3::from(*axis.get_ref()).normalize();
            let (x1, x2) = (p1.rotation * a, p2.rotation * a);
            let angle = x1.cross(&x2).norm().atan2(x1.dot(&x2));
            if angle > 4.0 * EPS32 {
                return Err(refused(
                    text,
                    "joint.axis",
                    axis,
                    format!(
                        "`axis` is given in both bodies' frames, and the bodies are turned differently: it points \
                         along {} in the world in `{}` and along {} in `{}` ({:.3e} rad apart), and rapier would \
                         turn the bodies into line in its first steps; give `{}` and `{}` rotations that agree \
                         about the axis",
                        fmt(&x1),
                        j.body1.get_ref(),
                        fmt(&x2),
                        j.body2.get_ref(),
                        angle,
                        j.body1.get_ref(),
                        j.body2.get_ref(),
                    ),
                ));
            }
        }
        JointKind::Fixed if relative > 4.0 * EPS32 => {
            return Err(refused(
                text,
                "joint.body2",
                &j.body2,
                format!(
                    "a fixed joint holds its bodies turned alike (the scene gives joints no frame rotation), and \
                     `{}` is turned {relative:.3e} rad from `{}`, so rapier would turn them into line in its \
                     first steps; give both bodies the same `rotation`",
                    j.body2.get_ref(),
                    j.body1.get_ref(),
                ),
            ));
        }
        _ => {}
    }
    Ok(())
}

fn fmt(v: &Vector3<f64>) -> String {
    format!("[{:.6}, {:.6}, {:.6}]", v.x, v.y, v.z)
}
