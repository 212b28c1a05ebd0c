//! The report being written: its folder, its README text, its CSV files.

use crate::cells::header;
use crate::ReportError;
use serde::Serialize;
use std::fmt::Write as _;
use std::path::{Path, PathBuf};

/// A report in progress.
#[derive(Debug)]
pub struct Report {
    dir: PathBuf,
    text: String,
    /// Quick mode (fewer points).
    pub quick: bool,
}

impl Report {
    /// Creates the output folder.
    ///
    /// # Errors
    /// [`ReportError::Io`].
    pub fn create(dir: &Path, quick: bool) -> Result<Self, ReportError> {
        std::fs::create_dir_all(dir).map_err(|source| ReportError::Io { path: dir.into(), source })?;
        let mut text = String::new();
        text.push_str("# flexhub comparisons report\n\n");
        let _ = writeln!(
            text,
            "Regenerate with `cargo run --release -- report{}`. Every table and plot has a CSV beside this file; \
             frequencies are nondimensional as in `shared/seed/MODEL.md` \
             (`omega_phys = omega sqrt(EI/(rhoA l^4))`, `eta = Omega sqrt(rhoA l^4/EI)`).\n",
            if quick { " --quick" } else { "" }
        );
        if quick {
            text.push_str("**Quick mode**: fewer points and shorter runs than the full report.\n\n");
        }
        Ok(Self { dir: dir.into(), text, quick })
    }

    /// Path of a file in the report folder.
    #[must_use]
    pub fn path(&self, name: &str) -> PathBuf {
        self.dir.join(name)
    }

    /// Appends Markdown to the README.
    pub fn md(&mut self, text: &str) {
        self.text.push_str(text);
        if !text.ends_with('\n') {
            self.text.push('\n');
        }
    }

    /// Writes a CSV file of typed rows: the header is the field names of
    /// `R` (a nested struct's in its place: `cells::header`), the cells
    /// their serialised values (the `cells` module of this crate). An
    /// empty table writes an empty file (the header comes from a row).
    ///
    /// # Errors
    /// [`ReportError::Csv`]; [`ReportError::Table`] when `R` is not a row.
    pub fn rows<R: Serialize>(&self, name: &str, rows: &[R]) -> Result<(), ReportError> {
        let path = self.path(name);
        let err = |source| ReportError::Csv { path: path.clone(), source };
        let mut w = csv::WriterBuilder::new().has_headers(false).from_path(&path).map_err(err)?;
        if let Some(first) = rows.first() {
            let names = header(first).map_err(|source| ReportError::Table { path: path.clone(), source })?;
            w.write_record(names).map_err(err)?;
        }
        for r in rows {
            w.serialize(r).map_err(err)?;
        }
        w.flush().map_err(|source| ReportError::Io { path: path.clone(), source })?;
        Ok(())
    }

    /// Writes `README.md`.
    ///
    /// # Errors
    /// [`ReportError::Io`].
    pub fn finish(self) -> Result<(), ReportError> {
        let path = self.path("README.md");
        std::fs::write(&path, &self.text).map_err(|source| ReportError::Io { path, source })
    }
}

/// Formats a number with 10 significant digits (stable across runs).
#[must_use]
pub fn num(x: f64) -> String {
    if x == 0.0 || !x.is_finite() {
        return format!("{x}");
    }
    let mag = x.abs().log10().floor() as i32;
    if (-4..10).contains(&mag) {
        let decimals = (9 - mag).max(0) as usize;
        format!("{x:.decimals$}")
    } else {
        format!("{x:.9e}")
    }
}

/// Appends one Markdown table row, `| a | b | ... |`, to `md`.
pub fn md_row<S: AsRef<str>>(md: &mut String, cells: &[S]) {
    md.push('|');
    for c in cells {
        md.push(' ');
        md.push_str(c.as_ref());
        md.push_str(" |");
    }
    md.push('\n');
}
