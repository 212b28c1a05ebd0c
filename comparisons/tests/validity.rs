//! The drooping blade and the regions of validity (committed quick report,
//! `validity_droop.csv`, `validity_regions.csv`): the truth of every
//! drooping scene is the reference runs' Richardson limit in elements plus
//! the step correction; every setting's error bound is the larger over its
//! two peaks of `|peak - truth| / |truth|` plus the truth's relative error;
//! and every region is the largest deflection over length (or step) up to
//! which all points are below the level, re-derived here from those rows,
//! the Kane hierarchy (`hierarchy_kane.csv`) and `spinup_converged.csv`.

mod committed;

use committed::{num, rows, Row};

/// Ten significant digits in every cell.
fn close(a: f64, b: f64) -> bool {
    (a - b).abs() <= 1e-8 * b.abs().max(a.abs()) + 1e-12
}

/// Relative rounding of a cell: ten significant digits.
const CELL: f64 = 5e-10;

/// A bound or error estimate formed from differences of peaks: `tol` is
/// the cells' rounding carried through the extrapolations, relative to the truth.
fn close_bound(a: f64, b: f64, tol: f64) -> bool {
    (a - b).abs() <= (1e-8 + tol) * b.abs() + tol
}

/// Richardson limit and error of three points whose knob doubles; the last
/// value and change when the changes do not shrink. Third: how much a
/// cell's rounding can grow in the limit: the correction `d2 x`,
/// `x = 1 / (r - 1) = d2 / (d1 - d2)`, moves by `(2|x| + x^2)` times a
/// change in `d2` and `x^2` times one in `d1`, each change two cells.
fn limit(v: [f64; 3]) -> (f64, f64, f64) {
    let (d1, d2) = (v[1] - v[0], v[2] - v[1]);
    if d2 == 0.0 {
        return (v[2], 0.0, 3.0);
    }
    let r = d1 / d2;
    if r > 1.0 {
        let x = 1.0 / (r - 1.0);
        (v[2] + d2 * x, (d2 * x).abs(), 1.0 + 4.0 * x.abs() + 4.0 * x * x)
    } else {
        (v[2], d2.abs(), 3.0)
    }
}

/// The scenes' rows, grouped by `(gravity, omega_s)` in file order.
fn scenes(droop: &[Row]) -> Vec<Vec<&Row>> {
    let mut out: Vec<Vec<&Row>> = Vec::new();
    for r in droop {
        match out.last_mut() {
            Some(s) if s[0]["gravity"] == r["gravity"] && s[0]["omega_s"] == r["omega_s"] => s.push(r),
            _ => out.push(vec![r]),
        }
    }
    out
}

#[test]
fn the_truth_and_every_bound_follow_from_the_runs() {
    let droop = rows("validity_droop.csv");
    let all = scenes(&droop);
    assert_eq!(all.len(), 9, "three gravity scales at three spin rates");
    for scene in all {
        let truth = scene.iter().find(|r| r["setting"] == "truth").unwrap();
        // The reference rows: three element counts at 1 ms, then three steps at the coarsest.
        let refs: Vec<&&Row> = scene.iter().filter(|r| r["setting"].starts_with("reference")).collect();
        assert_eq!(refs.len(), 6);
        let mut t = [(0.0, 0.0); 2];
        let mut tol: f64 = 0.0;
        for (k, key) in ["peak_inplane", "peak_outofplane"].iter().enumerate() {
            let v: Vec<f64> = refs.iter().map(|r| num(r, key).unwrap()).collect();
            let (s, es, gs) = limit([v[0], v[1], v[2]]);
            let (d, ed, gd) = limit([v[3], v[4], v[5]]);
            t[k] = (s + d - v[0], es + ed);
            // Each cell's rounding, carried through both extrapolations.
            let grow = CELL * (gs + gd + 1.0);
            assert!((num(truth, key).unwrap() - t[k].0).abs() <= grow * v[0].abs(), "{truth:?}: {key} {t:?}");
            tol = tol.max(2.0 * grow * v[0].abs() / t[k].0.abs());
        }
        let rel = (t[0].1 / t[0].0.abs()).max(t[1].1 / t[1].0.abs());
        assert!(close_bound(num(truth, "error_bound").unwrap(), rel, tol), "{truth:?}");
        let d = t[0].0.abs().max(t[1].0.abs()) / 10.0;
        for r in &scene {
            assert!(close(num(r, "d_over_l").unwrap(), d), "{r:?}");
            let Some(bound) = num(r, "error_bound") else { continue };
            if r["setting"] == "truth" {
                continue;
            }
            let e =
                |key: &str, (v, err): (f64, f64)| (num(r, key).unwrap() - v).abs() / v.abs() + err / v.abs();
            let expected = e("peak_inplane", t[0]).max(e("peak_outofplane", t[1]));
            assert!(close_bound(bound, expected, tol), "{r:?}: {bound} vs {expected}");
        }
    }
}

#[test]
fn every_region_is_the_largest_deflection_below_its_level() {
    let droop = rows("validity_droop.csv");
    let kane = rows("hierarchy_kane.csv");
    let truth = rows("spinup_converged.csv");
    let regions = rows("validity_regions.csv");
    let mut checked = 0;
    for g in regions.iter().filter(|g| g["axis"] == "d/l") {
        let level = num(g, "level").unwrap();
        let mine = |r: &&Row| {
            r["setting"] == g["setting"] && r["knobs"] == g["knobs"] && r["omega_s"] == g["omega_s"]
        };
        let mut pts: Vec<(f64, Option<f64>)> =
            droop.iter().filter(mine).map(|r| (num(r, "d_over_l").unwrap(), num(r, "error_bound"))).collect();
        let t =
            truth.iter().find(|t| t["omega_s"] == g["omega_s"] && t["family"] == "reference beam").unwrap();
        let kane_err = kane.iter().find(mine).and_then(|r| num(r, "error_bound"));
        pts.push((num(t, "peak_tip").unwrap().abs() / 10.0, kane_err));
        pts.sort_by(|a, b| a.0.total_cmp(&b.0));
        let expected = pts.iter().take_while(|p| p.1.is_some_and(|e| e <= level)).last().map(|p| p.0);
        match expected {
            Some(d) => assert!(close(num(g, "largest").unwrap(), d), "{g:?}: {d}"),
            None => assert_eq!(g["largest"], "none", "{g:?}"),
        }
        checked += 1;
    }
    assert_eq!(checked, 9 * 3 * 3, "nine settings, three levels, three spin rates");
    // The claim on the drooping blade (1 g, Omega_s = 4, 6, 10):
    // every second-order setting is within 1e-3 (its bound: both peaks'
    // gaps plus the truth's error estimate) where no Stiffened one is.
    let mut claimed = 0;
    for r in droop.iter().filter(|r| r["gravity"].starts_with("9.81")) {
        let Some(bound) = num(r, "error_bound") else { continue };
        if r["setting"].starts_with("SecondOrder") {
            assert!(bound <= 1e-3, "{r:?}");
            claimed += 1;
        } else if r["setting"].starts_with("Stiffened") {
            assert!(bound > 1e-3, "{r:?}");
        }
    }
    assert_eq!(claimed, 3 * 4, "four second-order settings at three spin rates");
}

/// The hierarchy at the extremes (`extremes_spinup.csv`): each scene's
/// truth is its reference runs' Richardson limit in elements plus the
/// step correction, and every setting's bound is `|peak - truth| / |truth|`
/// plus the truth's relative error estimate, re-derived from the rows.
#[test]
fn the_extremes_truths_and_bounds_follow_from_the_runs() {
    let all = rows("extremes_spinup.csv");
    let mut scenes: Vec<Vec<&Row>> = Vec::new();
    for r in &all {
        match scenes.last_mut() {
            Some(s) if s[0]["scene"] == r["scene"] => s.push(r),
            _ => scenes.push(vec![r]),
        }
    }
    assert_eq!(scenes.len(), 3, "a heavy tip, a large hub, a fast spin");
    let mut converged = 0;
    for scene in scenes {
        let truth = scene.iter().find(|r| r["setting"] == "truth").unwrap();
        let refs: Vec<Option<f64>> = scene
            .iter()
            .filter(|r| r["setting"].starts_with("reference"))
            .map(|r| num(r, "peak_inplane"))
            .collect();
        assert_eq!(refs.len(), 6);
        let Some(v) = refs.into_iter().collect::<Option<Vec<f64>>>() else {
            assert_eq!(truth["peak_inplane"], "error", "{truth:?}: a failed reference run leaves no truth");
            continue;
        };
        let (s, es, gs) = limit([v[0], v[1], v[2]]);
        let (d, ed, gd) = limit([v[3], v[4], v[5]]);
        let (t, err) = (s + d - v[0], es + ed);
        let grow = CELL * (gs + gd + 1.0);
        assert!((num(truth, "peak_inplane").unwrap() - t).abs() <= grow * v[0].abs(), "{truth:?}: {t}");
        let tol = 2.0 * grow * v[0].abs() / t.abs();
        assert!(close_bound(num(truth, "error_bound").unwrap(), err / t.abs(), tol), "{truth:?}");
        for r in scene.iter().filter(|r| r["setting"] != "truth") {
            let Some(bound) = num(r, "error_bound") else { continue };
            let expected = (num(r, "peak_inplane").unwrap() - t).abs() / t.abs() + err / t.abs();
            assert!(close_bound(bound, expected, tol), "{r:?}: {bound} vs {expected}");
        }
        converged += 1;
    }
    assert!(converged >= 2, "the heavy tip and the large hub converge even in the quick report's meshes");
}
