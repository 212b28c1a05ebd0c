//! The scene key `integrator = "game"` (flexhub-rapier's generalized-alpha
//! step on a spin-axis host and on a composite, its theory page G6-G7) on
//! the shipped scenes:
//! - `models/scenes/rotor_y_up.toml` (a jointed rotor spun up by a folded
//!   motor, undamped blades) at `dt = 1/30` and `1/60`, six and three times
//!   its own step: the midpoint rule rings there (its in-plane tip rings
//!   over the last second by 30 and 9 times the scene's own 5 ms run),
//!   the game step does not;
//! - `tests/scenes/free_tilting_rotor.toml` (a rotor on a free, tumbling
//!   nacelle: the composite, H11) with undamped modes (theory page,
//!   "Still open"),
//!   runs 20 s with the game step at 2.5, 5 and 10 ms.
use flexhub_scene::{Row, Simulation};
use std::path::Path;

const ROOT: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../..");

/// The scene at `rel` (from the workspace root) with `from` replaced by `to` everywhere.
fn scene(rel: &str, from: &str, to: &str) -> String {
    let text = std::fs::read_to_string(Path::new(ROOT).join(rel)).expect("scene");
    assert!(text.contains(from), "{rel} has {from:?}");
    text.replace(from, to)
}

/// Every row of `text` run to `t_end` at `dt`, or the error.
fn run(text: &str, dt: f64, t_end: f64) -> Result<Vec<Row>, String> {
    let mut sim = Simulation::from_toml_str(text, Path::new(ROOT)).map_err(|e| e.to_string())?;
    sim.set_dt(dt).map_err(|e| e.to_string())?;
    let mut rows = Vec::new();
    sim.run(t_end, |row| {
        rows.push(row.clone());
        Ok(())
    })
    .map_err(|e| format!("{e} (after {} rows)", rows.len()))?;
    Ok(rows)
}

/// The largest transverse tip deflection of any beam \[m\].
fn largest_tip(rows: &[Row]) -> f64 {
    rows.iter().flat_map(|r| r.tips.iter().map(|t| t[1].abs().max(t[2].abs()))).fold(0.0, f64::max)
}

/// The first beam's in-plane tip over the last fifth of the run: its
/// largest distance from its mean there \[m\].
fn ringing(rows: &[Row]) -> f64 {
    let tail = &rows[rows.len() - rows.len() / 5..];
    let mean = tail.iter().map(|r| r.tips[0][1]).sum::<f64>() / tail.len() as f64;
    tail.iter().map(|r| (r.tips[0][1] - mean).abs()).fold(0.0, f64::max)
}

/// The Y-up rotor at a big step: bounded and damped. The reference is the
/// scene at its own `dt = 0.005` with the midpoint rule, whose in-plane
/// ringing over the last second (2.3e-4 m: the blades are undamped, the
/// spin-up excites them) is the physical one. A dissipative step adds no
/// ringing: the game step's must not exceed it (measured 1.6e-4 at 1/60,
/// 1.6e-4 at 1/30), where the midpoint rule at the same steps rings 2.1e-3
/// and 7.1e-3 m; nor may its largest tip exceed the midpoint's at the same
/// step (measured 1.7e-2 and 2.1e-2 m against 2.2e-2 and 3.2e-2; the 5 ms
/// run's 1.5e-2).
#[test]
fn the_y_up_rotor_with_the_game_step_at_dt_1_30_and_1_60_is_bounded_and_does_not_ring() {
    let path = "models/scenes/rotor_y_up.toml";
    let midpoint = scene(path, "modes = 4\n", "modes = 4\n");
    let game = scene(path, "modes = 4\n", "modes = 4\nintegrator = \"game\"\n");
    let reference = run(&midpoint, 0.005, 5.0).expect("the scene runs");
    let ring_ref = ringing(&reference);
    for dt in [1.0 / 60.0, 1.0 / 30.0] {
        let (g, m) = (run(&game, dt, 5.0).expect("game"), run(&midpoint, dt, 5.0).expect("midpoint"));
        println!(
            "rotor_y_up at dt {dt:.4}: ringing game {:.3e}, midpoint {:.3e} (5 ms: {ring_ref:.3e}); \
             largest tip game {:.3e}, midpoint {:.3e} (5 ms: {:.3e}); energy at 5 s game {:.2}, midpoint {:.2} (5 ms: {:.2}) J",
            ringing(&g),
            ringing(&m),
            largest_tip(&g),
            largest_tip(&m),
            largest_tip(&reference),
            g.last().unwrap().energy,
            m.last().unwrap().energy,
            reference.last().unwrap().energy,
        );
        assert!(ringing(&g) <= ring_ref, "dt {dt}: rings {:.3e} > {ring_ref:.3e}", ringing(&g));
        assert!(largest_tip(&g) <= largest_tip(&m), "dt {dt}: {} > {}", largest_tip(&g), largest_tip(&m));
    }
}

/// The rotor on a free nacelle (the composite, H11) with undamped modes
/// and the game step, 20 s at 2.5, 5 and 10 ms: it runs (the undamped
/// midpoint rule's outcome is printed: it runs too since H13', with tips
/// of 4.3e-2 m at 10 ms against the game step's 1.7e-2; with H13 alone
/// it stopped at 14.3 s and 9.9 s at 5 and 10 ms), its energy never
/// exceeds its start by more than 1e-3
/// (measured 1.7e-4, 2.2e-4, 4.8e-4; nothing drives the scene), and its
/// total angular momentum drifts as the shipped damped scene's does with
/// the midpoint rule (rapier's own drift, 5.1e-2, 7.8e-2, 1.3e-1 of its
/// size over 20 s: theory page, H11), within 1 % of it (measured 0.1 %).
#[test]
fn the_free_tilting_rotor_with_undamped_game_beams_runs_20_s_bounded() {
    let path = "tests/scenes/free_tilting_rotor.toml";
    let damped = scene(path, "modes = 3\n", "modes = 3\n");
    let game =
        scene(path, "modes = 3\ndamping = 0.01\n", "modes = 3\ndamping = 0.0\nintegrator = \"game\"\n");
    let undamped = scene(path, "modes = 3\ndamping = 0.01\n", "modes = 3\ndamping = 0.0\n");
    let drift = |rows: &[Row]| {
        let (l0, l) = (rows[0].angular_momentum, rows.last().unwrap().angular_momentum);
        let d: f64 = (0..3).map(|i| (l[i] - l0[i]).powi(2)).sum::<f64>().sqrt();
        d / (0..3).map(|i| l0[i] * l0[i]).sum::<f64>().sqrt()
    };
    for dt in [0.0025, 0.005, 0.01] {
        let g = run(&game, dt, 20.0).expect("the undamped game rotor runs");
        let e0 = g[0].energy;
        let rise = g.iter().map(|r| r.energy / e0 - 1.0).fold(f64::MIN, f64::max);
        let reference = drift(&run(&damped, dt, 20.0).expect("the shipped scene runs"));
        let midpoint = match run(&undamped, dt, 20.0) {
            Ok(rows) => format!("runs, largest tip {:.3e} m", largest_tip(&rows)),
            Err(e) => e.chars().take(60).collect(),
        };
        println!(
            "free tilting rotor, undamped, dt {dt}: game energy rise {rise:.2e}, largest tip {:.3e} m, \
             |dL|/|L| {:.3e} (damped midpoint {reference:.3e}); undamped midpoint: {midpoint}",
            largest_tip(&g),
            drift(&g)
        );
        assert!(rise <= 1e-3, "dt {dt}: energy rose by {rise:e}");
        assert!((drift(&g) - reference).abs() <= 0.01 * reference, "dt {dt}: {} vs {reference}", drift(&g));
    }
}
