//! Scenes shared by the plugin's tests, benches and the `hook_cost`
//! example (included with `#[path]`, so that the bench and callgrind count
//! the same scene), so that each is written once. The user-facing
//! examples (`hook_arm`, `contact_rotor`, `hook_rotor`) build their scenes
//! themselves, so that a user can copy them.
#![allow(dead_code)] // each includer uses a part

use ::nalgebra::{DVector, Matrix3, UnitQuaternion, Vector3};
use flexhub_beam::{BaseMotion, FlexBeam, FlexBeamBuilder, Integrator, Model};
use flexhub_rapier::flex_body::{frame_about, FlexBodyHandle, FlexBodySet, HostCoupling};
use flexhub_rapier::rapier::prelude::*;

/// A world without gravity, stepping at `dt` \[s\].
pub fn world(dt: Real) -> PhysicsWorld {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = dt;
    world
}

/// A dynamic hub spinning at `omega` \[rad/s\] about world `z`, with its
/// translations locked and only the `z` rotation free (no gyroscopic
/// forces, never asleep); the caller gives it a collider.
pub fn locked_hub(world: &mut PhysicsWorld, omega: Real) -> RigidBodyHandle {
    world.insert_body(
        RigidBodyBuilder::dynamic()
            .lock_translations()
            .enabled_rotations(false, false, true)
            .angvel(Vector::new(0.0, 0.0, omega))
            .gyroscopic_forces_enabled(false)
            .can_sleep(false),
    )
}

/// A dynamic hub spinning at `omega` \[rad/s\] on a revolute joint about
/// world `z` to a fixed ground body (no gyroscopic forces, never asleep);
/// the caller gives it a collider.
pub fn jointed_hub(world: &mut PhysicsWorld, omega: Real) -> RigidBodyHandle {
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub = world.insert_body(
        RigidBodyBuilder::dynamic()
            .angvel(Vector::new(0.0, 0.0, omega))
            .gyroscopic_forces_enabled(false)
            .can_sleep(false),
    );
    world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Z));
    hub
}

/// The hook bench's scene (also the `hook_cost` example's, so that
/// callgrind counts and criterion times measure the same thing): a ball
/// hub (r = 0.5 m, 1000 kg/m^3) spinning at 2 rad/s on a revolute joint
/// about `z`, no gravity, dt = 1/60 s.
pub fn hook_bench_scene() -> (PhysicsWorld, RigidBodyHandle) {
    let mut world = world(1.0 / 60.0);
    let hub = jointed_hub(&mut world, 2.0);
    world.insert_collider(ColliderBuilder::ball(0.5).density(1000.0), Some(hub));
    (world, hub)
}

/// The hook bench's scene with, instead of a beam, one more rapier
/// dynamic body of the bench beam's mass (a 10 m bar, 12 kg, from the
/// hub's surface out along `x`) on a revolute joint about the hub's axis
/// (contacts between the two off, as the beam has no collider): the
/// yardstick for the cost of a beam (issue 14, item 8), shared by
/// `benches/hook.rs` and the `hook_cost` example.
pub fn hook_bench_with_jointed_bar() -> PhysicsWorld {
    let (mut world, hub) = hook_bench_scene();
    let bar = world.insert_body(
        RigidBodyBuilder::dynamic()
            .translation(Vector::new(5.5, 0.0, 0.0))
            .angvel(Vector::new(0.0, 0.0, 2.0))
            .linvel(Vector::new(0.0, 11.0, 0.0))
            .gyroscopic_forces_enabled(false)
            .can_sleep(false),
    );
    world.insert_collider(ColliderBuilder::cuboid(5.0, 0.05, 0.05).density(120.0), Some(bar));
    let joint = RevoluteJointBuilder::new(Vector::Z)
        .local_anchor1(Vector::new(0.5, 0.0, 0.0))
        .local_anchor2(Vector::new(-5.0, 0.0, 0.0))
        .contacts_enabled(false);
    world.insert_impulse_joint(hub, bar, joint);
    world
}

/// The Kane beam (l = 10 m, rhoA = 1.2 kg/m, EI = 14000 N m^2) with
/// `modes` per plane, at rest in a frame spinning at `spin` \[rad/s\] with
/// a first-mode deflection `tip_y`, `tip_z` \[m\] at the tip.
pub fn kane_beam(modes: usize, tip_y: f64, tip_z: f64, spin: f64) -> FlexBeam {
    let mut b = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(modes).build().unwrap();
    let n = b.modes();
    let mut q = DVector::zeros(2 * n);
    let tip1 = b.matrices().tip[0];
    q[0] = tip_y / tip1;
    q[n] = tip_z / tip1;
    b.set_state(0.0, q, DVector::zeros(2 * n), &BaseMotion::spin_z(spin, 0.0)).unwrap();
    b
}

/// A 1 m link (a cuboid, 800 kg/m^3, centred 0.5 m out along `x`) on
/// `joint` to a fixed base at the origin (no gyroscopic forces, never
/// asleep): the robot-arm scenes.
pub fn arm_link(
    world: &mut PhysicsWorld,
    joint: RevoluteJointBuilder,
) -> (RigidBodyHandle, ImpulseJointHandle) {
    let base = world.insert_body(RigidBodyBuilder::fixed());
    let link =
        world.insert_body(RigidBodyBuilder::dynamic().gyroscopic_forces_enabled(false).can_sleep(false));
    world.insert_collider(
        ColliderBuilder::cuboid(0.5, 0.08, 0.08).translation(Vector::new(0.5, 0.0, 0.0)).density(800.0),
        Some(link),
    );
    let joint = world.insert_impulse_joint(base, link, joint);
    (link, joint)
}

/// Density of a ball of radius `r` \[m\] whose moment of inertia about a
/// diameter is `inertia` \[kg m^2\] (`J = 2/5 m r^2`) \[kg/m^3\].
pub fn ball_density(inertia: f64, r: f64) -> f64 {
    let mass = inertia / (0.4 * r * r);
    mass / (4.0 / 3.0 * std::f64::consts::PI * r.powi(3))
}

/// A free ball (radius 0.1 m of `density`; at 10: 0.04 kg, 1.7e-4 kg m^2)
/// carrying one 10 m Stiffened Kane blade (4 modes; no gravity, at rest)
/// started bent in plane to a tip deflection of `ratio` of its length
/// (first mode).
pub fn bent_blade_on_ball(ratio: f64, density: Real) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    let body = world.insert_body(RigidBodyBuilder::dynamic().can_sleep(false));
    world.insert_collider(ColliderBuilder::ball(0.1).density(density), Some(body));
    let mut beam = FlexBeamBuilder::new(10.0, 1.2, 1.4e4).modes(4).model(Model::Stiffened).build().unwrap();
    let mut q = DVector::zeros(8);
    q[0] = 1.0;
    beam.set_state(0.0, q.clone(), DVector::zeros(8), &BaseMotion::default()).unwrap();
    q[0] = ratio * 10.0 / beam.tip_deflection()[1];
    beam.set_state(0.0, q, DVector::zeros(8), &BaseMotion::default()).unwrap();
    let mut beams = FlexBodySet::new();
    beams.insert(beam, body, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    (world, beams, body)
}

/// A beam of `length` (1 kg/m, three modes, `integrator`) with a
/// first-mode tip deflection `tip` in both planes.
pub fn satellite_beam(length: f64, ei: f64, tip: f64, integrator: Integrator) -> FlexBeam {
    let mut b = FlexBeamBuilder::new(length, 1.0, ei).modes(3).integrator(integrator).build().unwrap();
    let n = b.modes();
    let mut q = DVector::zeros(2 * n);
    q[0] = tip / b.matrices().tip[0];
    q[n] = -0.5 * tip / b.matrices().tip[0];
    b.set_state(0.0, q, DVector::zeros(2 * n), &BaseMotion::default()).unwrap();
    b
}

/// A box (principal moments about 1 : 2.2 : 2.6 with the beams) with four
/// beams at skew frames, tumbling at `rate` about its intermediate axis
/// (plus 1 % about the major one), drifting at (0.3, -0.2, 0.1) m/s; the
/// beams step with `integrator` (`tests/hook_free_body.rs`,
/// `tests/hook_game_integrator.rs`).
pub fn satellite(
    world: &mut PhysicsWorld,
    rate: f64,
    integrator: Integrator,
) -> (FlexBodySet, RigidBodyHandle) {
    let body = world.insert_body(RigidBodyBuilder::dynamic().can_sleep(false));
    world.insert_collider(ColliderBuilder::cuboid(0.4, 0.8, 1.2).density(300.0), Some(body));
    let mut beams = FlexBodySet::new();
    let mounts = [
        (Vector::new(1.0, 0.2, 0.1), Vector::new(0.4, 0.1, 0.0), 3.0, 4000.0, 0.05),
        (Vector::new(-0.3, 1.0, 0.5), Vector::new(-0.4, 0.3, 0.6), 2.5, 3000.0, -0.04),
        (Vector::new(0.2, -0.4, 1.0), Vector::new(0.0, -0.8, -0.5), 2.0, 2500.0, 0.03),
        (Vector::new(0.6, 0.6, -0.8), Vector::new(0.2, 0.5, -1.2), 3.5, 6000.0, 0.06),
    ];
    for (axis, origin, length, ei, tip) in mounts {
        // The radial direction: outward from the centre, normal to the axis.
        let frame = frame_about(axis, origin, origin).unwrap();
        beams
            .insert(
                satellite_beam(length, ei, tip, integrator),
                body,
                frame,
                &mut world.bodies,
                &world.colliders,
            )
            .unwrap();
    }
    beams.set_host_coupling(body, HostCoupling::Free).unwrap();
    let rb = &mut world.bodies[body];
    let local = rb.mass_properties().local_mprops.reconstruct_inertia_matrix();
    let i_local = Matrix3::from_fn(|i, k| f64::from(local.col(k)[i]));
    let eig = i_local.symmetric_eigen();
    let mut order = [0, 1, 2];
    order.sort_by(|&a, &b| eig.eigenvalues[a].total_cmp(&eig.eigenvalues[b]));
    let (mid, major) =
        (eig.eigenvectors.column(order[1]).into_owned(), eig.eigenvectors.column(order[2]).into_owned());
    let w = (mid + major * 0.01) * rate;
    rb.set_angvel(Vector::new(w.x as Real, w.y as Real, w.z as Real), true);
    rb.set_linvel(Vector::new(0.3, -0.2, 0.1), true);
    (beams, body)
}

/// `f64` components of a rapier vector.
pub fn v64(v: Vector) -> Vector3<f64> {
    Vector3::new(f64::from(v.x), f64::from(v.y), f64::from(v.z))
}

/// What one step of a free host showed its beam (base-frame components),
/// recorded from rapier's state: the step's midpoint angular velocity,
/// the frame origin's midpoint velocity (world) and the base rotation at
/// the step's midpoint configuration.
pub struct Seen {
    pub omega_b: Vector3<f64>,
    pub origin_velocity: Vector3<f64>,
    pub base: UnitQuaternion<f64>,
}

fn rotation64(q: Rotation) -> UnitQuaternion<f64> {
    UnitQuaternion::from_quaternion(::nalgebra::Quaternion::new(
        f64::from(q.w),
        f64::from(q.x),
        f64::from(q.y),
        f64::from(q.z),
    ))
}

/// A tumbling box (dt `dt`, rapier's gravity on or off) with one skew 3 m
/// beam (first mode 7.8 rad/s, two modes, bent at the start), stepping
/// with `integrator`: the world, the set, the box, the beam's handle, the
/// beam as attached and its frame (`recorded_run`,
/// `tests/hook_game_integrator.rs`).
pub fn tumbling_box(
    dt: f64,
    gravity: bool,
    integrator: Integrator,
) -> (PhysicsWorld, FlexBodySet, RigidBodyHandle, FlexBodyHandle, FlexBeam, Pose) {
    let mut world = PhysicsWorld::new(); // rapier's gravity
    if !gravity {
        world.gravity = Vector::ZERO;
    }
    world.integration_parameters.dt = dt as Real;
    let body = world.insert_body(
        RigidBodyBuilder::dynamic()
            .can_sleep(false)
            .angvel(Vector::new(0.3, 0.5, -0.4))
            .linvel(Vector::new(1.0, 2.0, 0.0)),
    );
    world.insert_collider(ColliderBuilder::cuboid(0.3, 0.5, 0.7).density(200.0), Some(body));
    let mut beams = FlexBodySet::new();
    let start = {
        let mut b = FlexBeamBuilder::new(3.0, 1.0, 400.0).modes(2).integrator(integrator).build().unwrap();
        let mut q = DVector::zeros(4);
        q[0] = 0.05;
        q[2] = -0.03;
        b.set_state(0.0, q, DVector::zeros(4), &BaseMotion::default()).unwrap();
        b
    };
    let frame =
        frame_about(Vector::new(0.3, 1.0, 0.2), Vector::new(1.0, 0.0, 0.4), Vector::new(0.3, 0.1, 0.2))
            .unwrap();
    let handle = beams.insert(start.clone(), body, frame, &mut world.bodies, &world.colliders).unwrap();
    (world, beams, body, handle, start, frame)
}

/// The falling, tumbling box of [`tumbling_box`] stepped `steps` times: the
/// beam's `q` after every step and what each step showed it
/// (`tests/hook_free_body.rs`, `tests/hook_game_integrator.rs`).
pub fn recorded_run(
    dt: f64,
    steps: usize,
    gravity: bool,
    integrator: Integrator,
) -> (flexhub_beam::FlexBeam, Vec<DVector<f64>>, Vec<Seen>) {
    let (mut world, mut beams, body, handle, start, frame) = tumbling_box(dt, gravity, integrator);
    let (f_rot, f_t) = (rotation64(frame.rotation), v64(frame.translation));
    let (mut qs, mut seen) = (Vec::new(), Vec::new());
    for _ in 0..steps {
        let rb = &world.bodies[body];
        let r_k = rotation64(*rb.rotation());
        let local_com = v64(rb.mass_properties().local_mprops.local_com);
        beams.step_world(&mut world).unwrap();
        let rb = &world.bodies[body];
        let (w, v) = (v64(rb.angvel()), v64(rb.linvel()));
        let half = if w.norm() > 0.0 { w * (4.0 * (w.norm() * dt / 8.0).atan() / w.norm()) } else { w };
        let r_mid = UnitQuaternion::from_scaled_axis(half) * r_k;
        let arm = r_mid * (f_t - local_com);
        let base = r_mid * f_rot;
        seen.push(Seen { omega_b: base.inverse() * w, origin_velocity: v + w.cross(&arm), base });
        qs.push(beams[handle].beam().state().q.clone());
    }
    (start, qs, seen)
}

/// Heap allocations in 100 low-level steps of `beams` (each followed by
/// rapier's), after 3 warm-up steps (the test binary's global allocator
/// must be [`flexhub_test_support::CountingAllocator`]).
pub fn allocations_per_100_steps(
    world: &mut PhysicsWorld,
    beams: &mut FlexBodySet,
    body: RigidBodyHandle,
) -> u64 {
    let (dt, g) = (f64::from(world.integration_parameters.dt), world.gravity);
    for _ in 0..3 {
        beams.step(dt, g, &mut world.bodies).unwrap();
        world.step();
    }
    let mut counted = 0;
    for _ in 0..100 {
        world.bodies.get_mut(body).unwrap().reset_forces(false);
        let before = flexhub_test_support::allocations();
        beams.step(dt, g, &mut world.bodies).unwrap();
        counted += flexhub_test_support::allocations() - before;
        world.step();
    }
    counted
}
