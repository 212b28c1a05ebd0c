//! The spin-up as a picture that moves (`spinup_animation.svg`): the
//! deformed centrelines of the Linear and the Stiffened modal beams and
//! of a rapier link chain in the hub frame at `Omega_s` = 6 rad/s, every
//! 0.1 s of the manoeuvre, deflection scaled. A self-contained SVG whose
//! SMIL `<animate>` elements play in any browser (and in the report's
//! Markdown viewer); `scripts/check_animation.sh` screenshots it in
//! headless Chromium at two times and checks that the pictures differ.

use crate::families::chains::RapierLinkChain;
use crate::families::{settings, FamilyError};
use crate::output::Report;
use crate::ReportError;
use flexhub_beam::{spinup_observed, CentrelineTable, Model, Scene};
use flexhub_rapier_chain::{spinup_observed as chain_spinup_observed, RapierChain};
use std::fmt::Write as _;

/// The spin rate animated \[rad/s\].
pub const OMEGA_S: f64 = 6.0;
/// Rows (0.01 s each) between frames.
const ROWS_PER_FRAME: usize = 10;
/// Points of a modal beam's centreline.
const POINTS: usize = 21;
/// Links of the animated chain.
const LINKS: usize = 16;
/// The largest Stiffened deflection is drawn at this fraction of the length.
const DRAWN_PEAK: f64 = 0.3;
/// A drawn deflection is clipped at this fraction of the picture's half
/// height, and a point's radius to the straight beam's span (the Linear
/// model diverges and leaves the picture).
const CLIP: f64 = 0.9;

/// One curve's frames: hub-frame `(x, y)` points of its centreline \[m\].
struct Curve {
    label: String,
    colour: &'static str,
    frames: Vec<Vec<(f64, f64)>>,
}

/// The chain's centreline from its hinge angles: straight from the hub
/// to the first hinge, then each link turned by the sum of the hinge
/// rotations up to it, to the tip.
#[must_use]
pub fn chain_centreline(radii: &[f64], tip: f64, angles: &[f64]) -> Vec<(f64, f64)> {
    let Some(&r0) = radii.first() else { return Vec::new() };
    let mut points = vec![(r0, 0.0)];
    let (mut theta, mut p) = (0.0, (r0, 0.0));
    let ends = radii.iter().skip(1).copied().chain(std::iter::once(tip));
    for ((r_from, r_to), q) in radii.iter().copied().zip(ends).zip(angles) {
        theta += q;
        p = (p.0 + (r_to - r_from) * theta.cos(), p.1 + (r_to - r_from) * theta.sin());
        points.push(p);
    }
    points
}

fn modal_curve(scene: &Scene, model: Model, label: &str, colour: &'static str) -> Result<Curve, FamilyError> {
    let mut frames = Vec::new();
    let (mut table, mut row): (Option<CentrelineTable>, usize) = (None, 0);
    spinup_observed(scene, model, 1e-3, scene.spinup.t_end, 4, |beam| {
        if row % ROWS_PER_FRAME == 0 {
            let t = match &table {
                Some(t) => t,
                None => table.insert(CentrelineTable::new(beam, POINTS - 1)?),
            };
            frames.push(t.nodes(beam.state().q.as_slice()).iter().map(|p| (p.x, p.y)).collect());
        }
        row += 1;
        Ok(())
    })?;
    Ok(Curve { label: label.into(), colour, frames })
}

fn chain_curve(scene: &Scene) -> Result<Curve, FamilyError> {
    let setting = RapierLinkChain::new(LINKS, settings::RAPIER_DT);
    let spec = setting.scene_chain(scene)?;
    let mut frames = Vec::new();
    let mut row = 0;
    chain_spinup_observed(
        &spec,
        &scene.profile(),
        settings::RAPIER_DT,
        scene.spinup.t_end,
        |c: &RapierChain| {
            if row % ROWS_PER_FRAME == 0 {
                let (radii, tip) = c.radii();
                frames.push(chain_centreline(radii, tip, &c.hinge_angles()));
            }
            row += 1;
            Ok(())
        },
    )?;
    Ok(Curve { label: format!("rapier chain N={LINKS}"), colour: "#2ca02c", frames })
}

/// The SVG text: one polyline per curve, its `points` animated through the
/// frames; a bar that grows with time.
fn svg(curves: &[Curve], length: f64, hub: f64, seconds: f64) -> String {
    let (w, h, margin) = (900.0, 420.0, 40.0);
    let sx = (w - 2.0 * margin) / (hub + length);
    let peak = curves
        .iter()
        .filter(|c| c.label.starts_with("Stiffened"))
        .flat_map(|c| c.frames.iter().flatten())
        .fold(0.0_f64, |m, p| m.max(p.1.abs()));
    let scale = if peak > 0.0 { DRAWN_PEAK * length / peak } else { 1.0 };
    let to_px = |(x, y): (f64, f64)| {
        let x = if x.is_finite() { x.clamp(0.0, hub + length) } else { hub + length };
        let y = if y.is_finite() { y * scale * sx } else { f64::INFINITY };
        (margin + x * sx, h / 2.0 - y.clamp(-CLIP * h / 2.0, CLIP * h / 2.0))
    };
    let frame_points = |f: &[(f64, f64)]| {
        f.iter().map(|&p| to_px(p)).map(|(x, y)| format!("{x:.1},{y:.1}")).collect::<Vec<_>>().join(" ")
    };
    let mut s = format!(
        "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"{w}\" height=\"{h}\" viewBox=\"0 0 {w} {h}\">\n\
         <rect width=\"{w}\" height=\"{h}\" fill=\"white\"/>\n\
         <text x=\"{margin}\" y=\"22\" font-family=\"sans-serif\" font-size=\"15\">Kane spin-up, Omega_s = {OMEGA_S} rad/s, \
         hub frame, lateral deflection x{scale:.1} (clipped at the frame), 0 to {seconds} s in {seconds} s</text>\n\
         <line x1=\"{margin}\" y1=\"{}\" x2=\"{}\" y2=\"{}\" stroke=\"#bbb\" stroke-dasharray=\"4 4\"/>\n",
        h / 2.0,
        w - margin,
        h / 2.0
    );
    for (k, c) in curves.iter().enumerate() {
        let Some(first) = c.frames.first() else { continue };
        let values: Vec<String> = c.frames.iter().map(|f| frame_points(f)).collect();
        let _ = write!(
            s,
            "<polyline fill=\"none\" stroke=\"{}\" stroke-width=\"2.5\"{} points=\"{}\">\
             <animate attributeName=\"points\" dur=\"{seconds}s\" repeatCount=\"indefinite\" values=\"{}\"/></polyline>\n\
             <text x=\"{}\" y=\"{}\" font-family=\"sans-serif\" font-size=\"13\" fill=\"{}\">{}</text>\n",
            c.colour,
            // The Stiffened beam and the chain lie on top of each other: the later curve dashed.
            if k + 1 == curves.len() { " stroke-dasharray=\"9 6\"" } else { "" },
            frame_points(first),
            values.join(";"),
            margin,
            46.0 + 18.0 * k as f64,
            c.colour,
            c.label
        );
    }
    let _ = write!(
        s,
        "<rect x=\"{margin}\" y=\"{}\" width=\"0\" height=\"6\" fill=\"#555\">\
         <animate attributeName=\"width\" from=\"0\" to=\"{}\" dur=\"{seconds}s\" repeatCount=\"indefinite\"/></rect>\n</svg>\n",
        h - 20.0,
        w - 2.0 * margin
    );
    s
}

/// Runs the three curves and writes `spinup_animation.svg`; returns the
/// Markdown that shows it.
///
/// # Errors
/// A run's error, or the file's.
pub fn write(report: &Report, base: &Scene) -> Result<String, ReportError> {
    let scene = base.with_omega_s(OMEGA_S);
    let curves = [
        modal_curve(&scene, Model::Linear, "Linear static n=4", "#d62728")?,
        chain_curve(&scene)?,
        modal_curve(&scene, Model::Stiffened, "Stiffened static n=4 (dashed)", "#1f77b4")?,
    ];
    let text = svg(&curves, scene.beam.length, scene.beam.hub_radius, scene.spinup.t_end);
    let path = report.path("spinup_animation.svg");
    std::fs::write(&path, text).map_err(|source| ReportError::Io { path, source })?;
    Ok(format!(
        "**Animation** (`spinup_animation.svg`, plays in a browser): the deformed centrelines of the Linear \
         and the Stiffened beams (n = 4, 1 ms) and of the rapier chain (N = {LINKS}) in the hub frame at Omega_s = \
         {OMEGA_S} rad/s, one frame per {} s; the Linear beam leaves the picture as it diverges.\n\n\
         ![Kane spin-up animation](spinup_animation.svg)\n\n",
        ROWS_PER_FRAME as f64 * 0.01
    ))
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_straight_chain_is_straight_and_a_bent_one_turns() {
        let straight = chain_centreline(&[0.0, 1.0, 2.0], 3.0, &[0.0, 0.0, 0.0]);
        assert_eq!(straight, vec![(0.0, 0.0), (1.0, 0.0), (2.0, 0.0), (3.0, 0.0)]);
        let q = std::f64::consts::FRAC_PI_2;
        let bent = chain_centreline(&[0.0, 1.0], 2.0, &[0.0, q]);
        assert!((bent[2].0 - 1.0).abs() < 1e-15 && (bent[2].1 - 1.0).abs() < 1e-15, "{bent:?}");
    }

    /// The centreline drawn from the hinge angles ends where rapier puts
    /// the tip (f32 bodies: to a few f32 ulps of the 10 m length).
    #[test]
    fn the_drawn_chain_ends_at_rapiers_tip() {
        let scene = crate::families::kane_scene().unwrap().with_omega_s(OMEGA_S);
        let spec = RapierLinkChain::new(8, settings::RAPIER_DT).scene_chain(&scene).unwrap();
        let x0 = spec.hub_radius + spec.length;
        let mut drawn = Vec::new();
        let rows =
            chain_spinup_observed(&spec, &scene.profile(), settings::RAPIER_DT, 3.0, |c: &RapierChain| {
                let (radii, tip) = c.radii();
                drawn.push(*chain_centreline(radii, tip, &c.hinge_angles()).last().unwrap());
                Ok(())
            })
            .unwrap();
        assert!(rows.last().unwrap().tip_inplane.abs() > 1e-2, "the chain must bend");
        let tol = 64.0 * f64::from(f32::EPSILON) * x0;
        for (r, d) in rows.iter().zip(&drawn) {
            assert!((d.1 - r.tip_inplane).abs() < tol && (d.0 - x0 - r.tip_axial).abs() < tol, "{r:?} {d:?}");
        }
    }
}
