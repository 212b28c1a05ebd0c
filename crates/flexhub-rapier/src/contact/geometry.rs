//! The chain of capsules on the deformed centreline of one beam.
//!
//! The nodes are those of the beam's [`CentrelineTable`] (crate docs of
//! [`flexhub_beam::centreline`], C1): exact for the beam's shape
//! functions, tables computed once. Capsule `j` joins nodes `r_j` and
//! `r_{j+1}`. A point at fraction `t` of segment `j` moves with the nodes,
//! `r = (1 - t) r_j + t r_{j+1}`, so its displacement's gradient in `q` is
//! the interpolated table (G2, used by the contact loads):
//!
//! ```text
//! d r_y / d q_y = phi_bar = (1 - t) phi(xi_j) + t phi(xi_{j+1}),    d r_x / d q_y = -D_bar q_y,   D_bar = (1 - t) D_j + t D_{j+1}     (G2)
//! ```
//!
//! The chord of a segment of length `h = l / S` deviates from the curve
//! by at most `h^2 kappa_max / 8` (`kappa_max` the largest curvature of the
//! centreline on it): the tolerance of `tests/contact_geometry.rs`.

use super::FlexBodyLocation;
use crate::convert::vec_in;
use crate::flex_body::{FlexBody, FlexBodyError, FlexBodyHandle};
use crate::rapier::math::{Real, Vector};
use crate::rapier::parry::bounding_volume::Aabb;
use crate::rapier::parry::shape::Capsule;
use flexhub_beam::{BeamState, CentrelineTable, FlexBeam};
use nalgebra::{DMatrix, Isometry3, Point3, Vector3};

/// Largest segment count accepted.
pub const MAX_SEGMENTS: usize = flexhub_beam::MAX_CENTRELINE_SEGMENTS;

/// The default segment count for a beam of `length`, cross-section
/// `radius` and `modes` per plane: 8 segments per half wavelength of the
/// highest mode (mode `n` has a half wavelength of about
/// `l / (n - 1/2)`: `beta_n ~ (n - 1/2) pi`), at least 4, and not more than
/// `l / radius` (segments shorter than the radius add no geometric
/// detail the capsules can show), at most 256.
#[must_use]
pub fn default_segments(length: f64, radius: f64, modes: usize) -> usize {
    let by_modes = (8.0 * (modes as f64 - 0.5)).ceil().max(4.0);
    let by_radius = (length / radius).ceil().max(4.0);
    by_modes.min(by_radius).min(256.0) as usize
}

/// Collision shape settings of one beam.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct FlexBodyShape {
    /// Capsule radius (the beam's cross-section half-thickness) \[m\].
    pub radius: f64,
    /// Number of capsules along the beam; `None` = [`default_segments`].
    pub segments: Option<usize>,
}

impl FlexBodyShape {
    /// Capsules of `radius` \[m\], default segment count.
    #[must_use]
    pub fn new(radius: f64) -> Self {
        Self { radius, segments: None }
    }
    /// Sets the number of capsules.
    #[must_use]
    pub fn segments(mut self, segments: usize) -> Self {
        self.segments = Some(segments);
        self
    }
}

/// The capsule chain of one beam: shape tables and the current nodes.
#[derive(Debug, Clone)]
pub struct FlexBodyGeometry {
    pub(crate) handle: FlexBodyHandle,
    pub(crate) radius: f64,
    pub(crate) segments: usize,
    pub(crate) modes: usize,
    /// `phi_k(xi_j)` and `D_j` at the nodes.
    pub(crate) table: CentrelineTable,
    /// `M^{-1}` of the beam, n x n \[1/kg\].
    pub(crate) mass_inverse: DMatrix<f64>,
    /// Nodes in the base frame \[m\].
    pub(crate) local: Vec<Point3<f64>>,
    /// Nodes in world coordinates \[m\].
    pub(crate) world: Vec<Vector>,
    /// World pose of the base frame at the last update.
    pub(crate) base: Isometry3<f64>,
    /// World AABB of the chain (radius included).
    pub(crate) aabb: Aabb,
    /// Modal coordinates at the last contact step, 2n \[m\] (for the damping's rates).
    pub(crate) previous_q: Vec<f64>,
    /// Whether `previous_q` holds a step.
    pub(crate) has_previous: bool,
}

impl FlexBodyGeometry {
    /// Tables for `beam` (validated `shape`).
    pub(crate) fn new(
        handle: FlexBodyHandle,
        beam: &FlexBeam,
        shape: &FlexBodyShape,
    ) -> Result<Self, FlexBodyError> {
        let r = flexhub_check::positive("radius", shape.radius)?;
        let p = beam.parameters();
        let n = beam.modes();
        let s = shape.segments.unwrap_or_else(|| default_segments(p.length, r, n));
        // The table refuses a segment count outside 1..=MAX_SEGMENTS.
        let table = CentrelineTable::new(beam, s)?;
        let mass_inverse = beam.mass_inverse().clone();
        Ok(Self {
            handle,
            radius: r,
            segments: s,
            modes: n,
            table,
            mass_inverse,
            local: vec![Point3::origin(); s + 1],
            world: vec![Vector::ZERO; s + 1],
            base: Isometry3::identity(),
            aabb: Aabb::new_invalid(),
            previous_q: vec![0.0; 2 * n],
            has_previous: false,
        })
    }

    /// The beam this chain follows.
    #[must_use]
    pub fn beam(&self) -> FlexBodyHandle {
        self.handle
    }
    /// Capsule radius \[m\].
    #[must_use]
    pub fn radius(&self) -> f64 {
        self.radius
    }
    /// Number of capsules.
    #[must_use]
    pub fn segments(&self) -> usize {
        self.segments
    }
    /// Nodes of the chain in the beam's base frame at the last update \[m\].
    #[must_use]
    pub fn local_nodes(&self) -> &[Point3<f64>] {
        &self.local
    }
    /// Nodes of the chain in world coordinates at the last update \[m\].
    #[must_use]
    pub fn world_nodes(&self) -> &[Vector] {
        &self.world
    }
    /// World AABB of the chain at the last update.
    #[must_use]
    pub fn aabb(&self) -> &Aabb {
        &self.aabb
    }
    /// Capsule `j` in world coordinates.
    ///
    /// # Panics
    /// If `j >= segments()`.
    #[must_use]
    pub fn capsule(&self, j: usize) -> Capsule {
        Capsule::new(self.world[j], self.world[j + 1], self.radius as Real)
    }

    /// Modal rates of the last drift, `(q_k - q_{k-1}) / h`, per plane: the
    /// leapfrog velocity the state moved with (the stored rates are off by
    /// part of a kick, how much depends on the beam's integrator); the
    /// state's rates before the first contact step.
    pub(crate) fn drift_rates(&self, h: f64, st: &BeamState, rate_y: &mut [f64], rate_z: &mut [f64]) {
        let n = self.modes;
        let (qy, qz) = st.q.as_slice().split_at(n);
        let (vy, vz) = st.v.as_slice().split_at(n);
        for a in 0..n {
            if self.has_previous {
                rate_y[a] = (qy[a] - self.previous_q[a]) / h;
                rate_z[a] = (qz[a] - self.previous_q[n + a]) / h;
            } else {
                rate_y[a] = vy[a];
                rate_z[a] = vz[a];
            }
        }
    }

    /// The gradients of a point at fraction `t` of segment `j0` (G2):
    /// `phi_bar` and `D_bar q` of each plane (`dq = [y, z]`), n each;
    /// `tmp` is n of scratch.
    #[allow(clippy::needless_range_loop)] // index loops mirror (G2)
    pub(crate) fn interpolate(
        &self,
        j0: usize,
        t: f64,
        q: &[f64],
        phi_bar: &mut [f64],
        dq: [&mut [f64]; 2],
        tmp: &mut [f64],
    ) {
        let n = self.modes;
        let (p0, p1) = (self.table.phi(j0), self.table.phi(j0 + 1));
        for k in 0..n {
            phi_bar[k] = (1.0 - t) * p0[k] + t * p1[k];
        }
        for (plane, d) in dq.into_iter().enumerate() {
            let qb = &q[plane * n..(plane + 1) * n];
            self.table.fore_times(j0, qb, d);
            self.table.fore_times(j0 + 1, qb, tmp);
            for k in 0..n {
                d[k] = (1.0 - t) * d[k] + t * tmp[k];
            }
        }
    }

    /// Recomputes the nodes from the beam's state and the base pose (C1). No allocation.
    pub(crate) fn update(&mut self, hooked: &FlexBody, base: Isometry3<f64>) {
        let q = hooked.beam().state().q.as_slice();
        let mut lo = Vector3::repeat(f64::INFINITY);
        let mut hi = Vector3::repeat(f64::NEG_INFINITY);
        for j in 0..=self.segments {
            let local = self.table.node(j, q);
            let world = base * local;
            lo = lo.inf(&world.coords);
            hi = hi.sup(&world.coords);
            self.local[j] = local;
            self.world[j] = Vector::new(world.x as Real, world.y as Real, world.z as Real);
        }
        let r = self.radius;
        // Widen by the radius and by one f32 rounding of the coordinates.
        let pad = Vector3::repeat(r) + (lo.abs().sup(&hi.abs())) * (4.0 * f64::from(Real::EPSILON));
        let (lo, hi) = (lo - pad, hi + pad);
        self.aabb = Aabb::new(
            Vector::new(lo.x as Real, lo.y as Real, lo.z as Real),
            Vector::new(hi.x as Real, hi.y as Real, hi.z as Real),
        );
        self.base = base;
    }

    /// AABB of capsule `j` (world).
    pub(crate) fn segment_aabb(&self, j: usize) -> Aabb {
        let (a, b) = (self.world[j], self.world[j + 1]);
        let r = self.radius as Real;
        Aabb::new(a.min(b) - Vector::splat(r), a.max(b) + Vector::splat(r))
    }

    /// Where `p` (world, on or near capsule `j`) is on this beam.
    pub(crate) fn location(&self, j: usize, p: Vector) -> FlexBodyLocation {
        let (_, xi) = self.locate(j, p);
        FlexBodyLocation { beam: self.handle, segment: j, xi, point: vec_in(p) }
    }

    /// Fraction `t` of segment `j` of the axis point closest to `p` (world), and `xi`.
    pub(crate) fn locate(&self, j: usize, p: Vector) -> (f64, f64) {
        let (a, b) = (self.world[j], self.world[j + 1]);
        let ab = b - a;
        let len2 = ab.length_squared();
        let t = if len2 > 0.0 { f64::from((p - a).dot(ab) / len2).clamp(0.0, 1.0) } else { 0.0 };
        (t, (j as f64 + t) / self.segments as f64)
    }
}
