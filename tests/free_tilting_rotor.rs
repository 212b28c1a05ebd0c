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
//! angular momentum drifts at first order in `dt` (3.2e-3, 8.5e-3, 1.9e-2
//! of its size over 4 s at 1, 2.5, 5 ms; session 10: 6.1e-3 at 1 ms). At
//! 10 ms the run was still unstable until session 15 found the axis's
//! turn exchanged twice (theory page, H11); now it is bounded for 20 s.
//! Undamped, with one mode per blade, it is bounded for 20 s at 2.5 and
//! 5 ms since session 17 (H11'''': the blades' spin momentum turned with
//! the hub's), and at 6 to 10 ms, with one or three modes, since session
//! 18 (H13': the trials' rate along the balance's axis).

mod cli_support;

use cli_support::{flexhub, scratch};

const SCENE: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/tests/scenes/free_tilting_rotor.toml");

/// `(largest |L - L_0| / |L_0|, largest energy / first energy, exit code)` of a run.
fn run(dt: &str, t_end: &str) -> (f64, f64, i32) {
    run_scene(SCENE, dt, t_end)
}

/// [`run`] on the scene at `scene`.
fn run_scene(scene: &str, dt: &str, t_end: &str) -> (f64, f64, i32) {
    let (code, out, _) = flexhub(&["simulate", scene, "--t-end", t_end, "--dt", dt]);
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
    // (measured x1.0004 at 1 ms before session 15; now it never rises at 1
    // or 5 ms). Unstable runs grew past x2 within 4 s.
    assert!(growth_fine < 1.01 && growth_coarse < 1.01, "energy grows: {growth_fine}, {growth_coarse}");
    // The drift is first order in dt (measured 3.2e-3 and 1.9e-2: order
    // 1.09): at least 5^0.75 and at most 5^1.25 between the two steps.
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

/// The axis's turn was exchanged twice in the composite's step (theory
/// page, H11, "The 10 ms failure: the axis's turn counted twice"): before
/// the fix the scene's run at 10 ms blew up (energy x3.2, the tip past its
/// length at 4.1 s), and undamped with one mode per blade at 2.5 ms its
/// energy grew x4.4 in 20 s. The bound is the 5 ms run's: the scheme adds
/// no energy (the modes are damped, the exchange exact), and what rapier's
/// step does to the rigid bodies, measured on the rigid twin (the beams'
/// rigid mass only), loses energy at 10 ms (-6.9 % in 20 s).
#[test]
fn the_10_ms_run_stays_bounded_for_20_s() {
    let (drift, growth, code) = run("0.01", "20");
    println!("dt = 10 ms, 20 s: |dL|/|L| {drift:.3e}, energy x{growth:.5}");
    assert_eq!(code, 0, "the 10 ms run fails");
    assert!(growth < 1.01, "energy x{growth}");
}

/// The scene with one undamped mode per blade.
fn undamped(t: &str) -> String {
    let one = undamped_three(t).replace("modes = 3", "modes = 1");
    assert_eq!(one.matches("modes = 1").count(), 2, "the scene's two beams");
    one
}

/// The scene with its three modes per blade undamped.
fn undamped_three(t: &str) -> String {
    let three = t.replace("damping = 0.01", "damping = 0.0");
    assert_eq!(three.matches("damping = 0.0\n").count(), 2, "the scene's two beams");
    three
}

/// Undamped, one mode per blade, at 2.5 ms: bounded for 20 s (before the
/// fix, energy x4.4 and the tips at 0.88 m).
#[test]
fn undamped_with_one_mode_the_2_5_ms_run_stays_bounded_for_20_s() {
    let (drift, growth, code) = run_variant("undamped", undamped, "0.0025", "20");
    println!("undamped, 1 mode, dt = 2.5 ms, 20 s: |dL|/|L| {drift:.3e}, energy x{growth:.5}");
    assert_eq!(code, 0);
    assert!(growth < 1.01, "energy x{growth}");
}

/// Undamped, one mode per blade, at 5 ms: bounded for 20 s. The angular
/// impulse turned the last step's spin momentum of the blades while
/// rapier's step turns the hub's new one, a torque `Omega x a (g_k -
/// g_k-1) / h` on the composite that fed the collective lead-lag mode
/// (theory page, H11''''): the run grew and was refused at 15.7 s (the
/// in-plane tips from 2 mm to 1.5 m). Now it is held along the turned
/// axis with this step's spin momentum (measured: largest energy / first
/// 1.00014 at 1.3 s, falling to 0.974 at 20 s as the damped scene's at
/// 5 ms does, 0.975; the in-plane tips stay below 3.5 mm). The bound is
/// the dense-hub test's: the scheme adds no energy, and `1e-3` is ten
/// times the first-order excursion that rapier's step makes.
#[test]
fn undamped_with_one_mode_the_5_ms_run_stays_bounded_for_20_s() {
    let (drift, growth, code) = run_variant("undamped-5ms", undamped, "0.005", "20");
    println!("undamped, 1 mode, dt = 5 ms, 20 s: |dL|/|L| {drift:.3e}, energy x{growth:.5}");
    assert_eq!(code, 0, "the undamped 5 ms run fails");
    assert!(growth < 1.001, "energy x{growth}");
}

/// Undamped, one mode per blade, at 6, 7.5 and 10 ms, and with three
/// modes per blade at 5 and 10 ms: bounded for 20 s since H13' (theory
/// page): the trials took the host's spin of the normal angular
/// impulse's moment about the step's starting axis, which the balance
/// along the midpoint axis counts as normal momentum, and the collective
/// lead-lag grew (one mode: refused at 16.6 / 11.4 / 8.25 s on H13, x1.47
/// at 20 s / refused at 14.3 s / x1.89 at 20 s on H11''''; three modes:
/// refused at 14.25 / 9.9 s on H13, 1.0008 / refused at 18.9 s on
/// H11''''). Measured now: largest energy / first 1.00033, 1.00064,
/// 1.00122 and 1.00078, 1.00115. The bound is the undamped 5 ms test's
/// reasoning with the largest step's excursion: the scheme adds no
/// energy, and what rapier's step makes of the tumbling bodies' energy
/// grows with `dt` (1.4e-4 at 5 ms, 1.2e-3 at 10 ms); `1e-2` is eight
/// times the largest, and the growing runs passed x1.4.
#[test]
fn undamped_runs_at_6_to_10_ms_stay_bounded_for_20_s() {
    let cases = [
        ("undamped-6ms", "0.006", false),
        ("undamped-7.5ms", "0.0075", false),
        ("undamped-10ms", "0.01", false),
        ("undamped3-5ms", "0.005", true),
        ("undamped3-10ms", "0.01", true),
    ];
    for (name, dt, three) in cases {
        let edit = if three { undamped_three } else { undamped };
        let (drift, growth, code) = run_variant(name, edit, dt, "20");
        let modes = if three { "three modes" } else { "one mode" };
        println!("undamped, {modes}, dt = {dt}, 20 s: |dL|/|L| {drift:.3e}, energy x{growth:.5}");
        assert_eq!(code, 0, "the undamped run with {modes} at {dt} fails");
        assert!(growth < 1.01, "{modes} at {dt}: energy x{growth}");
    }
}

/// Runs the scene edited by `edit` (written to a scratch file named
/// `name`; the edit checks that it applied) for `t_end` at `dt`: as
/// [`run_scene`].
fn run_variant(name: &str, edit: impl Fn(&str) -> String, dt: &str, t_end: &str) -> (f64, f64, i32) {
    let dir = scratch("free-tilting", name);
    let path = dir.join(format!("{name}.toml"));
    let text = edit(&std::fs::read_to_string(SCENE).unwrap());
    std::fs::write(&path, text).unwrap();
    let out = run_scene(path.to_str().unwrap(), dt, t_end);
    std::fs::remove_dir_all(&dir).ok();
    out
}

/// The dense hub (density x10), undamped, one mode per blade, at 10 ms:
/// bounded for 20 s. The exchange's angular impulse is normal to the
/// step's midpoint axis, so it has a moment about the composite's axis at
/// the step's start; H11'' gave that moment to the nacelle's turn about
/// the axis (the Schur complement assumes none) and the run's energy grew
/// x1.69 in 20 s. It goes to the hub's spin now (theory page, H11''').
/// The bound is the scheme's: it adds no energy (the exchange is exact),
/// and rapier's step on the rigid bodies loses energy at 10 ms (the rigid
/// twin: -6.9 % in 20 s); the 5 ms run's largest energy is its first
/// (1.00000) and the 10 ms run's before H11'' 1.00009. `1e-3` allows ten
/// times that excursion (a first-order one doubles from 5 to 10 ms).
#[test]
fn a_dense_undamped_hub_at_10_ms_stays_bounded_for_20_s() {
    let dense = |t: &str| {
        let dense = undamped(t).replace("density = 3000.0", "density = 30000.0");
        assert_eq!(dense.matches("density = 30000.0").count(), 1, "the hub");
        dense
    };
    let (drift, growth, code) = run_variant("dense", dense, "0.01", "20");
    println!("dense hub, undamped, 1 mode, dt = 10 ms, 20 s: |dL|/|L| {drift:.3e}, energy x{growth:.5}");
    assert_eq!(code, 0);
    assert!(growth < 1.001, "energy x{growth}");
}
