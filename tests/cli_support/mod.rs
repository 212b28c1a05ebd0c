//! What the CLI tests share: running the `flexhub` binary.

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
