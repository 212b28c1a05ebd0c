//! What the CLI tests share: running the `flexhub` binary, a scratch
//! directory, a refusal's error text and a CSV column.
//!
//! Each test file compiles its own copy of this module and uses a part of
//! it, hence the `dead_code` allowance.
#![allow(dead_code)]

use std::path::PathBuf;
use std::process::Command;

/// Runs `flexhub args` from the workspace root (where the shipped
/// `models/` paths resolve); returns its exit code (-1 if killed by a
/// signal), stdout and stderr.
pub fn flexhub(args: &[&str]) -> (i32, String, String) {
    let out = Command::new(env!("CARGO_BIN_EXE_flexhub"))
        .args(args)
        .current_dir(env!("CARGO_MANIFEST_DIR"))
        .output()
        .expect("runs");
    (
        out.status.code().unwrap_or(-1),
        String::from_utf8(out.stdout).expect("utf-8"),
        String::from_utf8(out.stderr).expect("utf-8"),
    )
}

/// Runs `flexhub args`, which must succeed; returns its stdout.
pub fn ok(args: &[&str]) -> String {
    let (code, out, err) = flexhub(args);
    assert_eq!(code, 0, "{args:?}: {err}");
    out
}

/// Runs `flexhub args`, which must be refused (exit code 2, nothing on
/// stdout); returns its stderr.
pub fn refused(args: &[&str]) -> String {
    let (code, out, err) = flexhub(args);
    assert_eq!(code, 2, "{args:?} should be refused; stdout {out}, stderr {err}");
    assert!(out.is_empty(), "{args:?} printed {out}");
    err
}

/// A fresh directory under the system's temporary one, named by the test
/// file (`suite`), this process and `name`.
pub fn scratch(suite: &str, name: &str) -> PathBuf {
    let dir = std::env::temp_dir().join(format!("flexhub-{suite}-{}-{name}", std::process::id()));
    std::fs::create_dir_all(&dir).expect("scratch dir");
    dir
}

/// Column `i` of a CSV with one header line, as numbers.
pub fn column(out: &str, i: usize) -> Vec<f64> {
    out.lines().skip(1).map(|l| l.split(',').nth(i).expect("column").parse().expect("number")).collect()
}
