//! The committed quick report is the output of the committed code: running
//! `flexhub report --quick` now reproduces every deterministic CSV in
//! `comparisons/report-quick/` byte for byte (timings, `timing_*.csv`,
//! are excluded: they are measurements, not results). Regenerate with
//! `make report` after changing a model.

use std::path::Path;

#[test]
fn quick_report_matches_the_committed_csvs() {
    let committed = Path::new(env!("CARGO_MANIFEST_DIR")).join("report-quick");
    let fresh = std::env::temp_dir().join(format!("flexhub-quick-{}", std::process::id()));
    let mut options = flexhub_comparisons::ReportOptions::new(&fresh, true);
    options.progress = false;
    flexhub_comparisons::run(&options).expect("quick report runs");
    let mut compared = 0;
    for entry in std::fs::read_dir(&committed).expect("committed quick report exists") {
        let path = entry.unwrap().path();
        let name = path.file_name().unwrap().to_string_lossy().to_string();
        if !name.ends_with(".csv") || name.starts_with("timing_") {
            continue;
        }
        let want = std::fs::read(&path).unwrap();
        let got = std::fs::read(fresh.join(&name)).unwrap_or_else(|_| panic!("{name} not produced"));
        assert!(want == got, "{name} differs from the committed quick report: run `make report`");
        compared += 1;
    }
    assert!(compared >= 5, "only {compared} CSVs compared");
    let _ = std::fs::remove_dir_all(&fresh);
}
