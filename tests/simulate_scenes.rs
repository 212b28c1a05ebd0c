//! Invariant: each scene shipped in `models/scenes/` runs through
//! `flexhub simulate` with gravity where it has it, prints the columns
//! issue 14 names (one row per 0.01 s, every number finite), and stays
//! bounded inside the beam model's small-deflection range: every tip
//! deflection below `DEFLECTION_LIMIT` (0.1) of its length and no warning.
//! Where a scene's physics gives a number, it is checked against it: the
//! Y-up rotor's droop against the static tip deflection of a cantilever
//! under its own weight (`g rhoA l^4 / (8 EI)`, swinging to at most twice
//! that when released straight, plus the higher modes' share: 2.5x), and
//! the free satellite's momenta at `t = 0` against their values computed
//! by hand from the scene's numbers (rapier stores masses and inertias in
//! `f32`: relative tolerance 8 `f32` epsilons).
//! Short end times keep CI fast (a second of simulated time each).

use flexhub_rapier::flex_body::DEFLECTION_LIMIT;
use std::collections::HashMap;
use std::process::Command;

const SCENES: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/models/scenes");

struct Table {
    header: Vec<String>,
    rows: Vec<HashMap<String, String>>,
}

impl Table {
    fn num(&self, row: usize, column: &str) -> f64 {
        self.rows[row][column].parse().unwrap_or_else(|_| panic!("{column} is not a number"))
    }
    fn max_abs(&self, column: &str) -> f64 {
        (0..self.rows.len()).map(|r| self.num(r, column).abs()).fold(0.0, f64::max)
    }
}

/// `flexhub simulate` on a shipped scene, parsed.
fn simulate(scene: &str, t_end: &str) -> Table {
    simulate_with(scene, &["--t-end", t_end])
}

/// `flexhub simulate` on a shipped scene with `args`, parsed.
fn simulate_with(scene: &str, args: &[&str]) -> Table {
    let out = Command::new(env!("CARGO_BIN_EXE_flexhub"))
        .args(["simulate", &format!("{SCENES}/{scene}")])
        .args(args)
        .output()
        .expect("runs");
    assert!(out.status.success(), "{scene}: {}", String::from_utf8_lossy(&out.stderr));
    let mut reader = csv::Reader::from_reader(out.stdout.as_slice());
    let header: Vec<String> = reader.headers().expect("header").iter().map(str::to_string).collect();
    let rows = reader
        .records()
        .map(|r| header.iter().cloned().zip(r.expect("row").iter().map(str::to_string)).collect())
        .collect();
    Table { header, rows }
}

/// The columns issue 14 names, for these beams and bodies.
fn expected_header(beams: &[&str], bodies: &[&str]) -> Vec<String> {
    let mut h: Vec<String> = ["t", "linear_momentum_x", "linear_momentum_y", "linear_momentum_z"]
        .into_iter()
        .chain(["angular_momentum_x", "angular_momentum_y", "angular_momentum_z", "energy"])
        .map(str::to_string)
        .collect();
    for b in beams {
        h.extend(["tip_axial", "tip_inplane", "tip_outofplane"].map(|c| format!("{b}.{c}")));
    }
    for b in bodies {
        let c = ["x", "y", "z", "qw", "qx", "qy", "qz", "vx", "vy", "vz", "wx", "wy", "wz"];
        h.extend(c.map(|c| format!("{b}.{c}")));
    }
    h.push("warnings".to_string());
    h
}

/// Rows every 0.01 s, all numbers finite, no warning, every tip inside
/// the model's range (`lengths`: each beam's length).
fn check_bounded(t: &Table, t_end: f64, beams: &[(&str, f64)]) {
    let rows = (t_end / 0.01).round() as usize + 1;
    assert_eq!(t.rows.len(), rows);
    for (k, row) in t.rows.iter().enumerate() {
        assert!((t.num(k, "t") - k as f64 * 0.01).abs() < 1e-9, "row {k} at t = {}", row["t"]);
        for c in t.header.iter().filter(|c| *c != "warnings") {
            assert!(t.num(k, c).is_finite(), "{c} = {} at row {k}", row[c]);
        }
        assert_eq!(row["warnings"], "", "row {k}");
    }
    for (b, length) in beams {
        for c in ["tip_inplane", "tip_outofplane"] {
            let m = t.max_abs(&format!("{b}.{c}"));
            assert!(m < DEFLECTION_LIMIT * length, "{b}.{c} reaches {m} m");
        }
    }
}

#[test]
fn rotor_y_up_spins_up_and_droops_by_its_static_deflection() {
    let t = simulate("rotor_y_up.toml", "1");
    assert_eq!(t.header, expected_header(&["blade_a", "blade_b"], &["ground", "hub"]));
    check_bounded(&t, 1.0, &[("blade_a", 5.0), ("blade_b", 5.0)]);
    // Gravity -9.81 along y = the blades' base z: static droop g rhoA l^4 / (8 EI).
    let stat = 9.81 * 10.0 * 5.0_f64.powi(4) / (8.0 * 1.0e6);
    for b in ["blade_a", "blade_b"] {
        let droop = (0..t.rows.len()).map(|r| -t.num(r, &format!("{b}.tip_outofplane"))).fold(0.0, f64::max);
        assert!(droop > stat && droop < 2.5 * stat, "{b}: droop {droop} m, static {stat} m");
    }
    // The motor spins the hub up about y, towards its 6 rad/s target.
    let last = t.rows.len() - 1;
    let w = t.num(last, "hub.wy");
    assert!(w > 0.5 && w < 6.0 + 1e-3, "hub rate {w} rad/s");
}

/// Rapier's default step 1/60 s is longer than the output interval: one row
/// per step, at the step's own time, drooping by the same static deflection
/// as the shipped 5 ms run, with the motor's gain warning (U2 #8: it was
/// refused). A step
/// typed to 11 digits (1/300) keeps one row per 0.01 s (U1 #16: refused).
#[test]
fn rapiers_default_step_and_a_typed_third_of_a_row_run() {
    let t = simulate_with("rotor_y_up.toml", &["--t-end", "1", "--dt", "0.0166666666667"]);
    assert_eq!(t.rows.len(), 61);
    for r in 0..t.rows.len() {
        // (t is printed to the nanosecond)
        assert!((t.num(r, "t") - r as f64 * 0.016_666_666_666_7).abs() <= 0.5e-9, "row {r}");
    }
    let stat = 9.81 * 10.0 * 5.0_f64.powi(4) / (8.0 * 1.0e6);
    let droop = (0..t.rows.len()).map(|r| -t.num(r, "blade_a.tip_outofplane")).fold(0.0, f64::max);
    assert!(droop > stat && droop < 2.5 * stat, "droop {droop} m, static {stat} m");
    // ... and its velocity motor, sized for 5 ms (an explicit gain past the
    // limit 2 at 1/60), is folded into the coupled step (flexhub-rapier's
    // theory page, "Joint motors", M4-M7): no warning on any row.
    assert!(t.rows.iter().all(|r| r["warnings"].is_empty()));
    let t = simulate_with("rotor_y_up.toml", &["--t-end", "0.5", "--dt", "0.00333333333"]);
    assert_eq!(t.rows.len(), 51);
    for r in 0..t.rows.len() {
        // Row r after 3r steps: its time 3r 0.00333333333 s, printed to the nanosecond.
        assert!((t.num(r, "t") - r as f64 * 0.009_999_999_99).abs() <= 1e-9, "row {r}");
    }
}

#[test]
fn tilting_rotor_tilts_its_shaft_and_stays_bounded() {
    let t = simulate("tilting_rotor.toml", "1");
    assert_eq!(t.header, expected_header(&["blade_a", "blade_b"], &["ground", "nacelle", "hub"]));
    check_bounded(&t, 1.0, &[("blade_a", 4.0), ("blade_b", 4.0)]);
    // The shaft (the hub's position above the tilt axis) has tilted.
    let last = t.rows.len() - 1;
    let tilt = t.num(last, "hub.z").atan2(t.num(last, "hub.y"));
    assert!(tilt > 0.1, "shaft tilt {tilt} rad");
}

#[test]
fn satellite_free_is_bounded_and_starts_with_the_momenta_of_its_numbers() {
    let t = simulate("satellite_free.toml", "1");
    let booms = ["boom_px", "boom_nx", "boom_py", "boom_ny"];
    assert_eq!(t.header, expected_header(&booms, &["bus"]));
    check_bounded(&t, 1.0, &booms.map(|b| (b, 4.0)));
    // The scene's numbers: a 1.2 x 1.0 x 0.8 m bus of 300 kg/m^3 at
    // (1, -2, 0.5) and four 4 kg booms (1 kg/m) from its faces, straight
    // and at rest relative to it at t = 0 (no elastic momenta).
    let (a, b, c) = (1.2_f64, 1.0_f64, 0.8_f64);
    let m_bus = 300.0 * a * b * c;
    let boom = |r: f64| ((r + 4.0).powi(3) - r.powi(3)) / 3.0; // int x^2 dm over a boom [kg m^2]
    let (bx, by) = (2.0 * boom(0.6), 2.0 * boom(0.5)); // booms along x, along y
    let inertia = [
        m_bus / 12.0 * (b * b + c * c) + by,
        m_bus / 12.0 * (a * a + c * c) + bx,
        m_bus / 12.0 * (a * a + b * b) + bx + by,
    ];
    let mass = m_bus + 16.0;
    let (pos, v, w) = ([1.0, -2.0, 0.5], [0.1, 0.0, -0.05], [0.05, -0.03, 0.5]);
    let p = v.map(|x| mass * x);
    let l = [
        pos[1] * p[2] - pos[2] * p[1] + inertia[0] * w[0],
        pos[2] * p[0] - pos[0] * p[2] + inertia[1] * w[1],
        pos[0] * p[1] - pos[1] * p[0] + inertia[2] * w[2],
    ];
    let tol = 8.0 * f64::from(f32::EPSILON);
    let norm = |x: [f64; 3]| x.iter().map(|v| v * v).sum::<f64>().sqrt();
    for (name, want) in [("linear_momentum", p), ("angular_momentum", l)] {
        let got = ["x", "y", "z"].map(|c| t.num(0, &format!("{name}_{c}")));
        let err = norm([got[0] - want[0], got[1] - want[1], got[2] - want[2]]) / norm(want);
        assert!(err < tol, "{name}: {got:?} against {want:?} (relative {err:e})");
    }
}

#[test]
fn robot_arm_from_mjcf_moves_its_flexible_forearm_under_gravity() {
    let t = simulate("robot_arm.toml", "1");
    assert_eq!(t.header, expected_header(&["flex_forearm"], &["base", "upper_arm", "forearm"]));
    check_bounded(&t, 1.0, &[("flex_forearm", 1.5)]);
    // Gravity -z (the MJCF file's) along the beam's base z: it droops.
    let last = t.rows.len() - 1;
    assert!(t.num(last, "flex_forearm.tip_outofplane") < 0.0);
    // The shoulder's velocity motor turns the arm about z.
    assert!(t.num(last, "upper_arm.wz") > 0.1, "shoulder rate {}", t.num(last, "upper_arm.wz"));
}

#[test]
fn blade_strike_knocks_the_free_box_away() {
    let t = simulate("blade_strike.toml", "0.6");
    let bodies = ["ground", "floor", "hub", "box"];
    assert_eq!(t.header, expected_header(&["blade_a", "blade_b"], &bodies));
    check_bounded(&t, 0.6, &[("blade_a", 5.0), ("blade_b", 5.0)]);
    // The box rests until blade_a reaches it (0.5 rad ahead at 2 rad/s,
    // less its half width: about 0.2 s), then moves off.
    assert!(t.num(10, "box.vx").abs() + t.num(10, "box.vz").abs() < 1e-2);
    let last = t.rows.len() - 1;
    let speed = t.num(last, "box.vx").hypot(t.num(last, "box.vz"));
    assert!(speed > 1.0, "box speed {speed} m/s");
    // The strike bent the blade in the plane of rotation.
    assert!(t.max_abs("blade_a.tip_inplane") > 1e-2);
}

/// The shoulder rate of `robot_arm.toml` (the scene's comment gives these
/// figures; U6, issue 14, L7: it said "drives the arm towards 1 rad/s",
/// and the arm reached 0.45 rad/s at 3 s) and of the same arm without its
/// beam, at `times` \[s\], with the arm's inertias at the start: the upper
/// arm's own about its centre and the whole arm's about the shoulder axis
/// (rapier's mass properties, beam folded in) \[kg m^2\].
fn shoulder_rates(with_beam: bool, times: &[f64]) -> (Vec<f64>, f64, f64) {
    use flexhub_scene::Simulation;
    let text = std::fs::read_to_string(format!("{SCENES}/robot_arm.toml")).expect("reads");
    let text =
        if with_beam { text.clone() } else { text[..text.find("[[beam]]").expect("a beam")].to_string() };
    let mut sim = Simulation::from_toml_str(&text, std::path::Path::new(SCENES)).expect("loads");
    let body = |sim: &Simulation, name: &str| sim.body_names.iter().find(|(n, _)| n == name).expect(name).1;
    let (upper, fore) = (body(&sim, "upper_arm"), body(&sim, "forearm"));
    let shoulder = sim.world.bodies[upper].translation();
    // (the bodies start unturned: their frames' z is the hinges' world z)
    let about_z = |h: flexhub_rapier::rapier::prelude::RigidBodyHandle| {
        let rb = &sim.world.bodies[h];
        let own = f64::from(rb.mass_properties().local_mprops.reconstruct_inertia_matrix().z_axis.z);
        let d = rb.center_of_mass() - shoulder;
        (own, own + f64::from(rb.mass()) * f64::from(d.x * d.x + d.y * d.y))
    };
    let k = sim.body_names.iter().position(|(n, _)| n == "upper_arm").expect("upper_arm");
    let (link, upper_j) = about_z(upper);
    let total = upper_j + about_z(fore).1;
    let mut rates = Vec::new();
    let mut next = times.iter().peekable();
    sim.run(*times.last().expect("times"), |row| {
        if next.peek().is_some_and(|&&t| (row.t - t).abs() < 1e-9) {
            next.next();
            rates.push(row.bodies[k][12]); // `upper_arm.wz`
        }
        Ok(())
    })
    .expect("runs");
    (rates, link, total)
}

#[test]
fn robot_arms_shoulder_reaches_the_rates_its_comment_gives() {
    let (rates, link, total) = shoulder_rates(true, &[3.0, 6.0, 12.0]);
    let (rigid, _, rigid_total) = shoulder_rates(false, &[3.0]);
    let tau = 6.0 / ((1.0 - rates[1]) / (1.0 - rates[2])).ln();
    // rapier's fraction per 5 ms step with 4 substeps (M1): f = s / (1 + s), s = h / 4 * 20
    let s: f64 = 0.005 / 4.0 * 20.0;
    let g = 1.0 - (1.0 - s / (1.0 + s)).powi(4);
    println!(
        "shoulder rate {rates:?} (tau {tau:.3} s, M1 estimate {:.3} s), without the beam {rigid:?}; \
         inertias: link {link:.4}, arm {total:.3}, without the beam {rigid_total:.3} kg m^2; G/J_link {g:.4}",
        0.005 * total / (g * link)
    );
    // The figures, to the digits the comment prints them with.
    let near = |x: f64, printed: f64, half_unit: f64| (x - printed).abs() <= half_unit;
    assert!(
        near(rates[0], 0.45, 0.005) && near(rates[1], 0.69, 0.005) && near(rates[2], 0.90, 0.005),
        "{rates:?}"
    );
    assert!(near(tau, 5.2, 0.05), "{tau}");
    assert!(near(rigid[0], 0.52, 0.005), "{rigid:?}");
    assert!(near(g, 0.094, 0.0005) && near(link, 0.57, 0.005), "{g} {link}");
    assert!(near(total, 60.5, 0.05) && near(rigid_total, 47.3, 0.05), "{total} {rigid_total}");
    assert!(near(0.005 * total / (g * link), 5.6, 0.05), "the estimate");
}
