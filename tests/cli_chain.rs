//! Invariant: `flexhub chain --engine rapier` identifies each mode by its
//! shape, so mode 1 is the same whatever `--modes` asks for (the step map
//! and the identification of mode 1 do not depend on it: the printed digits
//! are identical), and it prints what the library function the report's
//! rapier chain calls (`flexhub_rapier_chain::chain_modes`) returns for the
//! same chain, digit for digit.

mod cli_support;

use cli_support::flexhub;
use flexhub_chain::{ChainSpec, Plane, Section};
use flexhub_rapier_chain::{chain_frequencies, LinearSettings};

fn rapier_rows(modes: usize) -> Vec<String> {
    let m = modes.to_string();
    let args = [
        "chain", "--engine", "rapier", "--links", "6", "--plane", "in", "--eta", "0", "--mu", "1", "--modes",
        &m,
    ];
    let (code, out, err) = flexhub(&args);
    assert_eq!(code, 0, "{err}");
    let lines: Vec<String> = out.lines().map(str::to_owned).collect();
    assert_eq!(lines[0], "mode,omega");
    assert_eq!(lines.len(), 1 + modes, "{out}");
    lines
}

#[test]
fn rapier_mode_1_does_not_depend_on_the_modes_asked_for() {
    let rows: Vec<Vec<String>> = (1..=3).map(rapier_rows).collect();
    assert_eq!(rows[0][1], rows[1][1]);
    assert_eq!(rows[0][1], rows[2][1]);
    assert_eq!(rows[1][2], rows[2][2], "mode 2 too");
    // The library call the report's rapier family makes, same chain.
    let spec =
        ChainSpec::nondimensional(Plane::InPlane, 6, 0.0, 1.0).expect("spec").with_section(Section::Line);
    let w = chain_frequencies(&spec, 0.0, 3, &LinearSettings::default()).expect("modes identified");
    for (k, row) in rows[2][1..].iter().enumerate() {
        let printed: f64 = row.split(',').nth(1).expect("omega").parse().expect("number");
        // `sig15` prints 15 significant digits.
        assert!((printed / w[k] - 1.0).abs() < 1e-14, "mode {}: {printed} vs {}", k + 1, w[k]);
    }
}
