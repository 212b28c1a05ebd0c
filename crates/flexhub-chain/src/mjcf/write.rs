//! The MJCF writer: a [`ChainSpec`] as a chain of nested bodies on a hub.
//!
//! Pure Rust; the output is a deterministic string (the golden files in
//! `models/` are checked byte for byte).
//!
//! # Geometry
//! ```text
//! world ── hub (hinge z, huge armature) ── link 0 ── link 1 ── ... ── link N-1
//!          origin                  x = R      x = R + h            x = R + (N-1) h
//! ```
//! The beam lies along the hub's `x` axis, root at the rim `x = R`. Body
//! `link<k>` is segment `k` of [`ChainSpec::segments`], its hinge `j<k>` at
//! its inner end (the cell-midpoint scheme's stub `link0` has none); a site
//! `tip` marks the free end. Hinge axes: `z` (parallel to the spin axis)
//! for in-plane bending, `y` (tangential) for out-of-plane bending. No
//! geoms, hence no collisions; gravity is off unless requested. The tip
//! mass is merged into the last link's `<inertial>` (parallel-axis
//! theorem) so it costs no nesting. A chain with a section table
//! ([`ChainSpec::table`]) writes each link's own mass, centre of mass,
//! inertia and spring; the header says so.
//!
//! # Hub
//! The hub is a body of the beam's mass on a `z` hinge with armature
//! `armature_ratio * J` (`J` = the rigid beam's inertia about the axis,
//! [`ChainSpec::axial_inertia`]), so the beam's reaction changes the hub
//! rate only at relative order `1 / armature_ratio` (default `1e8`); a
//! driver (flexhub-mujoco's `drive`) applies the torque that prescribes its
//! angle. Time step, integrator and gravity are MuJoCo `<option>`s
//! ([`MjcfOptions`]); a reader that prescribes the hub itself (the rapier
//! chain) ignores them.

use std::fmt::Write as _;

use crate::spec::{ChainSpec, Discretisation, Section, DERIVED_OVERFLOW};
use crate::{ChainError, Plane};
use flexhub_check::ParamError;

/// MuJoCo's integrators, as MJCF names them (`<option integrator=>`).
#[derive(Debug, Clone, Copy, PartialEq, Eq, Hash, Default)]
pub enum Integrator {
    /// `Euler`: semi-implicit (symplectic) Euler, velocity first.
    #[default]
    Euler,
    /// `RK4`: classical fourth-order Runge-Kutta.
    Rk4,
    /// `implicit`: implicit in velocity-dependent forces.
    Implicit,
}

impl Integrator {
    /// The MJCF attribute value (`<option integrator="..."/>`).
    #[must_use]
    pub fn mjcf_name(self) -> &'static str {
        match self {
            Integrator::Euler => "Euler",
            Integrator::Rk4 => "RK4",
            Integrator::Implicit => "implicit",
        }
    }
}

/// What an MJCF file carries besides the chain: MuJoCo's simulation
/// options and the hub's armature.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct MjcfOptions {
    /// Time step written into the model \[s\].
    pub timestep: f64,
    /// Integrator written into the model.
    pub integrator: Integrator,
    /// Hub armature over the rigid beam's axial inertia `J`.
    pub armature_ratio: f64,
    /// Gravity \[m/s^2\], world frame (spin axis is `z`).
    pub gravity: [f64; 3],
}

/// Ratio of the default time step to the estimated stability limit.
const DT_SAFETY: f64 = 0.25;

impl MjcfOptions {
    /// The defaults for `spec`: a quarter of semi-implicit Euler's limit
    /// `2 / omega_max` ([`ChainSpec::omega_max_estimate`]), Euler, hub
    /// armature `1e8 J`, no gravity.
    #[must_use]
    pub fn for_chain(spec: &ChainSpec) -> Self {
        Self {
            timestep: default_timestep(spec),
            integrator: Integrator::Euler,
            armature_ratio: 1e8,
            gravity: [0.0; 3],
        }
    }

    /// Checks every field against `spec`.
    ///
    /// # Errors
    /// [`ChainError::InvalidParameter`] for a non-finite or non-positive
    /// time step or armature ratio, non-finite gravity, or a hub armature
    /// that overflows.
    pub fn validate(&self, spec: &ChainSpec) -> Result<(), ChainError> {
        flexhub_check::positive("armature_ratio", self.armature_ratio)?;
        flexhub_check::all_finite("gravity", &self.gravity)?;
        let armature = self.armature_ratio * spec.axial_inertia();
        if !(armature.is_finite() && armature > 0.0) {
            return Err(ParamError::rule("hub armature armature_ratio J", armature, DERIVED_OVERFLOW).into());
        }
        flexhub_check::positive("timestep", self.timestep)?;
        Ok(())
    }
}

/// `DT_SAFETY` (1/4) of semi-implicit Euler's limit `2 / omega_max` \[s\].
#[must_use]
pub fn default_timestep(spec: &ChainSpec) -> f64 {
    DT_SAFETY * 2.0 / spec.omega_max_estimate()
}

impl ChainSpec {
    /// The MJCF document of the chain with `options` (module docs).
    ///
    /// # Errors
    /// As [`ChainSpec::validate`] and [`MjcfOptions::validate`].
    pub fn to_mjcf(&self, options: &MjcfOptions) -> Result<String, ChainError> {
        self.validate()?;
        options.validate(self)?;
        Ok(write(self, options))
    }
}

fn write(spec: &ChainSpec, options: &MjcfOptions) -> String {
    let j = spec.axial_inertia();
    let (plane, axis) = match spec.plane {
        Plane::InPlane => ("inplane", "0 0 1"),
        Plane::OutOfPlane => ("outofplane", "0 1 0"),
    };
    let section = match spec.section {
        Section::Cylinder { radius } => num(radius),
        Section::Line => "line".to_owned(),
    };
    let n = spec.links;
    let mut s = String::new();
    let mut w = |line: String| {
        s.push_str(&line);
        s.push('\n');
    };
    let close = if spec.table.is_some() { "" } else { " -->" };
    w("<!-- Generated by flexhub-chain (ChainSpec::to_mjcf); do not edit.".into());
    w(format!(
        "     plane={plane} N={n} l={} rhoA={} EI={} R={} M={} r={section} scheme={} armature_ratio={}{close}",
        num(spec.length),
        num(spec.rho_a),
        num(spec.ei),
        num(spec.hub_radius),
        num(spec.tip_mass),
        spec.discretisation.name(),
        num(options.armature_ratio)
    ));
    if let Some(t) = &spec.table {
        w(format!(
            "     section table of {} stations: per-link masses, inertias and springs (rhoA, EI above: root values) -->",
            t.stations().len()
        ));
    }
    w(format!("<mujoco model=\"flexhub_chain_{plane}_N{n}\">"));
    w("  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>".into());
    let g = options.gravity;
    w(format!(
        "  <option timestep=\"{}\" integrator=\"{}\" gravity=\"{} {} {}\"/>",
        num(options.timestep),
        options.integrator.mjcf_name(),
        num(g[0]),
        num(g[1]),
        num(g[2])
    ));
    w("  <worldbody>".into());
    w("    <body name=\"hub\" pos=\"0 0 0\">".into());
    w(format!(
        "      <joint name=\"hub\" type=\"hinge\" axis=\"0 0 1\" armature=\"{}\"/>",
        num(options.armature_ratio * j)
    ));
    w(format!(
        "      <inertial pos=\"0 0 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>",
        num(spec.beam_mass()),
        num(j),
        num(j),
        num(j)
    ));
    let segments = spec.segments();
    let mut pos = spec.hub_radius;
    for (k, seg) in segments.iter().enumerate() {
        let ind = "  ".repeat(k + 3);
        w(format!("{ind}<body name=\"link{k}\" pos=\"{} 0 0\">", num(pos)));
        if let Some(c) = seg.stiffness {
            w(format!(
                "{ind}  <joint name=\"j{k}\" type=\"hinge\" axis=\"{axis}\" stiffness=\"{}\"/>",
                num(c)
            ));
        }
        let (m, d) = (seg.inertial, seg.inertial.diaginertia);
        w(format!(
            "{ind}  <inertial pos=\"{} 0 0\" mass=\"{}\" diaginertia=\"{} {} {}\"/>",
            num(m.pos[0]),
            num(m.mass),
            num(d[0]),
            num(d[1]),
            num(d[2])
        ));
        pos = seg.length;
    }
    let depth = segments.len();
    w(format!("{}<site name=\"tip\" pos=\"{} 0 0\"/>", "  ".repeat(depth + 3), num(pos)));
    for k in (0..depth).rev() {
        w(format!("{}</body>", "  ".repeat(k + 3)));
    }
    w("    </body>".into());
    w("  </worldbody>".into());
    w("</mujoco>".into());
    s
}

/// Bodies the MJCF of `spec` nests below `<worldbody>`: the hub and one
/// per segment.
#[must_use]
pub fn nested_bodies(spec: &ChainSpec) -> usize {
    1 + match spec.discretisation {
        Discretisation::CellMidpoint => spec.links + 1,
        _ => spec.links,
    }
}

/// Deterministic number formatting: Rust's shortest round-trip form,
/// switching to exponent notation outside `[1e-4, 1e9)`.
fn num(x: f64) -> String {
    let a = x.abs();
    let mut s = String::new();
    if x == 0.0 {
        s.push('0');
    } else if (1e-4..1e9).contains(&a) {
        let _ = write!(s, "{x}");
    } else {
        let _ = write!(s, "{x:e}");
    }
    s
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn number_format_round_trips() {
        for x in [0.0, 1.0, 0.05, 1e-7, 2.5e-7, 3.3e12, -4.0, 1.0 / 3.0] {
            assert_eq!(num(x).parse::<f64>().unwrap(), x);
        }
    }

    #[test]
    fn rejects_bad_options() {
        let spec = ChainSpec::kane(10).unwrap();
        let ok = MjcfOptions::for_chain(&spec);
        for edit in [
            |o: &mut MjcfOptions| o.timestep = 0.0,
            |o: &mut MjcfOptions| o.timestep = f64::NAN,
            |o: &mut MjcfOptions| o.armature_ratio = -1.0,
            |o: &mut MjcfOptions| o.gravity[1] = f64::INFINITY,
        ] {
            let mut o = ok;
            edit(&mut o);
            assert!(spec.to_mjcf(&o).is_err(), "{o:?}");
        }
        assert!(spec.to_mjcf(&ok).is_ok());
    }
}
