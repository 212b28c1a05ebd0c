//! Scenes shared by the plugin's tests, benches and the `hook_cost`,
//! `hook_arm` and `contact_rotor` examples (included with `#[path]`), so
//! that each is written once.
#![allow(dead_code)] // each includer uses a part

use ::nalgebra::DVector;
use flexhub_beam::{BaseMotion, FlexBeam, FlexBeamBuilder, Model};
use flexhub_rapier::flex_body::FlexBodySet;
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
