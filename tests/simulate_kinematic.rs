//! Invariant: on a kinematic host the CSV's momenta count the beam's own
//! mass moving with its host (U4, issue 14, M5: a 50 kg blade on a
//! kinematic ball at 3 m/s and 4 rad/s showed `linear_momentum_x` = 0.339,
//! the 0.113 kg ball's alone). At t = 0 the beam is undeformed, so the
//! momenta are the ball's plus the line of mass's, in closed form: a
//! uniform beam of `rho_a` from `r` to `r + L` along x, its base origin
//! at the ball's centre moving at `v`, spinning at `w` about y:
//! `P = m v + S (w x e_x)`, `L_y = w I2` about the origin on the axis
//! (`S = rho_a ((r + L)^2 - r^2) / 2`, `I2 = rho_a ((r + L)^3 - r^3) / 3`).
//! Rapier holds the velocities in `f32`: checked to 1e-6 relative.

use flexhub_scene::Simulation;

const SCENE: &str = r#"
[world]
t_end = 0.01

[[body]]
name = "hub"
type = "kinematic"
shape = "ball"
radius = 0.3
density = 1.0
linvel = [3.0, 0.0, 0.0]
angvel = [0.0, 4.0, 0.0]

[[beam]]
name = "blade"
host = "hub"
axis = [0.0, 1.0, 0.0]
direction = [1.0, 0.0, 0.0]
[beam.properties]
length = 5.0
rho_a = 10.0
ei = 1.0e6
hub_radius = 0.3
"#;

#[test]
fn a_kinematic_hosts_momenta_count_its_beams_mass() {
    let mut sim = Simulation::from_toml_str(SCENE, std::path::Path::new(".")).expect("loads");
    let row = sim.row();
    let (rho, r, len, v, w): (f64, f64, f64, f64, f64) = (10.0, 0.3, 5.0, 3.0, 4.0);
    let ball = 1.0 * 4.0 / 3.0 * std::f64::consts::PI * 0.3_f64.powi(3);
    let (m, s, i2) =
        (rho * len, rho * ((r + len).powi(2) - r * r) / 2.0, rho * ((r + len).powi(3) - r.powi(3)) / 3.0);
    // w e_y x e_x = -w e_z
    let p = [(m + ball) * v, 0.0, -w * s];
    let close = |a: f64, b: f64, scale: f64| (a - b).abs() <= 1e-6 * scale;
    let scale = p[0].abs().max(p[2].abs());
    for k in 0..3 {
        assert!(close(row.linear_momentum[k], p[k], scale), "P {:?} against {p:?}", row.linear_momentum);
    }
    // about y: the beam's w I2 (the ball's own spin, 2/5 m r^2 w, is
    // 1e-3 of it and is rapier's: both counted)
    let ly = w * i2 + 0.4 * ball * 0.09 * w;
    assert!(close(row.angular_momentum[1], ly, ly), "L_y {} against {ly}", row.angular_momentum[1]);
}
