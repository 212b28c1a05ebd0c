//! The scene the hook bench and the `hook_cost` example share, so that
//! callgrind counts and criterion times measure the same thing: a dynamic
//! hub (ball, 1000 kg/m^3, spinning at 2 rad/s) on a revolute joint about
//! `z`, no gravity, dt = 1/60 s.

use flexhub_rapier::rapier::prelude::*;

/// The world and its hub.
pub fn scene() -> (PhysicsWorld, RigidBodyHandle) {
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = 1.0 / 60.0;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub = world.insert_body(
        RigidBodyBuilder::dynamic()
            .angvel(Vector::new(0.0, 0.0, 2.0))
            .gyroscopic_forces_enabled(false)
            .can_sleep(false),
    );
    world.insert_collider(ColliderBuilder::ball(0.5).density(1000.0), Some(hub));
    world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Z));
    (world, hub)
}
