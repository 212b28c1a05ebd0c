//! Cost of the hook: one rapier step of a 1-body scene (a dynamic hub on
//! a revolute joint to the ground, one collider) against the same scene
//! with a 4-mode beam hooked to the hub (coupled spin step + rapier step).
//! (The hook's step alone cannot be timed: the set refuses a second hook
//! step with no rapier step between; callgrind's inclusive count of
//! `FlexBodySet::step` in `examples/hook_cost.rs` gives it.) The overhead ratio is
//! `(hooked - bare) / bare`. Two groups: batches of 600 steps from a
//! fresh scene (`hook_600_steps`), and single steps of one long-running
//! scene (`hook_steady_state`; the free rotor conserves its energy, so the
//! state stays bounded however many steps criterion runs). Instruction
//! counts of the same scenes: `examples/hook_cost.rs` under callgrind.
//! A third group (`hook_free_host_600_steps`) times the free host's step
//! (`HostCoupling::Free`, F1-F7 of the theory page): the same ball hub
//! with no joint, floating, with the same beam. A fourth
//! (`hook_beam_vs_jointed_body_600_steps`) puts the beam side by side
//! with its rapier yardstick (issue 14, item 8): the same jointed hub
//! alone, with one more dynamic body (a bar of the beam's mass) on a
//! revolute joint, and with the beam; the cost ratio of a beam to a
//! jointed body is `(beam - alone) / (bar - alone)`, the goal
//! `<= 1`. Session 8 measured 0.97 (0.88 to 1.05); the spin-axis step's
//! trials through the free step (H8-H10) raised it, and session 15's
//! analytic rate derivative and extrapolated Newton start (2.00 trials a
//! step, from 3.49) lowered it again: medians over runs alternating with
//! session 14's build (session 15, load 12-16: very noisy), 1.25 (1.10 to
//! 1.63, 5 runs) against 1.49 (0.71 to 1.75, 6 runs); the load-independent
//! instruction counts (`examples/hook_cost.rs`, modes `bare`, `bar`,
//! `hooked`) 1.78 against 2.14, and 1.67 since session 16 (the midpoint
//! energy formed when read; criterion medians 1.21 against 1.29, load
//! 12-14): the goal is not met (theory page, "Cost").
use criterion::measurement::WallTime;
use criterion::{criterion_group, criterion_main, BatchSize, BenchmarkGroup, Criterion};
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::{FlexBodySet, HostCoupling};
use flexhub_rapier::rapier::prelude::*;
use std::hint::black_box;
use std::time::{Duration, Instant};

#[path = "../tests/support/mod.rs"]
mod support;
use support::{hook_bench_scene as scene, hook_bench_with_jointed_bar as with_jointed_bar};

/// Steps per timed batch (10 s of game time); each batch starts from a
/// fresh scene so that millions of iterations do not drift the state.
const STEPS: usize = 600;

/// A scene (a world and its hub) with the bench's 4-mode beam hooked to
/// the hub, coupled as `coupling` says (else as `step_world` chooses).
fn hook(
    (mut world, hub): (PhysicsWorld, RigidBodyHandle),
    coupling: Option<HostCoupling>,
) -> (PhysicsWorld, FlexBodySet) {
    let mut beams = FlexBodySet::new();
    let beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(4).build().unwrap();
    beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders).unwrap();
    if let Some(coupling) = coupling {
        beams.set_host_coupling(hub, coupling).unwrap();
    }
    (world, beams)
}

fn hooked() -> (PhysicsWorld, FlexBodySet) {
    hook(scene(), None)
}

/// The free-host scene: the bench's hub without its joint, floating.
fn free_scene() -> (PhysicsWorld, RigidBodyHandle) {
    let mut world = support::world(1.0 / 60.0);
    let hub =
        world.insert_body(RigidBodyBuilder::dynamic().angvel(Vector::new(0.0, 0.0, 2.0)).can_sleep(false));
    world.insert_collider(ColliderBuilder::ball(0.5).density(1000.0), Some(hub));
    (world, hub)
}

fn free_hooked() -> (PhysicsWorld, FlexBodySet) {
    hook(free_scene(), Some(HostCoupling::Free))
}

/// Batches of [`STEPS`] steps from a fresh scene: rapier alone on `bare`'s
/// world (`names[0]`), then the beams' step and rapier's on `hooked`'s
/// (`names[1]`).
fn batches(
    g: &mut BenchmarkGroup<'_, WallTime>,
    names: [&str; 2],
    bare: fn() -> PhysicsWorld,
    hooked: fn() -> (PhysicsWorld, FlexBodySet),
) {
    g.bench_function(names[0], |b| {
        b.iter_batched_ref(
            bare,
            |world| (0..STEPS).for_each(|_| black_box(&mut *world).step()),
            BatchSize::LargeInput,
        )
    });
    g.bench_function(names[1], |b| {
        b.iter_batched_ref(
            hooked,
            |(world, beams)| (0..STEPS).for_each(|_| beams.step_world(black_box(&mut *world)).unwrap()),
            BatchSize::LargeInput,
        )
    });
}

/// Steps per scene in the steady-state group (100 s of game time: long
/// enough to amortise the scene's cold start, short enough that the
/// unbalanced hub's slow drift of its rate stays small).
const LONG: u64 = 6000;

/// Times `iters` single steps, on fresh scenes of `LONG` steps each, one
/// untimed second of warm-up per scene.
fn steady<S>(iters: u64, mut setup: impl FnMut() -> S, mut step: impl FnMut(&mut S)) -> Duration {
    let (mut total, mut done) = (Duration::ZERO, 0);
    while done < iters {
        let mut s = setup();
        (0..60).for_each(|_| step(&mut s));
        let n = (iters - done).min(LONG);
        let start = Instant::now();
        (0..n).for_each(|_| step(&mut s));
        total += start.elapsed();
        done += n;
    }
    total
}

fn bench(c: &mut Criterion) {
    let mut g = c.benchmark_group("hook_600_steps");
    g.sample_size(20);
    batches(&mut g, ["rapier_step_1_body", "rapier_step_1_body_plus_4_mode_beam"], || scene().0, hooked);
    g.finish();
    let mut g = c.benchmark_group("hook_steady_state");
    g.bench_function("rapier_step_1_body", |b| {
        b.iter_custom(|iters| steady(iters, || scene().0, |world| black_box(world).step()))
    });
    g.bench_function("rapier_step_1_body_plus_4_mode_beam", |b| {
        b.iter_custom(|iters| {
            steady(iters, hooked, |(world, beams)| beams.step_world(black_box(world)).unwrap())
        })
    });
    g.finish();
    let mut g = c.benchmark_group("hook_free_host_600_steps");
    g.sample_size(10);
    let names = ["rapier_step_1_free_body", "rapier_step_1_free_body_plus_4_mode_beam"];
    batches(&mut g, names, || free_scene().0, free_hooked);
    g.finish();
    let mut g = c.benchmark_group("hook_beam_vs_jointed_body_600_steps");
    g.sample_size(20);
    g.bench_function("hub_alone", |b| {
        b.iter_batched_ref(
            || scene().0,
            |world| (0..STEPS).for_each(|_| black_box(&mut *world).step()),
            BatchSize::LargeInput,
        )
    });
    g.bench_function("hub_plus_jointed_bar", |b| {
        b.iter_batched_ref(
            with_jointed_bar,
            |world| (0..STEPS).for_each(|_| black_box(&mut *world).step()),
            BatchSize::LargeInput,
        )
    });
    g.bench_function("hub_plus_4_mode_beam", |b| {
        b.iter_batched_ref(
            hooked,
            |(world, beams)| (0..STEPS).for_each(|_| beams.step_world(black_box(&mut *world)).unwrap()),
            BatchSize::LargeInput,
        )
    });
    g.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
