//! Invariant: the report's CSV files are a pure function of the code and
//! the options, whatever the number of threads. Two `--quick` runs into
//! different folders, one on a rayon pool of 1 thread and one on 2 threads
//! (the report's parallel sweeps use rayon's current pool), write the
//! same set of CSV files with identical bytes (FNV-1a hashes printed),
//! except the `timing_*.csv` files (wall-clock measurements, by design
//! the only non-deterministic data).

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

/// 64-bit FNV-1a hash of `bytes` (a fingerprint to compare runs by eye).
fn fnv1a(bytes: &[u8]) -> u64 {
    bytes.iter().fold(0xcbf2_9ce4_8422_2325, |h, &b| (h ^ u64::from(b)).wrapping_mul(0x0100_0000_01b3))
}

#[test]
fn quick_runs_on_one_and_two_threads_write_identical_csv_bytes() {
    let dirs = [unique_dir("a"), unique_dir("b")];
    for (d, threads) in dirs.iter().zip([1, 2]) {
        let mut options = ReportOptions::new(d, true);
        options.progress = false;
        let pool = rayon::ThreadPoolBuilder::new().num_threads(threads).build().expect("thread pool");
        pool.install(|| run(&options)).expect("quick report");
    }
    let (a, b) = (csvs(&dirs[0]), csvs(&dirs[1]));
    for (name, bytes) in &a {
        println!("{name}: fnv1a64 {:016x} (1 thread), {:016x} (2 threads)", fnv1a(bytes), fnv1a(&b[name]));
    }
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
            panic!("{name} differs between the 1- and 2-thread runs (first at line {line})");
        }
    }
    for d in &dirs {
        let _ = std::fs::remove_dir_all(d);
    }
}
