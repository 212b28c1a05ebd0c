//! `flexhub advise` climbs the model ladder rigid < Linear < Stiffened <
//! SecondOrder (< reference): on the Kane spin-up a tip tolerance below
//! Stiffened's model-error floor (its dropped second-order terms, about
//! 9e-5 of the length there) gets SecondOrder, a looser one does not, and
//! the reference is always reported as the truth, never chosen.

mod cli_support;

use cli_support::{flexhub, scratch};

#[test]
fn the_kane_tip_climbs_to_second_order_below_the_stiffened_floor() {
    let (code, out, err) =
        flexhub(&["advise", "models/kane.toml", "--quantity", "tip", "--tolerance", "1e-5"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("choice: SecondOrder"), "{out}");
    assert!(out.contains("reference (geometrically exact, the truth, not for real time)"), "{out}");
    assert!(out.contains(", model "), "{out}");
    let (code, out, err) =
        flexhub(&["advise", "models/kane.toml", "--quantity", "tip", "--tolerance", "1e-3"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("choice: Stiffened"), "{out}");
    assert!(out.contains("- second order, static basis: n = "), "{out}");
}

/// A beam with a section table: the tapered Kane blade climbs the same
/// ladder on its own table, on the table's own bases (none refused).
#[test]
fn a_section_table_is_advised_on_its_own_table() {
    let (code, out, err) = flexhub(&["advise", "models/advise_tapered_blade.toml"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("choice: Stiffened, n = "), "{out}");
    assert!(out.contains("section table of 2 stations"), "{out}");
    assert!(!out.contains("is not available for a section table"), "{out}");
    assert!(out.contains("- stiffened, rotating basis at eta_d = "), "{out}");
    assert!(out.contains("- stiffened, enriched basis: n = "), "{out}");
    let (code, out, err) = flexhub(&["advise", "models/advise_tapered_blade.toml", "--tolerance", "1e-5"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.starts_with("choice: SecondOrder, n = "), "{out}");
}

/// A table scene that also gives the uniform beam's mass is refused with
/// the field and the reason, not run with one of the two.
#[test]
fn a_table_with_a_uniform_mass_is_refused() {
    let dir = scratch("cli-advise", "run");
    let text = std::fs::read_to_string("models/advise_tapered_blade.toml").unwrap();
    let path = dir.join("bad.toml");
    std::fs::write(&path, text.replace("length = 10.0       # m", "length = 10.0\nrho_a = 1.2")).unwrap();
    let (code, out, err) = flexhub(&["advise", path.to_str().unwrap()]);
    assert_ne!(code, 0, "{out}");
    assert!(err.contains("beam.rho_a") && err.contains("the table gives"), "{err}");
    let missing = dir.join("missing.toml");
    let table = "[beam]\nlength = 10.0\n[section]\nfile = \"none.csv\"\n[spinup]\nomega_s = 6.0\nt_s = 15.0\nt_end = 20.0\n";
    std::fs::write(&missing, table).unwrap();
    let (code, _, err) = flexhub(&["advise", missing.to_str().unwrap()]);
    assert_ne!(code, 0);
    assert!(err.contains("none.csv"), "{err}");
    std::fs::remove_dir_all(&dir).ok();
}

/// The mode list is the chosen model's, labelled so, with the exact
/// frequency of each mode at the fastest spin beside it (U6, issue 14,
/// L5: a model's third mode printed 2.5x the exact one, unlabelled). The
/// Kane beam spins up to 6 rad/s: eta = 6 sqrt(rho_a l^4 / EI).
#[test]
fn the_mode_list_is_the_chosen_models_with_the_exact_frequencies_beside() {
    use flexhub_exact::{frequencies, Plane, Problem};
    let (code, out, err) = flexhub(&["advise", "models/kane.toml", "--tolerance", "1e-3"]);
    assert_eq!(code, 0, "{err}");
    assert!(out.contains("modes of the chosen model at the scene's fastest spin: the model's frequency omega, the exact one beside it"), "{out}");
    let t = (1.2 * 1.0e4 / 14000.0_f64).sqrt();
    let mut seen = 0;
    for (plane, word) in [(Plane::OutOfPlane, "OutOfPlane"), (Plane::InPlane, "InPlane")] {
        let exact = frequencies(&Problem::new(plane, 6.0 * t, 0.0, 0.0).unwrap(), 8).unwrap().omega;
        for line in out.lines().filter(|l| l.starts_with(&format!("mode {word} "))) {
            let k: usize = line[5 + word.len() + 1..].split(':').next().unwrap().parse().unwrap();
            let num = |after: &str| -> f64 {
                let rest = &line[line.find(after).unwrap() + after.len()..];
                rest.split([' ', ',']).next().unwrap().parse().unwrap()
            };
            let (model, printed, percent) = (num("omega = "), num("(exact "), num("rad/s, "));
            // printed to 4 decimals; the exact solver is good to 1e-12
            assert!((printed - exact[k - 1] / t).abs() <= 5e-5 + 1e-9, "{line}: exact {}", exact[k - 1] / t);
            assert!((percent - 100.0 * (model / printed - 1.0)).abs() < 6e-3, "{line}");
            seen += 1;
        }
    }
    assert!(seen >= 2, "{out}");
}
