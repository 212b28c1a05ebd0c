//! A beam attached to a rigid body: the [`FlexBody`] and what it reports.

use super::dynamic_step::StepWork;
use super::free_coupling::FreeCoupling;
use super::free_step::FreeStepWork;
use super::FlexBodyError;
use crate::convert::{iso, vec_out};
use crate::rapier::dynamics::{RigidBodyHandle, RigidBodySet};
use crate::rapier::math::{Pose, Vector};
use flexhub_beam::{BaseMotion, CentrelineTable, FlexBeam};
use nalgebra::{DVector, Isometry3, Vector3};
use std::sync::Mutex;

/// A motion function for [`FlexBodySet::prescribe`](crate::FlexBodySet::prescribe): time \[s\] -> base motion (base-frame components).
pub type MotionFn = Box<dyn Fn(f64) -> BaseMotion + Send + Sync>;

/// A beam attached to a rigid body.
pub struct FlexBody {
    pub(super) beam: FlexBeam,
    pub(super) body: RigidBodyHandle,
    pub(super) frame_pose: Pose,
    /// Base frame relative to the body, f64.
    pub(super) frame: Isometry3<f64>,
    pub(super) prescribed: Option<MotionFn>,
    /// The centreline table of the last `centreline` call (built on first use).
    pub(super) centreline: Mutex<Option<CentrelineTable>>,
    /// Conjugate modal momentum `p = M v + b + w_x E q` (F1; (H2) on a spin axis), 2n \[kg m/s\].
    pub(super) p: DVector<f64>,
    /// Elastic angular momentum of the last step about the beam's own `+z` (F4, H10) \[kg m^2/s\].
    pub(super) spin_momentum: f64,
    /// Elastic energy at the end of the last step (the deflection's kinetic
    /// terms of F1, strain, `-g . S`) \[J\], unless `free` keeps the last
    /// spin-axis step's midpoint, whose energy (H6) is then computed when read.
    pub(super) elastic_energy: f64,
    /// Elastic linear momentum, world \[kg m/s\].
    pub(super) linear_momentum: Vector3<f64>,
    /// Elastic angular momentum normal to the spin axis, world \[kg m^2/s\]; in
    /// a composite (H11'''') plus the turn of the spin momentum by the step's
    /// rotation, `(R z - z) spin_momentum`.
    pub(super) normal_momentum: Vector3<f64>,
    /// Step-average angular velocity (world) and frame-origin velocity (world) of the last step.
    pub(super) last_rates: Option<(Vector3<f64>, Vector3<f64>)>,
    /// Per-step quantities of the coupled step of a dynamic host.
    pub(super) work: StepWork,
    /// The beam's side of a free host's step (F1-F4).
    pub(super) free: FreeCoupling,
    /// The host took the free step last (the spin-axis step then takes `p` afresh).
    pub(super) free_ready: bool,
    /// Results of the last free step's last trial.
    pub(super) free_step: FreeStepWork,
}

impl std::fmt::Debug for FlexBody {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("FlexBody")
            .field("body", &self.body)
            .field("frame", &self.frame)
            .field("modes", &self.beam.modes())
            .field("prescribed", &self.prescribed.is_some())
            .field("spin_momentum", &self.spin_momentum)
            .field("elastic_energy", &self.elastic_energy())
            .finish_non_exhaustive()
    }
}

impl FlexBody {
    /// An upper bound of the distance of the rigid beam's centre of mass
    /// from the host's origin \[m\]: the frame's offset plus the centre's
    /// distance along the beam.
    pub(super) fn reach(&self) -> f64 {
        let m = self.beam.matrices();
        self.frame.translation.vector.norm() + (m.first_moment / m.total_mass).abs()
    }

    /// The beam (its state, tip deflection, reaction).
    #[must_use]
    pub fn beam(&self) -> &FlexBeam {
        &self.beam
    }
    /// The host body.
    #[must_use]
    pub fn body(&self) -> RigidBodyHandle {
        self.body
    }
    /// The attachment frame (base frame in body-local coordinates).
    #[must_use]
    pub fn frame(&self) -> &Pose {
        &self.frame_pose
    }
    /// Elastic angular momentum about the beam's base `+z` at the last
    /// step's midpoint (F4; `g = Omega q^T A q + c^T v_bar` (H3) when the
    /// host does not tilt) \[kg m^2/s\] (dynamic hosts; 0 before the first step).
    #[must_use]
    pub fn spin_momentum(&self) -> f64 {
        self.spin_momentum
    }
    /// Elastic energy at the end of the last step \[J\] (dynamic hosts): the
    /// deflection's share of the kinetic energy in the frame's motion
    /// (F1), its strain energy and its potential in gravity `-g . S`; for
    /// a spin-axis host, the `sum_b` part of (H6). After a step it is that
    /// of the step's midpoint, whose rate is rapier's; before the first
    /// step the node's, so a beam started at rest under a load shows a
    /// one-time step (theory page, "The first step's energy").
    #[must_use]
    pub fn elastic_energy(&self) -> f64 {
        self.free.kept_energy().unwrap_or(self.elastic_energy)
    }
    /// Elastic linear momentum \[kg m/s\] and angular momentum about the
    /// world origin \[kg m^2/s\] (world components) of the last step's
    /// midpoint on a free host ([`HostCoupling::Free`](crate::flex_body::HostCoupling::Free), F4-F6
    /// of the theory page): what the deflection adds to the momenta of the
    /// rigid beam rapier holds. Zero on other hosts and before the first step.
    #[must_use]
    pub fn elastic_momenta(&self) -> (Vector3<f64>, Vector3<f64>) {
        if self.free_ready {
            self.free_step.momenta
        } else {
            (Vector3::zeros(), Vector3::zeros())
        }
    }
    /// World pose of the beam's base frame.
    ///
    /// # Errors
    /// [`FlexBodyError::MissingBody`] if the host is gone.
    pub fn base_pose(&self, bodies: &RigidBodySet) -> Result<Isometry3<f64>, FlexBodyError> {
        let rb = bodies.get(self.body).ok_or(FlexBodyError::MissingBody { body: self.body })?;
        Ok(iso(rb.position()) * self.frame)
    }
    /// `points >= 2` points along the deformed centreline, root to tip,
    /// in world coordinates (all modes, exact foreshortening:
    /// [`CentrelineTable`]; the last point is the tip of
    /// [`FlexBeam::tip_deflection`]). The table is kept for the next call
    /// with the same `points`.
    ///
    /// # Errors
    /// [`FlexBodyError::MissingBody`] if the host is gone;
    /// [`FlexBodyError::Beam`] for `points > 4097`.
    pub fn centreline(&self, bodies: &RigidBodySet, points: usize) -> Result<Vec<Vector>, FlexBodyError> {
        let pose = self.base_pose(bodies)?;
        Ok(self.centreline_local(points)?.into_iter().map(|p| vec_out(&(pose * p).coords)).collect())
    }
    /// Points along the deformed centreline in the beam's base frame, f64 \[m\].
    ///
    /// # Errors
    /// [`FlexBodyError::Beam`] for `points > 4097`.
    pub fn centreline_local(&self, points: usize) -> Result<Vec<nalgebra::Point3<f64>>, FlexBodyError> {
        let segments = points.max(2) - 1;
        let mut cached = self.centreline.lock().unwrap_or_else(std::sync::PoisonError::into_inner);
        let table = match cached.take() {
            Some(t) if t.segments() == segments => t,
            _ => CentrelineTable::new(&self.beam, segments)?,
        };
        let nodes = table.nodes(self.beam.state().q.as_slice());
        *cached = Some(table);
        Ok(nodes)
    }
}
