//! The hook benchmark's scene (`benches/hook.rs`) as a plain program, for
//! instruction counts under callgrind (repeatable where wall-clock timings
//! on a shared machine are not): a dynamic hub on a revolute joint to the
//! ground with one collider, stepped `steps` times at `dt = 1/60`, bare
//! (`bare`), with a 4-mode beam hooked on (`hooked`: hook step + rapier
//! step), rapier's step alone with the beam attached (`folded`: its rigid
//! mass folded into the hub, the beam not stepped), or with the beam's
//! rapier yardstick instead of the beam (`bar`: one more dynamic body of
//! the beam's mass on a revolute joint, the bench group
//! `hook_beam_vs_jointed_body_600_steps`), or hooked with the beam on the
//! game integrator (`game`: generalized-alpha, theory page G6-G7). The hook's own step is the
//! `FlexBodySet::step` line of callgrind's inclusive profile of `hooked`
//! (it cannot run alone: the set refuses two hook steps with no rapier
//! step between them).
//!
//! ```text
//! cargo build --release -p flexhub-rapier --example hook_cost
//! valgrind --tool=callgrind target/release/examples/hook_cost hooked 600
//! ```
//! The per-step cost is the difference of two runs with different
//! `steps` divided by the step difference (this cancels the setup).
use flexhub_beam::FlexBeamBuilder;
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;
use std::hint::black_box;

#[path = "../tests/support/mod.rs"]
mod support;
use support::{hook_bench_scene as scene, hook_bench_with_jointed_bar};

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let usage = "usage: hook_cost bare|hooked|folded|bar|game [steps]";
    let mode = args.first().map(String::as_str).ok_or(usage)?;
    let steps: usize = match args.get(1) {
        Some(s) => s.parse().map_err(|_| usage)?,
        None => 600,
    };
    let (mut world, hub) = scene();
    if mode == "bar" {
        world = hook_bench_with_jointed_bar();
    }
    let mut beams = FlexBodySet::new();
    if mode == "hooked" || mode == "folded" || mode == "game" {
        let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(4).build()?;
        if mode == "game" {
            beam.set_integrator(flexhub_beam::Integrator::game())?;
        }
        beams.insert(beam, hub, Pose::IDENTITY, &mut world.bodies, &world.colliders)?;
    }
    for _ in 0..steps {
        match mode {
            "bare" | "folded" | "bar" => black_box(&mut world).step(),
            "hooked" | "game" => beams.step_world(black_box(&mut world))?,
            _ => return Err(usage.into()),
        }
    }
    println!("{mode}: {steps} steps, hub rate {} rad/s", world.bodies[hub].angvel().z);
    Ok(())
}
