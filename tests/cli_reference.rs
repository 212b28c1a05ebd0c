//! Invariant: `flexhub spinup --model reference` and `flexhub modal
//! --model reference` print what the library (`flexhub_reference`) returns
//! for the same beam, digit for digit at the printed 15 significant
//! digits, with the other spin-up models' time grid and header; and the
//! modal beam's options are refused with the reference model (and the
//! reference's with the modal beams); `flexhub modal --model second-order
//! --ea-ratio K` prints the library's extensible second-order frequencies.

mod cli_support;

use cli_support::{column, flexhub};
use flexhub_beam::Scene;
use flexhub_exact::{Plane, Problem};
use flexhub_reference::ReferenceBeam;

#[test]
fn spinup_prints_the_library_rows() {
    let args = ["spinup", "--model", "reference", "--elements", "3", "--ea-ratio", "1e6", "--t-end", "0.3"];
    let (code, out, err) = flexhub(&args);
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().next(), Some("t,tip_inplane,tip_axial,tip_outofplane"));
    let (_, stiff, _) = flexhub(&["spinup", "--model", "stiffened", "--t-end", "0.3"]);
    assert_eq!(column(&out, 0), column(&stiff, 0), "the same time grid");
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/models/kane.toml")).expect("scene");
    let rows = ReferenceBeam::new(scene.beam)
        .elements(3)
        .ea_ratio(1e6)
        .spinup(&scene.profile(), 1e-3, 0.3)
        .expect("library");
    for (printed, row) in column(&out, 1).iter().zip(&rows) {
        assert!((printed - row.tip_inplane).abs() <= 1e-14 * row.tip_inplane.abs(), "{printed} vs {row:?}");
    }
}

#[test]
fn modal_prints_the_library_eigenvalues() {
    let args =
        ["modal", "--model", "reference", "--plane", "in", "--eta", "10", "--alpha", "0.5", "--mu", "0.2"];
    let (code, out, err) =
        flexhub(&[&args[..], &["--elements", "8", "--ea-ratio", "1e8", "--modes", "3"]].concat());
    assert_eq!(code, 0, "{err}");
    assert_eq!(out.lines().next(), Some("mode,omega,sigma"));
    let p = Problem::new(Plane::InPlane, 10.0, 0.5, 0.2).expect("problem");
    let lib = flexhub_reference::modal(&p, 8, 1e8, 3).expect("library");
    let printed = column(&out, 1);
    assert_eq!(printed.len(), 3);
    for (w, m) in printed.iter().zip(&lib) {
        assert!((w / m.omega - 1.0).abs() < 1e-14, "{w} vs {}", m.omega);
    }
    // Defaults: 16 elements, K = 1e7, 4 modes.
    let (code, out, _) = flexhub(&args);
    assert_eq!(code, 0);
    let lib = flexhub_reference::modal(&p, 16, 1e7, 4).expect("library");
    let printed = column(&out, 1);
    assert_eq!(printed.len(), 4);
    assert!((printed[0] / lib[0].omega - 1.0).abs() < 1e-14);
}

#[test]
fn options_of_the_other_models_are_refused() {
    let base = ["modal", "--plane", "in", "--eta", "3"];
    for extra in [
        &["--model", "reference", "--n", "4"][..],
        &["--model", "reference", "--basis", "rotating"],
        &["--model", "reference", "--basis", "enriched"],
        &["--model", "stiffened", "--n", "4", "--basis", "enriched", "--design-eta", "3"],
        &["--model", "stiffened", "--n", "4", "--elements", "8"],
        &["--model", "stiffened", "--n", "4", "--ea-ratio", "1e7"],
        &["--model", "stiffened"],
    ] {
        let (code, out, err) = flexhub(&[&base[..], extra].concat());
        assert_eq!(code, 2, "{extra:?}: {out}");
        assert!(err.starts_with("flexhub: error:") && err.lines().count() == 1, "{err}");
    }
    // Counts name the option the user typed, with the number (U3 L4).
    for (extra, says) in [
        (
            &["--model", "stiffened", "--n", "0"][..],
            "invalid argument `n`: 0 assumed modes: must be in 1..=64",
        ),
        (&["--model", "stiffened", "--n", "65"], "invalid argument `n`: 65 assumed modes: must be in 1..=64"),
        (
            &["--model", "stiffened", "--n", "1", "--modes", "2"],
            "invalid argument `modes`: 2: must be in 1..=n = 1..=1",
        ),
        (
            &["--model", "reference", "--n", "4"],
            "only meaningful with --model linear, stiffened or second-order",
        ),
    ] {
        let (code, _, err) = flexhub(&[&base[..], extra].concat());
        assert_eq!(code, 2, "{extra:?}");
        assert!(err.contains(says), "{extra:?}: {err}");
    }
    // `spinup --ea-ratio` belongs to the extensible models only.
    for model in ["linear", "stiffened", "mujoco", "rapier-chain", "rapier-hook"] {
        let (code, out, err) = flexhub(&["spinup", "--model", model, "--ea-ratio", "1e4", "--t-end", "0.01"]);
        assert_eq!(code, 2, "{model}: {out}");
        assert!(err.contains("ea-ratio") && err.lines().count() == 1, "{err}");
    }
}

/// `flexhub modal --model second-order --ea-ratio K` prints the library's
/// frequencies about the stretched steady spin (`modal_eigen` with
/// `ea_ratio`); bad axial input is refused with one line.
#[test]
fn second_order_modal_takes_the_axial_stiffness() {
    let args =
        ["modal", "--model", "second-order", "--plane", "in", "--eta", "10", "--n", "6", "--modes", "2"];
    let (code, out, err) = flexhub(&[&args[..], &["--ea-ratio", "1e4", "--axial-modes", "5"]].concat());
    assert_eq!(code, 0, "{err}");
    let mut req = flexhub_beam::ModalRequest::new(Plane::InPlane, 10.0);
    req.model = flexhub_beam::Model::SecondOrder;
    (req.n, req.modes, req.ea_ratio, req.axial_modes) = (6, 2, Some(1e4), 5);
    let lib = flexhub_beam::modal_eigen(&req).expect("library");
    let printed = column(&out, 1);
    assert_eq!(printed.len(), 2);
    for (w, m) in printed.iter().zip(&lib) {
        assert!((w / m.omega - 1.0).abs() < 1e-14, "{w} vs {}", m.omega);
    }
    // The stretched steady spin is stable: a growth rate of exactly 0 (the
    // eigen-solver's round-off real parts are not printed as growth).
    assert!(column(&out, 2).iter().all(|&s| s == 0.0), "{out}");
    for extra in [
        &["--ea-ratio", "-1"][..],
        &["--ea-ratio", "nan"],
        &["--ea-ratio", "1e4", "--axial-modes", "0"],
        &["--axial-modes", "4"],
    ] {
        let (code, out, err) = flexhub(&[&args[..], extra].concat());
        assert_ne!(code, 0, "{extra:?}: {out}");
        assert!(err.starts_with("flexhub: error:") && err.lines().count() == 1, "{err}");
    }
}

/// `--basis polynomial` reaches the library's `Basis::Polynomial`, the basis
/// on which the extensible second-order model's stretched law converges
/// (`flexhub-reference/tests/axial_shift.rs`): the printed omega_1 is the
/// library's, and it differs from the static basis's by the static
/// basis's slow convergence (1.0e-4 of omega_1 here), far
/// above the 1e-14 of the printing.
#[test]
fn second_order_modal_takes_the_polynomial_basis() {
    let args = [
        "modal",
        "--model",
        "second-order",
        "--plane",
        "in",
        "--eta",
        "10",
        "--n",
        "10",
        "--modes",
        "1",
        "--ea-ratio",
        "1e3",
        "--axial-modes",
        "8",
    ];
    let (code, poly, err) = flexhub(&[&args[..], &["--basis", "polynomial"]].concat());
    assert_eq!(code, 0, "{err}");
    let (code, stat, err) = flexhub(&args);
    assert_eq!(code, 0, "{err}");
    let mut req = flexhub_beam::ModalRequest::new(Plane::InPlane, 10.0);
    req.model = flexhub_beam::Model::SecondOrder;
    req.basis = flexhub_beam::Basis::Polynomial;
    (req.n, req.modes, req.ea_ratio, req.axial_modes) = (10, 1, Some(1e3), 8);
    let lib = flexhub_beam::modal_eigen(&req).expect("library")[0].omega;
    let (p, s) = (column(&poly, 1)[0], column(&stat, 1)[0]);
    assert!((p / lib - 1.0).abs() < 1e-14, "{p} vs {lib}");
    assert!((p / s - 1.0).abs() > 1e-6, "the basis is used: {p} vs {s}");
}

/// `flexhub spinup --model second-order --ea-ratio K` prints
/// `flexhub_beam::spinup_extensible`'s rows.
#[test]
fn second_order_spinup_takes_the_axial_stiffness() {
    let args = ["spinup", "--model", "second-order", "--modes", "3", "--ea-ratio", "1e4", "--t-end", "0.5"];
    let (code, out, err) = flexhub(&args);
    assert_eq!(code, 0, "{err}");
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/models/kane.toml")).expect("scene");
    let rows = flexhub_beam::spinup_extensible(&scene, 1e-3, 0.5, 3, 1e4).expect("library");
    let (inplane, axial) = (column(&out, 1), column(&out, 2));
    assert_eq!(inplane.len(), rows.len());
    for ((w, a), row) in inplane.iter().zip(&axial).zip(&rows) {
        assert!((w - row.tip_inplane).abs() <= 1e-14 * row.tip_inplane.abs().max(1e-300), "{w} vs {row:?}");
        assert!((a - row.tip_axial).abs() <= 1e-14 * row.tip_axial.abs().max(1e-300), "{a} vs {row:?}");
    }
    let (code, _, err) = flexhub(&["spinup", "--model", "second-order", "--ea-ratio", "0", "--t-end", "0.1"]);
    assert_ne!(code, 0);
    assert!(err.contains("ea_ratio"), "{err}");
}

/// `modal --basis enriched` prints the library's enriched-basis
/// frequencies, and at `n = 8` the case (in-plane, eta 10, mu 1,
/// where the static basis is 1.8e-3 off) is within 1e-4 of exact
/// (`crates/flexhub-beam/tests/convergence.rs` measures the whole range).
#[test]
fn modal_enriched_basis_is_the_library_and_within_1e_4_at_eight_modes() {
    let args = ["modal", "--model", "stiffened", "--basis", "enriched", "--n", "8", "--plane", "in"];
    let (code, out, err) = flexhub(&[&args[..], &["--eta", "10", "--mu", "1", "--modes", "2"]].concat());
    assert_eq!(code, 0, "{err}");
    let printed = column(&out, 1);
    let mut r = flexhub_beam::ModalRequest::new(Plane::InPlane, 10.0);
    r.basis = flexhub_beam::Basis::Enriched;
    r.n = 8;
    r.mu = 1.0;
    r.modes = 2;
    let lib = flexhub_beam::modal_eigen(&r).expect("library");
    let exact =
        flexhub_exact::frequencies(&Problem::new(Plane::InPlane, 10.0, 0.0, 1.0).expect("problem"), 2)
            .expect("exact");
    assert_eq!(printed.len(), 2);
    for k in 0..2 {
        assert!((printed[k] / lib[k].omega - 1.0).abs() < 1e-14, "{} vs {}", printed[k], lib[k].omega);
        assert!((printed[k] / exact.omega[k] - 1.0).abs() < 1e-4, "{} vs {}", printed[k], exact.omega[k]);
    }
}

/// A scene with `[spinup] gravity` (the drooping blade): the models that
/// carry gravity print the droop in `tip_outofplane`, the library's value;
/// the planar link chains and the hooked driver refuse it with a message.
#[test]
fn spinup_under_gravity_droops_or_is_refused() {
    let scene = concat!(env!("CARGO_MANIFEST_DIR"), "/models/drooping_blade.toml");
    let (code, out, err) =
        flexhub(&["spinup", "--model", "second-order", "--scene", scene, "--t-end", "0.5"]);
    assert_eq!(code, 0, "{err}");
    let droop = column(&out, 3);
    let s = Scene::from_path(scene).expect("scene");
    let rows = flexhub_beam::spinup(&s, flexhub_beam::Model::SecondOrder, 1e-3, 0.5, 4).expect("library");
    assert!(droop[50] < -0.1, "the tip falls under 1 g: {}", droop[50]);
    for (printed, row) in droop.iter().zip(&rows) {
        assert!(
            (printed - row.tip_outofplane).abs() <= 1e-14 * row.tip_outofplane.abs(),
            "{printed} vs {row:?}"
        );
    }
    for model in ["mujoco", "rapier-chain", "rapier-hook"] {
        let (code, _, err) = flexhub(&["spinup", "--model", model, "--scene", scene, "--t-end", "0.1"]);
        assert_ne!(code, 0, "{model}");
        assert!(err.contains("gravity"), "{model}: {err}");
    }
}

/// `flexhub spinup --basis` runs the modal beams in the library's basis:
/// the extensible second-order beam on `polynomial` prints
/// `flexhub_beam::spinup_with`'s rows for that builder and differs from
/// the static basis' run; `rotating` is designed at the final spin's eta
/// unless `--design-eta`; the non-modal models refuse the options.
#[test]
fn spinup_takes_the_basis_of_the_modal_beams() {
    let common = ["spinup", "--model", "second-order", "--modes", "3", "--ea-ratio", "1e3", "--t-end", "0.4"];
    let (code, out, err) = flexhub(&[&common[..], &["--basis", "polynomial"]].concat());
    assert_eq!(code, 0, "{err}");
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/models/kane.toml")).expect("scene");
    let builder = scene.beam_builder().modes(3).model(flexhub_beam::Model::SecondOrder).ea_ratio(1e3);
    let polynomial = builder.basis(flexhub_beam::Basis::Polynomial);
    let rows = flexhub_beam::spinup_with(&scene, polynomial, 1e-3, 0.4).expect("library");
    let axial = column(&out, 2);
    assert_eq!(axial.len(), rows.len());
    for (a, row) in axial.iter().zip(&rows) {
        assert!((a - row.tip_axial).abs() <= 1e-14 * row.tip_axial.abs().max(1e-300), "{a} vs {row:?}");
    }
    let (_, stat, _) = flexhub(&common);
    let last = |o: &str| *column(o, 2).last().expect("rows");
    assert!(
        (last(&out) / last(&stat) - 1.0).abs() > 1e-9,
        "the basis is used: {} vs {}",
        last(&out),
        last(&stat)
    );

    let rot = ["spinup", "--model", "stiffened", "--modes", "2", "--basis", "rotating", "--t-end", "0.3"];
    let (code, out, err) = flexhub(&rot);
    assert_eq!(code, 0, "{err}");
    let eta = scene.spinup.omega_s * scene.beam.time_scale();
    let (_, given, _) = flexhub(&[&rot[..], &["--design-eta", &eta.to_string()]].concat());
    assert_eq!(out, given, "the default design eta is the final spin's");
    let (_, other, _) = flexhub(&[&rot[..], &["--design-eta", "1"]].concat());
    assert_ne!(out, other, "the design eta is used");

    for bad in [
        &["spinup", "--model", "reference", "--elements", "2", "--basis", "enriched"][..],
        &["spinup", "--model", "stiffened", "--design-eta", "3"][..],
        &["spinup", "--model", "stiffened", "--basis", "rotating", "--design-eta", "1e6"][..],
        &[
            "modal",
            "--model",
            "stiffened",
            "--basis",
            "rotating",
            "--n",
            "2",
            "--plane",
            "in",
            "--eta",
            "1",
            "--design-eta",
            "1001",
        ][..],
    ] {
        let (code, _, err) = flexhub(bad);
        assert_ne!(code, 0, "{bad:?}");
        assert!(err.contains("basis") || err.contains("design-eta"), "{err}");
    }
}
