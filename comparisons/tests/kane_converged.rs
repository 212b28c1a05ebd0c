//! The verdicts of the Kane section's converged-peaks table
//! (`spinup_converged.csv` of the committed quick report) follow their
//! stated criterion, and the claims the text makes from them hold: the
//! second-order model and the MuJoCo chain agree with the reference beam
//! at every spin rate, the Stiffened beam does not, and the second-order
//! model closes at least `EXPLAINED_SHARE` of the Stiffened gap.

use std::collections::HashMap;
use std::path::Path;

const AGREEMENT_FACTOR: f64 = 2.0;
const EXPLAINED_SHARE: f64 = 0.9;

fn rows() -> Vec<HashMap<String, String>> {
    let path = Path::new(env!("CARGO_MANIFEST_DIR")).join("report-quick/spinup_converged.csv");
    let mut reader = csv::Reader::from_path(&path).expect("spinup_converged.csv");
    let header: Vec<String> = reader.headers().unwrap().iter().map(str::to_owned).collect();
    reader
        .records()
        .map(|r| header.iter().cloned().zip(r.unwrap().iter().map(str::to_owned)).collect())
        .collect()
}

fn num(row: &HashMap<String, String>, key: &str) -> f64 {
    row[key].parse().unwrap_or_else(|_| panic!("{key} = {} is not a number", row[key]))
}

#[test]
fn verdicts_follow_the_criterion_and_the_claims_hold() {
    let rows = rows();
    let omegas = ["4.000000000", "6.000000000", "10.00000000"];
    for w in omegas {
        let at = |family: &str| rows.iter().find(|r| r["omega_s"] == w && r["family"] == family).unwrap();
        let truth = at("reference beam");
        for r in rows.iter().filter(|r| r["omega_s"] == w && r["family"] != "reference beam") {
            let gap = num(r, "peak_tip") - num(truth, "peak_tip");
            // Each peak is written with 10 significant digits (|peak| < 1 m: 5e-11 m each).
            assert!((gap - num(r, "gap_to_reference")).abs() <= 2e-10 + 1e-9 * gap.abs(), "{r:?}");
            let agrees =
                gap.abs() <= AGREEMENT_FACTOR * (num(r, "error_estimate") + num(truth, "error_estimate"));
            assert_eq!(r["verdict"], if agrees { "agrees" } else { "differs" }, "{r:?}");
        }
        for family in ["SecondOrder modal beam", "MuJoCo chain"] {
            assert_eq!(at(family)["verdict"], "agrees", "{family} at Omega_s = {w}");
        }
        let stiffened = at("Stiffened modal beam");
        assert_eq!(stiffened["verdict"], "differs", "Stiffened at Omega_s = {w}");
        let share = 1.0 - num(at("SecondOrder modal beam"), "relative_gap") / num(stiffened, "relative_gap");
        assert!(share >= EXPLAINED_SHARE, "second order closes {share} of the gap at Omega_s = {w}");
    }
}
