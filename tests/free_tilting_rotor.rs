//! What a jointed spin-axis host does when its shaft tilts freely
//! (issue 14, item 1; `tests/scenes/free_tilting_rotor.toml`: the rotor of
//! `models/scenes/tilting_rotor.toml` on a free-floating, tumbling nacelle,
//! no gravity, nothing external acting). The total angular momentum
//! about the world origin and the energy, as `flexhub simulate` prints
//! them, should stay constant.
//!
//! Measured (session 10, after the tilt rates reached the modes): at
//! dt = 1 ms the angular momentum drifts 0.6 % of its size over 4 s
//! (0.9 % over 20 s) and the energy by +0.3 %; at 5 ms (the scene's step in
//! `tilting_rotor.toml`) the run is unstable: the energy grows from 3.5e3 J
//! past 1e5 J and the step ends in `LargeDeflection` at 3.3 s. Before the
//! tilt terms (the spin-axis step of session 9) it was bounded for 4 s at
//! 5 ms but blew up the same way by 6.2 s. The cause named on the theory
//! page: the beams' angular momentum normal to the shaft is not exchanged
//! with the host (its explicit exchange was unstable). This test asserts
//! today's behaviour, both ways, so that it fails, and is turned round,
//! when the exchange is made stable.

mod cli_support;

use cli_support::flexhub;

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/scenes/free_tilting_rotor.toml");

/// `(largest |L - L_0| / |L_0|, largest energy / first energy, exit code)` of a run.
fn run(dt: &str) -> (f64, f64, i32) {
    let (code, out, _) = flexhub(&["simulate", SCENE, "--t-end", "4", "--dt", dt]);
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
fn a_freely_tilting_jointed_rotor_is_bounded_at_1_ms_and_unstable_at_5_ms() {
    let (drift, growth, code) = run("0.001");
    println!("dt = 1 ms: |dL|/|L| {drift:.2e}, energy x{growth:.4}");
    assert_eq!(code, 0);
    assert!(drift < 2e-2 && growth < 1.01, "bounded at 1 ms: {drift:e}, {growth}");
    let (drift, growth, code) = run("0.005");
    println!("dt = 5 ms: |dL|/|L| {drift:.2e}, energy x{growth:.1}, exit {code}");
    assert!(code != 0 || growth > 2.0, "the instability at 5 ms is gone: turn this test round");
}
