//! Scenes for beams with a section table: a TOML file giving the length,
//! hub radius and tip mass, with the table inline or in a file beside it.
//! The hub radius and the tip mass default to 0.
//!
//! ```toml
//! [beam]
//! length = 61.5          # m, flexible length
//! hub_radius = 1.5       # m, root's distance from the rotation axis
//! tip_mass = 0.0         # kg (optional)
//!
//! [section]
//! file = "nrel5mw_blade.csv"   # beside the scene: .csv, or .dat = ElastoDyn blade file
//! # or inline, the four columns of `Section::new`:
//! # station = [0.0, 1.0]
//! # mass = [2.0, 1.0]    # kg/m
//! # flap = [8.0, 1.0]    # N m^2, out of the plane of rotation
//! # edge = [8.0, 1.0]    # N m^2, in the plane of rotation
//! ```

use super::read::with_line;
use super::{Section, SectionBeam};
use crate::ExactError;
use flexhub_check::toml_location::{line_col, locate};
use serde::Deserialize;
use std::path::Path;
use toml::Spanned;

/// The tables other flexhub commands read from the same scene file (the
/// advisor's `[spinup]`, `[motion]`, `[host]`, `[accuracy]`): a section
/// scene may carry them, and the section reader leaves them to those
/// commands. Any other table is refused, so a misspelt one is not lost.
pub const OTHER_COMMANDS_TABLES: [&str; 4] = ["spinup", "motion", "host", "accuracy"];

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawScene {
    beam: RawBeam,
    section: RawSection,
    // Read by other commands (`OTHER_COMMANDS_TABLES`), not here.
    #[serde(default, rename = "spinup")]
    _spinup: Option<toml::Value>,
    #[serde(default, rename = "motion")]
    _motion: Option<toml::Value>,
    #[serde(default, rename = "host")]
    _host: Option<toml::Value>,
    #[serde(default, rename = "accuracy")]
    _accuracy: Option<toml::Value>,
}

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawBeam {
    length: Spanned<f64>,
    #[serde(default)]
    hub_radius: Option<Spanned<f64>>,
    #[serde(default)]
    tip_mass: Option<Spanned<f64>>,
}

type Column = Spanned<Vec<Spanned<f64>>>;

#[derive(Deserialize)]
#[serde(deny_unknown_fields)]
struct RawSection {
    file: Option<Spanned<String>>,
    station: Option<Column>,
    mass: Option<Column>,
    flap: Option<Column>,
    edge: Option<Column>,
}

/// A parse or value error of a scene text, with the 1-based line of the
/// field at fault for errors that do not carry their own (0 if unknown).
type Located = (usize, ExactError);

fn format_error(line: usize, table: Option<&str>, reason: impl Into<String>) -> Located {
    (0, ExactError::SceneFormat { line, table: table.map(str::to_string), reason: reason.into() })
}

/// Reads a section file by its extension: `.dat` is an ElastoDyn blade
/// file, anything else a CSV table. Errors name the file
/// ([`ExactError::InFile`]).
///
/// # Errors
/// [`ExactError::Io`] if the file cannot be read; else as
/// [`Section::from_csv_str`] / [`Section::from_elastodyn_str`], in an
/// [`ExactError::InFile`].
pub fn read_section_file(path: &Path) -> Result<Section, ExactError> {
    let text = std::fs::read_to_string(path)
        .map_err(|e| ExactError::Io { path: path.display().to_string(), reason: e.to_string() })?;
    let read = if path.extension().is_some_and(|e| e.eq_ignore_ascii_case("dat")) {
        Section::from_elastodyn_str(&text)
    } else {
        Section::from_csv_str(&text)
    };
    read.map_err(|e| in_file(path, 0, e))
}

/// What a section scene's reader does not apply, one sentence each (for a
/// command to print as a warning): the `Adj*` factors other than 1 of an
/// ElastoDyn blade file named by `[section] file`
/// ([`super::elastodyn_adjustments`]). Empty for any other scene, and for
/// one that cannot be read (its reader reports that).
#[must_use]
pub fn scene_notes(path: &Path) -> Vec<String> {
    let file = std::fs::read_to_string(path)
        .ok()
        .and_then(|t| t.parse::<toml::Table>().ok())
        .and_then(|t| t.get("section")?.get("file")?.as_str().map(str::to_string));
    let Some(file) = file.filter(|f| f.to_ascii_lowercase().ends_with(".dat")) else { return Vec::new() };
    let table = path.parent().unwrap_or(Path::new(".")).join(&file);
    let Ok(text) = std::fs::read_to_string(&table) else { return Vec::new() };
    super::elastodyn_adjustments(&text)
        .into_iter()
        .map(|(name, value)| {
            format!("`{}`: {name} = {value} is not applied (the table is read as printed)", table.display())
        })
        .collect()
}

fn in_file(path: &Path, line: usize, error: ExactError) -> ExactError {
    ExactError::InFile { path: path.display().to_string(), line, error: Box::new(error) }
}

/// The values of an inline column, and the line of each.
fn column(text: &str, c: Column) -> (Vec<f64>, Vec<usize>) {
    c.into_inner().into_iter().map(|v| (*v.get_ref(), line_col(text, v.span().start).0)).unzip()
}

fn parse(text: &str, dir: &Path) -> Result<SectionBeam, Located> {
    let raw: RawScene = toml::from_str(text).map_err(|e| {
        let at = locate(text, &e);
        let message = e.message().trim().lines().collect::<Vec<_>>().join("; ");
        let top_level = at.field.as_deref().is_some_and(|f| !f.contains('.'));
        let message = if message.contains("unknown field") && top_level {
            format!("{message} (tables read by other commands, left to them: {OTHER_COMMANDS_TABLES:?})")
        } else {
            message
        };
        // `beam.rho_a`: the table is the part before the dot.
        let table = at.field.as_deref().and_then(|f| f.split_once('.')).map(|(t, _)| t);
        format_error(at.line, table, message)
    })?;
    let s = raw.section;
    let header = line_col(text, text.find("[section]").unwrap_or(0)).0;
    let section = match (s.file, s.station, s.mass, s.flap, s.edge) {
        (Some(file), None, None, None, None) => {
            let line = line_col(text, file.span().start).0;
            read_section_file(&dir.join(file.get_ref())).map_err(|e| (line, e))?
        }
        (None, Some(station), Some(mass), Some(flap), Some(edge)) => {
            let columns = [station, mass, flap, edge].map(|c| column(text, c));
            let lines = columns.clone().map(|(_, l)| l);
            let [station, mass, flap, edge] = columns.map(|(v, _)| v);
            Section::new(station, mass, flap, edge).map_err(|e| {
                let column_lines = |name: &str| match name {
                    "mass" => &lines[1],
                    "flap" => &lines[2],
                    "edge" => &lines[3],
                    _ => &lines[0],
                };
                match &e {
                    ExactError::InvalidSection { column, .. } => {
                        let at = column_lines(column);
                        (0, with_line(e.clone(), |row| at.get(row).copied()))
                    }
                    _ => (header, e),
                }
            })?
        }
        (file, station, mass, flap, edge) => {
            let given = [("station", station.is_some()), ("mass", mass.is_some())];
            let given = given.into_iter().chain([("flap", flap.is_some()), ("edge", edge.is_some())]);
            let (arrays, missing): (Vec<_>, Vec<_>) = given.partition(|g| g.1);
            let names =
                |v: Vec<(&str, bool)>| v.iter().map(|g| format!("`{}`", g.0)).collect::<Vec<_>>().join(", ");
            let reason = if file.is_some() {
                format!("[section] has both `file` and arrays ({}): give one, not both", names(arrays))
            } else if arrays.is_empty() {
                "[section] needs either `file` or all of `station`, `mass`, `flap`, `edge`".to_string()
            } else {
                format!(
                    "[section] arrays: {} missing (a table needs `station`, `mass`, `flap` and `edge`)",
                    names(missing)
                )
            };
            return Err(format_error(header, Some("section"), reason));
        }
    };
    let b = raw.beam;
    let value = |v: &Spanned<f64>| (line_col(text, v.span().start).0, *v.get_ref());
    let length = value(&b.length);
    let hub_radius = b.hub_radius.as_ref().map_or((0, 0.0), value);
    let tip_mass = b.tip_mass.as_ref().map_or((0, 0.0), value);
    SectionBeam::new(section, length.1, hub_radius.1, tip_mass.1).map_err(|e| {
        let line = match &e {
            ExactError::InvalidParameter(p) if p.name == "hub_radius" => hub_radius.0,
            ExactError::InvalidParameter(p) if p.name == "tip_mass" => tip_mass.0,
            _ => length.0,
        };
        (line, e)
    })
}

impl SectionBeam {
    /// Parses a scene; a `file` in `[section]` is resolved against `dir`
    /// (the scene's folder). Tables of other commands
    /// ([`OTHER_COMMANDS_TABLES`]) are left alone.
    ///
    /// # Errors
    /// [`ExactError::SceneFormat`] for TOML that does not fit the scene
    /// (the TOML error's message, with its line and table); [`ExactError::Io`] for an
    /// unreadable table file; a table file's own error in an
    /// [`ExactError::InFile`] naming it; else as [`SectionBeam::new`].
    pub fn from_toml_str(text: &str, dir: &Path) -> Result<Self, ExactError> {
        parse(text, dir).map_err(|(_, e)| e)
    }

    /// Reads a scene file (see [`SectionBeam::from_toml_str`]). Every
    /// error is an [`ExactError::InFile`] naming it, with the line of the
    /// field at fault.
    ///
    /// # Errors
    /// [`ExactError::Io`] if it cannot be read; else as
    /// [`SectionBeam::from_toml_str`], in an [`ExactError::InFile`].
    pub fn from_file(path: &Path) -> Result<Self, ExactError> {
        let text = std::fs::read_to_string(path)
            .map_err(|e| ExactError::Io { path: path.display().to_string(), reason: e.to_string() })?;
        parse(&text, path.parent().unwrap_or(Path::new("."))).map_err(|(line, e)| in_file(path, line, e))
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    const TABLE: &str = "station = [0.0, 1.0]\nmass = [2.0, 1.0]\nflap = [8.0, 1.0]\nedge = [8.0, 1.0]\n";

    fn read(text: &str) -> Result<SectionBeam, ExactError> {
        SectionBeam::from_toml_str(text, Path::new("."))
    }

    #[test]
    fn other_commands_tables_are_left_alone_and_others_refused() {
        let scene = format!(
            "[beam]\nlength = 2.0\nhub_radius = 0.5\n\n[section]\n{TABLE}\n[spinup]\nomega_s = 3.0\n"
        );
        assert_eq!(read(&scene).unwrap().length(), 2.0);
        let typo = format!(
            "[beam]\nlength = 2.0\nhub_radius = 0.5\n\n[section]\n{TABLE}\n[spinpu]\nomega_s = 3.0\n"
        );
        match read(&typo) {
            Err(ExactError::SceneFormat { line: 11, table: None, reason }) => {
                assert!(reason.contains("spinpu") && reason.contains("other commands"), "{reason}");
            }
            other => panic!("expected a located format error, got {other:?}"),
        }
    }

    #[test]
    fn inline_values_and_toml_errors_carry_their_lines() {
        let bad = "[beam]\nlength = 2.0\nhub_radius = 0.5\n[section]\nstation = [0.0, 1.0]\nmass = [2.0,\n  -1.0]\nflap = [8.0, 1.0]\nedge = [8.0, 1.0]\n";
        let err = read(bad).unwrap_err();
        assert!(matches!(err, ExactError::InvalidSection { row: 1, line: 7, column: "mass", .. }), "{err:?}");
        assert_eq!(
            err.to_string(),
            "invalid section table, station 2 (line 7), column `mass` = -1: must be positive"
        );
        let err = read("[beam]\nlength = 2.0\nhub_radius = x\n").unwrap_err();
        assert!(matches!(err, ExactError::SceneFormat { line: 3, .. }), "{err:?}");
        // An unknown key of `[beam]` names the beam table, not the section table (U3 L3).
        let err = read(&format!("[beam]\nlength = 2.0\nhub_radius = 0.5\n\nrho_a = 1.0\n[section]\n{TABLE}"))
            .unwrap_err();
        assert!(
            err.to_string()
                .starts_with("cannot read the scene's [beam] table (line 5): unknown field `rho_a`"),
            "{err}"
        );
    }

    #[test]
    fn a_file_names_itself_and_the_table_file_it_reads() {
        let dir = std::env::temp_dir().join(format!("flexhub-exact-scene-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        std::fs::write(dir.join("t.csv"), "station,mass,flap,edge\n0,1,1,1\n1,0,1,1\n").unwrap();
        std::fs::write(
            dir.join("s.toml"),
            "[beam]\nlength = 2.0\nhub_radius = 0.5\n[section]\nfile = \"t.csv\"\n",
        )
        .unwrap();
        std::fs::write(
            dir.join("r.toml"),
            format!("[beam]\nlength = -2.0\nhub_radius = 0.5\n[section]\n{TABLE}"),
        )
        .unwrap();
        let table = SectionBeam::from_file(&dir.join("s.toml")).unwrap_err().to_string();
        let beam = SectionBeam::from_file(&dir.join("r.toml")).unwrap_err();
        std::fs::remove_dir_all(&dir).unwrap();
        assert!(
            table.contains("s.toml` (line 5): `")
                && table.contains("t.csv`: invalid section table, station 2 (line 3), column `mass` = 0"),
            "{table}"
        );
        assert!(matches!(beam.innermost(), ExactError::InvalidParameter(p) if p.name == "length"));
        assert!(beam.to_string().contains("r.toml` (line 2): invalid parameter `length`"), "{beam}");
    }
}
