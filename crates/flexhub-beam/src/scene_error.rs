//! The one scene error: what this crate's scene parser and
//! `flexhub-advisor`'s return when a TOML scene cannot be read or holds
//! something they refuse, located by [`crate::toml_location`].

use crate::toml_location::{line_col, locate, Location};
use std::ops::Range;
use std::path::Path;
use thiserror::Error;

/// A scene file that cannot be read, or holds what a scene parser refuses.
#[derive(Debug, Clone, PartialEq, Error)]
#[non_exhaustive]
pub enum SceneError {
    /// A scene file is malformed, misses a field, has an unknown field, a
    /// wrong type, an invalid value, or values that contradict each other.
    #[error("{}scene error{}{}: {message}", file_prefix(.file), place(*.line, *.column), field_suffix(.field))]
    Invalid {
        /// The scene file, when the text was read from one.
        file: Option<String>,
        /// 1-based line of the offending text (0 if unknown).
        line: usize,
        /// 1-based column of the offending text (0 if unknown).
        column: usize,
        /// Dotted field name (`beam.length`, `motion.max_spin_rate`), when known.
        field: Option<String>,
        /// What is wrong.
        message: String,
    },
    /// A scene file could not be read.
    #[error("cannot read scene `{path}`: {message}")]
    Io {
        /// The path that was asked for.
        path: String,
        /// The operating system's message.
        message: String,
    },
}

/// ` at line L, column C`, or nothing for an unknown place (line 0).
fn place(line: usize, column: usize) -> String {
    match (line, column) {
        (0, _) => String::new(),
        (l, 0) => format!(" at line {l}"),
        (l, c) => format!(" at line {l}, column {c}"),
    }
}

fn file_prefix(file: &Option<String>) -> String {
    file.as_ref().map_or_else(String::new, |f| format!("`{f}`: "))
}

fn field_suffix(field: &Option<String>) -> String {
    match field {
        Some(f) => format!(" (field `{f}`)"),
        None => String::new(),
    }
}

impl SceneError {
    /// A `toml` deserialisation error of `text`, located by [`locate`]
    /// (the parser's message on one line: its line breaks become `; `),
    /// with what a scene is when the text is a section table's CSV or an
    /// ElastoDyn blade file given in a scene's place.
    #[must_use]
    pub fn parse(text: &str, e: &toml::de::Error) -> Self {
        let Location { line, column, field } = locate(text, e);
        let mut message = e.message().trim().lines().collect::<Vec<_>>().join("; ");
        if let Some(what) = not_a_scene(text) {
            message = format!(
                "{message}; this is {what}, not a TOML scene: a section scene has `[beam]` (length, \
                 hub_radius, tip_mass) and `[section]`, which names such a file as `file = \"NAME\"` \
                 (as models/nrel5mw_blade.toml does)"
            );
        }
        Self::Invalid { file: None, line, column, field, message }
    }

    /// A refused value of `field`, written at `span` of `text`.
    #[must_use]
    pub fn at(text: &str, field: &str, span: Range<usize>, message: impl ToString) -> Self {
        let (line, column) = line_col(text, span.start);
        Self::Invalid {
            file: None,
            line,
            column,
            field: Some(field.to_string()),
            message: message.to_string(),
        }
    }

    /// A field that is missing or wrong as a whole (no place in the text).
    #[must_use]
    pub fn field(field: &str, message: impl ToString) -> Self {
        Self::Invalid {
            file: None,
            line: 0,
            column: 0,
            field: Some(field.to_string()),
            message: message.to_string(),
        }
    }
}

impl SceneError {
    /// The error, naming the scene file it was found in.
    #[must_use]
    pub fn in_file(self, path: &Path) -> Self {
        match self {
            Self::Invalid { file: None, line, column, field, message } => {
                Self::Invalid { file: Some(path.display().to_string()), line, column, field, message }
            }
            other => other,
        }
    }
}

/// What a text that fails to parse as TOML is, when it is one of the
/// section-table files a scene names (U6, issue 14, L4: `flexhub exact
/// --section blade.csv` said only "expected `.`, `=`"): its first line
/// that is neither blank nor a `#` comment is a CSV header (commas, no
/// `=`, no `[`), or an ElastoDyn file's title line.
fn not_a_scene(text: &str) -> Option<&'static str> {
    let first = text.lines().map(str::trim).find(|l| !l.is_empty() && !l.starts_with('#'))?;
    if first.contains(',') && !first.contains('=') && !first.starts_with('[') {
        Some("a CSV table (a section table's columns)")
    } else if first.to_ascii_uppercase().contains("ELASTODYN") && !first.contains('=') {
        Some("an ElastoDyn blade file")
    } else {
        None
    }
}

/// The text of the scene file at `path`.
///
/// # Errors
/// [`SceneError::Io`] if it cannot be read.
pub fn read_scene(path: &Path) -> Result<String, SceneError> {
    std::fs::read_to_string(path)
        .map_err(|e| SceneError::Io { path: path.display().to_string(), message: e.to_string() })
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn messages_name_line_column_and_field() {
        let text = "[beam]\nlength = -1\n";
        let e = SceneError::at(text, "beam.length", 16..18, "must be positive");
        assert_eq!(e.to_string(), "scene error at line 2, column 10 (field `beam.length`): must be positive");
        let e = read_scene(Path::new("/nonexistent/scene.toml")).unwrap_err();
        assert!(e.to_string().starts_with("cannot read scene `/nonexistent/scene.toml`: "), "{e}");
    }

    #[test]
    fn a_section_file_in_a_scenes_place_is_named() {
        let csv = "# blade\nstation,mass,flap,edge\n0.0,13.0,2.0e5,6.0e6\n";
        let e = toml::from_str::<toml::Table>(csv).unwrap_err();
        let e = SceneError::parse(csv, &e).to_string();
        assert!(e.contains("this is a CSV table (a section table's columns), not a TOML scene"), "{e}");
        assert!(e.contains("`[section]`, which names such a file as `file = \"NAME\"`"), "{e}");
        let dat = "------- ELASTODYN V1.00.* INDIVIDUAL BLADE INPUT FILE --------------------------\n";
        let e = toml::from_str::<toml::Table>(dat).unwrap_err();
        assert!(SceneError::parse(dat, &e).to_string().contains("an ElastoDyn blade file"));
        // a TOML typo is not named as either
        let typo = "[beam]\nlength = = 1\n";
        let e = toml::from_str::<toml::Table>(typo).unwrap_err();
        assert!(!SceneError::parse(typo, &e).to_string().contains("not a TOML scene"));
    }
}
