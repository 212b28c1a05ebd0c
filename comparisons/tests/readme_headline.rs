//! The root README's headline is the committed full report's: every figure
//! in it is computed from `comparisons/report/*.csv` by
//! `flexhub_comparisons::headline::readme_block`, and this test fails when
//! the README and the report disagree (regenerate both with `make report`,
//! which runs `flexhub report --readme README.md`).

use flexhub_comparisons::headline::{readme_block, splice, BEGIN, END};
use flexhub_comparisons::ReportError;
use std::path::Path;

#[test]
fn the_readme_headline_is_computed_from_the_committed_report() {
    let root = Path::new(env!("CARGO_MANIFEST_DIR")).join("..");
    let readme = std::fs::read_to_string(root.join("README.md")).expect("README.md");
    let expected = readme_block(&root.join("comparisons/report")).expect("the committed report's CSVs");
    let start = readme.find(BEGIN).expect("README.md has the headline start marker");
    let end = readme.find(END).expect("README.md has the headline end marker") + END.len() + 1;
    let held = &readme[start..end.min(readme.len())];
    assert!(
        held == expected,
        "README.md's headline differs from the committed report (run `make report`); expected:\n{expected}"
    );
}

#[test]
fn splice_replaces_only_the_block_and_refuses_missing_markers() {
    let text = format!("intro\n{BEGIN}\nold\n{END}\noutro\n");
    let block = format!("{BEGIN}\nnew\n{END}\n");
    assert_eq!(splice(&text, &block).unwrap(), format!("intro\n{block}outro\n"));
    assert!(matches!(splice("no markers", &block), Err(ReportError::Readme(_))));
    assert!(matches!(splice(&format!("{END}\n{BEGIN}\n"), &block), Err(ReportError::Readme(_))));
}
