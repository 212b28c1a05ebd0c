//! Invariant: a one-blade rotor on a revolute joint to the ground, given
//! only its hub's `angvel`, runs as that motion says (issue 14, U3 H2).
//!
//! * The flexhub-scene README's example (one beam, a ball hub at 2 rad/s,
//!   no motor; gravity along the axis, so nothing acts about it): the hub
//!   keeps its rate and the energy is kept to rapier's own joint error,
//!   which is first order in `dt` (`flexhub-rapier`'s
//!   `tests/hook_unbalanced.rs` measures it on the hub's rigid twin:
//!   7.1e-1, 3.6e-1, 1.8e-1 J of 1009 J over 1 s at 5, 2.5, 1.25 ms).
//!   Before the fix (insertion left rapier's centre-of-mass velocity at 0
//!   while the fold moved the centre 0.51 m off the joint) the energy went
//!   867 -> 1593 J in 1 s at 5 ms, the hub rate -7.8 to 12.7 rad/s.
//! * U3's Y-up one-blade rotor (`game.toml`: 8 m blade, 200 kg cylinder,
//!   a velocity motor holding 3 rad/s, gravity along the axis), which went
//!   to -65494 J at t = 0.01 s: the hub stays at its motor's 3 rad/s and
//!   the energy converges in `dt`.

use flexhub_scene::{Row, Simulation};

const README_EXAMPLE: &str = r#"
[world]
t_end = 1.0

[[body]]
name = "ground"
type = "fixed"

[[body]]
name = "hub"
shape = "ball"
radius = 0.3
density = 2000.0
angvel = [0.0, 2.0, 0.0]
gyroscopic = false

[[joint]]
type = "revolute"
body1 = "ground"
body2 = "hub"
axis = [0.0, 1.0, 0.0]

[[beam]]
name = "blade"
host = "hub"
axis = [0.0, 1.0, 0.0]
direction = [1.0, 0.0, 0.0]
[beam.properties]
length = 5.0
rho_a = 10.0
ei = 1.0e6
hub_radius = 0.3
"#;

/// U3's `game.toml` (issue 14), verbatim but for `t_end`.
const GAME: &str = r#"
[world]
gravity = [0.0, -9.81, 0.0]
dt = 0.005
t_end = 1.0

[[body]]
name = "ground"
type = "fixed"

[[body]]
name = "rotor"
shape = "cylinder"
radius = 0.5
half_height = 0.2
mass = 200.0
angvel = [0.0, 3.0, 0.0]
gyroscopic = false

[[joint]]
type = "revolute"
body1 = "ground"
body2 = "rotor"
axis = [0.0, 1.0, 0.0]
motor = { target_velocity = 3.0, damping = 5.0 }

[[beam]]
name = "b1"
host = "rotor"
axis = [0.0, 1.0, 0.0]
direction = [1.0, 0.0, 0.0]
modes = 4
[beam.properties]
length = 8.0
rho_a = 12.0
ei = 4.0e5
ei_out = 2.0e5
hub_radius = 0.5
"#;

/// The rows of `scene` run to its 1 s at `dt`.
fn rows(scene: &str, dt: f64) -> Vec<Row> {
    let mut sim = Simulation::from_toml_str(scene, std::path::Path::new(".")).expect("loads");
    sim.set_dt(dt).expect("dt");
    let mut rows = Vec::new();
    sim.run(sim.t_end, |r| {
        rows.push(r.clone());
        Ok(())
    })
    .expect("runs");
    rows
}

/// The hub's (body 1) rate about y over the rows: (min, max).
fn rate_range(rows: &[Row]) -> (f64, f64) {
    rows.iter()
        .map(|r| r.bodies[1][11])
        .fold((f64::INFINITY, f64::NEG_INFINITY), |(a, b), w| (a.min(w), b.max(w)))
}

fn energy_error(rows: &[Row]) -> f64 {
    rows.iter().map(|r| (r.energy - rows[0].energy).abs()).fold(0.0, f64::max)
}

#[test]
fn the_readme_example_keeps_its_rate_and_energy_converging_in_dt() {
    let steps = [0.005, 0.0025, 0.00125];
    let runs: Vec<_> = steps.iter().map(|&dt| rows(README_EXAMPLE, dt)).collect();
    let errors: Vec<f64> = runs.iter().map(|r| energy_error(r)).collect();
    for ((r, dt), e) in runs.iter().zip(steps).zip(&errors) {
        let (lo, hi) = rate_range(r);
        println!("dt {dt}: E0 {:.4} J, max |dE| {e:.4e} J, hub rate {lo:.5}..{hi:.5}", r[0].energy);
        // the elastic exchange's wobble, 1e-3 of the rate at 5 ms
        assert!(lo > 1.99 && hi < 2.01, "dt {dt}: rate {lo}..{hi}");
    }
    for k in 0..2 {
        // rapier's joint error: first order
        let order = (errors[k] / errors[k + 1]).log2();
        println!("order {} -> {}: {order:.3}", steps[k], steps[k + 1]);
        assert!((0.8..1.25).contains(&order), "energy error order {order}");
    }
}

#[test]
fn the_one_blade_game_rotor_holds_its_motor_rate_and_converges() {
    let steps = [0.005, 0.0025, 0.00125];
    let runs: Vec<_> = steps.iter().map(|&dt| rows(GAME, dt)).collect();
    let ends: Vec<f64> = runs.iter().map(|r| r.last().expect("rows").energy).collect();
    for ((r, dt), e) in runs.iter().zip(steps).zip(&ends) {
        let (lo, hi) = rate_range(r);
        println!(
            "dt {dt}: E {:.3} -> {e:.3} J, max |dE| {:.3e}, rotor rate {lo:.5}..{hi:.5}",
            r[0].energy,
            energy_error(r)
        );
        // the motor's 3 rad/s; the exchange with the blade's lag within 1 %
        assert!(lo > 2.97 && hi < 3.03, "dt {dt}: rate {lo}..{hi}");
    }
    // the end energy converges at rapier's first order (its joint and motor)
    let (d1, d2) = ((ends[0] - ends[1]).abs(), (ends[1] - ends[2]).abs());
    let order = (d1 / d2).log2();
    println!("end energy differences {d1:.4e}, {d2:.4e}: order {order:.3}");
    assert!((0.8..1.25).contains(&order), "end energy {ends:?}: order {order}");
}
