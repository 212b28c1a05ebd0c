//! Long runs through the hook: a free rotor (dynamic hub, two hooked
//! Kane beams, no external torque) keeps its angular momentum about the
//! spin axis over `N` rapier steps, and stepping does not grow memory.
//!
//! Momentum: the hook's variational midpoint step conserves the discrete
//! momentum exactly up to its Newton tolerance; what remains is rapier's
//! `f32` storage of the hub's angular velocity, rounded once per step
//! (relative error at most `eps_32 / 2`). The worst case adds those
//! linearly, `N eps_32 / 2`, which is the bound asserted; independent
//! roundings add like a random walk, `sqrt(N) eps_32 / 2`, printed next to
//! the measured drift for comparison.
//!
//! Memory: a counting global allocator tracks live heap bytes on the test
//! thread (rapier runs single-threaded here). Buffers reach their working
//! size early (a 3.3 kB rise in the first 1000 steps, and one 48-byte
//! buffer growth between steps 1.3e5 and 2.6e5 seen in the 10^6 run); a
//! leak grows with the number of steps, so the live bytes at the end must
//! equal those at half the run (exact, no tolerance). The live bytes at
//! each power of two are printed.
//!
//! CI runs 10^4 steps; the 10^6-step run is behind `#[ignore]`:
//! `cargo test -p flexhub-rapier --release --test hook_long_run -- --ignored --nocapture`.

use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;
use flexhub_test_support::{live_bytes, CountingAllocator};

mod support;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

const DT: f32 = 1.0 / 60.0;

/// Runs `steps` steps of a free rotor (hub inertia equal to the blades')
/// spinning at 2 rad/s; returns (max relative momentum drift, live-bytes
/// growth after the warm-up).
fn run(steps: usize) -> (f64, i64) {
    let mut world = support::world(DT);
    let j_beams = 2.0 * 1.2 * 1000.0 / 3.0;
    let r = 0.5_f64;
    let density = support::ball_density(j_beams, r);
    let hub = support::locked_hub(&mut world, 2.0);
    world.insert_collider(ColliderBuilder::ball(r as f32).density(density as f32), Some(hub));
    let mut beams = FlexBodySet::new();
    let frames = [Pose::IDENTITY, Pose::from_rotation(Rotation::from_rotation_z(std::f32::consts::PI))];
    for (frame, (ty, tz)) in frames.into_iter().zip([(0.5, 0.3), (-0.2, 0.0)]) {
        beams
            .insert(support::kane_beam(4, ty, tz, 2.0), hub, frame, &mut world.bodies, &world.colliders)
            .unwrap();
    }
    let p0 = beams.axial_momentum(hub, &world.bodies).unwrap();
    let mut drift = 0.0_f64;
    let mut after_warm_up = 0;
    let start = live_bytes();
    for k in 1..=steps {
        beams.step_world(&mut world).unwrap();
        if k == steps / 2 {
            after_warm_up = live_bytes();
        }
        if k.is_power_of_two() || k == steps {
            println!("  step {k:>8}: live heap {} bytes above the start", live_bytes() - start);
        }
        if k % 100 == 0 || k == steps {
            let p = beams.axial_momentum(hub, &world.bodies).unwrap();
            drift = drift.max(((p - p0) / p0).abs());
        }
    }
    let growth = live_bytes() - after_warm_up;
    let (n, e) = (steps as f64, f64::from(f32::EPSILON));
    println!(
        "{steps} steps: max |P - P0| / P0 = {drift:.3e} (random walk sqrt(N) eps32/2 = {:.2e}, \
         linear bound N eps32/2 = {:.2e}); live heap growth over the second half: {growth} bytes",
        n.sqrt() * e / 2.0,
        n * e / 2.0
    );
    (drift, growth)
}

fn check(steps: usize) {
    let (drift, growth) = run(steps);
    let bound = steps as f64 * f64::from(f32::EPSILON) / 2.0;
    assert!(drift <= bound, "momentum drift {drift:e} above the linear rounding bound {bound:e}");
    assert!(growth <= 0, "memory grew by {growth} bytes");
}

#[test]
fn free_rotor_momentum_and_memory_over_1e4_steps() {
    check(10_000);
}

#[test]
#[ignore = "10^6 rapier steps (minutes); run with --ignored"]
fn free_rotor_momentum_and_memory_over_1e6_steps() {
    check(1_000_000);
}
