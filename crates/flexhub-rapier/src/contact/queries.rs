//! Scene queries against the deformed beams: rays, points, shapes (parry
//! on the capsule chains, after an AABB test per beam and per capsule).

use super::{FlexBodyLocation, FlexContactSet};
use crate::convert::vec_in;
use crate::flex_body::FlexBodyHandle;
use crate::rapier::geometry::ColliderHandle;
use crate::rapier::math::{Pose, Real, Vector};
use crate::rapier::parry::bounding_volume::{Aabb, BoundingVolume};
use crate::rapier::parry::query::{self, PointQuery, Ray, RayCast};
use crate::rapier::parry::shape::Shape;
use crate::rapier::pipeline::QueryPipeline;
use nalgebra::Vector3;

/// A ray's first hit on a beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlexBodyRayHit {
    /// The hit point.
    pub location: FlexBodyLocation,
    /// Ray parameter of the hit (distance for a unit direction).
    pub time_of_impact: Real,
    /// Surface normal at the hit, world.
    pub normal: Vector3<f64>,
}

/// The point of the beams nearest a query point.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FlexBodyPointProjection {
    /// The nearest surface point.
    pub location: FlexBodyLocation,
    /// Distance from the query point to the surface (0 inside for a solid query) \[m\].
    pub distance: f64,
    /// Whether the query point is inside a capsule.
    pub is_inside: bool,
}

/// The first hit of a ray on the beams or on the rapier scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub enum SceneRayHit {
    /// A beam was hit first.
    Beam(FlexBodyRayHit),
    /// A rapier collider was hit first (handle, time of impact).
    Collider(ColliderHandle, Real),
}

impl FlexContactSet {
    /// First hit of `ray` (world) on any beam within `max_time_of_impact`;
    /// `solid`: a ray starting inside a capsule hits at 0.
    #[must_use]
    pub fn cast_ray(&self, ray: &Ray, max_time_of_impact: Real, solid: bool) -> Option<FlexBodyRayHit> {
        let mut best: Option<FlexBodyRayHit> = None;
        for g in &self.entries {
            let mut limit = best.map_or(max_time_of_impact, |b| b.time_of_impact);
            if !g.aabb.intersects_local_ray(ray, limit) {
                continue;
            }
            for j in 0..g.segments {
                if !g.segment_aabb(j).intersects_local_ray(ray, limit) {
                    continue;
                }
                if let Some(hit) = g.capsule(j).cast_local_ray_and_get_normal(ray, limit, solid) {
                    if hit.time_of_impact <= limit {
                        let point = ray.point_at(hit.time_of_impact);
                        limit = hit.time_of_impact;
                        best = Some(FlexBodyRayHit {
                            location: g.location(j, point),
                            time_of_impact: hit.time_of_impact,
                            normal: vec_in(hit.normal),
                        });
                    }
                }
            }
        }
        best
    }

    /// [`FlexContactSet::cast_ray`] merged with a rapier query pipeline's
    /// own `cast_ray` (the nearer hit wins; the beams' host colliders are
    /// whatever the pipeline's filter leaves in).
    #[must_use]
    pub fn cast_ray_scene(
        &self,
        pipeline: &QueryPipeline<'_>,
        ray: &Ray,
        max_time_of_impact: Real,
        solid: bool,
    ) -> Option<SceneRayHit> {
        let scene = pipeline.cast_ray(ray, max_time_of_impact, solid);
        let limit = scene.map_or(max_time_of_impact, |(_, t)| t);
        match (self.cast_ray(ray, limit, solid), scene) {
            (Some(b), Some((_, t))) if b.time_of_impact <= t => Some(SceneRayHit::Beam(b)),
            (Some(b), None) => Some(SceneRayHit::Beam(b)),
            (_, Some((h, t))) => Some(SceneRayHit::Collider(h, t)),
            (None, None) => None,
        }
    }

    /// The beam surface point nearest `point` (world); `None` without beams.
    #[must_use]
    pub fn project_point(&self, point: Vector, solid: bool) -> Option<FlexBodyPointProjection> {
        let mut best: Option<FlexBodyPointProjection> = None;
        for g in &self.entries {
            for j in 0..g.segments {
                if let Some(b) = &best {
                    // A capsule whose AABB is farther than the best distance cannot win.
                    if f64::from(g.segment_aabb(j).distance_to_local_point(point, true)) > b.distance {
                        continue;
                    }
                }
                let proj = g.capsule(j).project_local_point(point, solid);
                let d = f64::from((proj.point - point).length());
                let d = if proj.is_inside && solid { 0.0 } else { d };
                if best.as_ref().is_none_or(|b| d < b.distance) {
                    best = Some(FlexBodyPointProjection {
                        location: g.location(j, proj.point),
                        distance: d,
                        is_inside: proj.is_inside,
                    });
                }
            }
        }
        best
    }

    /// The first beam capsule `(beam, segment)` intersecting `shape` at `pose` (world).
    #[must_use]
    pub fn intersect_shape(&self, pose: &Pose, shape: &dyn Shape) -> Option<(FlexBodyHandle, usize)> {
        let aabb = shape.compute_aabb(pose);
        for g in &self.entries {
            if !g.aabb.intersects(&aabb) {
                continue;
            }
            for j in 0..g.segments {
                if g.segment_aabb(j).intersects(&aabb)
                    && query::intersection_test(&Pose::IDENTITY, &g.capsule(j), pose, shape)
                        .is_ok_and(|i| i.intersecting)
                {
                    return Some((g.handle, j));
                }
            }
        }
        None
    }

    /// Clearance between `shape` at `pose` (world) and the nearest beam
    /// capsule within `max_distance` \[m\]: `(beam, segment, distance)`
    /// (0 when they overlap); `None` if no capsule is that close.
    #[must_use]
    pub fn distance_to_shape(
        &self,
        pose: &Pose,
        shape: &dyn Shape,
        max_distance: f64,
    ) -> Option<(FlexBodyHandle, usize, f64)> {
        let aabb: Aabb = shape.compute_aabb(pose).loosened(max_distance as Real);
        let mut best: Option<(FlexBodyHandle, usize, f64)> = None;
        for g in &self.entries {
            if !g.aabb.intersects(&aabb) {
                continue;
            }
            for j in 0..g.segments {
                if !g.segment_aabb(j).intersects(&aabb) {
                    continue;
                }
                if let Ok(d) = query::distance(&Pose::IDENTITY, &g.capsule(j), pose, shape) {
                    let d = f64::from(d.distance);
                    if d <= max_distance && best.is_none_or(|b| d < b.2) {
                        best = Some((g.handle, j, d));
                    }
                }
            }
        }
        best
    }
}
