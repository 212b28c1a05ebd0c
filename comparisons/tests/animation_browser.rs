//! The committed quick report's spin-up animation draws and moves in a
//! real browser: `scripts/check_animation.sh` screenshots it in headless
//! Chromium (installed by `scripts/setup.sh`) at two virtual times and
//! fails if either picture is blank or if they are the same.

use std::path::Path;
use std::process::Command;

#[test]
fn the_animation_draws_and_moves_in_chromium() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).parent().unwrap();
    let svg = root.join("comparisons/report-quick/spinup_animation.svg");
    let out = std::env::temp_dir().join(format!("flexhub-animation-{}", std::process::id()));
    let run = Command::new("bash")
        .arg(root.join("scripts/check_animation.sh"))
        .arg(&svg)
        .arg(&out)
        .output()
        .expect("bash runs");
    let said = format!("{}{}", String::from_utf8_lossy(&run.stdout), String::from_utf8_lossy(&run.stderr));
    assert!(run.status.success(), "browser check failed (run scripts/setup.sh for chromium): {said}");
    assert!(out.join("early.png").exists() && out.join("late.png").exists(), "{said}");
    let _ = std::fs::remove_dir_all(&out);
}
