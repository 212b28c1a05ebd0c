//! The collision capsules follow the *deformed* beam: every point of the
//! analytic centreline (K1 of `flexhub_beam`, built here independently
//! from `flexhub_exact::mode_shape` and a Gauss rule for the
//! foreshortening) lies within the chord bound `h^2 |c''|_max / 8` of the
//! capsule axes (linear interpolation error of a C2 curve with node
//! spacing `h = l / S`), plus the rounding of the world coordinates to
//! rapier's `Real`; a ray hits the beam where the deformed shape is, and
//! misses where the undeformed one would be; bad shape settings are typed
//! errors.
use ::nalgebra::{DVector, Isometry3, Point3, Translation3, UnitQuaternion, Vector3};
use flexhub_beam::ParamError;
use flexhub_beam::{BaseMotion, FlexBeamBuilder};
use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::{ModeShape, Plane, Problem};
use flexhub_rapier::contact::{FlexBodyShape, FlexContactSet, FlexContactSettings};
use flexhub_rapier::flex_body::FlexBodyError;
use flexhub_rapier::flex_body::{FlexBodyHandle, FlexBodySet};
use flexhub_rapier::rapier::prelude::*;

const L: f64 = 10.0;
const R: f64 = 0.5;
const RADIUS: f64 = 0.1;

struct Scene {
    world: PhysicsWorld,
    beams: FlexBodySet,
    beam: FlexBodyHandle,
    host: RigidBodyHandle,
    q: DVector<f64>,
}

fn scene(q: &[f64]) -> Scene {
    let mut world = PhysicsWorld::new();
    let host = world.insert_body(
        RigidBodyBuilder::fixed()
            .translation(Vector::new(1.0, -2.0, 0.5))
            .rotation(Vector::new(0.3, -0.2, 0.9)),
    );
    let mut beam = FlexBeamBuilder::new(L, 1.2, 14000.0).hub_radius(R).modes(4).build().unwrap();
    let q = DVector::from_column_slice(q);
    beam.set_state(0.0, q.clone(), DVector::zeros(8), &BaseMotion::default()).unwrap();
    let mut beams = FlexBodySet::new();
    let beam = beams.insert(beam, host, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    Scene { world, beams, beam, host, q }
}

fn shapes() -> Vec<ModeShape> {
    let problem = Problem::new(Plane::OutOfPlane, 0.0, R / L, 0.0).unwrap();
    (1..=4).map(|k| flexhub_exact::mode_shape(&problem, k).unwrap()).collect()
}

/// `(v, w, v', w', v'', w'')` at `xi` (derivatives in x).
fn deflection(shapes: &[ModeShape], q: &DVector<f64>, xi: f64) -> [f64; 6] {
    let mut d = [0.0; 6];
    for (k, s) in shapes.iter().enumerate() {
        let y = s.eval(xi);
        for (i, scale) in [1.0, 1.0 / L, 1.0 / (L * L)].into_iter().enumerate() {
            d[2 * i] += y[i] * q[k] * scale;
            d[2 * i + 1] += y[i] * q[4 + k] * scale;
        }
    }
    d
}

/// Analytic centreline point at `xi`, base frame: `(R + x - s, v, w)`, `s` by a 24-point Gauss rule.
fn centreline(shapes: &[ModeShape], q: &DVector<f64>, xi: f64) -> Point3<f64> {
    let rule = GaussLegendre::new(24);
    let s: f64 = rule
        .nodes
        .iter()
        .zip(&rule.weights)
        .map(|(&x, &w)| {
            let d = deflection(shapes, q, x * xi);
            w * xi * L * 0.5 * (d[2] * d[2] + d[3] * d[3])
        })
        .sum();
    let d = deflection(shapes, q, xi);
    Point3::new(R + xi * L - s, d[0], d[1])
}

fn base_pose(world: &PhysicsWorld, host: RigidBodyHandle) -> Isometry3<f64> {
    let p = world.bodies[host].position();
    let (t, r) = (p.translation, p.rotation);
    Isometry3::from_parts(
        Translation3::new(f64::from(t.x), f64::from(t.y), f64::from(t.z)),
        UnitQuaternion::from_quaternion(::nalgebra::Quaternion::new(
            f64::from(r.w),
            f64::from(r.x),
            f64::from(r.y),
            f64::from(r.z),
        )),
    )
}

fn to64(v: Vector) -> Vector3<f64> {
    Vector3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z))
}

fn point_segment_distance(p: &Vector3<f64>, a: &Vector3<f64>, b: &Vector3<f64>) -> f64 {
    let ab = b - a;
    let t = ((p - a).dot(&ab) / ab.norm_squared()).clamp(0.0, 1.0);
    (p - (a + ab * t)).norm()
}

const Q: [f64; 8] = [0.4, -0.1, 0.05, 0.02, 0.2, 0.08, -0.03, 0.01];

#[test]
fn capsules_sit_on_the_deformed_centreline() {
    let s = scene(&Q);
    let shapes = shapes();
    let base = base_pose(&s.world, s.host);
    // |c''| bound over the beam: c'' = (-(v'v'' + w'w''), v'', w''), sampled finely (the max of a smooth function).
    let samples = 2001;
    let (mut cx, mut cy, mut cz) = (0.0_f64, 0.0_f64, 0.0_f64);
    for i in 0..samples {
        let d = deflection(&shapes, &s.q, i as f64 / (samples - 1) as f64);
        cx = cx.max((d[2] * d[4] + d[3] * d[5]).abs());
        cy = cy.max(d[4].abs());
        cz = cz.max(d[5].abs());
    }
    let curvature = (cx * cx + cy * cy + cz * cz).sqrt();
    // World coordinates are rounded once to Real: 4 eps of the largest coordinate (|c| < 13 m here).
    let rounding = 4.0 * f64::from(Real::EPSILON) * 13.0;
    for segments in [8, 32, 128] {
        let mut contacts = FlexContactSet::new(FlexContactSettings::default()).unwrap();
        contacts
            .insert(&s.beams, &s.world.bodies, s.beam, FlexBodyShape::new(RADIUS).segments(segments))
            .unwrap();
        let g = contacts.geometry(s.beam).unwrap();
        let nodes: Vec<Vector3<f64>> = g.world_nodes().iter().map(|&v| to64(v)).collect();
        assert_eq!(nodes.len(), segments + 1);
        // Nodes are exact centreline points (G1): quadrature ~1e-12, plus the rounding.
        for (j, node) in nodes.iter().enumerate() {
            let exact = base * centreline(&shapes, &s.q, j as f64 / segments as f64);
            assert!((node - exact.coords).norm() <= rounding + 1e-9, "node {j} of {segments}");
        }
        let h = L / segments as f64;
        let bound = h * h * curvature / 8.0 + rounding;
        let mut worst = 0.0_f64;
        for i in 0..=4000 {
            let p = (base * centreline(&shapes, &s.q, i as f64 / 4000.0)).coords;
            let d = nodes
                .windows(2)
                .map(|w| point_segment_distance(&p, &w[0], &w[1]))
                .fold(f64::INFINITY, f64::min);
            worst = worst.max(d);
        }
        eprintln!("S = {segments}: chord error {worst:.3e} m, bound {bound:.3e} m");
        assert!(worst <= bound, "S = {segments}: chord error {worst:.3e} > bound {bound:.3e}");
        // Every capsule's axis is on the curve: the capsule surface is the radius away.
        let proj = contacts.project_point(Vector::new(1.0e3, 0.0, 0.0), true).unwrap();
        assert!(proj.distance > 0.0);
    }
}

#[test]
fn a_ray_hits_the_deformed_beam_not_the_undeformed_one() {
    // Large in-plane deflection (tip 1.2 m), some out-of-plane.
    let q = [1.2, 0.0, 0.0, 0.0, 0.3, 0.0, 0.0, 0.0];
    let mut s = scene(&q);
    // Host at the origin, unrotated, to read coordinates directly.
    s.world.bodies[s.host].set_position(Pose::IDENTITY, true);
    let shapes = shapes();
    let segments = 64;
    let mut contacts = FlexContactSet::new(FlexContactSettings::default()).unwrap();
    contacts
        .insert(&s.beams, &s.world.bodies, s.beam, FlexBodyShape::new(RADIUS).segments(segments))
        .unwrap();
    // |c''| on this deflection (sampled finely: the max of a smooth function).
    let curv = (0..=1000)
        .map(|i| {
            let d = deflection(&shapes, &s.q, i as f64 / 1000.0);
            (d[4] * d[4] + d[5] * d[5] + (d[2] * d[4] + d[3] * d[5]).powi(2)).sqrt()
        })
        .fold(0.0, f64::max);
    for xi in [0.55, 0.8, 0.97] {
        let c = centreline(&shapes, &s.q, xi);
        let down = Vector::new(0.0, 0.0, -1.0);
        let ray = Ray::new(Vector::new(c.x as Real, c.y as Real, 20.0), down);
        let hit = contacts.cast_ray(&ray, 100.0, true).expect("ray over the deformed beam hits");
        // The top of the capsule over the curve: z = w + radius, less the chord error's
        // effect (a lateral axis offset e lowers the top by e^2 / (2 r) and the slope
        // of w shifts it by e |w'|), plus rounding.
        let h = L / segments as f64;
        let chord = h * h * curv / 8.0;
        let want = c.z + RADIUS;
        let zhit = f64::from(20.0 - hit.time_of_impact);
        // Rounding: the time of impact (~20 m) and the nodes in Real, 8 eps of 20 m.
        let tol = chord * chord / (2.0 * RADIUS) + chord + 8.0 * f64::from(Real::EPSILON) * 20.0;
        assert!((zhit - want).abs() <= tol, "xi {xi}: hit at z {zhit}, deformed top at {want}");
        assert!((hit.location.xi - xi).abs() <= 1.0 / segments as f64, "xi {xi}: hit xi {}", hit.location.xi);
        // The undeformed beam is at (R + x, 0, 0): a ray there passes beside the deformed one.
        let ray0 = Ray::new(Vector::new(c.x as Real, 0.0, 20.0), down);
        assert!(c.y > 3.0 * RADIUS, "deflection large enough for the check");
        assert!(contacts.cast_ray(&ray0, 100.0, true).is_none(), "xi {xi}: ray at the undeformed beam hit");
    }
    // Clearance query: a ball 1 m above the deformed beam at xi = 0.8.
    let c = centreline(&shapes, &s.q, 0.8);
    let ball = Ball::new(0.25);
    let pose = Pose::from_translation(Vector::new(c.x as Real, c.y as Real, (c.z + 1.0) as Real));
    let (_, _, d) = contacts.distance_to_shape(&pose, &ball, 5.0).expect("within 5 m");
    assert!((d - (1.0 - 0.25 - RADIUS)).abs() <= 1e-3, "clearance {d}");
    assert!(contacts.intersect_shape(&pose, &ball).is_none());
    let pose = Pose::from_translation(Vector::new(c.x as Real, c.y as Real, c.z as Real));
    assert!(contacts.intersect_shape(&pose, &ball).is_some());
    // Scene query merged with rapier's pipeline: a collider below the beam is hit second.
    s.world.insert_collider(
        ColliderBuilder::cuboid(20.0, 20.0, 0.1).translation(Vector::new(0.0, 0.0, -3.0)),
        None,
    );
    s.world.step();
    let ray = Ray::new(Vector::new(c.x as Real, c.y as Real, 20.0), Vector::new(0.0, 0.0, -1.0));
    let pipeline = s.world.query_pipeline();
    assert!(matches!(
        contacts.cast_ray_scene(&pipeline, &ray, 100.0, true),
        Some(flexhub_rapier::contact::SceneRayHit::Beam(_))
    ));
    let ray = Ray::new(Vector::new(c.x as Real, 0.0, 20.0), Vector::new(0.0, 0.0, -1.0));
    assert!(matches!(
        contacts.cast_ray_scene(&pipeline, &ray, 100.0, true),
        Some(flexhub_rapier::contact::SceneRayHit::Collider(..))
    ));
}

#[test]
fn bad_shape_and_settings_are_typed_errors() {
    let s = scene(&[0.0; 8]);
    let mut contacts = FlexContactSet::new(FlexContactSettings::default()).unwrap();
    for r in [0.0, -0.1, f64::NAN, f64::INFINITY] {
        let e = contacts.insert(&s.beams, &s.world.bodies, s.beam, FlexBodyShape::new(r)).unwrap_err();
        assert!(matches!(e, FlexBodyError::InvalidParameter(ParamError { name: "radius", .. })), "{e}");
    }
    let e =
        contacts.insert(&s.beams, &s.world.bodies, s.beam, FlexBodyShape::new(0.1).segments(0)).unwrap_err();
    assert!(
        matches!(
            e,
            FlexBodyError::Beam(flexhub_beam::BeamError::InvalidCount { name: "segments", value: 0, .. })
        ),
        "{e}"
    );
    contacts.insert(&s.beams, &s.world.bodies, s.beam, FlexBodyShape::new(0.1)).unwrap();
    assert!(matches!(
        contacts.insert(&s.beams, &s.world.bodies, s.beam, FlexBodyShape::new(0.1)),
        Err(FlexBodyError::AlreadyAttached(_))
    ));
    // Default count: 8 per half wavelength of mode 4 = 28 (below l / r = 100).
    assert_eq!(contacts.geometry(s.beam).unwrap().segments(), 28);
    for settings in [
        FlexContactSettings::default().with_stiffness(0.0),
        FlexContactSettings::default().with_stiffness(f64::NAN),
        FlexContactSettings::default().with_frequency_ratio(2.0),
        FlexContactSettings::default().with_frequency_ratio(0.0),
        FlexContactSettings::default().with_damping_ratio(-0.1),
    ] {
        assert!(matches!(FlexContactSet::new(settings), Err(FlexBodyError::InvalidParameter(_))));
    }
    let mut world = s.world;
    let mut beams = s.beams;
    for dt in [0.0, -1.0, f64::NAN] {
        assert!(matches!(
            contacts.step(dt, &mut beams, &mut world.bodies, &world.colliders),
            Err(FlexBodyError::InvalidParameter(ParamError { name: "dt", .. }))
        ));
    }
    // A removed beam is a typed error at the next step, not a panic.
    beams.remove(s.beam, &mut world.bodies, &world.colliders);
    assert!(matches!(
        contacts.step(1.0 / 60.0, &mut beams, &mut world.bodies, &world.colliders),
        Err(FlexBodyError::MissingBeam(_))
    ));
}
