//! Invariant: the advisor accepts a section table (the scene format of
//! `flexhub exact/modal --section`). A uniform table gets the uniform
//! beam's frequency advice on the static basis (same choice, same
//! predicted errors to the exact solvers' agreement); the table's
//! reference tip is converged in its static modes; bad table scenes are
//! typed errors naming the field; and, *by simulation* against the
//! geometrically exact reference beam on the same table, the rung the
//! advisor picks meets the tolerance on the tapered Kane blade and on the
//! tapered robot-arm link at three tip tolerances each (the link also under
//! gravity, its tip in both planes: the reference bends with the table's
//! flap and edge columns on its section frame), and on the tapered
//! blade and the NREL 5 MW blade for frequencies (40-120 s on two threads,
//! depending on the machine's load). The table's own rotating and enriched
//! bases are offered as for a uniform beam.

use flexhub_advisor::section::TABLE_REFERENCE_MODES;
use flexhub_advisor::validation::tables::{table_validation, tapered_blade, TABLE_TOLERANCES};
use flexhub_advisor::{
    advise, AdviceError, AdviceRequest, AdviceScene, Allowed, Choice, Host, MotionEnvelope, Quantity,
    SceneError, ValidationRow,
};
use flexhub_beam::{Integrator, SectionBuilder};
use flexhub_exact::{Section, SectionBeam};

const MODELS: &str = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/");

fn envelope(max: f64, acc: f64) -> MotionEnvelope {
    MotionEnvelope {
        min_spin_rate: 0.0,
        max_spin_rate: max,
        max_angular_acceleration: acc,
        gravity: 0.0,
        bandwidth: max,
    }
}

const HOST: Host = Host { dt: 1e-3, integrator: Integrator::ImplicitMidpoint };

#[test]
fn the_tapered_blade_scene_reads_as_a_table() {
    let scene = AdviceScene::from_path(format!("{MODELS}advise_tapered_blade.toml")).unwrap();
    let section = scene.section.as_ref().expect("a table");
    assert_eq!(section, &tapered_blade().unwrap());
    // The span averages: the Kane values at mid-span, for a linear taper.
    assert!((scene.beam.rho_a - 1.2).abs() < 1e-12 && (scene.beam.ei - 14000.0).abs() < 1e-9);
    assert_eq!(scene.motion.max_spin_rate, 6.0);
    let req = scene.request(None, None).unwrap();
    assert_eq!(req.quantity, Quantity::TipDeflection);
    let advice = advise(&scene, &req).unwrap();
    assert!(advice.predicted_error <= req.tolerance);
    // The table's own rotating and enriched bases are weighed with the static one.
    let has = |f: fn(flexhub_beam::Basis) -> bool| {
        advice.candidates.iter().any(|c| c.choice.basis().is_some_and(f))
    };
    assert!(has(|b| b == flexhub_beam::Basis::Static));
    assert!(has(|b| matches!(b, flexhub_beam::Basis::Rotating { .. })));
    let listed: Vec<String> = advice.candidates.iter().map(|c| c.choice.to_string()).collect();
    assert!(has(|b| b == flexhub_beam::Basis::Enriched), "{listed:?}");
    assert!(!advice.reasons.iter().any(|r| r.contains("section table:")), "{:?}", advice.reasons);
    // The chosen beam is built on the table.
    let beam = advice.build_beam().unwrap().expect("not rigid");
    assert_eq!(beam.section(), Some(section));
    assert!(advice.builder().is_none() && advice.section_builder().is_some());
}

#[test]
fn a_uniform_table_gets_the_uniform_frequency_advice() {
    // The Kane beam at 6 rad/s, as a uniform table and as a uniform beam,
    // on the static basis.
    let table = SectionBeam::new(Section::uniform(1.2, 14000.0, 14000.0).unwrap(), 10.0, 1.0, 0.5).unwrap();
    let host = Host { dt: 1e-4, ..HOST };
    let on_table = AdviceScene::with_section(table, envelope(6.0, 0.8), host).unwrap();
    let mut uniform = on_table.clone();
    uniform.section = None;
    let allowed = Allowed { rotating_basis: false, enriched_basis: false, ..Allowed::default() };
    for tol in [1e-3, 1e-5] {
        let mut req = AdviceRequest::new(Quantity::Frequency, tol);
        req.modes = 2;
        req.allowed = allowed;
        let (a, b) = (advise(&on_table, &req).unwrap(), advise(&uniform, &req).unwrap());
        assert_eq!(a.choice, b.choice, "tol {tol}");
        // The non-uniform solver reproduces the uniform one to 1e-12
        // relative (flexhub-exact tests), the table's matrices the
        // uniform ones to round-off: the errors agree far below them.
        for (x, y) in a.candidates.iter().zip(&b.candidates) {
            assert_eq!(x.choice, y.choice);
            if x.predicted_error.is_finite() {
                assert!((x.predicted_error - y.predicted_error).abs() <= 1e-9, "{x:?} vs {y:?}");
            }
        }
    }
}

#[test]
fn the_tables_reference_tip_is_converged_in_its_modes() {
    // The quasi-static in-plane tip under the Euler load at the fastest spin:
    // TABLE_REFERENCE_MODES static modes against twice as many.
    let blade = tapered_blade().unwrap();
    let tip = |n: usize| {
        let b = SectionBuilder::new(&blade).modes(n).build().unwrap();
        let m = b.matrices();
        let w2 = 36.0;
        let k = &m.stiffness_y - &m.mass * w2 + &m.geometric_spin * w2;
        let q = ((&k + k.transpose()) * 0.5).cholesky().unwrap().solve(&(&m.load_moment * 0.8));
        m.tip.dot(&q)
    };
    let (a, b) = (tip(TABLE_REFERENCE_MODES), tip(2 * TABLE_REFERENCE_MODES));
    let gap = (a - b).abs() / 10.0;
    println!("reference tip: {a:.12} m (n = {TABLE_REFERENCE_MODES}) vs {b:.12} m (n = 48): {gap:.2e} of l");
    // Far below the smallest tolerance validated here (1e-5 of the length).
    assert!(gap <= 1e-2 * TABLE_TOLERANCES[2], "{gap:e}");
}

fn scene_error(text: &str) -> (Option<String>, String) {
    match AdviceScene::from_toml_str(text) {
        Err(AdviceError::Scene(SceneError::Invalid { field, message, .. })) => (field, message),
        other => panic!("expected a scene error for\n{text}\ngot {other:?}"),
    }
}

const TABLE: &str =
    "[section]\nstation = [0.0, 1.0]\nmass = [1.8, 0.6]\nflap = [2.1e4, 7e3]\nedge = [2.1e4, 7e3]\n";
const SPINUP: &str = "[spinup]\nomega_s = 6.0\nt_s = 15.0\nt_end = 20.0\n";

#[test]
fn bad_table_scenes_are_typed_errors() {
    // The table gives the mass and the stiffnesses.
    let (field, message) = scene_error(&format!("[beam]\nlength = 10.0\nrho_a = 1.2\n{TABLE}{SPINUP}"));
    assert_eq!(field.as_deref(), Some("beam.rho_a"));
    assert!(message.contains("the table gives"), "{message}");
    // No other [beam] field (no finite EA for a table).
    let (field, _) = scene_error(&format!("[beam]\nlength = 10.0\nea_ratio = 1e4\n{TABLE}{SPINUP}"));
    assert_eq!(field.as_deref(), Some("beam.ea_ratio"));
    // A bad length, located.
    let (field, _) = scene_error(&format!("[beam]\nlength = -1.0\n{TABLE}{SPINUP}"));
    assert_eq!(field.as_deref(), Some("beam.length"));
    // A malformed table: flexhub-exact's reader's message, on `section`.
    let bad = TABLE.replace("mass = [1.8, 0.6]", "mass = [1.8]");
    let (field, message) = scene_error(&format!("[beam]\nlength = 10.0\n{bad}{SPINUP}"));
    assert_eq!(field.as_deref(), Some("section"), "{message}");
    // A table file that is not there.
    let (field, message) =
        scene_error(&format!("[beam]\nlength = 10.0\n[section]\nfile = \"no_such_table.csv\"\n{SPINUP}"));
    assert_eq!(field.as_deref(), Some("section"));
    assert!(message.contains("no_such_table.csv"), "{message}");
    // A hand-made scene whose beam is not the table's averages.
    let mut scene = AdviceScene::with_section(tapered_blade().unwrap(), envelope(6.0, 0.8), HOST).unwrap();
    scene.beam.rho_a = 2.0;
    let req = AdviceRequest::new(Quantity::Frequency, 1e-3);
    assert!(matches!(advise(&scene, &req), Err(AdviceError::Contradiction { .. })));
}

#[test]
fn the_chosen_rung_meets_the_tolerance_on_the_tables_in_simulation() {
    let t0 = std::time::Instant::now();
    let rows = table_validation().expect("every table scene has an answer");
    println!("{}", ValidationRow::MARKDOWN_HEADER);
    for r in &rows {
        println!("{}", r.markdown_row());
    }
    println!("took {:.1} s", t0.elapsed().as_secs_f64());
    assert_eq!(rows.len(), 3 * TABLE_TOLERANCES.len() + 5);
    for r in &rows {
        assert!(
            r.adequate(),
            "{}: {} simulated {:e} + reference {:e} above {:e}",
            r.label,
            r.choice,
            r.measured_error,
            r.reference_error,
            r.tolerance
        );
        // The reference's own error is a small share of the tolerance.
        assert!(r.reference_error <= 0.1 * r.tolerance, "{}: reference {:e}", r.label, r.reference_error);
        // Frequencies: the prediction within the agreement factor of the
        // simulation, or flagged as an upper estimate (as for uniform beams).
        if r.quantity == Quantity::Frequency {
            assert!(
                r.agrees() || r.conservative,
                "{}: predicted {:e}, measured {:e}",
                r.label,
                r.predicted_error,
                r.measured_error
            );
        }
    }
    // The ladder's rungs appear: the strictest blade tolerance is below
    // Stiffened's predicted floor and gets SecondOrder (in simulation a
    // Stiffened beam on the table's rotating basis meets it too, at a tenth
    // of the cost: the floor's prediction is conservative there).
    let strict = &rows[TABLE_TOLERANCES.len() - 1];
    assert!(matches!(strict.choice, Choice::SecondOrder { .. }), "{}", strict.choice);
    assert!(rows.iter().any(|r| matches!(r.choice, Choice::Stiffened { .. } | Choice::Linear { .. })));
}

/// The NREL 5 MW blade's frequencies below the 2e-3 that its stand-in basis
/// (the uniform cantilever's modes) could not reach: the advisor now
/// answers, and the beam it picks is within the tolerance of the table's
/// exact frequencies (flexhub-exact's non-uniform solver, 1e-10) at rest
/// and at the rated speed, both planes, modes 1-2 (the rung's simulated check is
/// `the_chosen_rung_meets_the_tolerance_on_the_tables_in_simulation`).
#[test]
fn the_nrel_blade_gets_frequency_tolerances_below_2e_3() {
    let blade = flexhub_advisor::validation::tables::nrel5mw_blade().unwrap();
    let rated = 12.1 * std::f64::consts::TAU / 60.0;
    let scene = AdviceScene::with_section(blade.clone(), envelope(rated, 0.0), HOST).unwrap();
    for tol in [1e-3, 1e-4] {
        let mut req = AdviceRequest::new(Quantity::Frequency, tol);
        req.modes = 2;
        let advice = advise(&scene, &req).unwrap();
        let beam = advice.build_beam().unwrap().expect("not rigid");
        let mut worst = 0.0_f64;
        for plane in [flexhub_beam::Plane::InPlane, flexhub_beam::Plane::OutOfPlane] {
            for spin in [0.0, rated] {
                let s = beam.plane_eigenvalues(plane, &flexhub_beam::BaseMotion::spin_z(spin, 0.0)).unwrap();
                let exact = blade.frequencies_hz(plane, spin, 2).unwrap();
                for k in 0..2 {
                    worst = worst.max((s[k].sqrt() / (exact[k] * std::f64::consts::TAU) - 1.0).abs());
                }
            }
        }
        println!(
            "NREL tol {tol:.0e}: {} predicted {:.2e}, modal error at 0 and 12.1 rpm {worst:.2e}",
            advice.choice, advice.predicted_error
        );
        assert!(worst <= tol, "tol {tol:e}: {} computed {worst:e}", advice.choice);
    }
}
