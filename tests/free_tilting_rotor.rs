//! What a jointed spin-axis host does when its shaft tilts freely
//! (issue 14, item 1; `tests/scenes/free_tilting_rotor.toml`: the rotor of
//! `models/scenes/tilting_rotor.toml` on a free-floating, tumbling nacelle,
//! no gravity, nothing external acting). The total angular momentum
//! about the world origin and the energy, as `flexhub simulate` prints
//! them, should stay constant.
//!
//! Session 10 (the beams' normal angular momentum not exchanged, their
//! linear momentum exchanged one step late): bounded at 1 ms, unstable at
//! 5 ms (energy x137, then `LargeDeflection` at 3.3 s). The cause, measured
//! by switching parts off: the loop of that late linear exchange with the
//! origin's extrapolated velocity change (H8). Now (H11) the host and the
//! nacelle it is jointed to form one composite body, and the beams'
//! linear and normal angular momenta are exchanged implicitly with it:
//! bounded at 1 and 5 ms (5 ms for 20 s), the energy not growing; the
//! angular momentum drifts at first order in `dt` (3.9e-3, 9.0e-3, 1.9e-2
//! of its size over 4 s at 1, 2.5, 5 ms; session 10: 6.1e-3 at 1 ms). At
//! 10 ms the run is still unstable (theory page, H11).

mod cli_support;

use cli_support::flexhub;

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/scenes/free_tilting_rotor.toml");

/// `(largest |L - L_0| / |L_0|, largest energy / first energy, exit code)` of a run.
fn run(dt: &str, t_end: &str) -> (f64, f64, i32) {
    let (code, out, _) = flexhub(&["simulate", SCENE, "--t-end", t_end, "--dt", dt]);
    let mut lines = out.lines();
    let header: Vec<&str> = lines.next().expect("a header").split(',').collect();
    let col = |name: &str| header.iter().position(|h| *h == name).expect(name);
    let (lx, ly, lz, e) =
        (col("angular_momentum_x"), col("angular_momentum_y"), col("angular_momentum_z"), col("energy"));
    let rows: Vec<Vec<f64>> =
        lines.map(|l| l.split(',').map(|c| c.parse().unwrap_or(f64::NAN)).collect()).collect();
    let l = |r: &Vec<f64>| [r[lx], r[ly], r[lz]];
    let l0 = l(&rows[0]);
    let norm = |x: [f64; 3]| x.iter().map(|v| v * v).sum::<f64>().sqrt();
    let drift =
        rows.iter().map(|r| norm([l(r)[0] - l0[0], l(r)[1] - l0[1], l(r)[2] - l0[2]])).fold(0.0, f64::max)
            / norm(l0);
    let growth = rows.iter().map(|r| r[e]).fold(f64::MIN, f64::max) / rows[0][e];
    (drift, growth, code)
}

#[test]
fn a_freely_tilting_jointed_rotor_is_bounded_at_1_and_5_ms_its_momentum_drift_first_order() {
    let (fine, growth_fine, code) = run("0.001", "4");
    println!("dt = 1 ms: |dL|/|L| {fine:.3e}, energy x{growth_fine:.5}");
    assert_eq!(code, 0);
    let (coarse, growth_coarse, code) = run("0.005", "4");
    println!("dt = 5 ms: |dL|/|L| {coarse:.3e}, energy x{growth_coarse:.5}");
    assert_eq!(code, 0, "the 5 ms run fails");
    // Energy: the scheme adds none (damped modes, symmetric exchange); what
    // rapier's own step adds to the jointed tumbling bodies is first order
    // (measured x1.0004 at 1 ms). Unstable runs grew past x2 within 4 s.
    assert!(growth_fine < 1.01 && growth_coarse < 1.01, "energy grows: {growth_fine}, {growth_coarse}");
    // The drift is first order in dt (measured 3.9e-3 and 1.9e-2: order
    // 0.98): at least 5^0.75 and at most 5^1.25 between the two steps.
    let ratio = coarse / fine;
    assert!((5f64.powf(0.75)..=5f64.powf(1.25)).contains(&ratio), "drift ratio {ratio} over dt x5");
}

#[test]
fn the_5_ms_run_stays_bounded_for_20_s() {
    let (drift, growth, code) = run("0.005", "20");
    println!("dt = 5 ms, 20 s: |dL|/|L| {drift:.3e}, energy x{growth:.5}");
    assert_eq!(code, 0);
    assert!(growth < 1.01, "energy x{growth}");
}
