//! The link chains' `N^-2` band: is every chain point mode `k` of its
//! chain, converging to the exact value as the links shorten, or is it
//! another mode, noise, or a chain still too coarse?
//!
//! A chain of `N` rigid links is a second-order discretisation of the
//! beam: its relative error is `e_N = a / N^2 + O(N^-4)`. In that regime
//! going from `N` to `N' > N` links divides the error by `(N'/N)^2`. The
//! check, at each `(case, plane, mode, eta)`, pairs each point with its
//! neighbours in `N` in the same family (the settings whose labels differ
//! only in `N=`): a pair is **in the band** when both errors have the same
//! sign and their ratio lies within a factor [`FACTOR`] of `(N'/N)^2`, i.e.
//! the leading `N^-2` term dominates its remainder (observed local order
//! `p` within `2 +- log2(FACTOR)`). A point is inside when one of its pairs
//! is; otherwise it is listed as a failure, named *pre-asymptotic* when it is
//! the family's coarsest point and its finer neighbour is inside (the chain
//! is too coarse for that spin, not wrong), else *outside*. A mode the chain
//! did not find is *not found*.

use super::{CaseCells, Sweeps, CASES, PLANES};
use crate::cells::{Num, SettingCells, Value};
use crate::common::rel_err;
use serde::Serialize;
use std::fmt::Write as _;

/// How far a pair's error ratio may stray from `(N'/N)^2` (either way).
pub const FACTOR: f64 = 2.0;

/// A chain setting's label `STEM N=k` split into its family stem and `k`.
#[must_use]
pub fn chain_links(label: &str) -> Option<(&str, usize)> {
    let (stem, k) = label.rsplit_once("N=")?;
    Some((stem, k.parse().ok()?))
}

/// Whether the errors `e` at `n` links and `e2` at `n2 > n` links lie in
/// one `N^-2` band (module docs).
#[must_use]
pub fn pair_in_band(n: usize, e: f64, n2: usize, e2: f64) -> bool {
    let expected = (n2 as f64 / n as f64).powi(2);
    let ratio = e / e2;
    e.is_finite()
        && e2.is_finite()
        && e * e2 > 0.0
        && ratio >= expected / FACTOR
        && ratio <= expected * FACTOR
}

/// The verdict of one chain point.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum Band {
    /// One of its pairs is in the band.
    Inside,
    /// The family's coarsest point, outside while its finer pair is inside.
    PreAsymptotic,
    /// No pair in the band.
    Outside,
    /// The chain did not find this mode.
    NotFound,
}

impl Band {
    /// The word in the CSV and the text.
    #[must_use]
    pub fn word(self) -> &'static str {
        match self {
            Self::Inside => "inside",
            Self::PreAsymptotic => "pre-asymptotic",
            Self::Outside => "outside",
            Self::NotFound => "not found",
        }
    }
}

/// The verdicts of one family's errors at one point of the grid: `errs[j]`
/// at `links[j]` links, `links` increasing.
#[must_use]
pub fn verdicts(links: &[usize], errs: &[f64]) -> Vec<Band> {
    let pair = |j: usize| pair_in_band(links[j], errs[j], links[j + 1], errs[j + 1]);
    let last = links.len().saturating_sub(1);
    (0..links.len())
        .map(|j| {
            if !errs[j].is_finite() {
                Band::NotFound
            } else if (j > 0 && pair(j - 1)) || (j < last && pair(j)) {
                Band::Inside
            } else if j == 0 && last >= 2 && pair(1) {
                Band::PreAsymptotic
            } else {
                Band::Outside
            }
        })
        .collect()
}

/// One chain point and its verdict (`beam_chain_band.csv`).
#[derive(Serialize)]
pub(super) struct BandRow {
    case: CaseCells,
    setting: SettingCells,
    eta: Num,
    mode: usize,
    rel_err: Num,
    /// `rel_err * N^2`: constant in the band.
    scaled_err: Num,
    /// The ratio of this point's error to the next finer point's.
    ratio_to_finer: Value,
    band: &'static str,
}

/// The chain families of `all`: per stem, the settings' indices and links, by links.
fn families(all: &Sweeps) -> Vec<Vec<(usize, usize)>> {
    let mut fams: Vec<(String, Vec<(usize, usize)>)> = Vec::new();
    for (s, setting) in all.settings.iter().enumerate() {
        let label = setting.label();
        let Some((stem, n)) = chain_links(&label) else { continue };
        match fams.iter_mut().find(|(st, _)| st == stem) {
            Some((_, v)) => v.push((s, n)),
            None => fams.push((stem.to_string(), vec![(s, n)])),
        }
    }
    fams.into_iter()
        .map(|(_, mut v)| {
            v.sort_by_key(|&(_, n)| n);
            v
        })
        .collect()
}

/// Every chain point with its verdict.
pub(super) fn rows(all: &Sweeps) -> Vec<BandRow> {
    let mut rows = Vec::new();
    for fam in families(all) {
        let links: Vec<usize> = fam.iter().map(|&(_, n)| n).collect();
        for (c, p) in (0..CASES.len()).flat_map(|c| (0..PLANES.len()).map(move |p| (c, p))) {
            let ex = all.exact(c, p);
            for (i, &eta) in all.etas.iter().enumerate() {
                for (k, &exact) in ex[i].iter().enumerate() {
                    let errs: Vec<f64> = fam
                        .iter()
                        .map(|&(s, _)| rel_err(all.sweep(c, p, s).0[i][k].map(|m| m.omega), Some(exact)))
                        .collect();
                    for (j, band) in verdicts(&links, &errs).into_iter().enumerate() {
                        let (s, n) = fam[j];
                        rows.push(BandRow {
                            case: CaseCells::of(c, p),
                            setting: SettingCells::of(all.settings[s].as_ref()),
                            eta: Num(eta),
                            mode: k + 1,
                            rel_err: Num(errs[j]),
                            scaled_err: Num(errs[j] * (n * n) as f64),
                            ratio_to_finer: Value::or_na(errs.get(j + 1).map(|e2| errs[j] / e2)),
                            band: band.word(),
                        });
                    }
                }
            }
        }
    }
    rows
}

/// The section's text: the criterion, the count inside, and every failure,
/// grouped by setting, case, plane, mode and verdict (eta as ranges of the grid).
pub(super) fn text(rows: &[BandRow]) -> String {
    let inside = rows.iter().filter(|r| r.band == Band::Inside.word()).count();
    let mut md = format!(
        "**The chains' N^-2 band** (`beam_chain_band.csv`): a chain of N rigid links is a second-order \
         discretisation, relative error a/N^2 + O(N^-4). At each (case, plane, mode, eta) each chain point is \
         paired with its neighbours in N in the same family: a pair is in the band when both errors have the \
         same sign and their ratio is within a factor {FACTOR} of (N'/N)^2 (the N^-2 term dominates its \
         remainder: local order within 2 +- {:.0}). A point is inside when one of its pairs is; otherwise it is \
         listed below, as *pre-asymptotic* when it is its family's coarsest point and its finer pair is inside \
         (too few links for that spin), else *outside*; *not found* is a mode the chain did not identify. \
         {inside} of {} chain points are inside.",
        FACTOR.log2(),
        rows.len()
    );
    let mut groups: Vec<(String, Vec<f64>)> = Vec::new();
    for r in rows.iter().filter(|r| r.band != Band::Inside.word()) {
        let key = format!(
            "{} ({}, alpha {}, mu {}), mode {}: {}",
            r.setting.setting, r.case.plane_name, r.case.alpha.0, r.case.mu.0, r.mode, r.band
        );
        match groups.iter_mut().find(|(k, _)| *k == key) {
            Some((_, etas)) => etas.push(r.eta.0),
            None => groups.push((key, vec![r.eta.0])),
        }
    }
    if groups.is_empty() {
        md.push_str(" None is outside.\n\n");
        return md;
    }
    md.push_str(" Listed as failures:\n\n");
    for (key, etas) in groups {
        let first = etas[0];
        let last = etas[etas.len() - 1];
        let span =
            if etas.len() == 1 { format!("eta = {first}") } else { format!("eta in [{first}, {last}]") };
        let points = if etas.len() == 1 { "1 point".to_string() } else { format!("{} points", etas.len()) };
        let _ = writeln!(md, "- {key} at {points}, {span}");
    }
    md.push('\n');
    md
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn a_clean_second_order_sequence_is_inside() {
        let links = [8, 16, 32];
        let errs = [-0.456 / 64.0, -0.457 / 256.0, -0.444 / 1024.0];
        assert_eq!(verdicts(&links, &errs), vec![Band::Inside; 3]);
    }

    #[test]
    fn another_mode_at_the_finest_chain_is_outside() {
        // The report of issue 15: rapier N=32 at eta 0.5 found omega = 1.134 for 3.523 (-68 %).
        let links = [8, 16, 32];
        let errs = [-0.456 / 64.0, -0.457 / 256.0, -0.68];
        assert_eq!(verdicts(&links, &errs), vec![Band::Inside, Band::Inside, Band::Outside]);
    }

    #[test]
    fn a_coarse_chain_at_high_spin_is_pre_asymptotic() {
        // alpha 1, mu 0.5, in-plane mode 2 at eta = 20 (full report): 8 links too few.
        let links = [8, 16, 32];
        let errs = [-0.0066926, -0.0053816, -0.0019043];
        assert_eq!(verdicts(&links, &errs), vec![Band::PreAsymptotic, Band::Inside, Band::Inside]);
    }

    #[test]
    fn sign_changes_missing_modes_and_two_point_families() {
        assert!(!pair_in_band(8, 1e-3, 16, -2.5e-4));
        assert_eq!(verdicts(&[8, 16], &[f64::NAN, 1e-3]), vec![Band::NotFound, Band::Outside]);
        assert_eq!(verdicts(&[10, 20], &[4e-3, 1e-3]), vec![Band::Inside; 2]);
        assert_eq!(verdicts(&[10, 20], &[1.1e-3, 1e-3]), vec![Band::Outside; 2]);
        // Links not doubling: the expected ratio is (N'/N)^2.
        assert!(pair_in_band(10, 9e-3, 30, 1e-3));
    }

    #[test]
    fn chain_labels() {
        assert_eq!(chain_links("rapier N=16"), Some(("rapier ", 16)));
        assert_eq!(chain_links("MuJoCo Euler N=80"), Some(("MuJoCo Euler ", 80)));
        assert_eq!(chain_links("Stiffened static n=4"), None);
    }
}
