//! Invariant: the drooping blade of issue 16 (the Kane beam horizontal
//! under 1 g along the spin axis, released straight and at rest and spun
//! up to Omega_s = 6 rad/s over 20 s) is within 1e-3 of the geometrically
//! exact reference in the second-order modal model where the Stiffened
//! one is not. The tip droops to 2.09 m (slope about 0.3) and the droop
//! couples into the plane of rotation: the reference's in-plane peak is
//! -1.0645 m against the Stiffened -0.574.
//!
//! Measured (`drooping_blade_peaks_measured`, `--ignored`): reference
//! N = 16 and 32 at 1 ms differ by 1.1e-4 (in-plane) and 7.5e-5 (droop)
//! relative; the modal beams at n = 6 and 8 by below 1.2e-5. Against the
//! N = 32 reference, SecondOrder n = 8: in-plane -3.61e-3, droop +6.94e-4;
//! Stiffened: in-plane -0.460, droop +1.84e-2. Asserted: the SecondOrder
//! droop within 1e-3 (the gap plus both discretisation residuals is 7.7e-4),
//! its in-plane peak within 1e-2 (the fourth power of the slope, 8e-3, is
//! the order of the terms it drops), and the Stiffened droop outside 1e-3.

use flexhub_beam::{peak_tip_inplane, spinup, Model, Scene, SpinUpRow};
use flexhub_reference::ReferenceBeam;

/// The scene: the Kane beam and spin-up under 1 g along the spin axis.
fn drooping() -> Scene {
    Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/drooping_blade.toml")).expect("scene")
}

/// (peak in-plane, peak droop) of a spin-up's rows (largest magnitudes).
fn peaks(rows: &[SpinUpRow]) -> (f64, f64) {
    let droop =
        rows.iter().map(|r| r.tip_outofplane).fold(0.0, |a: f64, b| if b.abs() > a.abs() { b } else { a });
    (peak_tip_inplane(rows), droop)
}

fn reference(elements: usize, dt: f64, t_end: f64) -> (f64, f64) {
    let scene = drooping();
    let beam = ReferenceBeam::new(scene.beam).elements(elements).gravity(scene.spinup.gravity);
    peaks(&beam.spinup(&scene.profile(), dt, t_end).unwrap())
}

fn modal(model: Model, n: usize, dt: f64, t_end: f64) -> (f64, f64) {
    peaks(&spinup(&drooping(), model, dt, t_end, n).unwrap())
}

fn relative(a: (f64, f64), b: (f64, f64)) -> (f64, f64) {
    (a.0 / b.0 - 1.0, a.1 / b.1 - 1.0)
}

#[test]
fn the_drooping_blade_is_within_1e_3_in_second_order_only() {
    let t_end = drooping().spinup.t_end;
    let r = reference(16, 1e-3, t_end);
    let second = relative(modal(Model::SecondOrder, 6, 1e-3, t_end), r);
    let stiff = relative(modal(Model::Stiffened, 6, 1e-3, t_end), r);
    println!(
        "reference N = 16 {r:?}; relative (in-plane, droop): SecondOrder {second:?}, Stiffened {stiff:?}"
    );
    assert!(second.1.abs() <= 1e-3, "{second:?}");
    assert!(second.0.abs() <= 1e-2, "{second:?}");
    assert!(stiff.1.abs() > 1e-3 && stiff.0.abs() > 1e-1, "{stiff:?}");
}

#[test]
#[ignore = "measurement, about a minute"]
fn drooping_blade_peaks_measured() {
    let t_end = drooping().spinup.t_end;
    let r = [16, 32].map(|e| reference(e, 1e-3, t_end));
    println!("reference N = 16, 32 at 1 ms: {r:?}");
    for model in [Model::Stiffened, Model::SecondOrder] {
        for n in [6, 8] {
            let m = modal(model, n, 1e-3, t_end);
            println!(
                "{model:?} n = {n}: {m:?}; relative to N = 32 (in-plane, droop): {:?}",
                relative(m, r[1])
            );
        }
    }
}

#[test]
#[ignore = "scratch"]
fn scratch_droop() {
    let t_end = drooping().spinup.t_end;
    let truth = [(4.0, -0.8973455815), (6.0, -1.064665731), (10.0, -1.290556952)];
    for (om, tr) in truth {
        let scene = drooping().with_omega_s(om);
        for n in [4, 8] {
            let t = std::time::Instant::now();
            let m = peaks(&spinup(&scene, Model::SecondOrder, 1e-3, t_end, n).unwrap());
            println!("Os {om} n {n}: {m:?} rel {:.3e} ({:?})", m.0 / tr - 1.0, t.elapsed());
        }
    }
}
