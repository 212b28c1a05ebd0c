//! Drawing the beams: every beam's deformed centreline, from the beam's
//! own [`flexhub_beam::CentrelineTable`] (all modes, exact foreshortening),
//! and the debug-render helper.

use super::{FlexBodyError, FlexBodySet};
use crate::rapier::dynamics::RigidBodySet;
#[cfg(feature = "debug-render")]
use crate::rapier::pipeline::{DebugRenderBackend, DebugRenderObject};

/// Colour of beam centrelines in `FlexBodySet::debug_render` (HSLA, rapier's `DebugColor` convention).
pub const BEAM_DEBUG_COLOR: [f32; 4] = [190.0, 1.0, 0.55, 1.0];

impl FlexBodySet {
    /// Draws every beam's deformed centreline as `points - 1` line
    /// segments through rapier's [`DebugRenderBackend`] (object: the host
    /// body), in [`BEAM_DEBUG_COLOR`]. Beams whose host is gone are skipped.
    /// (Feature `debug-render`.)
    #[cfg(feature = "debug-render")]
    pub fn debug_render(&self, bodies: &RigidBodySet, backend: &mut impl DebugRenderBackend, points: usize) {
        for (_, b) in self.iter() {
            let Some(rb) = bodies.get(b.body()) else { continue };
            let object = DebugRenderObject::RigidBody(b.body(), rb);
            if !backend.filter_object(object) {
                continue;
            }
            let Ok(line) = b.centreline(bodies, points) else { continue };
            for seg in line.windows(2) {
                backend.draw_line(
                    DebugRenderObject::RigidBody(b.body(), rb),
                    seg[0],
                    seg[1],
                    BEAM_DEBUG_COLOR,
                );
            }
        }
    }

    /// Every beam's centreline (`points` per beam, world), for a renderer.
    ///
    /// # Errors
    /// [`FlexBodyError::MissingBody`] if a host is gone.
    pub fn centrelines(
        &self,
        bodies: &RigidBodySet,
        points: usize,
    ) -> Result<Vec<(super::FlexBodyHandle, Vec<crate::rapier::math::Vector>)>, FlexBodyError> {
        self.iter().map(|(h, b)| Ok((h, b.centreline(bodies, points)?))).collect()
    }
}
