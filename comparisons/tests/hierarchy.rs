//! The model hierarchy of the Kane section (committed quick report,
//! `hierarchy_kane.csv` and `timing_hierarchy.csv`): every error bound is
//! `|peak - truth| / |truth|` plus the truth's relative error estimate, with
//! the reference beam's converged peak of `spinup_converged.csv` as the
//! truth, and the text's "cheapest setting below each level" is the
//! cheapest timed setting whose bounds are below it at every spin rate.

mod committed;

use committed::{dir, num, rows, Row};

#[test]
fn bounds_are_measured_against_the_converged_reference() {
    let truth = rows("spinup_converged.csv");
    let ladder = rows("hierarchy_kane.csv");
    assert!(ladder.len() >= 3 * 10, "every rung at three spin rates");
    for r in &ladder {
        let t =
            truth.iter().find(|t| t["omega_s"] == r["omega_s"] && t["family"] == "reference beam").unwrap();
        let (v, e) = (num(t, "peak_tip").unwrap(), num(t, "error_estimate").unwrap());
        let Some(peak) = num(r, "peak_tip") else { continue };
        let expected = (peak - v).abs() / v.abs() + e / v.abs();
        let bound = num(r, "error_bound").unwrap();
        // Ten significant digits in every cell.
        assert!((bound - expected).abs() <= 1e-8 * expected + 1e-9, "{r:?}: {bound} vs {expected}");
    }
}

#[test]
fn the_cheapest_setting_per_level_follows_the_table() {
    let ladder = rows("hierarchy_kane.csv");
    let costs = rows("timing_hierarchy.csv");
    let text = std::fs::read_to_string(dir().join("README.md")).unwrap();
    for level in [1e-2, 1e-3, 1e-4] {
        let adequate = |c: &Row| {
            let mine: Vec<&Row> =
                ladder.iter().filter(|r| r["knobs"] == c["knobs"] && r["setting"] == c["setting"]).collect();
            mine.len() == 3 && mine.iter().all(|r| num(r, "error_bound").is_some_and(|e| e <= level))
        };
        let best = costs
            .iter()
            .filter(|c| num(c, "cpu_s_per_sim_s").is_some() && adequate(c))
            .min_by(|a, b| num(a, "cpu_s_per_sim_s").unwrap().total_cmp(&num(b, "cpu_s_per_sim_s").unwrap()));
        let said = match best {
            Some(c) => format!(" {level:e}: {} (", c["setting"]),
            None => format!(" {level:e}: none of the timed settings"),
        };
        assert!(text.contains(&said), "the text says `{said}`");
    }
}
