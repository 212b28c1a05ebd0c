//! Invariant: `flexhub simulate` fails loudly and intelligibly, never
//! silently or for ever (issue 14, a new user's findings U1 #4, #12, #13, #14):
//! - a small step converges: the hub rate's Newton test is relative to
//!   the trials' own round-off, which grows as `1/dt` (flex_body theory,
//!   "Round-off of a trial"), so `dt = 1e-5` and `1e-6` run on the Y-up rotor
//!   and `1e-6` on the robot arm (they failed with `NoConvergence` at a
//!   correction of `1e-12` rad/s);
//! - a step error names the scene's beam and body, not the plugin's handles;
//! - the robot arm is bounded at `dt = 0.01` (its forearm on an upper arm
//!   pinned to the ground is a grounded composite, flex_body theory, H11'):
//!   its energy over 20 s converges at second order in `dt` from 0.01 down,
//!   so nothing grows at 0.01; with two undamped modes the arm and a
//!   200 kg parent pinned to the ground are bounded too (every member of
//!   the composite is given its share of the exchange, H11'');
//! - a run of more than the spin-up's step budget (`SPINUP_MAX_STEPS`, 1e8)
//!   is refused before the first row (it ran until killed);
//! - an MJCF file with a negative, zero or non-finite size, mass, density or
//!   inertia is refused with its file, line, element and attribute.

mod cli_support;

use std::process::{Command, Output, Stdio};
use std::time::{Duration, Instant};

const SCENES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/scenes");

/// `flexhub simulate` with `args`, killed (and the test failed) after
/// `limit`: a run that never ends must fail the test, not hang it.
fn simulate(args: &[&str], limit: Duration) -> Output {
    let mut child = Command::new(env!("CARGO_BIN_EXE_flexhub"))
        .arg("simulate")
        .args(args)
        .stdout(Stdio::piped())
        .stderr(Stdio::piped())
        .spawn()
        .expect("runs");
    let start = Instant::now();
    // (the CSV of a long run would fill the pipe: read it on a thread)
    let mut stdout = child.stdout.take().expect("piped");
    let reader = std::thread::spawn(move || {
        let mut text = Vec::new();
        std::io::Read::read_to_end(&mut stdout, &mut text).expect("reads stdout");
        text
    });
    loop {
        if child.try_wait().expect("waits").is_some() {
            break;
        }
        if start.elapsed() > limit {
            child.kill().expect("kills the run");
            child.wait().expect("waits");
            panic!("simulate {args:?} still running after {limit:?}");
        }
        std::thread::sleep(Duration::from_millis(20));
    }
    let mut out = child.wait_with_output().expect("output");
    out.stdout = reader.join().expect("reader");
    out
}

fn scene(name: &str) -> String {
    format!("{SCENES}/{name}")
}

fn stderr(out: &Output) -> String {
    String::from_utf8_lossy(&out.stderr).into_owned()
}

/// The last CSV row's fields, all finite.
fn last_row_finite(out: &Output) {
    let text = String::from_utf8_lossy(&out.stdout);
    let last = text.lines().last().expect("rows");
    let fields: Vec<&str> = last.split(',').collect();
    let numbers = &fields[..fields.len() - 1];
    assert!(numbers.iter().all(|x| x.parse::<f64>().is_ok_and(f64::is_finite)), "{last}");
}

#[test]
fn small_steps_converge_on_the_rotor_and_the_arm() {
    for (file, dt, t_end) in [
        ("rotor_y_up.toml", "1e-5", "0.02"),
        ("rotor_y_up.toml", "1e-6", "0.011"),
        ("robot_arm.toml", "1e-6", "0.015"),
    ] {
        let out = simulate(&[&scene(file), "--dt", dt, "--t-end", t_end], Duration::from_secs(120));
        assert!(out.status.success(), "{file} at dt = {dt}: {}", stderr(&out));
        last_row_finite(&out);
    }
}

#[test]
fn a_step_error_names_the_scenes_beam() {
    // The arm's forearm beam 1000 times softer (EI 2 N m^2): its static
    // droop, 6 mm at the shipped EI and linear in 1 / EI, would be 6 m
    // against its 1.5 m length, so the tip deflection passes the length
    // (at 0.41 s) and the step is refused, naming the beam.
    let text = std::fs::read_to_string(scene("robot_arm.toml")).expect("reads");
    let soft = text.replacen("ei = 2000.0", "ei = 2.0", 1).replacen(
        "\"robot_arm.xml\"",
        &format!("\"{SCENES}/robot_arm.xml\""),
        1,
    );
    assert!(soft.contains("ei = 2.0") && soft.contains(SCENES), "{soft}");
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("robust_soft_forearm.toml");
    std::fs::write(&path, soft).expect("writes");
    let out = simulate(&[path.to_str().expect("utf-8")], Duration::from_secs(120));
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("beam `flex_forearm`: tip deflection / length"), "{err}");
    assert!(!err.contains("Handle"), "{err}");
}

#[test]
fn a_step_error_names_the_scenes_host() {
    // The Y-up rotor on a hub of almost no mass. Its rate ran away under
    // rapier's motor after the coupled step (an explicit gain per step far
    // past 2); folded into the coupled step (flexhub-rapier's theory page,
    // "Joint motors", M4-M7) the motor spins it up to its 6 rad/s: the
    // energy at 5 s is the rigid rotor's 1/2 J 6^2 (J = 993 kg m^2) within
    // 1 % (measured 17823 J of 17874 J). A step too long for its beams is
    // refused, naming the host.
    let text = std::fs::read_to_string(scene("rotor_y_up.toml")).expect("reads");
    let light = text.replacen("density = 2000.0", "density = 0.001", 1);
    assert_ne!(light, text);
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("robust_light_hub.toml");
    std::fs::write(&path, light).expect("writes");
    let out = simulate(&[path.to_str().expect("utf-8")], Duration::from_secs(120));
    assert!(out.status.success(), "{}", stderr(&out));
    let spun = 0.5 * 993.0 * 36.0;
    let energy = last_value(&out, "energy");
    assert!((energy - spun).abs() <= 0.01 * spun, "energy {energy} J at 5 s, the spun-up rotor's {spun} J");
    let out = simulate(&[path.to_str().expect("utf-8"), "--dt", "0.05"], Duration::from_secs(120));
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("host `hub`"), "{err}");
    assert!(!err.contains("Handle"), "{err}");
}

#[test]
fn a_run_over_the_step_budget_is_refused_before_the_first_row() {
    for (args, option) in [
        (vec!["satellite_free.toml", "--dt", "1e-11", "--t-end", "0.2"], "`--dt`"),
        (vec!["rotor_y_up.toml", "--t-end", "1e9"], "`--t-end`"),
        (vec!["satellite_free.toml", "--dt", "1e-9"], "`--t-end`"),
    ] {
        let mut args: Vec<String> = args.into_iter().map(str::to_string).collect();
        args[0] = scene(&args[0]);
        let args: Vec<&str> = args.iter().map(String::as_str).collect();
        let out = simulate(&args, Duration::from_secs(60));
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{args:?}: {err}");
        assert!(err.contains(option) && err.contains("more than SPINUP_MAX_STEPS = 1e8 steps"), "{err}");
        let lines = String::from_utf8_lossy(&out.stdout).lines().count();
        assert!(lines <= 1, "{args:?}: {lines} lines (rows before the refusal)");
    }
}

/// `robot_arm.toml` with `modes` modes per plane and modal damping
/// `damping`, written as `name`; its path.
fn arm_variant(modes: &str, damping: &str, name: &str) -> String {
    let text = std::fs::read_to_string(scene("robot_arm.toml")).expect("reads");
    let t = text.replacen("modes = 3", &format!("modes = {modes}"), 1);
    let t = t.replacen("damping = 0.02", &format!("damping = {damping}"), 1);
    let t = t.replacen("\"robot_arm.xml\"", &format!("\"{SCENES}/robot_arm.xml\""), 1);
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("robust_{name}.toml"));
    std::fs::write(&path, t).expect("writes");
    path.to_str().expect("utf-8").to_string()
}

#[test]
fn the_arm_is_bounded_at_dt_0_01_and_converges_at_second_order() {
    // Issue 14: at dt = 0.01 the arm's forearm beam's second in-plane mode
    // (about 310 rad/s, omega dt = 3.1) grew until the tip passed its
    // length at 3.9 s. As a grounded composite (H11', H11'') it runs
    // bounded for 20 s at every dt from the step rule's 0.04 down, and its
    // energy (which the shoulder's motor raises, 153 J -> 181 J) converges
    // at the coupled step's second order: at every whole second the
    // differences E(h) - E(h/2) and E(h/2) - E(h/4) from h = 0.02 and 0.01
    // are in the ratio 2^p with p within 1/4 of 2 (measured 1.85 to 2.14).
    // A growth at one dt that the smaller steps do not have would grow its
    // difference in time and break the ratio; the error at 0.01 is ~0.92 J
    // from 1 s to 20 s. (From h = 0.04, p is 2.09 to 2.27: its excess over 2
    // about twice the one from 0.02 at the same time, a third-order term,
    // whose share halves with h.)
    let steps = ["0.04", "0.02", "0.01", "0.005", "0.0025"];
    let runs: Vec<Output> = steps
        .iter()
        .map(|dt| {
            let out =
                simulate(&[&scene("robot_arm.toml"), "--dt", dt, "--t-end", "20"], Duration::from_secs(120));
            assert!(out.status.success(), "dt = {dt}: {}", stderr(&out));
            last_row_finite(&out);
            out
        })
        .collect();
    for t in (1..=20).map(f64::from) {
        let e: Vec<f64> = runs.iter().map(|out| value_at(out, "energy", t)).collect();
        for (i, w) in e.windows(3).enumerate().skip(1) {
            let order = ((w[0] - w[1]) / (w[1] - w[2])).log2();
            assert!(
                (order - 2.0).abs() <= 0.25,
                "t = {t} s, dt from {}: energies {w:?} J, observed order {order}",
                steps[i]
            );
        }
    }
    // (the in-plane tip at 20 s: -2.1e-4 m at 0.01, -2.8e-4 m at 0.00125;
    // the out-of-plane one is the 6 mm gravity droop)
    let tip = last_value(&runs[2], "flex_forearm.tip_inplane");
    assert!(tip.abs() < 1e-3, "tip_inplane {tip} m at 20 s");
}

#[test]
fn two_undamped_modes_are_bounded_on_the_arm_and_on_a_fixed_elbow() {
    // Issue 14: with two modes per plane and no modal damping the arm's
    // ~310 rad/s mode grew at dt = 0.01 (refused at 5.6 s) and 0.005
    // (5.1 s) while its beams' exchange was given to the forearm alone;
    // with every member of the grounded composite given its share (H11'')
    // it runs 20 s at both. Bounded: the energy's difference to the
    // dt = 0.0025 run (0.50 J at 0.01 and 0.21 J at 0.005 at 1 s, the
    // start-up, whose undamped ringing stays) is at no whole second up to
    // 20 s more than twice its value at 1 s. This resolves a growth of
    // ln 2 / 1900 steps = 3.6e-4 of the difference per step at 0.01; the
    // growth before was about 0.3 per second (156 J at 2 s, 279 J at 4 s).
    let one = arm_variant("1", "0.02", "arm_one_mode");
    let out = simulate(&[&one, "--dt", "0.01", "--t-end", "6"], Duration::from_secs(120));
    assert!(out.status.success(), "{}", stderr(&out));
    last_row_finite(&out);
    let two = arm_variant("2", "0.0", "arm_two_modes");
    let runs: Vec<Output> = ["0.01", "0.005", "0.0025"]
        .iter()
        .map(|dt| {
            let out = simulate(&[&two, "--dt", dt, "--t-end", "20"], Duration::from_secs(120));
            assert!(out.status.success(), "two undamped modes at dt = {dt}: {}", stderr(&out));
            last_row_finite(&out);
            out
        })
        .collect();
    for (run, dt) in runs[..2].iter().zip(["0.01", "0.005"]) {
        let gap = |t: f64| (value_at(run, "energy", t) - value_at(&runs[2], "energy", t)).abs();
        let start = gap(1.0);
        for t in (2..=20).map(f64::from) {
            assert!(gap(t) <= 2.0 * start, "dt = {dt}, t = {t} s: {} J against {start} J at 1 s", gap(t));
        }
    }
    // The same forearm, beam and motor jointed to a fixed body: bounded at
    // dt = 0.01 with two undamped modes.
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("robust_elbow_on_ground.toml");
    std::fs::write(&path, ELBOW_ON_GROUND).expect("writes");
    let out = simulate(&[path.to_str().expect("utf-8")], Duration::from_secs(120));
    assert!(out.status.success(), "{}", stderr(&out));
    last_row_finite(&out);
    // (settled: the released droop's ringing has decayed, nothing grew)
    let tip = last_value(&out, "flex_forearm.tip_inplane");
    assert!(tip.abs() < 1e-6, "tip_inplane {tip} m at 8 s");
}

#[test]
fn two_undamped_modes_settle_on_a_pinned_parent_as_on_a_free_one() {
    // The forearm, beam and elbow motor of `robot_arm.toml` (two undamped
    // in-plane modes, 49 and ~310 rad/s), gravity off, jointed to a 200 kg
    // body that is pinned to the ground 1 m away (a grounded composite,
    // H11') or floats free (a composite, H11), dt = 0.01. The motor's
    // damping settles both. The pinned one grew by a factor 5 per 0.25 s
    // until the step failed at 2.0 s while the beams' exchange was given to
    // the forearm alone; with every member given its share (H11'') it
    // settles: after 2.5 s its energy stays below 1e-6 of its largest
    // (measured 8.6e-7 J of 6.0 J), which that growth would pass within
    // 2.7 s. (The window started at 2 s, measured 3.5e-7 J, before the
    // exchange's moment about the axis moved the composite, H13: at
    // this dt the ringing now decays more slowly through 2 s, 5.1e-6 J
    // there against 3.0e-7, while at 5 and 2.5 ms it settles faster than
    // before, 1.0e-7 J at 2 s against 4.6e-7 and 3.8e-7.)
    let chain = elbow_on_parent(true);
    let out = simulate(&[&chain], Duration::from_secs(120));
    assert!(out.status.success(), "{}", stderr(&out));
    last_row_finite(&out);
    let energies = column(&out, "energy");
    let largest = energies.iter().map(|&(_, e)| e).fold(0.0, f64::max);
    let after = energies.iter().filter(|&&(t, _)| t >= 2.5).map(|&(_, e)| e.abs()).fold(0.0, f64::max);
    assert!(after <= 1e-6 * largest, "pinned: {after} J after 2.5 s against {largest} J");
    let free = elbow_on_parent(false);
    let out = simulate(&[&free], Duration::from_secs(120));
    assert!(out.status.success(), "{}", stderr(&out));
    last_row_finite(&out);
    // (after the motor has settled, 2 s: 8.0e-6 J; this bound 1 % in 6 s)
    let (settled, last) = (value_at(&out, "energy", 2.0), last_value(&out, "energy"));
    assert!(last <= 1.01 * settled && last > 0.0, "energy {settled} J at 2 s, {last} J at 8 s");
}

/// `ELBOW_ON_GROUND`'s forearm, beam (two undamped modes) and motor,
/// gravity off, on a revolute joint to a free 200 kg cube
/// below it, which is `pinned` by a revolute joint to a fixed body 1 m
/// away or floats free; dt = 0.01 s, 8 s. The scene's path.
fn elbow_on_parent(pinned: bool) -> String {
    let pin = if pinned {
        "[[body]]\nname = \"pin\"\ntype = \"fixed\"\n\n[[joint]]\ntype = \"revolute\"\nbody1 = \"pin\"\n\
         body2 = \"parent\"\naxis = [0.0, 0.0, 1.0]\nanchor1 = [-1.0, 0.0, -1.0]\nanchor2 = [-1.0, 0.0, 0.0]\n"
    } else {
        ""
    };
    let text = ELBOW_ON_GROUND
        .replacen("gravity = [0.0, 0.0, -9.81]", "gravity = [0.0, 0.0, 0.0]", 1)
        .replacen(
            "name = \"ground\"\ntype = \"fixed\"",
            &format!(
                "name = \"parent\"\nshape = \"cuboid\"\nhalf_extents = [0.2, 0.2, 0.2]\n\
                 position = [0.0, 0.0, -1.0]\nmass = 200.0\n\n{pin}"
            ),
            1,
        )
        .replacen("body1 = \"ground\"", "body1 = \"parent\"\nanchor1 = [0.0, 0.0, 1.0]", 1);
    assert!(
        text.contains("mass = 200.0") && !text.contains("ground") && !text.contains("rotation"),
        "{text}"
    );
    let name = if pinned { "robust_elbow_chain.toml" } else { "robust_elbow_free.toml" };
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(name);
    std::fs::write(&path, text).expect("writes");
    path.to_str().expect("utf-8").to_string()
}

/// The value of `column` in the row at time `t`.
fn value_at(out: &Output, column: &str, t: f64) -> f64 {
    let text = String::from_utf8_lossy(&out.stdout);
    let header: Vec<&str> = text.lines().next().expect("header").split(',').collect();
    let i = header.iter().position(|h| *h == column).expect("column");
    let row = text
        .lines()
        .skip(1)
        .find(|l| {
            l.split(',').next().and_then(|x| x.parse::<f64>().ok()).is_some_and(|x| (x - t).abs() < 1e-9)
        })
        .expect("a row at t");
    row.split(',').nth(i).expect("field").parse().expect("number")
}

/// Every row's `(t, column)`.
fn column(out: &Output, column: &str) -> Vec<(f64, f64)> {
    let text = String::from_utf8_lossy(&out.stdout);
    let header: Vec<&str> = text.lines().next().expect("header").split(',').collect();
    let i = header.iter().position(|h| *h == column).expect("column");
    cli_support::column(&text, 0).into_iter().zip(cli_support::column(&text, i)).collect()
}

/// The last row's value of `column`.
fn last_value(out: &Output, column: &str) -> f64 {
    let text = String::from_utf8_lossy(&out.stdout);
    let header: Vec<&str> = text.lines().next().expect("header").split(',').collect();
    let i = header.iter().position(|h| *h == column).expect("column");
    text.lines().last().expect("rows").split(',').nth(i).expect("field").parse().expect("number")
}

/// `robot_arm.toml`'s forearm (motor housing and link as one 43 kg
/// drum, its axis along the body's `y`: the body is not rotated, so that
/// the joint's axis is the same line in both bodies' frames), beam and
/// elbow motor, on a revolute joint to a fixed body.
const ELBOW_ON_GROUND: &str = r#"[world]
dt = 0.01
t_end = 8.0
gravity = [0.0, 0.0, -9.81]

[[body]]
name = "ground"
type = "fixed"

[[body]]
name = "forearm"
shape = "cylinder"
radius = 0.25
half_height = 0.05
mass = 43.0
gyroscopic = false

[[joint]]
type = "revolute"
body1 = "ground"
body2 = "forearm"
axis = [0.0, 0.0, 1.0]
motor = { target_position = 0.5, stiffness = 100.0, damping = 20.0 }

[[beam]]
name = "flex_forearm"
host = "forearm"
axis = [0.0, 0.0, 1.0]
direction = [1.0, 0.0, 0.0]
modes = 2
damping = 0.0
[beam.properties]
length = 1.5
rho_a = 2.0
ei = 2000.0
hub_radius = 0.3
"#;

/// A scene whose rigid part is the MJCF text `xml` (written beside it).
fn mjcf_scene(name: &str, xml: &str) -> Output {
    let dir = std::path::Path::new(env!("CARGO_TARGET_TMPDIR"));
    std::fs::write(dir.join(format!("{name}.xml")), xml).expect("writes");
    let toml = format!("[world]\nt_end = 0.02\n\n[mjcf]\nfile = \"{name}.xml\"\n");
    let path = dir.join(format!("{name}.toml"));
    std::fs::write(&path, toml).expect("writes");
    simulate(&[path.to_str().expect("utf-8")], Duration::from_secs(60))
}

const ARM: &str = r#"<mujoco><worldbody>
<body name="upper_arm"><joint name="shoulder" type="hinge" axis="0 0 1"/>
<geom type="sphere" size="0.1" mass="2"/>
<body name="forearm" pos="0.5 0 0"><joint name="elbow" type="hinge" axis="0 0 1"/>
<geom type="capsule" size="0.05" fromto="0 0 0 0.3 0 0" mass="1"/></body></body>
</worldbody></mujoco>"#;

#[test]
fn bad_mjcf_magnitudes_are_located_in_the_file() {
    assert!(mjcf_scene("robust_arm_good", ARM).status.success());
    let good = r#"<geom type="sphere" size="0.1" mass="2"/>"#;
    for (name, bad, says) in [
        (
            "robust_arm_size",
            r#"<geom type="sphere" size="-1" mass="-2"/>"#,
            "attribute `size` = \"-1\" must be positive",
        ),
        (
            "robust_arm_mass",
            r#"<geom type="sphere" size="0.1" mass="-2"/>"#,
            "attribute `mass` = \"-2\" must not be negative",
        ),
        ("robust_arm_density", r#"<geom type="sphere" size="0.1" density="inf"/>"#, "must be finite"),
        (
            "robust_arm_inertia",
            r#"<inertial pos="0 0 0" mass="1" diaginertia="0 1 1"/>"#,
            "attribute `diaginertia`",
        ),
    ] {
        let out = mjcf_scene(name, &ARM.replacen(good, bad, 1));
        let err = stderr(&out);
        assert_eq!(out.status.code(), Some(2), "{name}: {err}");
        let at = format!("{name}.xml, line 3: <");
        assert!(
            err.contains(&at) && err.contains("in body `upper_arm`") && err.contains(says),
            "{name}: {err}"
        );
        assert!(err.contains("(field `mjcf.file`)"), "{err}");
    }
    // A body whose only geom is massless (MuJoCo's mass="0") is left without mass.
    let out = mjcf_scene(
        "robust_arm_massless",
        &ARM.replacen(good, r#"<geom type="sphere" size="0.1" mass="0"/>"#, 1),
    );
    let err = stderr(&out);
    assert_eq!(out.status.code(), Some(2), "{err}");
    assert!(err.contains("body `upper_arm` has no mass"), "{err}");
}
