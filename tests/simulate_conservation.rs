//! Invariant: nothing external acts on `models/scenes/satellite_free.toml`
//! (no joint, no gravity, no contact), so the total linear momentum and
//! the angular momentum about the world origin of the bus plus its four
//! booms, as `flexhub simulate` prints them (the plugin's
//! `FlexBodySet::momentum`, the quantity the free step conserves), stay
//! constant, and the energy does not grow.
//!
//! Tolerance: the coupled step conserves the momenta to its Newton
//! tolerance (f64); what moves them is rapier's storage of the bus's
//! velocity, orientation and position in `f32`, a random walk bounded by
//! `flexhub_rapier::flex_body::storage_drift_bound` (its docs derive it)
//! with the run's largest scales. The energy may oscillate by the coupled
//! step's bounded `O(dt^2)` error but not grow: its last value stays
//! below its first plus the angular bound's relative size.
//!
//! History: on main before the full 3D coupling (issue 14, item 1) this
//! scene drifted 4.4e-4 (angular) relative over 10 s; with the coupling
//! 5.6e-5, while the rows still took rapier's momentum at the node
//! configuration and the spin-axis momentum about each boom's `z`.

use flexhub_rapier::flex_body::{storage_drift_bound, MotionScales};
use flexhub_scene::{Row, Simulation};

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/scenes/satellite_free.toml");

/// The rows, the number of steps, rapier's substeps per step and the
/// bus's largest motion scales.
fn rows() -> (Vec<Row>, u64, usize, MotionScales) {
    rows_to(None)
}

/// [`rows`] to `t_end` (default the scene's).
fn rows_to(t_end: Option<f64>) -> (Vec<Row>, u64, usize, MotionScales) {
    let mut sim = Simulation::from_path(SCENE).expect("the scene loads");
    if let Some(t) = t_end {
        sim.t_end = t;
    }
    let bus = sim.body_names.iter().find(|(n, _)| n == "bus").expect("the bus").1;
    let per_row = (0.01 / sim.dt()).round() as u64;
    let steps = (sim.t_end / sim.dt()).round() as u64;
    let mut scales = MotionScales::of(&sim.world.bodies[bus]);
    let mut rows = vec![sim.row()];
    for k in 1..=steps {
        sim.step().expect("the scene steps");
        scales = scales.max(MotionScales::of(&sim.world.bodies[bus]));
        if k % per_row == 0 {
            rows.push(sim.row());
        }
    }
    (rows, steps, sim.world.integration_parameters.num_solver_iterations, scales)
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
fn satellite_free_conserves_momentum_and_energy() {
    let (rows, steps, substeps, scales) = rows();
    let bound = storage_drift_bound(steps, substeps, &scales);
    let norm = |x: [f64; 3]| x.iter().map(|v| v * v).sum::<f64>().sqrt();
    let tol_p = bound.linear / norm(rows[0].linear_momentum);
    let tol_l = bound.angular / norm(rows[0].angular_momentum);
    let linear = relative_drift(&rows, |r| r.linear_momentum);
    let angular = relative_drift(&rows, |r| r.angular_momentum);
    for k in [125, 250, 500, 1000] {
        println!("drift to t = {}: {:.3e}", rows[k].t, relative_drift(&rows[..=k], |r| r.angular_momentum));
    }
    let (e0, e1) = (rows[0].energy, rows.last().expect("rows").energy);
    println!(
        "satellite_free, {steps} steps: linear drift {linear:.3e} (bound {tol_p:.3e}), \
         angular {angular:.3e} (bound {tol_l:.3e}), energy {e0} -> {e1} J"
    );
    assert!(linear < tol_p, "linear momentum drift {linear:e} (tolerance {tol_p:e})");
    assert!(angular < tol_l, "angular momentum drift {angular:e} (tolerance {tol_l:e})");
    assert!(e1 < e0 * (1.0 + tol_l), "energy {e0} -> {e1} J");
}

#[test]
fn satellite_free_over_200_s_drifts_by_its_f32_position_alone() {
    // The scene's docs: over 200 s the angular momentum about the world
    // origin drifts 0.8 % (its y component), within the storage bound,
    // whose systematic part is the position's; about the bus's origin,
    // `L - c x P`, that part drops out and the drift is within the
    // bound's random walk (the bound at distance 0).
    let (rows, steps, substeps, scales) = rows_to(Some(200.0));
    let norm = |x: [f64; 3]| x.iter().map(|v| v * v).sum::<f64>().sqrt();
    let l0 = norm(rows[0].angular_momentum);
    let about_bus = |r: &Row| {
        let (c, p, l) = (&r.bodies[0], r.linear_momentum, r.angular_momentum);
        let cross = [c[1] * p[2] - c[2] * p[1], c[2] * p[0] - c[0] * p[2], c[0] * p[1] - c[1] * p[0]];
        [l[0] - cross[0], l[1] - cross[1], l[2] - cross[2]]
    };
    let world = relative_drift(&rows, |r| r.angular_momentum);
    let bus = relative_drift(&rows, about_bus) * norm(about_bus(&rows[0])) / l0;
    let full = storage_drift_bound(steps, substeps, &scales).angular / l0;
    let walk = storage_drift_bound(steps, substeps, &MotionScales { distance: 0.0, ..scales }).angular / l0;
    println!("200 s: drift about the origin {world:.3e} (bound {full:.3e}), about the bus {bus:.3e} (walk {walk:.3e})");
    assert!(world < full, "drift about the origin {world:e} (bound {full:e})");
    assert!(bus < walk, "drift about the bus {bus:e} (random-walk bound {walk:e})");
    assert!(
        world > walk,
        "the position's drift ({world:e}) is no longer above the walk ({walk:e}): update the scene's docs"
    );
}
