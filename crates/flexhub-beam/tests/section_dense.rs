//! Invariant: a section table with many stations builds a modal beam of
//! bounded size (`section_basis` docs, "Dense tables": at most 64 pieces,
//! at the table's largest kinks), and that beam is the model of the
//! table as given:
//!
//! - a linear taper sampled at 20001 stations (U3's `modal --section`
//!   that asked for 115 GB) has the frequencies of its 2-station table:
//!   both models are one piece with the same functions and exact
//!   integrals, so they differ by rounding only (the integrals summed over
//!   20000 pieces or one), asserted to the table model's floor (1e-9,
//!   `tests/section.rs`, which holds the model's rounding); and at rest
//!   both are within that floor above the exact solver's frequencies;
//! - the NREL 5 MW blade refined to 1009 stations by linear
//!   interpolation (the same piecewise-linear columns; every one of its
//!   47 interior stations has a kink, the inserted ones none) keeps the
//!   blade's own 48 pieces (unit test `dense_tables_keep_their_kinks`):
//!   its beam has the blade's frequencies to the same floor, at rest and
//!   spinning (measured 1.5e-10: the conditioning of the 288-function
//!   eigenproblem on pieces as short as 0.3 % of the span, not the 2e-13
//!   of summing 1009 pieces), and at rest the exact ones to that floor
//!   both ways (the rounding can fall below the Ritz bound).

use flexhub_beam::{BaseMotion, Model, Plane, SectionBuilder};
use flexhub_exact::{Section, SectionBeam};

/// The table model's own error above the exact frequencies (`tests/section.rs`).
const TABLE_FLOOR: f64 = 1e-9;
fn hz(beam: &SectionBeam, n: usize, plane: Plane, omega: f64) -> Vec<f64> {
    let b = SectionBuilder::new(beam).modes(n).model(Model::Stiffened).build().expect("builds");
    let s = b.plane_eigenvalues(plane, &BaseMotion::spin_z(omega, 0.0)).expect("eigenvalues");
    s.iter().map(|s| s.sqrt() / std::f64::consts::TAU).collect()
}

fn rel(a: f64, b: f64) -> f64 {
    ((a - b) / b).abs()
}

#[test]
fn a_linear_taper_at_20001_stations_is_its_two_station_table() {
    let taper = |x: f64| (500.0 - 300.0 * x, 9e9 - 7e9 * x, 9.2e9 - 6e9 * x);
    let table =
        |n| SectionBeam::new(Section::sampled(n, taper).expect("valid"), 40.0, 1.2, 0.0).expect("valid");
    let (two, many) = (table(2), table(20_001));
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        for omega in [0.0, 2.0] {
            let (a, b) = (hz(&two, 4, plane, omega), hz(&many, 4, plane, omega));
            for k in 0..2 {
                assert!(
                    rel(b[k], a[k]) <= TABLE_FLOOR,
                    "{plane:?} omega {omega} mode {}: {} vs {}",
                    k + 1,
                    b[k],
                    a[k]
                );
            }
            // The static basis holds the table's modes at rest: their
            // model frequencies, at most the model floor above exact.
            if omega == 0.0 {
                let exact = many.frequencies_hz(plane, 0.0, 2).expect("exact");
                for k in 0..2 {
                    let d = (b[k] - exact[k]) / exact[k];
                    assert!((-1e-10..=TABLE_FLOOR).contains(&d), "{plane:?} mode {}: {d:e}", k + 1);
                }
            }
        }
    }
}

#[test]
fn a_refined_table_keeps_its_own_pieces() {
    let path = format!("{}/../../models/nrel5mw_blade.toml", env!("CARGO_MANIFEST_DIR"));
    let blade = SectionBeam::from_file(std::path::Path::new(&path)).expect("blade");
    let s = blade.section();
    let (x, m) = (s.stations(), s.mass());
    let (edge, flap) = (s.stiffness(Plane::InPlane), s.stiffness(Plane::OutOfPlane));
    let inserted = 20;
    let mut cols = [Vec::new(), Vec::new(), Vec::new(), Vec::new()];
    for j in 0..x.len() - 1 {
        for i in 0..=inserted {
            if i > 0 && j + 1 == x.len() {
                break;
            }
            let t = i as f64 / (inserted + 1) as f64;
            let lerp = |c: &[f64]| c[j] + t * (c[j + 1] - c[j]);
            for (col, v) in cols.iter_mut().zip([lerp(x), lerp(m), lerp(flap), lerp(edge)]) {
                col.push(v);
            }
        }
    }
    for (col, v) in cols.iter_mut().zip([x, m, flap, edge].map(|c| c[c.len() - 1])) {
        col.push(v);
    }
    let [xs, ms, fs, es] = cols;
    assert_eq!(xs.len(), 1 + 48 * (inserted + 1));
    let fine = Section::new(xs, ms, fs, es).expect("valid");
    let fine = SectionBeam::new(fine, blade.length(), blade.hub_radius(), blade.tip_mass()).expect("valid");
    let rated = 12.1 * std::f64::consts::TAU / 60.0;
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        for omega in [0.0, rated] {
            let (a, b) = (hz(&blade, 8, plane, omega), hz(&fine, 8, plane, omega));
            for k in 0..4 {
                assert!(
                    rel(b[k], a[k]) <= TABLE_FLOOR,
                    "{plane:?} omega {omega} mode {}: {} vs {}",
                    k + 1,
                    b[k],
                    a[k]
                );
            }
            if omega == 0.0 {
                // Rounding both ways (measured -1.6e-10 in-plane mode 1):
                // the floor, not the Ritz bound's one-sided -1e-10.
                let exact = fine.frequencies_hz(plane, 0.0, 4).expect("exact");
                for k in 0..4 {
                    let d = (b[k] - exact[k]) / exact[k];
                    assert!(d.abs() <= TABLE_FLOOR, "{plane:?} mode {}: {d:e}", k + 1);
                }
            }
        }
    }
}
