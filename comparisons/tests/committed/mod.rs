//! The committed quick report's CSVs as the checks of `tests/` read them:
//! one row a map from column name to cell.

use std::collections::HashMap;
use std::path::{Path, PathBuf};

/// A CSV row: column name to cell text.
pub type Row = HashMap<String, String>;

/// The committed quick report's folder.
#[allow(dead_code)]
pub fn dir() -> PathBuf {
    Path::new(env!("CARGO_MANIFEST_DIR")).join("report-quick")
}

/// Every row of `file` in the committed quick report.
pub fn rows(file: &str) -> Vec<Row> {
    let mut reader = csv::Reader::from_path(dir().join(file)).unwrap_or_else(|e| panic!("{file}: {e}"));
    let header: Vec<String> = reader.headers().unwrap().iter().map(str::to_owned).collect();
    reader
        .records()
        .map(|r| header.iter().cloned().zip(r.unwrap().iter().map(str::to_owned)).collect())
        .collect()
}

/// The cell `key` as a number (`None` for a word such as `n/a`).
#[allow(dead_code)]
pub fn num(row: &Row, key: &str) -> Option<f64> {
    row[key].parse().ok()
}
