//! The chains' N^-2 band of the committed quick report
//! (`beam_chain_band.csv`, section 2): every chain point of
//! `beam_frequencies.csv` has a verdict, each verdict follows the criterion
//! the text states (a pair of neighbours in N is in the band when their
//! errors share a sign and their ratio is within a factor 2 of (N'/N)^2),
//! and every point that is not inside is listed in the report's text.

mod committed;

use committed::{dir, rows, Row};
use std::collections::HashMap;

const FACTOR: f64 = 2.0;

fn links(row: &Row) -> usize {
    let label = &row["setting"];
    label.rsplit_once("N=").and_then(|(_, k)| k.parse().ok()).unwrap_or_else(|| panic!("{label}"))
}

fn err(row: &Row) -> f64 {
    row["rel_err"].parse().unwrap_or(f64::NAN)
}

fn in_band(n: usize, e: f64, n2: usize, e2: f64) -> bool {
    let expected = (n2 as f64 / n as f64).powi(2);
    e * e2 > 0.0 && (expected / FACTOR..=expected * FACTOR).contains(&(e / e2))
}

/// The key of a grid point of one family (everything but the links).
fn point_key(row: &Row) -> String {
    let stem = row["setting"].rsplit_once("N=").map_or("", |(s, _)| s);
    format!(
        "{}|{}|{}|{}|{}|{}|{}",
        row["family"], stem, row["alpha"], row["mu"], row["plane"], row["eta"], row["mode"]
    )
}

#[test]
fn every_chain_point_has_a_verdict_that_follows_the_criterion() {
    let band = rows("beam_chain_band.csv");
    let points: Vec<Row> =
        rows("beam_frequencies.csv").into_iter().filter(|r| r["family"].contains("chain")).collect();
    assert_eq!(band.len(), points.len(), "one verdict per chain point");
    assert!(points.iter().any(|r| r["family"] == "rapier chain"), "the rapier chain is in the band check");
    let mut families: HashMap<String, Vec<&Row>> = HashMap::new();
    for r in &band {
        let twin = points
            .iter()
            .find(|p| point_key(p) == point_key(r) && p["setting"] == r["setting"])
            .unwrap_or_else(|| panic!("{r:?} is not a point of beam_frequencies.csv"));
        assert_eq!(twin["rel_err"], r["rel_err"], "{r:?}");
        families.entry(point_key(r)).or_default().push(r);
    }
    for (key, mut fam) in families {
        fam.sort_by_key(|r| links(r));
        let pair = |j: usize| in_band(links(fam[j]), err(fam[j]), links(fam[j + 1]), err(fam[j + 1]));
        for (j, r) in fam.iter().enumerate() {
            let inside = (j > 0 && pair(j - 1)) || (j + 1 < fam.len() && pair(j));
            let expected = if !err(r).is_finite() {
                "not found"
            } else if inside {
                "inside"
            } else if j == 0 && fam.len() >= 3 && pair(1) {
                "pre-asymptotic"
            } else {
                "outside"
            };
            assert_eq!(r["band"], expected, "{key} at {} links", links(r));
        }
    }
}

#[test]
fn every_point_not_inside_is_listed_in_the_text() {
    let band = rows("beam_chain_band.csv");
    let text = std::fs::read_to_string(dir().join("README.md")).unwrap();
    let inside = band.iter().filter(|r| r["band"] == "inside").count();
    assert!(
        text.contains(&format!("{inside} of {} chain points are inside", band.len())),
        "the text states the count inside"
    );
    let mut listed: HashMap<String, usize> = HashMap::new();
    for r in band.iter().filter(|r| r["band"] != "inside") {
        let plane = if r["plane"] == "in" { "in-plane" } else { "out-of-plane" };
        let alpha: f64 = r["alpha"].parse().unwrap();
        let mu: f64 = r["mu"].parse().unwrap();
        let key = format!(
            "- {} ({plane}, alpha {alpha}, mu {mu}), mode {}: {} at ",
            r["setting"], r["mode"], r["band"]
        );
        *listed.entry(key).or_default() += 1;
    }
    for (key, count) in listed {
        let points = if count == 1 { "1 point,".to_string() } else { format!("{count} points,") };
        assert!(text.contains(&format!("{key}{points}")), "the text lists `{key}{points}`");
    }
}
