//! A free two-blade rotor strikes a box: the blades of
//! `models/contact_rotor.toml` (5 m, hub radius 0.3 m) hooked to a dynamic
//! hub on a revolute joint spinning at `omega_s` = 2 rad/s (tip speed
//! 10.6 m/s), each carrying a chain of parry capsules of radius 0.05 m
//! ([`flexhub_rapier::contact`]); a 20 kg cube sits at radius 4.3 m in
//! blade 0's path, free (default) or fixed (`--fixed`). Game steps,
//! `dt = 1/60`, for the scene's `t_end`.
//!
//! Writes `contact_rotor.csv` (per step: time, hub rate, blade tip
//! deflections, total contact force, deepest penetration, rotor and box
//! axial momenta, energy) and `contact_rotor.svg` (contact force and tip
//! deflection against time, and a top view of the bent blade at the
//! peak force) into the output folder (default: the current one).
//!
//! `cargo run --release -p flexhub-rapier --example contact_rotor [-- [--fixed] [OUT_DIR]]`
use flexhub_beam::Scene;
use flexhub_rapier::contact::{FlexBodyShape, FlexContactSet, FlexContactSettings};
use flexhub_rapier::flex_body::FlexBodySet;
use flexhub_rapier::rapier::prelude::*;
use std::fmt::Write as _;

const DT: Real = 1.0 / 60.0;
const BOX_RADIUS: Real = 4.3;
const BOX_ANGLE: Real = 0.5;

struct Row {
    t: f64,
    omega: f64,
    tips: [f64; 2],
    force: f64,
    depth: f64,
    rotor_momentum: f64,
    box_momentum: f64,
    energy: f64,
}

fn main() -> Result<(), Box<dyn std::error::Error>> {
    let args: Vec<String> = std::env::args().skip(1).collect();
    let fixed = args.iter().any(|a| a == "--fixed");
    let out =
        std::path::PathBuf::from(args.iter().find(|a| !a.starts_with("--")).map_or(".", String::as_str));
    std::fs::create_dir_all(&out)?;
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/contact_rotor.toml"))?;
    let omega0 = scene.spinup.omega_s as Real;

    // No gravity (the rotor plane is horizontal); the hub spins at omega0
    // on a revolute joint about world z to a fixed ground body.
    let mut world = PhysicsWorld::new();
    world.gravity = Vector::ZERO;
    world.integration_parameters.dt = DT;
    let ground = world.insert_body(RigidBodyBuilder::fixed());
    let hub = world.insert_body(
        RigidBodyBuilder::dynamic()
            .angvel(Vector::new(0.0, 0.0, omega0))
            .gyroscopic_forces_enabled(false)
            .can_sleep(false),
    );
    world.insert_impulse_joint(ground, hub, RevoluteJointBuilder::new(Vector::Z));
    world.insert_collider(ColliderBuilder::cylinder(0.2, 0.5).density(500.0), Some(hub));
    let mut beams = FlexBodySet::new();
    let mut contacts = FlexContactSet::new(FlexContactSettings::default())?;
    let mut blades = Vec::new();
    for angle in [0.0, std::f64::consts::PI as Real] {
        let beam = scene.beam_builder().modes(4).build()?;
        let frame = Pose::from_rotation(Rotation::from_rotation_z(angle));
        let h = beams.insert(beam, hub, frame, &mut world.bodies, &world.colliders)?;
        contacts.insert(&beams, &world.bodies, h, FlexBodyShape::new(0.05))?;
        blades.push(h);
    }
    let body = if fixed {
        RigidBodyBuilder::fixed()
    } else {
        RigidBodyBuilder::dynamic().gyroscopic_forces_enabled(false).can_sleep(false)
    };
    let block = world.insert_body(
        body.translation(Vector::new(BOX_RADIUS * BOX_ANGLE.cos(), BOX_RADIUS * BOX_ANGLE.sin(), 0.0))
            .rotation(Vector::new(0.0, 0.0, BOX_ANGLE)),
    );
    world.insert_collider(ColliderBuilder::cuboid(0.5, 0.5, 0.5).density(20.0), Some(block));

    let mut rows = Vec::new();
    let mut peak = (0.0, Vec::new(), Pose::IDENTITY);
    let steps = (scene.spinup.t_end as Real / DT).round() as usize;
    for k in 1..=steps {
        contacts.step_world(&mut beams, &mut world)?;
        let cs = contacts.contacts();
        let force: f64 = cs.iter().map(|c| c.force).sum();
        let depth = cs.iter().map(|c| c.depth).fold(0.0, f64::max);
        let potential: f64 = cs.iter().map(|c| c.potential_energy()).sum();
        if force > peak.0 {
            let nodes = contacts.geometry(blades[0]).map(|g| g.world_nodes().to_vec()).unwrap_or_default();
            peak = (force, nodes, *world.bodies[block].position());
        }
        let b = &world.bodies[block];
        let (c, v, w) = (b.center_of_mass(), b.linvel() * b.mass(), b.angvel());
        let iw = b.mass_properties().effective_angular_inertia() * w;
        let box_momentum = f64::from(c.x * v.y - c.y * v.x + iw.z);
        let box_energy = 0.5 * f64::from(b.linvel().length_squared() * b.mass() + w.dot(iw));
        rows.push(Row {
            t: f64::from(k as Real * DT),
            omega: f64::from(world.bodies[hub].angvel().z),
            tips: [beams[blades[0]].beam().tip_deflection()[1], beams[blades[1]].beam().tip_deflection()[1]],
            force,
            depth,
            rotor_momentum: beams.axial_momentum(hub, &world.bodies).unwrap_or(f64::NAN),
            box_momentum,
            energy: beams.energy(hub, &world.bodies).unwrap_or(f64::NAN) + box_energy + potential,
        });
    }

    let mut csv = String::from(
        "t_s,hub_rate_rad_s,tip_v0_m,tip_v1_m,contact_force_n,max_depth_m,rotor_momentum_kg_m2_s,box_momentum_kg_m2_s,energy_j\n",
    );
    for r in &rows {
        writeln!(
            csv,
            "{:.5},{:.6},{:.6},{:.6},{:.3},{:.5},{:.4},{:.4},{:.4}",
            r.t, r.omega, r.tips[0], r.tips[1], r.force, r.depth, r.rotor_momentum, r.box_momentum, r.energy
        )?;
    }
    std::fs::write(out.join("contact_rotor.csv"), csv)?;
    let title = format!(
        "Rotor blade strikes a {} box (dt = 1/60 s, tip speed {:.1} m/s)",
        if fixed { "fixed" } else { "free" },
        scene.spinup.omega_s * (scene.beam.hub_radius + scene.beam.length)
    );
    std::fs::write(out.join("contact_rotor.svg"), svg(&title, &rows, &peak.1, &peak.2))?;
    let first = &rows[0];
    let last = rows.last().expect("at least one step");
    println!(
        "{} box: peak contact force {:.0} N, deepest penetration {:.3} m, steps in contact {}",
        if fixed { "fixed" } else { "free" },
        rows.iter().map(|r| r.force).fold(0.0, f64::max),
        rows.iter().map(|r| r.depth).fold(0.0, f64::max),
        rows.iter().filter(|r| r.force > 0.0).count()
    );
    println!(
        "axial momentum rotor + box: {:.4} -> {:.4} kg m^2/s; energy {:.2} -> {:.2} J (max {:.2})",
        first.rotor_momentum + first.box_momentum,
        last.rotor_momentum + last.box_momentum,
        first.energy,
        last.energy,
        rows.iter().map(|r| r.energy).fold(0.0, f64::max)
    );
    println!(
        "wrote {} and {}",
        out.join("contact_rotor.csv").display(),
        out.join("contact_rotor.svg").display()
    );
    Ok(())
}

/// A hand-written SVG: two time plots and a top view.
fn svg(title: &str, rows: &[Row], blade: &[Vector], block: &Pose) -> String {
    let (w, h) = (900.0, 620.0);
    let mut s = format!(
        "<svg xmlns='http://www.w3.org/2000/svg' width='{w}' height='{h}' font-family='sans-serif' font-size='12'>\n\
         <rect width='100%' height='100%' fill='white'/>\n\
         <text x='20' y='22' font-size='15'>{title}</text>\n"
    );
    let t_max = rows.last().map_or(1.0, |r| r.t);
    let panel = |s: &mut String, y0: f64, title: &str, unit: &str, series: &[(&str, Vec<f64>)]| {
        let (x0, pw, ph) = (95.0, 460.0, 220.0);
        let lo = series.iter().flat_map(|(_, v)| v.iter().copied()).fold(0.0, f64::min);
        let hi = series.iter().flat_map(|(_, v)| v.iter().copied()).fold(0.0, f64::max);
        let span = if hi > lo { hi - lo } else { 1.0 };
        let _ = writeln!(s, "<rect x='{x0}' y='{y0}' width='{pw}' height='{ph}' fill='none' stroke='#888'/>");
        let _ = writeln!(s, "<text x='{x0}' y='{}'>{title}</text>", y0 - 6.0);
        let _ =
            writeln!(s, "<text x='{}' y='{}' text-anchor='end'>{hi:.4} {unit}</text>", x0 - 4.0, y0 + 10.0);
        let _ = writeln!(s, "<text x='{}' y='{}' text-anchor='end'>{lo:.3} {unit}</text>", x0 - 4.0, y0 + ph);
        let _ = writeln!(
            s,
            "<text x='{}' y='{}' text-anchor='end'>t = {t_max:.1} s</text>",
            x0 + pw,
            y0 + ph + 14.0
        );
        let zero = y0 + ph * (hi / span);
        let _ = writeln!(s, "<line x1='{x0}' y1='{zero:.1}' x2='{}' y2='{zero:.1}' stroke='#ccc'/>", x0 + pw);
        for (i, (name, v)) in series.iter().enumerate() {
            let color = ["#c0392b", "#2471a3", "#27ae60"][i % 3];
            let pts: Vec<String> = rows
                .iter()
                .zip(v)
                .map(|(r, y)| format!("{:.1},{:.1}", x0 + pw * r.t / t_max, y0 + ph * (hi - y) / span))
                .collect();
            let _ = writeln!(
                s,
                "<polyline fill='none' stroke='{color}' stroke-width='1.5' points='{}'/>",
                pts.join(" ")
            );
            let _ = writeln!(
                s,
                "<text x='{}' y='{}' fill='{color}'>{name}</text>",
                x0 + 10.0,
                y0 + 16.0 + 14.0 * i as f64
            );
        }
    };
    panel(
        &mut s,
        60.0,
        "Total contact force on the beams",
        "N",
        &[("force", rows.iter().map(|r| r.force).collect())],
    );
    panel(
        &mut s,
        350.0,
        "In-plane tip deflection",
        "m",
        &[
            ("blade 0 (strikes)", rows.iter().map(|r| r.tips[0]).collect()),
            ("blade 1", rows.iter().map(|r| r.tips[1]).collect()),
        ],
    );
    // Top view at the peak force: the blade's capsule axes and the box, 1 m = 50 px.
    let (cx, cy, scale) = (600.0, 560.0, 50.0);
    let _ = writeln!(s, "<text x='{}' y='60'>Top view at the peak force (blade 0, box)</text>", cx);
    let to = |x: Real, y: Real| (cx + scale * f64::from(x), cy - scale * f64::from(y));
    let pts: Vec<String> =
        blade.iter().map(|p| to(p.x, p.y)).map(|(x, y)| format!("{x:.1},{y:.1}")).collect();
    let _ = writeln!(
        s,
        "<polyline fill='none' stroke='#2471a3' stroke-width='{:.1}' stroke-linecap='round' points='{}'/>",
        0.1 * scale,
        pts.join(" ")
    );
    let corners: Vec<String> = [(-0.5, -0.5), (0.5, -0.5), (0.5, 0.5), (-0.5, 0.5)]
        .iter()
        .map(|&(x, y)| block.transform_point(Vector::new(x, y, 0.0)))
        .map(|p| to(p.x, p.y))
        .map(|(x, y)| format!("{x:.1},{y:.1}"))
        .collect();
    let _ = writeln!(s, "<polygon fill='#f5b7b1' stroke='#c0392b' points='{}'/>", corners.join(" "));
    let (hx, hy) = to(0.0, 0.0);
    let _ = writeln!(s, "<circle cx='{hx:.1}' cy='{hy:.1}' r='{:.1}' fill='#aaa'/>", 0.3 * scale);
    s.push_str("</svg>\n");
    s
}
