//! Invariant: the report's CSV files are a pure function of the code and
//! the options. Two `--quick` runs into different folders write the same
//! set of CSV files with identical bytes, except the `timing_*.csv` files
//! (wall-clock measurements, by design the only non-deterministic data).

use flexhub_comparisons::{run, ReportOptions};
use std::collections::BTreeMap;
use std::path::{Path, PathBuf};

fn unique_dir(tag: &str) -> PathBuf {
    let nanos =
        std::time::SystemTime::now().duration_since(std::time::UNIX_EPOCH).map_or(0, |d| d.as_nanos());
    std::env::temp_dir().join(format!("flexhub-determinism-{}-{nanos}-{tag}", std::process::id()))
}

/// Every non-timing CSV of a report folder, by file name.
fn csvs(dir: &Path) -> BTreeMap<String, Vec<u8>> {
    let mut out = BTreeMap::new();
    for entry in std::fs::read_dir(dir).expect("report folder") {
        let path = entry.expect("entry").path();
        let name = path.file_name().and_then(|n| n.to_str()).unwrap_or_default().to_string();
        if name.ends_with(".csv") && !name.starts_with("timing_") {
            out.insert(name, std::fs::read(&path).expect("readable CSV"));
        }
    }
    out
}

#[test]
fn two_quick_runs_write_identical_csv_bytes() {
    let dirs = [unique_dir("a"), unique_dir("b")];
    for d in &dirs {
        let mut options = ReportOptions::new(d, true);
        options.progress = false;
        run(&options).expect("quick report");
    }
    let (a, b) = (csvs(&dirs[0]), csvs(&dirs[1]));
    assert!(a.len() >= 10, "expected the report's CSV files, found {:?}", a.keys().collect::<Vec<_>>());
    assert_eq!(a.keys().collect::<Vec<_>>(), b.keys().collect::<Vec<_>>(), "different sets of CSV files");
    for (name, bytes) in &a {
        let other = &b[name];
        if bytes != other {
            let line = bytes
                .split(|&c| c == b'\n')
                .zip(other.split(|&c| c == b'\n'))
                .position(|(x, y)| x != y)
                .map_or(0, |i| i + 1);
            panic!("{name} differs between runs (first at line {line})");
        }
    }
    for d in &dirs {
        let _ = std::fs::remove_dir_all(d);
    }
}
