//! A small MJCF reader (the subset a link chain uses) and the chain writer.
//!
//! Read: `<mujoco><worldbody>` with nested `<body pos= [quat=]>`, each with
//! at most one `<inertial pos= mass= diaginertia=>`, any `<geom>`
//! (`sphere`, `capsule`, `cylinder`, `box`; used for mass only when the body
//! has no `<inertial>`, MuJoCo's `inertiafromgeom="auto"`), `<joint>`
//! (`hinge` with `pos`, `axis`, `stiffness`, `springref`, `damping`,
//! `armature`) and `<site name= pos=>`. Everything else (`<option>`,
//! `<default>`, `<actuator>`, `<visual>`, unknown attributes) is ignored, so
//! files written for MuJoCo load unchanged. `quat` must be the identity (the
//! chain generator never rotates bodies); `<compiler angle>` is irrelevant
//! because no angle is read.

use crate::spec::{positive, Discretisation};
use crate::{Plane, RapierError};
use std::fmt::Write as _;

/// A body's mass properties in its own frame.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Inertial {
    /// Centre of mass in the body frame \[m\].
    pub pos: [f64; 3],
    /// Mass \[kg\].
    pub mass: f64,
    /// Principal moments about the centre of mass, body axes \[kg m^2\].
    pub diaginertia: [f64; 3],
}

/// Kinds of MJCF joints.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
#[non_exhaustive]
pub enum JointKind {
    /// One rotational degree of freedom (`type="hinge"`, MJCF's default).
    Hinge,
    /// Anything else (`slide`, `ball`, `free`): read but not supported by the chain.
    Other,
}

/// One `<joint>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Joint {
    /// `name`, empty if absent.
    pub name: String,
    /// `type`.
    pub kind: JointKind,
    /// Anchor in the body frame \[m\].
    pub pos: [f64; 3],
    /// Axis in the body frame (not normalised).
    pub axis: [f64; 3],
    /// Spring stiffness \[N m/rad\].
    pub stiffness: f64,
    /// Spring rest angle \[rad\].
    pub springref: f64,
    /// Viscous damping \[N m s/rad\].
    pub damping: f64,
    /// Armature (rotor inertia added to the dof) \[kg m^2\].
    pub armature: f64,
}

/// One `<site>`.
#[derive(Debug, Clone, PartialEq)]
pub struct Site {
    /// `name`, empty if absent.
    pub name: String,
    /// Position in the body frame \[m\].
    pub pos: [f64; 3],
}

/// One `<body>`, flattened: `parent` indexes [`MjcfModel::bodies`]
/// (`None` for a child of `<worldbody>`).
#[derive(Debug, Clone, PartialEq)]
pub struct Body {
    /// `name`, or `body<i>` if absent.
    pub name: String,
    /// Parent body index.
    pub parent: Option<usize>,
    /// Origin in the parent frame \[m\].
    pub pos: [f64; 3],
    /// Mass properties: the `<inertial>` element, else accumulated from geoms,
    /// `None` for a massless body.
    pub inertial: Option<Inertial>,
    /// Joints to the parent.
    pub joints: Vec<Joint>,
    /// Sites.
    pub sites: Vec<Site>,
}

/// The bodies of an MJCF file, parents before children.
#[derive(Debug, Clone, PartialEq)]
pub struct MjcfModel {
    /// `<mujoco model=>`.
    pub name: String,
    /// Bodies in document order (so every parent precedes its children).
    pub bodies: Vec<Body>,
}

impl MjcfModel {
    /// Parses MJCF text.
    ///
    /// # Errors
    /// [`RapierError::Xml`] for malformed XML, [`RapierError::Mjcf`] for a
    /// missing `<mujoco>`/`<worldbody>`, unparsable numbers, wrong vector
    /// lengths, non-identity `quat` or negative masses.
    pub fn parse(text: &str) -> Result<Self, RapierError> {
        let doc = roxmltree::Document::parse(text).map_err(|e| RapierError::Xml(e.to_string()))?;
        let root = doc.root_element();
        if root.tag_name().name() != "mujoco" {
            return Err(mjcf_err("mujoco", "the root element must be <mujoco>"));
        }
        let world = root
            .children()
            .find(|n| n.has_tag_name("worldbody"))
            .ok_or_else(|| mjcf_err("worldbody", "missing"))?;
        let mut model = Self { name: root.attribute("model").unwrap_or("").to_owned(), bodies: Vec::new() };
        for child in world.children().filter(|n| n.has_tag_name("body")) {
            read_body(child, None, &mut model.bodies)?;
        }
        Ok(model)
    }

    /// Index of the body named `name`.
    #[must_use]
    pub fn body(&self, name: &str) -> Option<usize> {
        self.bodies.iter().position(|b| b.name == name)
    }

    /// Children of body `i` (document order).
    pub fn children(&self, i: usize) -> impl Iterator<Item = usize> + '_ {
        self.bodies.iter().enumerate().filter(move |(_, b)| b.parent == Some(i)).map(|(j, _)| j)
    }

    /// The site named `name` as `(body index, position in that body)`.
    #[must_use]
    pub fn site(&self, name: &str) -> Option<(usize, [f64; 3])> {
        self.bodies
            .iter()
            .enumerate()
            .find_map(|(i, b)| b.sites.iter().find(|s| s.name == name).map(|s| (i, s.pos)))
    }
}

/// Magnitude bound of every number a chain may hold: rapier's `f32`
/// arithmetic squares lengths, masses and rates (inertias, energies,
/// centrifugal terms), which stays finite and normal only inside
/// `sqrt(f32::MIN_POSITIVE) ~ 1e-19 .. sqrt(f32::MAX) ~ 1.8e19`.
pub const REPRESENTABLE: (f64, f64) = (1e-18, 1e18);

/// `x` is zero or its magnitude lies within [`REPRESENTABLE`].
fn representable(x: f64) -> bool {
    x == 0.0 || (REPRESENTABLE.0..=REPRESENTABLE.1).contains(&x.abs())
}

fn mjcf_err(element: &str, reason: impl Into<String>) -> RapierError {
    RapierError::Mjcf { element: element.to_owned(), reason: reason.into() }
}

fn numbers(node: roxmltree::Node<'_, '_>, attr: &str) -> Result<Option<Vec<f64>>, RapierError> {
    let Some(text) = node.attribute(attr) else {
        return Ok(None);
    };
    let element = || format!("{}/@{attr}", node.tag_name().name());
    let v = text
        .split_whitespace()
        .map(|t| t.parse::<f64>().map_err(|_| mjcf_err(&element(), format!("`{t}` is not a number"))))
        .collect::<Result<Vec<_>, _>>()?;
    if v.iter().any(|x| !x.is_finite()) {
        return Err(mjcf_err(&element(), "non-finite number"));
    }
    if let Some(x) = v.iter().find(|x| !representable(**x)) {
        return Err(mjcf_err(
            &element(),
            format!(
                "{x:e} is outside the range rapier's f32 bodies can hold (0 or 1e-18 ..= 1e18 in magnitude)"
            ),
        ));
    }
    Ok(Some(v))
}

fn vec3(node: roxmltree::Node<'_, '_>, attr: &str, default: [f64; 3]) -> Result<[f64; 3], RapierError> {
    match numbers(node, attr)? {
        None => Ok(default),
        Some(v) if v.len() == 3 => Ok([v[0], v[1], v[2]]),
        Some(v) => Err(mjcf_err(
            &format!("{}/@{attr}", node.tag_name().name()),
            format!("expected 3 numbers, found {}", v.len()),
        )),
    }
}

fn scalar(node: roxmltree::Node<'_, '_>, attr: &str, default: f64) -> Result<f64, RapierError> {
    match numbers(node, attr)? {
        None => Ok(default),
        Some(v) if v.len() == 1 => Ok(v[0]),
        Some(v) => Err(mjcf_err(
            &format!("{}/@{attr}", node.tag_name().name()),
            format!("expected 1 number, found {}", v.len()),
        )),
    }
}

fn read_body(
    node: roxmltree::Node<'_, '_>,
    parent: Option<usize>,
    out: &mut Vec<Body>,
) -> Result<(), RapierError> {
    let index = out.len();
    if let Some(q) = numbers(node, "quat")? {
        let identity = q.len() == 4 && (q[0] - 1.0).abs() < 1e-12 && q[1..].iter().all(|x| x.abs() < 1e-12);
        if !identity {
            return Err(mjcf_err("body/@quat", "only the identity orientation is supported"));
        }
    }
    let mut body = Body {
        name: node.attribute("name").map_or_else(|| format!("body{index}"), str::to_owned),
        parent,
        pos: vec3(node, "pos", [0.0; 3])?,
        inertial: None,
        joints: Vec::new(),
        sites: Vec::new(),
    };
    let mut geom_mass: Option<Inertial> = None;
    for child in node.children().filter(roxmltree::Node::is_element) {
        match child.tag_name().name() {
            "inertial" => {
                let mass = scalar(child, "mass", f64::NAN)?;
                if mass.is_nan() || mass < 0.0 {
                    return Err(mjcf_err("inertial/@mass", "required, finite and >= 0"));
                }
                let diaginertia = vec3(child, "diaginertia", [f64::NAN; 3])?;
                if diaginertia.iter().any(|x| x.is_nan() || *x < 0.0) {
                    return Err(mjcf_err(
                        "inertial/@diaginertia",
                        "required (fullinertia is not supported), >= 0",
                    ));
                }
                body.inertial = Some(Inertial { pos: vec3(child, "pos", [0.0; 3])?, mass, diaginertia });
            }
            "joint" => body.joints.push(Joint {
                name: child.attribute("name").unwrap_or("").to_owned(),
                kind: match child.attribute("type").unwrap_or("hinge") {
                    "hinge" => JointKind::Hinge,
                    _ => JointKind::Other,
                },
                pos: vec3(child, "pos", [0.0; 3])?,
                axis: vec3(child, "axis", [0.0, 0.0, 1.0])?,
                stiffness: scalar(child, "stiffness", 0.0)?,
                springref: scalar(child, "springref", 0.0)?,
                damping: scalar(child, "damping", 0.0)?,
                armature: scalar(child, "armature", 0.0)?,
            }),
            "site" => body.sites.push(Site {
                name: child.attribute("name").unwrap_or("").to_owned(),
                pos: vec3(child, "pos", [0.0; 3])?,
            }),
            "geom" => {
                if let Some(g) = geom_inertial(child)? {
                    geom_mass = Some(match geom_mass {
                        None => g,
                        Some(acc) => combine(acc, g),
                    });
                }
            }
            _ => {}
        }
    }
    if body.inertial.is_none() {
        body.inertial = geom_mass;
    }
    out.push(body);
    for child in node.children().filter(|n| n.has_tag_name("body")) {
        read_body(child, Some(index), out)?;
    }
    Ok(())
}

/// Mass properties of one geom: `mass` if given, else `density` (MuJoCo's
/// default 1000) times the volume. Capsules and cylinders along `fromto`
/// are treated as solid cylinders of the segment's length (capsule caps
/// ignored); inertia about their own axis is dropped to the axial-free rod
/// value when the axis is not a coordinate axis (not needed by chains).
fn geom_inertial(node: roxmltree::Node<'_, '_>) -> Result<Option<Inertial>, RapierError> {
    let kind = node.attribute("type").unwrap_or("sphere");
    let size = numbers(node, "size")?.unwrap_or_default();
    let density = scalar(node, "density", 1000.0)?;
    let explicit = match node.attribute("mass") {
        None => None,
        Some(_) => Some(scalar(node, "mass", 0.0)?),
    };
    let r = size.first().copied().unwrap_or(0.0);
    let (center, half_len, axis) = if let Some(ft) = numbers(node, "fromto")? {
        if ft.len() != 6 {
            return Err(mjcf_err("geom/@fromto", "expected 6 numbers"));
        }
        let d = [ft[3] - ft[0], ft[4] - ft[1], ft[5] - ft[2]];
        let len = (d[0] * d[0] + d[1] * d[1] + d[2] * d[2]).sqrt();
        let axis = if len > 0.0 { [d[0] / len, d[1] / len, d[2] / len] } else { [0.0, 0.0, 1.0] };
        ([(ft[0] + ft[3]) / 2.0, (ft[1] + ft[4]) / 2.0, (ft[2] + ft[5]) / 2.0], len / 2.0, axis)
    } else {
        (vec3(node, "pos", [0.0; 3])?, size.get(1).copied().unwrap_or(0.0), [0.0, 0.0, 1.0])
    };
    let pi = std::f64::consts::PI;
    let (volume, inertia_per_mass): (f64, [f64; 3]) = match kind {
        "sphere" => (4.0 / 3.0 * pi * r.powi(3), [0.4 * r * r; 3]),
        "capsule" | "cylinder" => {
            let l = 2.0 * half_len;
            let transverse = r * r / 4.0 + l * l / 12.0;
            let axial = r * r / 2.0;
            let i = [0, 1, 2].map(|k| axial * axis[k] * axis[k] + transverse * (1.0 - axis[k] * axis[k]));
            (pi * r * r * l, i)
        }
        "box" => {
            let s = [0, 1, 2].map(|k| size.get(k).copied().unwrap_or(0.0));
            (
                8.0 * s[0] * s[1] * s[2],
                [
                    (s[1] * s[1] + s[2] * s[2]) / 3.0,
                    (s[0] * s[0] + s[2] * s[2]) / 3.0,
                    (s[0] * s[0] + s[1] * s[1]) / 3.0,
                ],
            )
        }
        _ => return Ok(None),
    };
    let mass = explicit.unwrap_or(density * volume);
    if mass.is_nan() || mass < 0.0 {
        return Err(mjcf_err("geom/@mass", "must be >= 0"));
    }
    if mass == 0.0 {
        return Ok(None);
    }
    Ok(Some(Inertial { pos: center, mass, diaginertia: inertia_per_mass.map(|i| i * mass) }))
}

/// Sum of two mass distributions given with principal axes along the body
/// axes; the cross terms of the parallel-axis shift are dropped, exact when
/// the centres lie on a common coordinate axis (every chain body).
pub(crate) fn combine(a: Inertial, b: Inertial) -> Inertial {
    let mass = a.mass + b.mass;
    if mass == 0.0 {
        return a;
    }
    let pos = [0, 1, 2].map(|k| (a.mass * a.pos[k] + b.mass * b.pos[k]) / mass);
    let shift = |p: [f64; 3], m: f64| {
        let d = [p[0] - pos[0], p[1] - pos[1], p[2] - pos[2]];
        [m * (d[1] * d[1] + d[2] * d[2]), m * (d[0] * d[0] + d[2] * d[2]), m * (d[0] * d[0] + d[1] * d[1])]
    };
    let sa = shift(a.pos, a.mass);
    let sb = shift(b.pos, b.mass);
    Inertial {
        pos,
        mass,
        diaginertia: [0, 1, 2].map(|k| a.diaginertia[k] + b.diaginertia[k] + sa[k] + sb[k]),
    }
}

/// A beam in physical units, to be written as an MJCF link chain.
#[derive(Debug, Clone, Copy, PartialEq)]
#[non_exhaustive]
pub struct PhysicalChain {
    /// Number of hinged links `N >= 1`.
    pub links: usize,
    /// Bending plane.
    pub plane: Plane,
    /// Beam length `l` \[m\].
    pub length: f64,
    /// Mass per length `rhoA` \[kg/m\].
    pub rho_a: f64,
    /// Bending stiffness `EI` \[N m^2\].
    pub ei: f64,
    /// Hub radius `R` \[m\].
    pub hub_radius: f64,
    /// Tip mass `M` \[kg\].
    pub tip_mass: f64,
    /// Spring placement.
    pub discretisation: Discretisation,
}

/// Fraction of a link's transverse moment `m h^2/12` given to its inertia
/// about its own long axis: a line of mass has none, rapier wants a
/// positive definite tensor; the axial moment only enters through
/// gyroscopic products in out-of-plane motion, as `1e-4` of a term that is
/// itself `O(h^2)`.
pub const AXIAL_INERTIA_FRACTION: f64 = 1e-4;

impl PhysicalChain {
    /// The nondimensional chain of a [`crate::ChainSpec`] (`l = rhoA = EI = 1`).
    #[must_use]
    pub fn from_spec(spec: &crate::ChainSpec) -> Self {
        Self {
            links: spec.links,
            plane: spec.plane,
            length: 1.0,
            rho_a: 1.0,
            ei: 1.0,
            hub_radius: spec.alpha,
            tip_mass: spec.mu,
            discretisation: spec.discretisation,
        }
    }

    /// A chain in physical units, validated.
    ///
    /// # Errors
    /// [`RapierError::InvalidParameter`] for `links == 0`, a non-positive
    /// length, `rhoA` or `EI`, a negative hub radius or tip mass, NaN, or
    /// values whose link lengths, masses, inertias or stiffnesses fall
    /// outside [`REPRESENTABLE`].
    pub fn new(
        links: usize,
        plane: Plane,
        length: f64,
        rho_a: f64,
        ei: f64,
        hub_radius: f64,
        tip_mass: f64,
    ) -> Result<Self, RapierError> {
        let c = Self {
            links,
            plane,
            length,
            rho_a,
            ei,
            hub_radius,
            tip_mass,
            discretisation: Discretisation::default(),
        };
        c.validate()?;
        Ok(c)
    }

    /// Checks every field.
    ///
    /// # Errors
    /// See [`PhysicalChain::new`].
    pub fn validate(&self) -> Result<(), RapierError> {
        crate::ChainSpec {
            links: self.links,
            plane: self.plane,
            eta: 0.0,
            alpha: self.hub_radius,
            mu: self.tip_mass,
            discretisation: self.discretisation,
        }
        .validate()?;
        positive("length", self.length)?;
        positive("rho_a", self.rho_a)?;
        positive("ei", self.ei)?;
        // Every number the MJCF will hold must be representable.
        let bad = |name: &'static str, value: f64| RapierError::InvalidParameter {
            name,
            value,
            reason: "gives a chain value outside rapier's f32 range (0 or 1e-18 ..= 1e18)",
        };
        for (name, value) in [("hub_radius", self.hub_radius), ("tip_mass", self.tip_mass)] {
            if !representable(value) {
                return Err(bad(name, value));
            }
        }
        for (len, k) in self.segments() {
            let m = self.rho_a * len;
            let it = m * len * len / 12.0;
            if !(representable(len) && representable(0.01 * self.length)) {
                return Err(bad("length", self.length));
            }
            if !(representable(m) && representable(it) && representable(AXIAL_INERTIA_FRACTION * it)) {
                return Err(bad("rho_a", self.rho_a));
            }
            if k.is_some_and(|k| !representable(k)) {
                return Err(bad("ei", self.ei));
            }
        }
        Ok(())
    }

    /// Hinge axis in the hub frame (spin about `z`, beam along `x`).
    #[must_use]
    pub fn hinge_axis(&self) -> [f64; 3] {
        match self.plane {
            Plane::InPlane => [0.0, 0.0, 1.0],
            Plane::OutOfPlane => [0.0, 1.0, 0.0],
        }
    }

    /// The segments as `(length, hinge stiffness at its root)`, root first;
    /// the first entry of [`Discretisation::MidPoint`] is the welded stub
    /// (stiffness `None`).
    #[must_use]
    pub fn segments(&self) -> Vec<(f64, Option<f64>)> {
        let n = self.links;
        let h = self.length / n as f64;
        let k = self.ei / h;
        match self.discretisation {
            Discretisation::RootSpring => {
                (0..n).map(|j| (h, Some(if j == 0 { 2.0 * k } else { k }))).collect()
            }
            Discretisation::MidPoint => {
                let mut s = vec![(h / 2.0, None)];
                s.extend((1..n).map(|_| (h, Some(k))));
                s.push((h / 2.0, Some(k)));
                s
            }
        }
    }

    /// The chain as MJCF: a `hub` body on a `spin` hinge about `z`, a rim at
    /// `x = R`, the links as nested bodies (`link0` at the rim), each a
    /// uniform rod `rhoA h` with `<inertial>` and a massless capsule for
    /// display, each hinge with `stiffness` and `springref="0"`; the tip mass
    /// as a welded body `tip` and a site `tip` at the free end.
    #[must_use]
    pub fn to_mjcf(&self) -> String {
        let axis = self.hinge_axis();
        let axis = format!("{} {} {}", axis[0], axis[1], axis[2]);
        let radius = 0.01 * self.length;
        let mut s = String::new();
        let _ = writeln!(s, "<mujoco model=\"flexhub_chain_{}\">", self.links);
        let _ = writeln!(s, "  <compiler angle=\"radian\" inertiafromgeom=\"false\"/>");
        let _ = writeln!(s, "  <option gravity=\"0 0 0\"/>");
        let _ = writeln!(s, "  <worldbody>");
        let _ = writeln!(s, "    <body name=\"hub\" pos=\"0 0 0\">");
        let _ = writeln!(s, "      <joint name=\"spin\" type=\"hinge\" axis=\"0 0 1\" damping=\"0\"/>");
        let _ = writeln!(s, "      <inertial pos=\"0 0 0\" mass=\"1\" diaginertia=\"1 1 1\"/>");
        let mut depth = 2;
        let mut pos = self.hub_radius;
        for (j, (len, k)) in self.segments().into_iter().enumerate() {
            let ind = "  ".repeat(depth + 1);
            let m = self.rho_a * len;
            let it = m * len * len / 12.0;
            let _ = writeln!(s, "{ind}<body name=\"link{j}\" pos=\"{pos:e} 0 0\">");
            if let Some(k) = k {
                let _ = writeln!(s, "{ind}  <joint name=\"hinge{j}\" type=\"hinge\" axis=\"{axis}\" stiffness=\"{k:e}\" springref=\"0\" damping=\"0\" armature=\"0\"/>");
            }
            let _ = writeln!(
                s,
                "{ind}  <inertial pos=\"{:e} 0 0\" mass=\"{m:e}\" diaginertia=\"{:e} {it:e} {it:e}\"/>",
                len / 2.0,
                AXIAL_INERTIA_FRACTION * it
            );
            let _ = writeln!(s, "{ind}  <geom type=\"capsule\" fromto=\"0 0 0 {len:e} 0 0\" size=\"{radius:e}\" mass=\"0\" contype=\"0\" conaffinity=\"0\"/>");
            depth += 1;
            pos = len;
        }
        let ind = "  ".repeat(depth + 1);
        let _ = writeln!(s, "{ind}<site name=\"tip\" pos=\"{pos:e} 0 0\"/>");
        if self.tip_mass > 0.0 {
            let _ = writeln!(s, "{ind}<body name=\"tip\" pos=\"{pos:e} 0 0\">");
            let _ = writeln!(
                s,
                "{ind}  <inertial pos=\"0 0 0\" mass=\"{:e}\" diaginertia=\"0 0 0\"/>",
                self.tip_mass
            );
            let _ = writeln!(s, "{ind}</body>");
        }
        for d in (2..depth).rev() {
            let _ = writeln!(s, "{}</body>", "  ".repeat(d + 1));
        }
        let _ = writeln!(s, "    </body>");
        let _ = writeln!(s, "  </worldbody>");
        let _ = writeln!(s, "</mujoco>");
        s
    }
}
