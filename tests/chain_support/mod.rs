//! What the chain tests share (`simulate_joints.rs`, two-body chains;
//! `simulate_long_chains.rs`, longer ones): a scene's rows at a step, the
//! steps of the convergence runs, and the check that a hooked chain stays
//! in the model's range and converges in `dt` at first order.
//!
//! Each test file compiles its own copy of this module.

use flexhub_scene::{Row, Simulation};

/// The rows of `scene` run for 4 s at `dt`.
pub fn rows_of(scene: &str, dt: f64) -> Vec<Row> {
    let mut sim = Simulation::from_toml_str(scene, std::path::Path::new(".")).expect("loads");
    sim.set_dt(dt).expect("dt");
    let mut rows = Vec::new();
    sim.run(4.0, |r| {
        rows.push(r.clone());
        Ok(())
    })
    .unwrap_or_else(|e| panic!("dt = {dt}: {e}"));
    rows
}

/// The steps of the chain runs, and the reference's (a factor 2 below the finest).
pub const CHAIN_DTS: [f64; 4] = [0.005, 0.002, 0.001, 0.0005];
pub const CHAIN_REFERENCE_DT: f64 = 0.00025;

/// For the chain `scene` (bodies: ground, then `links` links, the host
/// last) with a beam of `length`, its runs at [`CHAIN_DTS`] (`name` in the
/// messages): at each the tip stays within the model's range (0.1 of the
/// length, the hook's deflection warning; before H13 a light link's passed
/// 1.8 within five steps), and the largest gap of each link's rotation
/// (quaternion `z`) to `reference` falls at least as the step does to
/// first order: between two steps a factor `r` apart by at least `0.8 r`
/// (the reference's own error is a fifth to a half of the finer run's,
/// which only steepens the fall). Returns the runs.
pub fn converges(name: &str, scene: &str, reference: &[Row], length: f64, links: usize) -> Vec<Vec<Row>> {
    let runs: Vec<_> = CHAIN_DTS.iter().map(|&dt| rows_of(scene, dt)).collect();
    let mut gaps = Vec::new();
    for (dt, rows) in CHAIN_DTS.iter().zip(&runs) {
        assert_eq!(rows.len(), reference.len(), "{name}, dt = {dt}: rows at the same times");
        let tip = rows.iter().map(|r| r.tips[0][1].abs().max(r.tips[0][2].abs())).fold(0.0, f64::max);
        let gap = |k: usize| {
            rows.iter()
                .zip(reference)
                .map(|(r, f)| (r.bodies[k][6] - f.bodies[k][6]).abs())
                .fold(0.0, f64::max)
        };
        let link_gaps: Vec<f64> = (1..=links).map(gap).collect();
        let shown: Vec<String> = link_gaps.iter().map(|g| format!("{g:.3e}")).collect();
        println!("{name}, dt = {dt}: tip / length {:.2e}, link gaps {}", tip / length, shown.join(" "));
        assert!(tip < 0.1 * length, "{name}, dt = {dt}: the tip leaves the small deflections ({tip} m)");
        gaps.push(link_gaps);
    }
    for k in 0..CHAIN_DTS.len() - 1 {
        let r = CHAIN_DTS[k] / CHAIN_DTS[k + 1];
        for link in 0..links {
            let fall = gaps[k][link] / gaps[k + 1][link];
            assert!(
                fall >= 0.8 * r,
                "{name}, link {link}: the gap falls {fall:.2}x over a step {r}x shorter ({gaps:?})"
            );
        }
    }
    runs
}
