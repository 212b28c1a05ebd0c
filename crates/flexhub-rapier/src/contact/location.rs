//! Where a contact, a ray hit or a point projection sits on the beams.

use crate::flex_body::FlexBodyHandle;
use nalgebra::Vector3;

/// A point on a beam's capsule chain: which beam, which capsule, the
/// arc-length fraction of the axis point nearest it, and where it is.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlexBodyLocation {
    /// The beam.
    pub beam: FlexBodyHandle,
    /// Capsule index along the beam (0 at the root).
    pub segment: usize,
    /// Arc-length fraction `x / l` of the axis point nearest `point` \[-\].
    pub xi: f64,
    /// The point, world \[m\].
    pub point: Vector3<f64>,
}
