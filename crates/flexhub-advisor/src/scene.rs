//! Advice scenes: a `models/kane.toml`-compatible TOML file with the
//! envelope of the base motion, the host's time step and the accuracy wanted.
//!
//! ```toml
//! [beam]                          # exactly as models/kane.toml
//! length = 10.0                   # m
//! rho_a = 1.2                     # kg/m
//! ei = 14000.0                    # N m^2 (in-plane)
//! # ei_out = 14000.0              # N m^2 (out-of-plane, default = ei)
//! tip_mass = 0.0                  # kg
//! hub_radius = 0.0                # m
//!
//! [spinup]                        # optional, as models/kane.toml
//! omega_s = 6.0                   # rad/s
//! t_s = 15.0                      # s
//! t_end = 20.0                    # s
//!
//! [motion]                        # optional when [spinup] is present
//! min_spin_rate = 0.0             # rad/s (default 0)
//! max_spin_rate = 6.0             # rad/s
//! max_angular_acceleration = 0.8  # rad/s^2
//! gravity = 0.0                   # m/s^2, magnitude along the spin axis: the steady droop (default 0)
//! bandwidth = 0.42                # rad/s, highest frequency of the base motion
//!                                 # (default: max(max_spin_rate, 2 pi / t_s))
//!
//! [host]                          # optional
//! dt = 0.001                     # s (default 0.001, the `flexhub spinup` step;
//!                                 #  a game host sets 0.016666666666666666)
//! integrator = "midpoint"         # or "generalized-alpha" (default "midpoint")
//! # rho_inf = 0.6                 # generalized-alpha only (default 0.6)
//!
//! [accuracy]                      # optional (the CLI may give them instead)
//! quantity = "freq"               # or "tip"
//! tolerance = 1e-3                # relative
//! modes = 1                       # frequencies that must meet it, 1..=4 (default 1)
//! planes = "both"                 # "in", "out" or "both" (default "both")
//! models = ["rigid", "linear", "stiffened", "second-order"]   # allowed (default: all)
//! rotating_basis = true           # may the Stiffened model use a rotating basis (default true)
//! enriched_basis = true           # may Stiffened / SecondOrder use the enriched basis (default true)
//! ```
//!
//! Without `[motion]`, the envelope is the Kane spin-up's:
//! `max_spin_rate = |omega_s|`, `max_angular_acceleration = 2 |omega_s| / t_s`
//! (the peak of `dOmega/dt = (omega_s/t_s)(1 - cos(2 pi t/t_s))`),
//! `bandwidth = 2 pi / t_s`, no gravity. So `models/kane.toml` is an advice
//! scene as it stands. A `[spinup] gravity` is refused unless `[motion]
//! gravity` states the envelope: a `[spinup]` releases the blade straight
//! under gravity, a transient the advisor does not predict (its tips start
//! in the static droop); and a gravity with a component in the plane of
//! rotation is refused in any case (the advisor's gravity is along the spin
//! axis). So `models/drooping_blade.toml` needs a `[motion]` table.
//!
//! A scene with a `[section]` table instead of `rho_a` and `ei` (the
//! scene format of `flexhub exact --section`, e.g.
//! `models/advise_tapered_blade.toml`) is read by [`crate::section`].

use crate::request::{Allowed, PlaneSet, Quantity};
use crate::AdviceError;
use flexhub_beam::scene_error::read_scene;
use flexhub_beam::{BeamTable, Integrator, SceneBeam, SceneError, SpinupTable};
use flexhub_check::{check_all, finite, in_range, non_negative, positive, ParamError, Rule};
use flexhub_exact::SectionBeam;
use serde::Deserialize;
use toml::Spanned;

/// Host time step when a scene has no `[host] dt`: the `flexhub spinup` default \[s\].
pub const DEFAULT_DT: f64 = 1e-3;

/// Envelope of the base motion: a spin about an axis perpendicular to the beam.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MotionEnvelope {
    /// Slowest spin the model must be accurate at \[rad/s\].
    pub min_spin_rate: f64,
    /// Fastest spin \[rad/s\].
    pub max_spin_rate: f64,
    /// Largest angular acceleration \[rad/s^2\].
    pub max_angular_acceleration: f64,
    /// Gravity magnitude, applied as a transverse load in both planes (the worst case) \[m/s^2\].
    pub gravity: f64,
    /// Highest frequency present in the base motion \[rad/s\].
    pub bandwidth: f64,
}

/// The host engine's stepping.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct Host {
    /// Time step \[s\].
    pub dt: f64,
    /// The integrator the beam will be stepped with.
    pub integrator: Integrator,
}

/// The accuracy a scene asks for: the quantity and the tolerance may be
/// left to the CLI (`--quantity`, `--tolerance`); the rest default as
/// [`AdviceRequest::new`](crate::AdviceRequest::new)'s (first frequency,
/// both planes, every model).
#[derive(Debug, Clone, PartialEq)]
pub struct SceneAccuracy {
    /// Quantity of interest, if the scene names it.
    pub quantity: Option<Quantity>,
    /// Relative tolerance, if the scene gives it.
    pub tolerance: Option<f64>,
    /// Number of frequencies that must meet the tolerance (default 1).
    pub modes: usize,
    /// Bending planes of interest (default both).
    pub planes: PlaneSet,
    /// Allowed model families (default all).
    pub allowed: Allowed,
}

impl Default for SceneAccuracy {
    fn default() -> Self {
        Self {
            quantity: None,
            tolerance: None,
            modes: 1,
            planes: PlaneSet::default(),
            allowed: Allowed::default(),
        }
    }
}

/// A validated advice scene.
#[derive(Debug, Clone, PartialEq)]
pub struct AdviceScene {
    /// The beam (same fields as `models/kane.toml`); for a scene with a
    /// `[section]` table, the table's span averages (as
    /// [`flexhub_beam::FlexBeam::parameters`] of a table's beam: `rho_a` the
    /// mean mass per length, `ei` / `ei_out` the mean edge / flap
    /// stiffness), which only the scene's summary line uses.
    pub beam: SceneBeam,
    /// The section table, if the scene has one ([`crate::section`]): the
    /// advisor then predicts on the table (its exact frequencies, its
    /// modal beam, its floors).
    pub section: Option<SectionBeam>,
    /// The envelope of the base motion.
    pub motion: MotionEnvelope,
    /// The host's time step and integrator.
    pub host: Host,
    /// What the scene file says about accuracy.
    pub accuracy: SceneAccuracy,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawMotion {
    min_spin_rate: Option<Spanned<f64>>,
    max_spin_rate: Spanned<f64>,
    max_angular_acceleration: Spanned<f64>,
    gravity: Option<Spanned<f64>>,
    bandwidth: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawHost {
    dt: Option<Spanned<f64>>,
    integrator: Option<Spanned<String>>,
    rho_inf: Option<Spanned<f64>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
pub(crate) struct RawAccuracy {
    quantity: Option<Spanned<String>>,
    tolerance: Option<Spanned<f64>>,
    modes: Option<Spanned<i64>>,
    planes: Option<Spanned<String>>,
    models: Option<Spanned<Vec<String>>>,
    rotating_basis: Option<bool>,
    enriched_basis: Option<bool>,
}

/// `[beam]` and `[spinup]` are flexhub-beam's tables, read and validated
/// by its own types; the advisor adds `[motion]`, `[host]`, `[accuracy]`.
#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScene {
    beam: BeamTable,
    spinup: Option<SpinupTable>,
    motion: Option<RawMotion>,
    host: Option<RawHost>,
    accuracy: Option<RawAccuracy>,
}

/// The tables an advice scene adds to its beam (with or without a
/// `[section]`): read by both parsers.
pub(crate) struct Tables<'a> {
    pub spinup: &'a Option<SpinupTable>,
    pub motion: &'a Option<RawMotion>,
    pub host: &'a Option<RawHost>,
    pub accuracy: &'a Option<RawAccuracy>,
}

impl Tables<'_> {
    /// The scene of `beam` (and its `section`, if any) with these tables.
    pub(crate) fn scene(
        &self,
        text: &str,
        beam: SceneBeam,
        section: Option<SectionBeam>,
    ) -> Result<AdviceScene, AdviceError> {
        let spin = match self.spinup {
            Some(table) => {
                let s = table.to_spinup(text)?;
                let [gx, gy, gz] = s.gravity;
                let gravity = (gx * gx + gy * gy + gz * gz).sqrt();
                if let (Some(g), true) = (&table.gravity, gravity > 0.0) {
                    released_gravity(text, g.span(), [gx, gy, gz], self.motion)?;
                }
                Some(Spin { omega_s: s.omega_s.abs(), t_s: s.t_s, gravity, span: table.omega_s.span() })
            }
            None => None,
        };
        let motion = match (self.motion, &spin) {
            (Some(m), _) => parse_motion(text, m, spin.as_ref())?,
            (None, Some(s)) => MotionEnvelope::of_spinup(s.omega_s, s.t_s, s.gravity),
            (None, None) => {
                let message = "missing table `[motion]` (or a `[spinup]` to derive it from)";
                return Err(SceneError::field("motion", message).into());
            }
        };
        let derived = [motion.max_angular_acceleration, motion.bandwidth];
        if let (Some(s), false) = (self.spinup, derived.iter().all(|v| v.is_finite())) {
            // Only the values derived from [spinup] (2 omega_s / t_s,
            // 2 pi / t_s) can overflow: the others were checked finite.
            let message = format!(
                "the envelope derived from omega_s = {} and t_s = {} overflows f64",
                s.omega_s.get_ref(),
                s.t_s.get_ref()
            );
            return contradiction(text, "spinup.t_s", s.t_s.span(), message);
        }
        let host = match self.host {
            None => Host { dt: DEFAULT_DT, integrator: Integrator::ImplicitMidpoint },
            Some(h) => parse_host(text, h)?,
        };
        let accuracy = match self.accuracy {
            None => SceneAccuracy::default(),
            Some(a) => parse_accuracy(text, a)?,
        };
        Ok(AdviceScene { beam, section, motion, host, accuracy })
    }
}

/// The `[spinup]` values the envelope needs: `|omega_s|` \[rad/s\], `t_s`
/// \[s\], and where `omega_s` is written.
#[derive(Clone)]
struct Spin {
    omega_s: f64,
    t_s: f64,
    /// `|gravity|` of the `[spinup]` table \[m/s^2\].
    gravity: f64,
    span: std::ops::Range<usize>,
}

/// Locates a value error at its span.
fn at<T>(text: &str, field: &str, span: std::ops::Range<usize>, e: AdviceError) -> Result<T, AdviceError> {
    Err(SceneError::at(text, field, span, e).into())
}

/// A check of one value, [`flexhub_check`]'s shape.
type Check = fn(&'static str, f64) -> Result<f64, ParamError>;

fn checked(text: &str, field: &'static str, value: &Spanned<f64>, check: Check) -> Result<f64, AdviceError> {
    match check(field, *value.get_ref()) {
        Ok(v) => Ok(v),
        Err(e) => at(text, field, value.span(), e.into()),
    }
}

fn opt(
    text: &str,
    field: &'static str,
    value: &Option<Spanned<f64>>,
    check: Check,
) -> Result<Option<f64>, AdviceError> {
    value.as_ref().map(|v| checked(text, field, v, check)).transpose()
}

/// Refuses a `[spinup] gravity` the advisor would misread: one with a
/// component in the plane of rotation (its tip scenes put gravity along the
/// spin axis), or, unless `[motion] gravity` states the envelope, any: a
/// `[spinup]` releases the blade straight under gravity, a step load whose
/// transient droops it up to twice the static droop, while the advisor's
/// predictions and its validation start in the static equilibrium (the
/// steady droop of `[motion] gravity`, `validation::tip`). Measured on
/// `models/drooping_blade.toml` released straight: its picks at 1e-2 to
/// 2e-4 missed by 3 to 12 times.
fn released_gravity(
    text: &str,
    span: std::ops::Range<usize>,
    [gx, gy, gz]: [f64; 3],
    motion: &Option<RawMotion>,
) -> Result<(), AdviceError> {
    if gx != 0.0 || gy != 0.0 {
        let message = format!(
            "gravity [{gx}, {gy}, {gz}] has a component in the plane of rotation, which the advisor does not \
             model (its gravity is along the spin axis z, an out-of-plane load)"
        );
        return contradiction(text, "spinup.gravity", span, message);
    }
    if motion.as_ref().is_none_or(|m| m.gravity.is_none()) {
        let message =
            "a [spinup] releases the blade straight under this gravity, a step load whose transient \
             the advisor does not predict (its tips start in the static droop); state the steady droop's \
             envelope with `[motion] gravity = |g|`, or remove the gravity"
                .to_string();
        return contradiction(text, "spinup.gravity", span, message);
    }
    Ok(())
}

fn contradiction<T>(
    text: &str,
    field: &str,
    span: std::ops::Range<usize>,
    message: String,
) -> Result<T, AdviceError> {
    at(text, field, span, AdviceError::Contradiction { message })
}

impl MotionEnvelope {
    /// The Kane spin-up's envelope: `max_spin_rate = omega_s`,
    /// `max_angular_acceleration = 2 omega_s / t_s` (the peak of
    /// `dOmega/dt = (omega_s/t_s)(1 - cos(2 pi t/t_s))`), bandwidth
    /// `max(omega_s, 2 pi / t_s)`, the magnitude of its gravity (none by default).
    fn of_spinup(omega_s: f64, t_s: f64, gravity: f64) -> Self {
        Self {
            min_spin_rate: 0.0,
            max_spin_rate: omega_s,
            max_angular_acceleration: 2.0 * omega_s / t_s,
            gravity,
            bandwidth: omega_s.max(2.0 * std::f64::consts::PI / t_s),
        }
    }
}

/// The `[motion]` table, checked against the `[spinup]` (if any) it must contain.
fn parse_motion(text: &str, m: &RawMotion, spin: Option<&Spin>) -> Result<MotionEnvelope, AdviceError> {
    let max = checked(text, "motion.max_spin_rate", &m.max_spin_rate, non_negative)?;
    let min = opt(text, "motion.min_spin_rate", &m.min_spin_rate, non_negative)?.unwrap_or(0.0);
    if min > max {
        let span = m.min_spin_rate.as_ref().map_or(0..0, Spanned::span);
        let message = format!("min_spin_rate = {min} exceeds max_spin_rate = {max}");
        return contradiction(text, "motion.min_spin_rate", span, message);
    }
    let acc = checked(text, "motion.max_angular_acceleration", &m.max_angular_acceleration, non_negative)?;
    if let Some(Spin { omega_s, t_s, span, .. }) = spin.cloned() {
        if omega_s > max * (1.0 + 1e-12) {
            let message = format!("the spin-up reaches {omega_s} rad/s, above motion.max_spin_rate = {max}");
            return contradiction(text, "spinup.omega_s", span, message);
        }
        let peak = 2.0 * omega_s / t_s;
        if peak > acc * (1.0 + 1e-12) {
            let message =
                format!("the spin-up's peak angular acceleration 2 omega_s / t_s = {peak} exceeds {acc}");
            return contradiction(
                text,
                "motion.max_angular_acceleration",
                m.max_angular_acceleration.span(),
                message,
            );
        }
    }
    let default_gravity = spin.map_or(0.0, |s| s.gravity);
    let default_bw = spin.map_or(max, |s| max.max(2.0 * std::f64::consts::PI / s.t_s));
    Ok(MotionEnvelope {
        min_spin_rate: min,
        max_spin_rate: max,
        max_angular_acceleration: acc,
        gravity: opt(text, "motion.gravity", &m.gravity, non_negative)?.unwrap_or(default_gravity),
        bandwidth: opt(text, "motion.bandwidth", &m.bandwidth, non_negative)?.unwrap_or(default_bw),
    })
}

/// `rho_inf` of generalized-alpha, in `[0, 1]`.
fn rho_inf(name: &'static str, value: f64) -> Result<f64, ParamError> {
    in_range(name, value, 0.0, 1.0)
}

/// The `[host]` table.
fn parse_host(text: &str, h: &RawHost) -> Result<Host, AdviceError> {
    let dt = opt(text, "host.dt", &h.dt, positive)?.unwrap_or(DEFAULT_DT);
    let rho = opt(text, "host.rho_inf", &h.rho_inf, rho_inf)?;
    let integrator = match h.integrator.as_ref().map(|s| (s.get_ref().as_str(), s.span())) {
        None | Some(("midpoint", _)) | Some(("implicit-midpoint", _)) => {
            if let Some(s) = &h.rho_inf {
                let message = "rho_inf is a generalized-alpha parameter; the integrator is the midpoint rule";
                return contradiction(text, "host.rho_inf", s.span(), message.into());
            }
            Integrator::ImplicitMidpoint
        }
        Some(("generalized-alpha", _)) | Some(("game", _)) => {
            Integrator::GeneralizedAlpha { rho_inf: rho.unwrap_or(0.6) }
        }
        Some((other, span)) => {
            let message =
                format!("unknown integrator `{other}` (expected `midpoint` or `generalized-alpha`)");
            return at(text, "host.integrator", span, AdviceError::Contradiction { message });
        }
    };
    Ok(Host { dt, integrator })
}

impl AdviceScene {
    /// Parses and validates a scene.
    ///
    /// # Errors
    /// [`AdviceError::Scene`] ([`SceneError::Invalid`]) with line, column and field for malformed
    /// TOML, a missing or unknown field, a wrong type, an invalid value
    /// (NaN, infinite, non-positive length/density/stiffness/dt/tolerance,
    /// negative masses, radii, rates), or contradictory values
    /// (`min_spin_rate > max_spin_rate`, a `[spinup]` outside the
    /// `[motion]` envelope, `rho_inf` with the midpoint rule, neither
    /// `[motion]` nor `[spinup]`).
    pub fn from_toml_str(text: &str) -> Result<Self, AdviceError> {
        Self::from_toml_str_in(text, std::path::Path::new("."))
    }

    /// Parses a scene whose `[section] file` (if any) is resolved against
    /// `dir`, the scene's folder ([`AdviceScene::from_path`] passes it).
    ///
    /// # Errors
    /// As [`AdviceScene::from_toml_str`], and for a `[section]` scene as
    /// [`crate::section`]'s reader.
    pub fn from_toml_str_in(text: &str, dir: &std::path::Path) -> Result<Self, AdviceError> {
        let doc: toml::Table = toml::from_str(text).map_err(|e| SceneError::parse(text, &e))?;
        if doc.contains_key("section") {
            return crate::section::table_scene(text, dir);
        }
        let raw: RawScene = toml::from_str(text).map_err(|e| SceneError::parse(text, &e))?;
        let beam = raw.beam.to_beam(text)?;
        let tables =
            Tables { spinup: &raw.spinup, motion: &raw.motion, host: &raw.host, accuracy: &raw.accuracy };
        tables.scene(text, beam, None)
    }

    /// Reads and parses a scene file.
    ///
    /// # Errors
    /// [`AdviceError::Scene`] ([`SceneError::Io`]) if the file cannot be
    /// read, else as [`AdviceScene::from_toml_str`].
    pub fn from_path(path: impl AsRef<std::path::Path>) -> Result<Self, AdviceError> {
        let path = path.as_ref();
        let dir = path.parent().unwrap_or(std::path::Path::new("."));
        Self::from_toml_str_in(&read_scene(path)?, dir).map_err(|e| match e {
            AdviceError::Scene(s) => AdviceError::Scene(s.in_file(path)),
            other => other,
        })
    }

    /// Checks every value of a scene built by hand (the fields are
    /// public, so [`AdviceScene::from_toml_str`]'s checks can be bypassed):
    /// beam values as in the scene file, a finite non-negative envelope
    /// with `min_spin_rate <= max_spin_rate`, a positive `dt`,
    /// `rho_inf` in `[0, 1]`, a tolerance (if any) in `(0, 1)`, and
    /// finite ratios `alpha`, `mu` and time scales.
    ///
    /// # Errors
    /// [`AdviceError::InvalidParameter`] naming the field (`beam.length`,
    /// `motion.max_spin_rate`, `host.dt`, ...); [`AdviceError::Contradiction`]
    /// for `min_spin_rate > max_spin_rate`.
    pub fn validate(&self) -> Result<(), AdviceError> {
        self.beam.validate()?;
        if let Some(section) = &self.section {
            if crate::section::span_averages(section)? != self.beam {
                return Err(AdviceError::Contradiction {
                    message: "a scene with a section table must carry the table's span averages as its beam \
                              (AdviceScene::with_section)"
                        .into(),
                });
            }
        }
        finite("alpha", self.alpha())?;
        finite("mu", self.mu())?;
        for plane in [flexhub_beam::Plane::InPlane, flexhub_beam::Plane::OutOfPlane] {
            positive("time_scale", self.time_scale(plane))?;
        }
        let m = &self.motion;
        check_all(&[
            ("motion.min_spin_rate", m.min_spin_rate, Rule::NonNegative),
            ("motion.max_spin_rate", m.max_spin_rate, Rule::NonNegative),
            ("motion.max_angular_acceleration", m.max_angular_acceleration, Rule::NonNegative),
            ("motion.gravity", m.gravity, Rule::NonNegative),
            ("motion.bandwidth", m.bandwidth, Rule::NonNegative),
        ])?;
        if m.min_spin_rate > m.max_spin_rate {
            return Err(AdviceError::Contradiction {
                message: format!(
                    "min_spin_rate = {} exceeds max_spin_rate = {}",
                    m.min_spin_rate, m.max_spin_rate
                ),
            });
        }
        positive("host.dt", self.host.dt)?;
        if let Integrator::GeneralizedAlpha { rho_inf: r } = self.host.integrator {
            rho_inf("host.rho_inf", r)?;
        }
        if let Some(t) = self.accuracy.tolerance {
            crate::request::check_tolerance(t)?;
        }
        Ok(())
    }

    /// `alpha = R / l` \[-\].
    #[must_use]
    pub fn alpha(&self) -> f64 {
        self.beam.hub_radius / self.beam.length
    }

    /// `mu = M / (rhoA l)` \[-\].
    #[must_use]
    pub fn mu(&self) -> f64 {
        self.beam.tip_mass / (self.beam.rho_a * self.beam.length)
    }

    /// Bending time scale `sqrt(rhoA l^4 / EI)` of the in-plane (`EI`) or
    /// out-of-plane (`EI_out`) bending \[s\]; `eta = Omega` times it.
    #[must_use]
    pub fn time_scale(&self, plane: flexhub_beam::Plane) -> f64 {
        let ei = match plane {
            flexhub_beam::Plane::InPlane => self.beam.ei,
            flexhub_beam::Plane::OutOfPlane => self.beam.ei_out,
        };
        (self.beam.rho_a * self.beam.length.powi(4) / ei).sqrt()
    }
}

fn parse_accuracy(text: &str, a: &RawAccuracy) -> Result<SceneAccuracy, AdviceError> {
    let quantity = match &a.quantity {
        None => None,
        Some(q) => match q.get_ref().parse::<Quantity>() {
            Ok(q) => Some(q),
            Err(message) => {
                return at(text, "accuracy.quantity", q.span(), AdviceError::Contradiction { message })
            }
        },
    };
    let tolerance = match &a.tolerance {
        None => None,
        Some(t) => match crate::request::check_tolerance(*t.get_ref()) {
            Ok(v) => Some(v),
            Err(e) => return at(text, "accuracy.tolerance", t.span(), e.into()),
        },
    };
    let modes = match &a.modes {
        None => None,
        Some(m) => {
            let v = *m.get_ref();
            if v < 1 || v > crate::MAX_MODES_OF_INTEREST as i64 {
                return at(
                    text,
                    "accuracy.modes",
                    m.span(),
                    ParamError::rule("modes", v as f64, "must be in 1..=4").into(),
                );
            }
            Some(v as usize)
        }
    };
    let planes = match &a.planes {
        None => None,
        Some(p) => match p.get_ref().parse::<PlaneSet>() {
            Ok(p) => Some(p),
            Err(message) => {
                return at(text, "accuracy.planes", p.span(), AdviceError::Contradiction { message })
            }
        },
    };
    let allowed = match &a.models {
        None if a.rotating_basis.is_none() && a.enriched_basis.is_none() => None,
        None => Some(Allowed {
            rotating_basis: a.rotating_basis.unwrap_or(true),
            enriched_basis: a.enriched_basis.unwrap_or(true),
            ..Allowed::default()
        }),
        Some(list) => {
            let mut al = Allowed::none();
            for m in list.get_ref() {
                match m.as_str() {
                    "rigid" => al.rigid = true,
                    "linear" => al.linear = true,
                    "stiffened" => al.stiffened = true,
                    "second-order" => al.second_order = true,
                    other => {
                        return at(
                            text,
                            "accuracy.models",
                            list.span(),
                            AdviceError::Contradiction {
                                message: format!(
                                "unknown model `{other}` (expected rigid, linear, stiffened, second-order)"
                            ),
                            },
                        )
                    }
                }
            }
            if !al.any_model() {
                return at(
                    text,
                    "accuracy.models",
                    list.span(),
                    AdviceError::Contradiction { message: "no model allowed".into() },
                );
            }
            al.rotating_basis = a.rotating_basis.unwrap_or(true);
            al.enriched_basis = a.enriched_basis.unwrap_or(true);
            Some(al)
        }
    };
    let d = SceneAccuracy::default();
    Ok(SceneAccuracy {
        quantity,
        tolerance,
        modes: modes.unwrap_or(d.modes),
        planes: planes.unwrap_or(d.planes),
        allowed: allowed.unwrap_or(d.allowed),
    })
}
