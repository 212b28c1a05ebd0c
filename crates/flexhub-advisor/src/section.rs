//! Advice scenes with a section table: the beam of `flexhub exact
//! --section` and `flexhub modal --section` (`models/nrel5mw_blade.toml`,
//! `models/tapered_link.toml`; [`flexhub_exact::SectionBeam`]'s scene
//! format) plus the advisor's `[spinup]`, `[motion]`, `[host]` and
//! `[accuracy]`:
//!
//! ```toml
//! [beam]
//! length = 10.0          # m
//! hub_radius = 0.0       # m (default 0)
//! tip_mass = 0.0         # kg (default 0)
//!
//! [section]              # as flexhub-exact reads it: inline, or `file = "blade.csv"`
//! station = [0.0, 1.0]   # (.csv or ElastoDyn .dat beside the scene)
//! mass = [1.8, 0.6]      # kg/m
//! flap = [21000.0, 7000.0]
//! edge = [21000.0, 7000.0]
//!
//! [spinup]               # and/or [motion]; [host], [accuracy] as for a uniform beam
//! omega_s = 6.0
//! t_s = 15.0
//! t_end = 20.0
//! ```
//!
//! The table gives the mass and both stiffnesses: a `rho_a`, `ei` or
//! `ei_out` beside a `[section]` is refused (a located contradiction), as
//! is any other `[beam]` field (there is no finite EA for a table).
//!
//! ## What the advisor predicts on a table
//!
//! * Frequencies: the table's exact frequencies (`flexhub-exact`'s
//!   non-uniform solver, [`SectionBeam::spectrum`]) against the
//!   eigenvalues of the table's modal beam ([`SectionBuilder`]) for each
//!   `n <= 8` (extrapolated above as for a uniform beam).
//! * Bases: the table's own static, rotating and enriched bases
//!   (flexhub-beam's `section` module docs: shapes computed for the table
//!   itself, the rotating basis at the design points' `eta` of the span
//!   averages), weighed as for a uniform beam. The polynomial basis is not
//!   offered (it is for a finite EA, which a table does not take); the
//!   predictor refuses it on a table with
//!   [`AdviceError::SectionUnsupported`]. On the NREL 5 MW blade the table's
//!   own bases answer frequency tolerances down to the host's time-step
//!   floor (`tests/tables.rs`: 1e-4 on Stiffened n = 4 at 12.1 rpm), where
//!   the uniform cantilever's modes that stood in for them before refused
//!   anything below 2e-3.
//! * Tip: the quasi-static tip of the table's Stiffened beam on
//!   [`TABLE_REFERENCE_MODES`] static modes is the reference
//!   deflection (a table has no exact rotating modes to sum; 1.2e-9 of
//!   the length from 48 modes on the tapered blade); the floors
//!   (F1, F2 of `crate::floor`) come from the table's own SecondOrder and
//!   Stiffened static equilibria.
//! * Cost: the uniform fits of [`crate::cost`]. A table's beam steps the
//!   same matrices (Linear, Stiffened: sizes `2n`, precomputed), and its
//!   SecondOrder tables have the same quadrature nodes as a uniform beam's
//!   (the table only changes the values stored at each node), so a step
//!   does the same operations. The bench group `table_step` of
//!   `flexhub-beam/benches/step.rs` times the table steps against the
//!   uniform ones (within the noise of each other on 2026-12-24:
//!   Stiffened n = 4 1006-1015 ns, SecondOrder n = 8 35.3-35.8 us for the
//!   uniform Kane beam, the tapered blade and the NREL 5 MW blade).

use crate::scene::{AdviceScene, Host, MotionEnvelope, RawAccuracy, RawHost, RawMotion, Tables};
use crate::AdviceError;
use flexhub_beam::{SceneBeam, SceneError, SectionBuilder, SpinupTable};
use flexhub_check::{non_negative, positive};
use flexhub_exact::SectionBeam;
use serde::Deserialize;
use std::path::Path;
use toml::Spanned;

/// Static modes of the table's reference quasi-static tip (module docs).
/// `tests/tables.rs` checks it against twice as many modes.
pub const TABLE_REFERENCE_MODES: usize = 24;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTableBeam {
    length: Spanned<f64>,
    hub_radius: Option<Spanned<f64>>,
    tip_mass: Option<Spanned<f64>>,
    rho_a: Option<Spanned<toml::Value>>,
    ei: Option<Spanned<toml::Value>>,
    ei_out: Option<Spanned<toml::Value>>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawTableScene {
    beam: RawTableBeam,
    #[allow(dead_code)]
    section: serde::de::IgnoredAny,
    spinup: Option<SpinupTable>,
    motion: Option<RawMotion>,
    host: Option<RawHost>,
    accuracy: Option<RawAccuracy>,
}

/// One `[beam]` value, checked and located.
fn value(
    text: &str,
    field: &'static str,
    v: &Option<Spanned<f64>>,
    check: fn(&'static str, f64) -> Result<f64, flexhub_check::ParamError>,
) -> Result<f64, AdviceError> {
    match v {
        None => Ok(0.0),
        Some(s) => check(field, *s.get_ref())
            .map_err(|e| AdviceError::from(SceneError::at(text, field, s.span(), AdviceError::from(e)))),
    }
}

/// The scene of a TOML text with a `[section]` (module docs); `dir` is the
/// folder a `[section] file` is in.
pub(crate) fn table_scene(text: &str, dir: &Path) -> Result<AdviceScene, AdviceError> {
    let raw: RawTableScene = toml::from_str(text).map_err(|e| SceneError::parse(text, &e))?;
    let b = &raw.beam;
    for (field, v) in [("beam.rho_a", &b.rho_a), ("beam.ei", &b.ei), ("beam.ei_out", &b.ei_out)] {
        if let Some(v) = v {
            let message = format!(
                "`{field}` beside a [section]: the table gives the mass per length and both stiffnesses"
            );
            return Err(SceneError::at(text, field, v.span(), AdviceError::Contradiction { message }).into());
        }
    }
    // The beam's values, checked here to be located with their columns;
    // then flexhub-exact's own reader of the `[beam]` + `[section]` scene
    // (it leaves this scene's other tables to this crate).
    value(text, "beam.length", &Some(b.length.clone()), positive)?;
    value(text, "beam.hub_radius", &b.hub_radius, non_negative)?;
    value(text, "beam.tip_mass", &b.tip_mass, non_negative)?;
    let section = SectionBeam::from_toml_str(text, dir).map_err(section_error)?;
    let tables =
        Tables { spinup: &raw.spinup, motion: &raw.motion, host: &raw.host, accuracy: &raw.accuracy };
    tables.scene(text, span_averages(&section)?, Some(section))
}

/// The section reader's refusal as a scene error, at the line it names.
fn section_error(e: flexhub_exact::ExactError) -> AdviceError {
    use flexhub_exact::ExactError as E;
    let line = match e.innermost() {
        E::SectionFormat { line, .. } | E::SceneFormat { line, .. } | E::InvalidSection { line, .. } => *line,
        _ => match &e {
            E::InFile { line, .. } => *line,
            _ => 0,
        },
    };
    let message = e.to_string();
    SceneError::Invalid { file: None, line, column: 0, field: Some("section".into()), message }.into()
}

/// The table's span averages as a uniform beam (its [`SectionBuilder`]'s
/// [`flexhub_beam::FlexBeam::parameters`]).
///
/// # Errors
/// The beam crate's refusal of the table.
pub(crate) fn span_averages(section: &SectionBeam) -> Result<SceneBeam, AdviceError> {
    let p = SectionBuilder::new(section).parameters();
    p.validate()?;
    Ok(p)
}

impl AdviceScene {
    /// The advice scene of a section table (the library entry point of a
    /// `[section]` scene): `beam` is set to the table's span averages.
    ///
    /// # Errors
    /// The beam crate's refusal of the table; as [`AdviceScene::validate`].
    pub fn with_section(
        section: SectionBeam,
        motion: MotionEnvelope,
        host: Host,
    ) -> Result<Self, AdviceError> {
        let scene = Self {
            beam: span_averages(&section)?,
            section: Some(section),
            motion,
            host,
            accuracy: crate::SceneAccuracy::default(),
        };
        scene.validate()?;
        Ok(scene)
    }
}
