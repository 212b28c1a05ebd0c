//! Cost of the hook: one rapier step of a 1-body scene (a dynamic hub on
//! a revolute joint to the ground, one collider) against the same scene
//! with a 4-mode beam hooked to the hub (coupled spin step + rapier step),
//! and the hook's step alone. The overhead ratio is
//! `(hooked - bare) / bare`.
use criterion::{criterion_group, criterion_main, BatchSize, Criterion};
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::hook::FlexBeamSet;
use flexhub_rapier::rapier::prelude::*;
use std::hint::black_box;

fn scene() -> (PhysicsWorld, RigidBodyHandle) {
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

/// Steps per timed batch (10 s of game time); each batch starts from a
/// fresh scene so that millions of iterations do not drift the state.
const STEPS: usize = 600;

fn hooked() -> (PhysicsWorld, FlexBeamSet) {
    let (mut world, hub) = scene();
    let mut beams = FlexBeamSet::new();
    let beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(4).build().unwrap();
    beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    (world, beams)
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("hook_600_steps");
    g.sample_size(20);
    g.bench_function("rapier_step_1_body", |b| {
        b.iter_batched_ref(
            || scene().0,
            |world| (0..STEPS).for_each(|_| black_box(&mut *world).step()),
            BatchSize::LargeInput,
        )
    });
    g.bench_function("rapier_step_1_body_plus_4_mode_beam", |b| {
        b.iter_batched_ref(
            hooked,
            |(world, beams)| (0..STEPS).for_each(|_| beams.step_world(black_box(&mut *world)).unwrap()),
            BatchSize::LargeInput,
        )
    });
    g.bench_function("hook_step_only_4_modes", |b| {
        b.iter_batched_ref(
            hooked,
            |(world, beams)| {
                (0..STEPS)
                    .for_each(|_| beams.step(1.0 / 60.0, Vector::ZERO, black_box(&mut world.bodies)).unwrap())
            },
            BatchSize::LargeInput,
        )
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
