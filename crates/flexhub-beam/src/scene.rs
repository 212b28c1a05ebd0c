//! TOML scenes (`models/*.toml`); [`crate::spinup()`] runs their spin-up.
//!
//! ```toml
//! [beam]
//! length = 10.0        # m
//! rho_a = 1.2          # kg/m
//! ei = 14000.0         # N m^2 (in-plane)
//! # ei_out = 14000.0   # N m^2 (out-of-plane, default = ei)
//! tip_mass = 0.0       # kg
//! hub_radius = 0.0     # m
//!
//! [spinup]             # Kane, Ryan & Banerjee (1987)
//! omega_s = 6.0        # rad/s
//! t_s = 15.0           # s
//! t_end = 20.0         # s
//! ```

use crate::scene_error::{read_scene, SceneError};
use crate::spin::SpinProfile;
use crate::FlexBeamBuilder;
use crate::{BeamError, BeamParameters};
use flexhub_check::{check_all, ParamError, Rule};
use flexhub_exact::{Section, SectionBeam};
use serde::Deserialize;
use toml::Spanned;

/// A beam's physical parameters as read from a scene's `[beam]` table:
/// the beam's own [`BeamParameters`] (one type for both).
pub type SceneBeam = BeamParameters;

/// The spin-up manoeuvre of a scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct SceneSpinup {
    /// Final spin rate `Omega_s` \[rad/s\].
    pub omega_s: f64,
    /// Spin-up time `T_s` \[s\].
    pub t_s: f64,
    /// End of the simulation \[s\].
    pub t_end: f64,
    /// Acceleration of gravity in the hub's inertial frame, whose `z` axis
    /// is the spin axis and whose `x` axis is the beam at `t = 0`
    /// \[m/s^2\] (`[spinup] gravity = [gx, gy, gz]`; none by default). The
    /// drooping blade of `models/drooping_blade.toml` has `[0, 0, -9.81]`:
    /// along the spin axis, normal to the plane of rotation.
    pub gravity: [f64; 3],
}

/// A validated scene.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Scene {
    /// The beam.
    pub beam: SceneBeam,
    /// The manoeuvre.
    pub spinup: SceneSpinup,
}

impl SceneSpinup {
    /// Checks every value: `omega_s` finite, `t_s` finite and positive,
    /// `t_end` finite and not negative. Errors name the scene field
    /// (`spinup.t_s`, ...).
    ///
    /// # Errors
    /// [`ParamError`] for the first bad value.
    pub fn validate(&self) -> Result<(), ParamError> {
        check_all(&[
            ("spinup.omega_s", self.omega_s, Rule::Finite),
            ("spinup.t_s", self.t_s, Rule::Positive),
            ("spinup.t_end", self.t_end, Rule::NonNegative),
            ("spinup.gravity", self.gravity[0], Rule::Finite),
            ("spinup.gravity", self.gravity[1], Rule::Finite),
            ("spinup.gravity", self.gravity[2], Rule::Finite),
        ])
    }

    /// Whether the manoeuvre has gravity (any non-zero component).
    #[must_use]
    pub fn has_gravity(&self) -> bool {
        self.gravity.iter().any(|&g| g != 0.0)
    }
}

/// The `[beam]` table of a scene file as written, each value with its
/// place in the text; every scene format that holds a beam (this crate's
/// [`Scene`], the advisor's scenes) reads it with this type.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct BeamTable {
    /// `length` \[m\].
    pub length: Spanned<f64>,
    /// `rho_a` \[kg/m\].
    pub rho_a: Spanned<f64>,
    /// `ei` \[N m^2\].
    pub ei: Spanned<f64>,
    /// `ei_out` \[N m^2\] (default `ei`).
    #[serde(default)]
    pub ei_out: Option<Spanned<f64>>,
    /// `tip_mass` \[kg\] (default 0).
    #[serde(default)]
    pub tip_mass: Option<Spanned<f64>>,
    /// `hub_radius` \[m\] (default 0).
    #[serde(default)]
    pub hub_radius: Option<Spanned<f64>>,
}

impl BeamTable {
    /// The beam with defaults filled in, validated by
    /// [`BeamParameters::validate`]; `text` is the scene the table was
    /// read from. Errors name the scene field (`beam.length`, ...).
    ///
    /// # Errors
    /// [`SceneError::Invalid`] with the line, column and field of the first
    /// bad value.
    pub fn to_beam(&self, text: &str) -> Result<SceneBeam, SceneError> {
        let v = |x: &Option<Spanned<f64>>, default: f64| x.as_ref().map_or(default, |x| *x.get_ref());
        let ei = *self.ei.get_ref();
        let beam = SceneBeam {
            length: *self.length.get_ref(),
            rho_a: *self.rho_a.get_ref(),
            ei,
            ei_out: v(&self.ei_out, ei),
            tip_mass: v(&self.tip_mass, 0.0),
            hub_radius: v(&self.hub_radius, 0.0),
        };
        beam.validate().map_err(|e| {
            let (field, span) = match e.name {
                "length" => ("beam.length", &self.length),
                "rho_a" => ("beam.rho_a", &self.rho_a),
                "ei_out" => ("beam.ei_out", self.ei_out.as_ref().unwrap_or(&self.ei)),
                "tip_mass" => ("beam.tip_mass", self.tip_mass.as_ref().unwrap_or(&self.ei)),
                "hub_radius" => ("beam.hub_radius", self.hub_radius.as_ref().unwrap_or(&self.ei)),
                _ => ("beam.ei", &self.ei),
            };
            value_error(text, span, ParamError { name: field, ..e })
        })?;
        Ok(beam)
    }
}

/// The `[spinup]` table of a scene file as written, each value with its
/// place in the text.
#[derive(Debug, Clone, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct SpinupTable {
    /// `omega_s` \[rad/s\].
    pub omega_s: Spanned<f64>,
    /// `t_s` \[s\].
    pub t_s: Spanned<f64>,
    /// `t_end` \[s\].
    pub t_end: Spanned<f64>,
    /// `gravity` \[m/s^2\], optional.
    #[serde(default)]
    pub gravity: Option<Spanned<[f64; 3]>>,
}

impl SpinupTable {
    /// The manoeuvre, validated by [`SceneSpinup::validate`]; `text` is
    /// the scene the table was read from.
    ///
    /// # Errors
    /// [`SceneError::Invalid`] with the line, column and field of the first
    /// bad value.
    pub fn to_spinup(&self, text: &str) -> Result<SceneSpinup, SceneError> {
        let spinup = SceneSpinup {
            omega_s: *self.omega_s.get_ref(),
            t_s: *self.t_s.get_ref(),
            t_end: *self.t_end.get_ref(),
            gravity: self.gravity.as_ref().map_or([0.0; 3], |g| *g.get_ref()),
        };
        spinup.validate().map_err(|e| {
            let span = match (e.name, &self.gravity) {
                ("spinup.omega_s", _) => self.omega_s.span(),
                ("spinup.t_s", _) => self.t_s.span(),
                ("spinup.gravity", Some(g)) => g.span(),
                _ => self.t_end.span(),
            };
            SceneError::at(text, e.name, span, e)
        })?;
        Ok(spinup)
    }
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScene {
    beam: BeamTable,
    spinup: SpinupTable,
}

/// A bad value of a scene, located at its place in `text`.
fn value_error(text: &str, value: &Spanned<f64>, e: ParamError) -> SceneError {
    SceneError::at(text, e.name, value.span(), e)
}

impl Scene {
    /// Parses and validates a scene.
    ///
    /// # Errors
    /// [`BeamError::Scene`] ([`SceneError::Invalid`]) with the line, column and field of malformed
    /// TOML, a missing or unknown field, a wrong type, or an invalid value
    /// (non-finite or non-positive length, density, stiffness, times;
    /// negative tip mass or hub radius).
    pub fn from_toml_str(text: &str) -> Result<Self, BeamError> {
        let raw: RawScene = toml::from_str(text).map_err(|e| {
            let has_section =
                toml::from_str::<toml::Table>(text).is_ok_and(|doc| doc.contains_key("section"));
            if has_section {
                let at = text.find("[section]").unwrap_or(0);
                SceneError::at(
                    text,
                    "section",
                    at..at,
                    "a spin-up scene has a uniform `[beam]`; a `[section]` table's spin-up is its modal \
                     beam's (`SectionBuilder`, `spinup_of`, its `[spinup]` by `scene::section_spinup`; \
                     `flexhub spinup` with the linear, stiffened and second-order models)",
                )
            } else {
                SceneError::parse(text, &e)
            }
        })?;
        Ok(Self { beam: raw.beam.to_beam(text)?, spinup: raw.spinup.to_spinup(text)? })
    }

    /// Reads and parses a scene file.
    ///
    /// # Errors
    /// [`BeamError::Scene`] ([`SceneError::Io`]) if the file cannot be
    /// read, else as [`Scene::from_toml_str`], the scene errors naming the
    /// file.
    pub fn from_path(path: impl AsRef<std::path::Path>) -> Result<Self, BeamError> {
        let path = path.as_ref();
        Self::from_toml_str(&read_scene(path)?).map_err(|e| match e {
            BeamError::Scene(s) => BeamError::Scene(s.in_file(path)),
            other => other,
        })
    }

    /// A builder for the scene's beam.
    pub fn beam_builder(&self) -> FlexBeamBuilder {
        self.beam.builder()
    }

    /// The scene with its spin-up's final rate `omega_s` \[rad/s\] replaced
    /// (not checked: [`SceneSpinup::validate`] refuses a bad one).
    #[must_use]
    pub fn with_omega_s(mut self, omega_s: f64) -> Self {
        self.spinup.omega_s = omega_s;
        self
    }

    /// The scene's spin-up profile ([`SpinProfile::KaneSpinUp`]).
    #[must_use]
    pub fn profile(&self) -> SpinProfile {
        SpinProfile::KaneSpinUp { omega_s: self.spinup.omega_s, t_s: self.spinup.t_s }
    }
}

/// The `[spinup]` table of a scene whose beam is a section table
/// (`[beam]` + `[section]`, [`SectionBeam::from_file`]), for a spin-up of
/// the table's modal beam ([`crate::SectionBuilder`],
/// [`crate::spinup::spinup_of`]); `None` for a scene without `[section]`
/// (a uniform one: [`Scene`]). The file's other tables are the table
/// reader's to check.
///
/// ```
/// let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
/// let spinup = flexhub_beam::scene::section_spinup(&dir.join("advise_tapered_blade.toml"))?;
/// assert_eq!(spinup.map(|s| s.omega_s), Some(6.0));
/// assert!(flexhub_beam::scene::section_spinup(&dir.join("kane.toml"))?.is_none());
/// # Ok::<(), flexhub_beam::BeamError>(())
/// ```
///
/// # Errors
/// [`BeamError::Scene`] naming the file, line and field: malformed TOML,
/// a `[section]` scene without `[spinup]`, or a refused spin-up value.
pub fn section_spinup(path: &std::path::Path) -> Result<Option<SceneSpinup>, BeamError> {
    let text = read_scene(path)?;
    let doc: toml::Table = toml::from_str(&text).map_err(|e| SceneError::parse(&text, &e).in_file(path))?;
    if !doc.contains_key("section") {
        return Ok(None);
    }
    #[derive(Deserialize)]
    struct SpinupOnly {
        spinup: Option<SpinupTable>,
    }
    let raw: SpinupOnly = toml::from_str(&text).map_err(|e| SceneError::parse(&text, &e).in_file(path))?;
    let Some(table) = raw.spinup else {
        let message = "a spin-up needs `[spinup]` (omega_s, t_s, t_end; optional gravity)";
        return Err(SceneError::field("spinup", message).in_file(path).into());
    };
    Ok(Some(table.to_spinup(&text).map_err(|e| e.in_file(path))?))
}

/// The beam of any scene file as a section table, for the commands that
/// take one (`flexhub campbell`, `exact --section`, `modal --section`,
/// `chain --section`): a `[section]` scene's own table
/// ([`SectionBeam::from_file`]), or a uniform `[beam]` (`rho_a`, `ei`,
/// `ei_out`, as in [`Scene`]) as the two-station table of
/// [`Section::uniform`] (`flap` = `ei_out`, `edge` = `ei`). Tables other
/// commands read from the same file
/// ([`flexhub_exact::section::OTHER_COMMANDS_TABLES`]) are left alone;
/// any other table is refused, so a misspelt one is not lost.
///
/// ```
/// let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
/// let kane = flexhub_beam::scene::section_of(&dir.join("kane.toml"))?;
/// assert_eq!((kane.length(), kane.section().stations()), (10.0, &[0.0, 1.0][..]));
/// # Ok::<(), flexhub_beam::BeamError>(())
/// ```
///
/// # Errors
/// [`BeamError::Scene`] naming the file, line and field for a uniform
/// scene; [`BeamError::Exact`] as [`SectionBeam::from_file`] for a
/// `[section]` scene.
pub fn section_of(path: &std::path::Path) -> Result<SectionBeam, BeamError> {
    use flexhub_exact::section::OTHER_COMMANDS_TABLES;
    let text = read_scene(path)?;
    let doc: toml::Table = toml::from_str(&text).map_err(|e| SceneError::parse(&text, &e).in_file(path))?;
    if doc.contains_key("section") {
        return Ok(SectionBeam::from_file(path)?);
    }
    if let Some(other) = doc.keys().find(|k| *k != "beam" && !OTHER_COMMANDS_TABLES.contains(&k.as_str())) {
        let message = format!(
            "unknown table `[{other}]` (a beam scene has `[beam]` or `[beam]` + `[section]`; \
             tables read by other commands, left to them: {OTHER_COMMANDS_TABLES:?})"
        );
        return Err(SceneError::field(other, message).in_file(path).into());
    }
    #[derive(Deserialize)]
    struct BeamOnly {
        beam: BeamTable,
    }
    let raw: BeamOnly = toml::from_str(&text).map_err(|e| SceneError::parse(&text, &e).in_file(path))?;
    let b = raw.beam.to_beam(&text).map_err(|e| e.in_file(path))?;
    let table = Section::uniform(b.rho_a, b.ei_out, b.ei)?;
    Ok(SectionBeam::new(table, b.length, b.hub_radius, b.tip_mass)?)
}
