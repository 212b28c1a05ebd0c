//! Invariant: `flexhub simulate` refuses a bad scene before stepping, with
//! exit code 2 and one line on stderr that names the file, the line and
//! column, and the field (`FILE: scene error at line L, column C (field
//! `F`): ...`), one test per kind of mistake: malformed TOML, unknown and
//! missing fields, a bad word, a bad number, a bad beam property,
//! contradicting or missing shape data, unknown body and joint names, a
//! step that is not positive, a degenerate beam frame, a beam frame off
//! its host's joint axis (its `axis` or its `origin`), a beam on a welded
//! host, a joint whose anchors or axes do not meet,
//! a beam the plugin refuses to attach, an MJCF file that cannot be loaded;
//! and a bad command-line option or an unreadable file, named as such.

use std::process::Command;

/// A good scene (a one-blade rotor on a revolute joint); each test breaks one thing.
const GOOD: &str = r#"[world]
dt = 0.005
t_end = 0.02

[[body]]
name = "ground"
type = "fixed"

[[body]]
name = "hub"
shape = "ball"
radius = 0.3
density = 2000.0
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
"#;

/// Writes `text` as a scene file named after the test and runs `flexhub simulate` on it.
fn run(name: &str, text: &str, extra: &[&str]) -> (i32, String, String) {
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join(format!("bad_scene_{name}.toml"));
    std::fs::write(&path, text).expect("writes the scene");
    let out = Command::new(env!("CARGO_BIN_EXE_flexhub"))
        .arg("simulate")
        .arg(&path)
        .args(extra)
        .output()
        .expect("runs");
    let path = path.display().to_string();
    (out.status.code().unwrap_or(-1), path, String::from_utf8(out.stderr).expect("utf-8"))
}

/// `GOOD` with `from` replaced by `to` must fail at `line` with `field`
/// and a message containing `says`.
fn refused(name: &str, from: &str, to: &str, line: usize, field: &str, says: &str) {
    assert!(GOOD.contains(from), "{from}");
    let (code, path, err) = run(name, &GOOD.replacen(from, to, 1), &[]);
    assert_eq!(code, 2, "{err}");
    assert_eq!(err.lines().count(), 1, "{err}");
    let head = format!("flexhub: error: {path}: scene error at line {line}, column ");
    assert!(err.starts_with(&head), "{err}\nexpected it to start with {head}");
    assert!(err.contains(&format!("(field `{field}`)")), "{err}\nexpected field {field}");
    assert!(err.contains(says), "{err}\nexpected it to say {says}");
}

#[test]
fn the_good_scene_runs() {
    let (code, _, err) = run("good", GOOD, &[]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn malformed_toml_is_located() {
    refused("malformed", "radius = 0.3", "radius = = 0.3", 12, "body.radius", "");
}

#[test]
fn an_unknown_field_is_named() {
    refused("unknown", "radius = 0.3", "radus = 0.3", 12, "body.radus", "unknown field `radus`");
}

#[test]
fn a_missing_field_is_named() {
    // Located at the header of the table that misses it.
    refused("missing", "host = \"hub\"\n", "", 22, "beam.host", "missing field `host`");
}

#[test]
fn a_bad_word_is_located() {
    refused("word", "type = \"revolute\"", "type = \"hinge\"", 17, "joint.type", "unknown variant `hinge`");
}

#[test]
fn a_bad_number_is_located() {
    refused(
        "number",
        "radius = 0.3",
        "radius = -0.3",
        12,
        "body.radius",
        "invalid parameter `body.radius` = -0.3",
    );
}

#[test]
fn a_bad_beam_property_is_located() {
    refused("property", "length = 5.0", "length = 0.0", 28, "beam.properties.length", "must be positive");
}

#[test]
fn density_and_mass_together_are_refused() {
    refused("both", "density = 2000.0", "density = 2000.0\nmass = 10.0", 14, "body.mass", "not both");
}

#[test]
fn a_dynamic_body_without_shape_is_refused() {
    refused(
        "shapeless",
        "shape = \"ball\"\nradius = 0.3\ndensity = 2000.0\n",
        "",
        10,
        "body.shape",
        "needs a `shape`",
    );
}

#[test]
fn an_unknown_body_is_named() {
    refused("body", "body2 = \"hub\"", "body2 = \"rotor\"", 19, "joint.body2", "no body named `rotor`");
    refused("host", "host = \"hub\"", "host = \"rotor\"", 24, "beam.host", "no body named `rotor`");
}

#[test]
fn a_motor_without_damping_is_located_at_the_motor() {
    let motor = "axis = [0.0, 1.0, 0.0]\nmotor = { target_velocity = 6.0 }";
    refused("motor", "axis = [0.0, 1.0, 0.0]", motor, 21, "joint.motor.damping", "needs `damping`");
}

/// rapier solves a motor with zero gains as a rigid lock of its joint (a
/// new user's "motor off" welded the link and the beam left its model in
/// 34 steps): refused at the motor, naming the fix.
#[test]
fn a_motor_with_zero_gains_is_refused_as_a_lock() {
    let motor = "axis = [0.0, 1.0, 0.0]\nmotor = { target_position = 0.0, stiffness = 0.0, damping = 0.0 }";
    refused(
        "zero-gains",
        "axis = [0.0, 1.0, 0.0]",
        motor,
        21,
        "joint.motor.damping",
        "rigid lock of the joint",
    );
}

/// With a target velocity the same zero gains are rapier's rigid speed
/// drive, which the plugin folds into the coupled step
/// (`crates/flexhub-rapier/tests/hook_motor_fold.rs` holds it against a
/// kinematic hub): the scene runs.
#[test]
fn a_motor_with_zero_gains_and_a_target_velocity_is_a_speed_drive_and_runs() {
    let motor = "axis = [0.0, 1.0, 0.0]\nmotor = { target_velocity = 6.0, damping = 0.0 }";
    assert!(GOOD.contains("axis = [0.0, 1.0, 0.0]"));
    let (code, _, err) = run("speed-drive", &GOOD.replacen("axis = [0.0, 1.0, 0.0]", motor, 1), &[]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_step_that_is_not_positive_is_refused() {
    refused("dt", "dt = 0.005", "dt = -0.003", 2, "world.dt", "must not be negative");
}

#[test]
fn a_beam_direction_along_its_axis_is_refused() {
    refused(
        "frame",
        "direction = [1.0, 0.0, 0.0]",
        "direction = [0.0, 2.0, 0.0]",
        26,
        "beam.direction",
        "along the axis",
    );
}

/// U6 (issue 14, L2): each of these named a field path or line that is
/// not where the mistake is written (`joint.target_vel`,
/// `beam.props.props`, `beam.properties` on the line after `modes`, and
/// `beam.direction` for an `axis` turned onto the direction).
#[test]
fn every_located_error_names_the_real_path_and_line() {
    let axis = "axis = [0.0, 1.0, 0.0]";
    let typo = "axis = [0.0, 1.0, 0.0]\nmotor = { target_vel = 6.0, damping = 2.0 }";
    refused("motor_typo", axis, typo, 21, "joint.motor.target_vel", "unknown field `target_vel`");
    let bad = "axis = [0.0, 1.0, 0.0]\nmotor = { target_velocity = 6.0, damping = -2.0 }";
    refused("motor_value", axis, bad, 21, "joint.motor.damping", "`joint.motor.damping` = -2");
    refused("props", "[beam.properties]", "[beam.props]", 27, "beam.props", "unknown field `props`");
    let beam_line = "direction = [1.0, 0.0, 0.0]\n";
    let modes = "direction = [1.0, 0.0, 0.0]\nmodes = 100\n";
    refused("modes", beam_line, modes, 27, "beam.modes", "more than the supported 64 modes");
    // The axis turned onto the direction, off the hub's joint: the axis.
    let turned = "axis = [1.0, 0.0, 0.0]\ndirection";
    refused(
        "axis_on_direction",
        "axis = [0.0, 1.0, 0.0]\ndirection",
        turned,
        25,
        "beam.axis",
        "revolute joint",
    );
    // On a free host the direction, naming the axis's line.
    let free = GOOD.replacen("[[joint]]\ntype = \"revolute\"\nbody1 = \"ground\"\nbody2 = \"hub\"\n", "", 1);
    let free = free.replacen("axis = [0.0, 1.0, 0.0]\n\n", "", 1);
    assert!(!free.contains("[[joint]]"), "{free}");
    let (code, path, err) =
        run("free_direction_along", &free.replacen(beam_line, "direction = [0.0, -1.0, 0.0]\n", 1), &[]);
    assert_eq!(code, 2, "{err}");
    let head = format!("flexhub: error: {path}: scene error at line 20, column 13 (field `beam.direction`)");
    assert!(err.starts_with(&head), "{err}\nexpected {head}");
    assert!(err.contains("is along the axis [0.0, 1.0, 0.0] (`axis`, line 19)"), "{err}");
}

#[test]
fn a_beam_the_plugin_refuses_is_located_at_its_axis() {
    // A second beam on the same jointed dynamic hub whose base z is not
    // parallel to the first one's (the plugin's `NonParallelAxes`, which
    // it decides at the first step). It is also off the revolute joint's
    // axis, which the scene checks once its joints and beams are in
    // (`FlexBodySet::check_joints`): refused at the beam's `axis`.
    let second =
        "\n[[beam]]\nname = \"skew\"\nhost = \"hub\"\naxis = [1.0, 0.0, 0.0]\ndirection = [0.0, 0.0, 1.0]\n\
                  [beam.properties]\nlength = 5.0\nrho_a = 10.0\nei = 1.0e6\n";
    let (code, path, err) = run("plugin", &format!("{GOOD}{second}"), &[]);
    assert_eq!(code, 2, "{err}");
    let line = GOOD.lines().count() + 5;
    let head = format!("flexhub: error: {path}: scene error at line {line}, column 8 (field `beam.axis`)");
    assert!(err.starts_with(&head), "{err}\nexpected {head}");
    assert!(
        err.contains("beam `skew`: its `axis`") && err.contains("revolute joint between `ground` and `hub`"),
        "{err}"
    );
}

#[test]
fn a_beam_off_its_hosts_joint_axis_is_located_at_its_axis() {
    // the z-up habit on the Y-up rotor: the beam turns about z, the joint
    // about y. The message names the joint by its bodies and the fix by
    // the scene's field (U3, M3: it showed `ImpulseJointHandle(Index {..})`
    // and Rust-API advice)
    let text = GOOD.replacen("axis = [0.0, 1.0, 0.0]\ndirection", "axis = [0.0, 0.0, 1.0]\ndirection", 1);
    assert_ne!(text, GOOD);
    let (code, path, err) = run("off_axis", &text, &[]);
    assert_eq!(code, 2, "{err}");
    let head = format!("flexhub: error: {path}: scene error at line 25, column 8 (field `beam.axis`)");
    assert!(err.starts_with(&head), "{err}\nexpected {head}");
    assert!(err.contains("revolute joint between `ground` and `hub`"), "{err}");
    assert!(err.contains("set `axis` of beam `blade` to the joint's axis"), "{err}");
    assert!(!err.contains("Index") && !err.contains("frame_about"), "{err}");
}

#[test]
fn a_beam_origin_off_its_hosts_joint_axis_is_located_at_its_origin() {
    // U3 (issue 14, M3): `origin = [0.3, 0, 0]` on a spinning jointed hub
    // ran silently to E = -41797 J at 0.3 s
    refused(
        "origin",
        "axis = [0.0, 1.0, 0.0]\ndirection",
        "origin = [0.3, 0.0, 0.0]\naxis = [0.0, 1.0, 0.0]\ndirection",
        25,
        "beam.origin",
        "beam `blade`: its `origin` is 0.300000 m off the axis of the revolute joint between `ground` and `hub`",
    );
    // on the axis, away from the hub's centre: runs
    let text = GOOD.replacen(
        "axis = [0.0, 1.0, 0.0]\ndirection",
        "origin = [0.0, 0.2, 0.0]\naxis = [0.0, 1.0, 0.0]\ndirection",
        1,
    );
    let (code, _, err) = run("origin_on_axis", &text, &[]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_joint_motor_past_the_gain_limit_is_a_warning_in_the_csv_unless_folded() {
    // the new user's repro (issue 14, U2): the rotor's light hub (density
    // 100), a velocity motor of damping 2 1/s, dt = 0.01: explicit gain per
    // step about 6 > 2 (G = 0.0198 J, J = 497 kg m^2, J_N = 1.7 kg m^2 for
    // this one blade; flexhub-rapier's theory page, "Joint motors"). The
    // coupled step folds the hub's motor in (M4-M7): no warning. A second
    // motorised joint on the hub is not folded: warned; on the heavy hub
    // at dt = 0.005 its gain is about 0.5: not warned.
    let motor =
        "axis = [0.0, 1.0, 0.0]\nmotor = { target_velocity = 6.0, damping = 2.0, max_torque = 2000.0 }";
    let second =
        format!("{motor}\n\n[[joint]]\ntype = \"revolute\"\nbody1 = \"ground\"\nbody2 = \"hub\"\n{motor}");
    let light =
        GOOD.replacen("density = 2000.0", "density = 100.0", 1).replacen("dt = 0.005", "dt = 0.01", 1);
    for (text, warned) in [
        (light.replacen("axis = [0.0, 1.0, 0.0]", motor, 1), false),
        (light.replacen("axis = [0.0, 1.0, 0.0]", &second, 1), true),
        (GOOD.replacen("axis = [0.0, 1.0, 0.0]", &second, 1), false),
    ] {
        let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("motor_gain.toml");
        std::fs::write(&path, &text).expect("writes the scene");
        let out =
            Command::new(env!("CARGO_BIN_EXE_flexhub")).arg("simulate").arg(&path).output().expect("runs");
        assert!(out.status.success(), "{}", String::from_utf8_lossy(&out.stderr));
        let csv = String::from_utf8(out.stdout).expect("utf-8");
        assert_eq!(csv.contains("hub: joint motor gain per step"), warned, "{text}\n{csv}");
        if warned {
            assert!(csv.contains("does not fold in"), "{csv}");
        }
    }
}

#[test]
fn a_missing_mjcf_file_is_located() {
    let text = GOOD.replacen(
        "[[body]]\nname = \"ground\"",
        "[mjcf]\nfile = \"nowhere.xml\"\n\n[[body]]\nname = \"ground\"",
        1,
    );
    let (code, path, err) = run("mjcf", &text, &[]);
    assert_eq!(code, 2, "{err}");
    let head =
        format!("flexhub: error: {path}: scene error at line 6, column 8 (field `mjcf.file`): cannot load");
    assert!(err.starts_with(&head), "{err}");
}

#[test]
fn an_unknown_mjcf_joint_is_named() {
    let arm = std::fs::read_to_string(concat!(env!("CARGO_MANIFEST_DIR"), "/models/scenes/robot_arm.toml"))
        .expect("reads")
        .replace("robot_arm.xml", concat!(env!("CARGO_MANIFEST_DIR"), "/models/scenes/robot_arm.xml"))
        .replacen("joint = \"elbow\"", "joint = \"wrist\"", 1);
    let (code, path, err) = run("mjcf_joint", &arm, &[]);
    assert_eq!(code, 2, "{err}");
    let line = arm.lines().position(|l| l.starts_with("joint = \"wrist\"")).expect("line") + 1;
    let head =
        format!("flexhub: error: {path}: scene error at line {line}, column 9 (field `mjcf.motor.joint`)");
    assert!(err.starts_with(&head) && err.contains("no MJCF joint named `wrist`"), "{err}");
}

#[test]
fn bad_options_and_unreadable_files_are_named() {
    let (code, _, err) = run("option", GOOD, &["--dt", "0"]);
    assert_eq!(code, 2);
    assert!(err.starts_with("flexhub: error: invalid option `--dt`:"), "{err}");
    let (code, path, err) = run("t_end", GOOD, &["--t-end", "-1"]);
    assert_eq!(code, 2);
    assert!(err.starts_with("flexhub: error: invalid option `--t-end`:"), "{err}");
    // (and no header-only CSV on stdout: the header comes with the first row)
    let out = Command::new(env!("CARGO_BIN_EXE_flexhub")).args(["simulate", &path, "--t-end", "-1"]).output();
    assert!(out.expect("runs").stdout.is_empty());
    let out = Command::new(env!("CARGO_BIN_EXE_flexhub"))
        .args(["simulate", "/nonexistent/scene.toml"])
        .output()
        .expect("runs");
    assert_eq!(out.status.code(), Some(2));
    let err = String::from_utf8(out.stderr).expect("utf-8");
    assert!(err.starts_with("flexhub: error: cannot read scene `/nonexistent/scene.toml`: "), "{err}");
}

#[test]
fn an_enriched_basis_runs_and_takes_no_design_rate() {
    let enriched = GOOD.replacen(
        "direction = [1.0, 0.0, 0.0]\n",
        "direction = [1.0, 0.0, 0.0]\nbasis = \"enriched\"\n",
        1,
    );
    let (code, _, err) = run("enriched", &enriched, &[]);
    assert_eq!(code, 0, "{err}");
    let (code, path, err) = run(
        "enriched_rate",
        &enriched.replacen("basis = \"enriched\"\n", "basis = \"enriched\"\ndesign_rate = 3.0\n", 1),
        &[],
    );
    assert_eq!(code, 2, "{err}");
    assert!(err.starts_with(&format!("flexhub: error: {path}: scene error at line 28, column ")), "{err}");
    assert!(
        err.contains("(field `beam.design_rate`)") && err.contains("needs `basis = \"rotating\"`"),
        "{err}"
    );
}

/// `section = "FILE"` builds the beam from a section-table scene (here the
/// tapered link, `models/tapered_link.toml`) in place of
/// `[beam.properties]`, on the table's own static, rotating and enriched
/// bases; both, neither, a missing file and a rotating basis without its
/// design rate are each refused at their field.
#[test]
fn a_section_table_beam_runs_and_its_mistakes_are_located() {
    let link = concat!(env!("CARGO_MANIFEST_DIR"), "/models/tapered_link.toml");
    let props = "[beam.properties]\nlength = 5.0\nrho_a = 10.0\nei = 1.0e6\n";
    let section = GOOD.replacen(props, &format!("section = \"{link}\"\n"), 1);
    assert_ne!(section, GOOD);
    let (code, _, err) = run("section", &section, &[]);
    assert_eq!(code, 0, "{err}");
    for (name, basis) in [
        ("section_rotating", "basis = \"rotating\"\ndesign_rate = 3.0\n"),
        ("section_enriched", "basis = \"enriched\"\n"),
    ] {
        let (code, _, err) =
            run(name, &section.replacen("section = ", &format!("{basis}section = "), 1), &[]);
        assert_eq!(code, 0, "{name}: {err}");
    }
    let cases = [
        (
            "section_both",
            GOOD.replacen(props, &format!("section = \"{link}\"\n{props}"), 1),
            "beam.section",
            "not both",
        ),
        ("section_none", GOOD.replacen(props, "", 1), "beam.name", "needs `[beam.properties]` or `section`"),
        (
            "section_missing",
            section.replacen("tapered_link.toml", "no_such_file.toml", 1),
            "beam.section",
            "no_such_file",
        ),
        (
            "section_rotating_without_rate",
            section.replacen("section = ", "basis = \"rotating\"\nsection = ", 1),
            "beam.design_rate",
            "needs `design_rate`",
        ),
    ];
    for (name, text, field, says) in cases {
        let (code, _, err) = run(name, &text, &[]);
        assert_eq!(code, 2, "{name}: {err}");
        assert!(
            err.lines().count() == 1 && err.contains(&format!("(field `{field}`)")) && err.contains(says),
            "{name}: {err}"
        );
    }
}

#[test]
fn a_joint_whose_anchors_are_apart_is_located_and_the_fix_is_named() {
    // U4 (issue 14, M2): the hub 1 m from its joint (a forgotten
    // `anchor1`) lost 75 % of the energy in the first row, and the error
    // that followed blamed the step length
    let apart = ("name = \"hub\"\n", "name = \"hub\"\nposition = [0.0, 1.0, 0.0]\n");
    refused(
        "anchors_apart",
        apart.0,
        apart.1,
        20,
        "joint.body2",
        "the joint's anchors are 1.000e0 m apart at the start",
    );
    let text = GOOD.replacen(apart.0, apart.1, 1);
    let (_, _, err) = run("anchors_apart", &text, &[]);
    assert!(err.contains("set `anchor1` to [0.000000, 1.000000, 0.000000]"), "{err}");
    assert!(err.contains("or `anchor2` to [0.000000, -1.000000, 0.000000]"), "{err}");
    // with the anchor the message names, it runs
    let fixed = text.replacen("body2 = \"hub\"\n", "body2 = \"hub\"\nanchor2 = [0.0, -1.0, 0.0]\n", 1);
    let (code, _, err) = run("anchors_met", &fixed, &[]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_revolute_axis_that_differs_between_the_bodies_is_located() {
    // `axis` is in both bodies' frames: a hub turned about x has it off
    // the ground's (last session's ELBOW_ON_GROUND test scene did this)
    refused(
        "axis_turned",
        "name = \"hub\"\n",
        "name = \"hub\"\nrotation = [0.5, 0.0, 0.0]\n",
        21,
        "joint.axis",
        "the bodies are turned differently",
    );
    // turned about the axis itself: the joint is assembled, and it runs
    let text = GOOD.replacen("name = \"hub\"\n", "name = \"hub\"\nrotation = [0.0, 0.5, 0.0]\n", 1);
    let (code, _, err) = run("axis_turned_about_itself", &text, &[]);
    assert_eq!(code, 0, "{err}");
}

#[test]
fn a_beam_on_a_welded_host_is_located_at_its_host() {
    // U4 (issue 14, H1): a beam on a block welded by a fixed joint blew up
    // in three steps, and the step the error asked for shrank with dt
    let revolute = "type = \"revolute\"\nbody1 = \"ground\"\nbody2 = \"hub\"\naxis = [0.0, 1.0, 0.0]\n";
    let weld = "type = \"fixed\"\nbody1 = \"ground\"\nbody2 = \"hub\"\n";
    refused(
        "welded",
        revolute,
        weld,
        23,
        "beam.host",
        "beam `blade`: its host `hub` is welded by the fixed joint between `ground` and `hub`",
    );
    // a weld between bodies turned differently is refused at the joint first
    let turned = GOOD.replacen(revolute, weld, 1).replacen(
        "name = \"hub\"\n",
        "name = \"hub\"\nrotation = [0.0, 0.5, 0.0]\n",
        1,
    );
    let (code, _, err) = run("welded_turned", &turned, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("(field `joint.body2`): a fixed joint holds its bodies turned alike"), "{err}");
}

#[test]
fn a_diverging_linear_beam_is_named_in_the_scenes_words() {
    // U4 (issue 14, M3): the message said `use Model::Stiffened, or opt in
    // with allow_divergence(true)` (Rust API, no scene key) and `beam:`
    // without its name. The hub at 60 rad/s, above the blade's first
    // frequency 44.5 rad/s, where the Linear model has no stable state.
    let text = GOOD
        .replacen("gyroscopic = false\n", "gyroscopic = false\nangvel = [0.0, 60.0, 0.0]\n", 1)
        .replacen("direction = [1.0, 0.0, 0.0]\n", "direction = [1.0, 0.0, 0.0]\nmodel = \"linear\"\n", 1);
    let (code, _, err) = run("linear_diverges", &text, &[]);
    assert_eq!(code, 2, "{err}");
    assert!(err.contains("beam `blade` with `model = \"linear\"` diverges under its host's motion"), "{err}");
    assert!(err.contains("use `model = \"stiffened\"`"), "{err}");
    assert!(!err.contains("Model::") && !err.contains("allow_divergence"), "{err}");
}

#[test]
fn the_game_damping_preset_runs_and_a_bad_damping_is_located() {
    // U4 (issue 14, L3): `damping = "game"` said `invalid type: string`
    let beam_line = "direction = [1.0, 0.0, 0.0]\n";
    let game = GOOD.replacen(beam_line, "direction = [1.0, 0.0, 0.0]\ndamping = \"game\"\n", 1);
    let (code, _, err) = run("damping_game", &game, &[]);
    assert_eq!(code, 0, "{err}");
    refused(
        "damping_typo",
        beam_line,
        "direction = [1.0, 0.0, 0.0]\ndamping = \"gaem\"\n",
        27,
        "beam.damping",
        "unknown damping preset `gaem`",
    );
    refused(
        "damping_negative",
        beam_line,
        "direction = [1.0, 0.0, 0.0]\ndamping = -0.1\n",
        27,
        "beam.damping",
        "-0.1",
    );
}

#[test]
fn the_game_integrator_key_runs_and_bad_values_are_located() {
    // Session 17: `integrator = "game"` (generalized-alpha on the jointed
    // hub's spin axis, flexhub-rapier theory G6-G7) and its `rho_inf`.
    let beam_line = "direction = [1.0, 0.0, 0.0]\n";
    for key in
        ["integrator = \"game\"\n", "integrator = \"game\"\nrho_inf = 0.3\n", "integrator = \"midpoint\"\n"]
    {
        let text = GOOD.replacen(beam_line, &format!("{beam_line}{key}"), 1);
        let (code, _, err) = run("integrator_game", &text, &[]);
        assert_eq!(code, 0, "{key}: {err}");
    }
    let cases = [
        ("integrator_typo", "integrator = \"gmae\"\n", "beam.integrator", "unknown integrator `gmae`"),
        ("rho_inf_alone", "rho_inf = 0.3\n", "beam.rho_inf", "needs `integrator = \"game\"`"),
        ("rho_inf_midpoint", "integrator = \"midpoint\"\nrho_inf = 0.3\n", "beam.rho_inf", "needs"),
        ("rho_inf_range", "integrator = \"game\"\nrho_inf = 1.5\n", "beam.rho_inf", "1.5"),
    ];
    for (name, key, field, says) in cases {
        let line = 27 + key.matches('\n').count() - 1;
        refused(name, beam_line, &format!("{beam_line}{key}"), line, field, says);
    }
}

#[test]
fn a_direction_with_a_part_along_the_axis_is_a_warning_in_the_first_row() {
    // U4 (issue 14, L1): a coned blade (`direction = [1, 1, 0]` about the
    // y axis: 45 degrees of precone) was laid flat silently
    let text = GOOD.replacen("direction = [1.0, 0.0, 0.0]\n", "direction = [1.0, 1.0, 0.0]\n", 1);
    let path = std::path::Path::new(env!("CARGO_TARGET_TMPDIR")).join("skew_direction.toml");
    std::fs::write(&path, &text).expect("writes the scene");
    let out = Command::new(env!("CARGO_BIN_EXE_flexhub")).arg("simulate").arg(&path).output().expect("runs");
    assert_eq!(out.status.code(), Some(0));
    let csv = String::from_utf8(out.stdout).expect("utf-8");
    let mut lines = csv.lines().skip(1);
    let first = lines.next().expect("a row at t = 0");
    assert!(first.ends_with("blade: `direction` is 45.000 deg off the plane normal to `axis`; its part along `axis` was removed (the beam lies in that plane: a precone is not modelled)"), "{first}");
    assert!(lines.all(|l| !l.contains("precone")), "said once");
    // in the plane: nothing said
    std::fs::write(&path, GOOD).expect("writes the scene");
    let out = Command::new(env!("CARGO_BIN_EXE_flexhub")).arg("simulate").arg(&path).output().expect("runs");
    assert!(!String::from_utf8(out.stdout).expect("utf-8").contains("precone"));
}
