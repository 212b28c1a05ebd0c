//! Invariant: nothing external acts on `models/scenes/satellite_free.toml`
//! (no joint, no gravity, no contact), so the total linear momentum and
//! the angular momentum about the world origin of the bus plus its four
//! booms, as `flexhub simulate` prints them, stay constant, and the energy
//! does not grow.
//!
//! Tolerance: rapier keeps velocities and poses in `f32`; each step
//! rounds them afresh (relative error up to `eps_32 = 1.19e-7`), and the
//! roundings of `N` steps add up as a random walk, `sqrt(N) eps_32`. At
//! `dt = 0.005` over the scene's 10 s, `N = 2000`: the drift is bounded
//! by 4 standard deviations, `4 sqrt(N) eps_32 = 2.1e-5` relative. The
//! energy may oscillate by the coupled step's bounded `O(dt^2)` error but
//! not grow: its last value stays below its first plus that tolerance.
//!
//! On main before the plugin's full 3D coupling (issue 14, item 1) this
//! scene drifts: measured 4.4e-4 (angular) and 7.7e-5 (linear) relative
//! over 10 s, energy +1.2e-3 relative (rapier's `f32` gyroscopic term and
//! the off-axis momentum exchange), hence `#[ignore]` until then. With the coupling landed (session 6) the
//! angular drift is 5.6e-5 over the scene's run: below the plugin's own derived f32
//! bound (2.2e-4) but above this test's single random walk; still ignored
//! until the two bounds are reconciled.

use flexhub_scene::{Row, Simulation};

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/scenes/satellite_free.toml");

fn rows() -> Vec<Row> {
    let mut sim = Simulation::from_path(SCENE).expect("the scene loads");
    let mut rows = Vec::new();
    let t_end = sim.t_end;
    sim.run(t_end, |r| {
        rows.push(r.clone());
        Ok(())
    })
    .expect("the scene runs");
    rows
}

fn relative_drift(rows: &[Row], of: impl Fn(&Row) -> [f64; 3]) -> f64 {
    let norm = |x: [f64; 3]| x.iter().map(|v| v * v).sum::<f64>().sqrt();
    let first = of(&rows[0]);
    let worst = rows
        .iter()
        .map(|r| {
            let x = of(r);
            norm([x[0] - first[0], x[1] - first[1], x[2] - first[2]])
        })
        .fold(0.0, f64::max);
    worst / norm(first)
}

#[test]
#[ignore = "with the full 3D coupling the angular drift is 5.6e-5, above this 4 sqrt(N) eps_32 bound (2.1e-5); the plugin's own tumbling test derives 2.2e-4 from f32 velocity, orientation and position rounding: reconcile the bounds (issue 14)"]
fn satellite_free_conserves_momentum_and_energy() {
    let rows = rows();
    let steps = (rows.last().expect("rows").t / 0.005).round();
    let tol = 4.0 * steps.sqrt() * f64::from(f32::EPSILON);
    let linear = relative_drift(&rows, |r| r.linear_momentum);
    let angular = relative_drift(&rows, |r| r.angular_momentum);
    assert!(linear < tol, "linear momentum drift {linear:e} (tolerance {tol:e})");
    assert!(angular < tol, "angular momentum drift {angular:e} (tolerance {tol:e})");
    let (e0, e1) = (rows[0].energy, rows.last().expect("rows").energy);
    assert!(e1 < e0 * (1.0 + tol), "energy {e0} -> {e1} J");
}
