//! Invariants (H14, flexhub-rapier's theory page "The whole connected
//! chain"): a beam on the last link of a chain longer than one dynamic body
//! between the host and the ground or free space runs bounded and
//! converges in `dt`, its composite the whole connected chain: a triple
//! pendulum (grounded), U6's MJCF arm falling with a free base, and a free
//! three-body arm spinning, which conserves its linear momentum to rapier's
//! storage of the bodies' velocities. Before H14 each was refused within
//! 0.2 to 3.3 s at 5 ms. (The two-body chains: `simulate_joints.rs`.)

mod chain_support;

use chain_support::{converges, rows_of, CHAIN_DTS, CHAIN_REFERENCE_DT};
use flexhub_scene::Simulation;

/// For the chain `scene` (bodies: ground, then `links` links, the host
/// last) with a beam of `length`, [`chain_support::converges`] against its
/// run at [`CHAIN_REFERENCE_DT`]. Returns the runs and the reference run.
fn chain_converges(
    scene: &str,
    length: f64,
    links: usize,
) -> (Vec<Vec<flexhub_scene::Row>>, Vec<flexhub_scene::Row>) {
    let reference = rows_of(scene, CHAIN_REFERENCE_DT);
    (converges("midpoint", scene, &reference, length, links), reference)
}

/// For the runs of a hooked chain at [`CHAIN_DTS`] and the same chain
/// without its beam (`rigid`): at each step the energy lost over the run is
/// at most the rigid chain's (rapier's first-order joint error). Returns the losses.
fn losses_within_rapiers(runs: &[Vec<flexhub_scene::Row>], rigid: &str) -> Vec<f64> {
    let mut losses = Vec::new();
    for (&dt, rows) in CHAIN_DTS.iter().zip(runs) {
        let hooked = rows[0].energy - rows[rows.len() - 1].energy;
        let rigid = {
            let rigid = rows_of(rigid, dt);
            rigid[0].energy - rigid[rigid.len() - 1].energy
        };
        println!("dt = {dt}: energy lost over 4 s {hooked:.4} J, the rigid pendulum's {rigid:.4} J");
        assert!(hooked.abs() <= rigid, "dt = {dt}: {hooked} J lost against rapier's own {rigid} J");
        losses.push(hooked);
    }
    losses
}

#[test]
fn a_beam_on_the_last_link_of_a_triple_pendulum_converges_and_keeps_its_energy_to_rapiers_joint_error() {
    // H14: the host's neighbour is jointed to another dynamic link, so
    // before H14 the set was no composite and the exchange explicit. Now
    // the composite is the whole chain, its mobility the locked inverse of
    // the three links' mass matrix: bounded and first order at 5 to 0.5 ms
    // (on main fec1670 refused at 0.22 s at 5 ms, E +13 kJ). The energy lost
    // stays within the rigid triple pendulum's; unlike the double
    // pendulum's it tends to a nonzero curve (the reported energy's missing
    // `V_O . P` term and the modal damping: -0.67 J at 4 s at 0.5 ms), so
    // what must fall to first order is its gap to the reference run's
    let (runs, reference) = chain_converges(include_str!("scenes/pendulum3_chain_beam.toml"), 1.0, 3);
    losses_within_rapiers(&runs, include_str!("scenes/pendulum3_chain.toml"));
    let gaps: Vec<f64> = runs
        .iter()
        .map(|rows| {
            let (e0, f0) = (rows[0].energy, reference[0].energy);
            rows.iter()
                .zip(&reference)
                .map(|(r, f)| ((r.energy - e0) - (f.energy - f0)).abs())
                .fold(0.0, f64::max)
        })
        .collect();
    println!("energy's gap to the reference run {gaps:?} J");
    for k in 0..CHAIN_DTS.len() - 1 {
        let r = CHAIN_DTS[k] / CHAIN_DTS[k + 1];
        let fall = gaps[k] / gaps[k + 1];
        assert!(fall >= 0.8 * r, "the energy's gap falls {fall:.2}x over a step {r}x shorter ({gaps:?})");
    }
}

/// The scenes' folder (for the MJCF file the free arm reads).
fn scenes() -> std::path::PathBuf {
    std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("tests/scenes")
}

/// `scene` without its `[[beam]]` tables (they come last).
fn without_beams(scene: &str) -> String {
    scene[..scene.find("[[beam]]").expect("a beam")].to_string()
}

/// The rows of `scene` (in the scenes' folder) at `dt`, to its end.
fn scene_rows(scene: &str, dt: f64) -> Vec<flexhub_scene::Row> {
    let mut sim = Simulation::from_toml_str(scene, &scenes()).expect("loads");
    sim.set_dt(dt).expect("dt");
    let mut rows = Vec::new();
    sim.run(sim.t_end, |r| {
        rows.push(r.clone());
        Ok(())
    })
    .unwrap_or_else(|e| panic!("dt = {dt}: {e}"));
    rows
}

#[test]
fn u6s_free_falling_mjcf_arm_with_a_beam_on_its_forearm_stays_undeformed_and_keeps_rapiers_energy() {
    // U6 (H1): the MJCF arm, free base -> upper arm -> forearm host, at rest
    // and falling, left the model at its 5 ms (E 465 -> 77974 J, refused):
    // the host's neighbour is jointed to the free base, no composite before
    // H14. In uniform gravity nothing deforms: the tip deflection is the
    // step's error alone, and it falls to first order (by at least 0.8 r
    // over a step r times shorter; measured 1.49e-3, 9.5e-4, 4.7e-4,
    // 2.4e-4 m at 5, 2.5, 1.25, 0.625 ms: the first halving 1.57x, so the
    // order is checked below 5 ms). The energy's change is rapier's free
    // fall's (its f32 positions and velocities, not monotone in dt): the
    // arm without the beam changes by the same share of its mass. Their
    // difference over the first 0.5 s (the beam's start-up, before the
    // rounding builds up) falls to first order (0.234, 0.106, 0.051,
    // 0.025 J); over the run it stays within the random walk of the two
    // runs' f32 storage of the bodies' heights and velocities,
    // `4 sqrt(N) u (M + M') (g z + v^2)` (`N` steps, `u = eps32 / 2`, the
    // largest height `z` above the start and speed `v`, 4 sigma; 0.70 J at
    // 5 ms against 0.23 measured).
    let scene = include_str!("scenes/mj_free_arm.toml");
    let rigid = without_beams(scene);
    // (the forearm's beam: 1.2 m of 2 kg/m; the rigid arm 45 kg)
    let (beam, arm) = (2.4, 45.0);
    let dts = [0.005, 0.0025, 0.00125, 0.000625];
    let (mut tips, mut early) = (Vec::new(), Vec::new());
    for &dt in &dts {
        let hooked = scene_rows(scene, dt);
        let alone = scene_rows(&rigid, dt);
        assert_eq!(hooked.len(), alone.len());
        let share = (arm + beam) / arm;
        let gap = |r: &flexhub_scene::Row, a: &flexhub_scene::Row| {
            ((r.energy - hooked[0].energy) - share * (a.energy - alone[0].energy)).abs()
        };
        let worst = hooked.iter().zip(&alone).map(|(r, a)| gap(r, a)).fold(0.0, f64::max);
        let start =
            hooked.iter().zip(&alone).filter(|(r, _)| r.t <= 0.5).map(|(r, a)| gap(r, a)).fold(0.0, f64::max);
        let tip =
            hooked.iter().flat_map(|r| r.tips.iter().map(|t| t[1].abs().max(t[2].abs()))).fold(0.0, f64::max);
        let (mut height, mut speed) = (0.0_f64, 0.0_f64);
        for r in hooked.iter().chain(&alone) {
            for (b, b0) in r.bodies.iter().zip(&hooked[0].bodies) {
                height = height.max((b[2] - b0[2]).abs());
                speed = speed.max((b[7] * b[7] + b[8] * b[8] + b[9] * b[9]).sqrt());
            }
        }
        let steps = (hooked[hooked.len() - 1].t / dt).round();
        let u = f64::from(f32::EPSILON) / 2.0;
        let walk = 4.0 * steps.sqrt() * u * (2.0 * arm + beam) * (9.81 * height + speed * speed);
        println!("dt = {dt}: tip {tip:.3e} m, energy off the rigid arm's share {start:.3e} J to 0.5 s, {worst:.3e} J (walk {walk:.3e})");
        assert!(tip < 0.1 * 1.2, "dt = {dt}: the tip leaves the small deflections ({tip} m)");
        assert!(
            worst <= walk,
            "dt = {dt}: the energy moves {worst} J off rapier's free fall (walk {walk} J)"
        );
        tips.push(tip);
        early.push(start);
    }
    for k in 0..dts.len() - 1 {
        let r = dts[k] / dts[k + 1];
        let fall = early[k] / early[k + 1];
        assert!(
            fall >= 0.8 * r,
            "the start-up's energy falls {fall:.2}x over a step {r}x shorter ({early:?})"
        );
        if k > 0 {
            let fall = tips[k] / tips[k + 1];
            assert!(fall >= 0.8 * r, "the tip falls {fall:.2}x over a step {r}x shorter ({tips:?})");
        }
    }
}

/// `|x - y|` of two vectors.
fn distance(x: [f64; 3], y: [f64; 3]) -> f64 {
    ((x[0] - y[0]).powi(2) + (x[1] - y[1]).powi(2) + (x[2] - y[2]).powi(2)).sqrt()
}

#[test]
fn a_free_spinning_three_body_arm_with_a_beam_conserves_its_momentum() {
    // H14: a free base, an upper arm and a forearm host, each joint turning,
    // no gravity: nothing external acts. The members' impulses sum to the
    // exchange and rapier's joints pass equal and opposite impulses, so the
    // linear momentum moves by rapier's f32 storage of each body's velocity
    // alone, bounded per body by `storage_drift_bound` with its largest
    // scales over the run (summed over the three). The angular momentum
    // about the origin and the energy move by rapier's joint error (the
    // anchors' drift, first order, as on the arm without the beam): their
    // largest changes fall by at least 0.8 r over a step r times shorter
    // (measured 1.67e-2, 8.2e-3, 4.3e-3 kg m^2/s of 35.9 and 2.8e-2,
    // 1.4e-2, 7.4e-3 J of 27.3 at 5, 2.5, 1.25 ms).
    use flexhub_rapier::flex_body::{storage_drift_bound, MotionScales};
    let scene = include_str!("scenes/free_arm3_spin.toml");
    let dts = [0.005, 0.0025, 0.00125];
    let (mut angular, mut energy) = (Vec::new(), Vec::new());
    for &dt in &dts {
        let mut sim = Simulation::from_toml_str(scene, &scenes()).expect("loads");
        sim.set_dt(dt).expect("dt");
        let handles: Vec<_> = sim.body_names.iter().map(|(_, h)| *h).collect();
        let mut scales: Vec<_> = handles.iter().map(|&h| MotionScales::of(&sim.world.bodies[h])).collect();
        let steps = (sim.t_end / dt).round() as u64;
        let first = sim.row();
        let (mut p, mut l, mut e, mut tip) = (0.0_f64, 0.0_f64, 0.0_f64, 0.0_f64);
        for _ in 0..steps {
            sim.step().unwrap_or_else(|e| panic!("dt = {dt}: {e}"));
            for (s, &h) in scales.iter_mut().zip(&handles) {
                *s = s.max(MotionScales::of(&sim.world.bodies[h]));
            }
            let r = sim.row();
            p = p.max(distance(r.linear_momentum, first.linear_momentum));
            l = l.max(distance(r.angular_momentum, first.angular_momentum));
            e = e.max((r.energy - first.energy).abs());
            tip = tip.max(r.tips[0][1].abs()).max(r.tips[0][2].abs());
        }
        let substeps = sim.world.integration_parameters.num_solver_iterations;
        let bound: f64 = scales.iter().map(|s| storage_drift_bound(steps, substeps, s).linear).sum();
        println!("dt = {dt}: |dP| {p:.3e} (bound {bound:.3e}) kg m/s, |dL| {l:.3e} kg m^2/s, |dE| {e:.3e} J, tip {tip:.2e} m");
        assert!(
            p <= bound,
            "dt = {dt}: the linear momentum moves {p} kg m/s, beyond rapier's storage ({bound})"
        );
        assert!(tip < 0.1 * 1.2, "dt = {dt}: the tip leaves the small deflections ({tip} m)");
        angular.push(l);
        energy.push(e);
    }
    for k in 0..dts.len() - 1 {
        let r = dts[k] / dts[k + 1];
        for (name, x) in [("angular momentum", &angular), ("energy", &energy)] {
            let fall = x[k] / x[k + 1];
            assert!(fall >= 0.8 * r, "the {name}'s change falls {fall:.2}x over a step {r}x shorter ({x:?})");
        }
    }
}
