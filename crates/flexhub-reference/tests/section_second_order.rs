//! Invariant: the second-order modal model on a section table
//! (`SectionBuilder::model(Model::SecondOrder)`: the S1-S6 terms with the
//! table's `rhoA(x)`, `EI(x)` and tension tails) is the uniform model when
//! the table is uniform, and on a tapered blade follows the geometrically
//! exact reference beam on the same table through the Kane spin-up, within
//! both models' measured convergence, where the Stiffened model stays at its
//! first-order floor.
//!
//! The tapered blade: the Kane blade's length (10 m) with `rhoA` falling
//! linearly from 1.8 to 0.6 kg/m and `EI` from 21000 to 7000 N m^2 (the
//! Kane values at mid-span), spun up to `Omega_s = 6` rad/s in 15 s.

use flexhub_beam::{peak_tip_inplane, spinup_of, BeamParameters, Model, SectionBuilder, SpinProfile};
use flexhub_exact::{Plane, Section, SectionBeam};
use flexhub_reference::{ReferenceBeam, ReferenceRun};

const T_END: f64 = 20.0;
const DT: f64 = 1e-3;
/// The Kane beam (`models/kane.toml`).
const KANE: BeamParameters =
    BeamParameters { length: 10.0, rho_a: 1.2, ei: 14000.0, ei_out: 14000.0, tip_mass: 0.0, hub_radius: 0.0 };

fn tapered() -> SectionBeam {
    let table =
        Section::new(vec![0.0, 1.0], vec![1.8, 0.6], vec![21000.0, 7000.0], vec![21000.0, 7000.0]).unwrap();
    SectionBeam::new(table, 10.0, 0.0, 0.0).unwrap()
}

fn modal(beam: &SectionBeam, model: Model, n: usize) -> f64 {
    let b = SectionBuilder::new(beam).model(model).modes(n).allow_divergence(true).build().unwrap();
    peak_tip_inplane(&spinup_of(b, &SpinProfile::KANE, [0.0; 3], DT, T_END).unwrap())
}

fn reference(beam: &SectionBeam, elements: usize) -> f64 {
    // The length, hub and tip of the table's beam; its rhoA and EI come from the table.
    let p = KANE;
    let run =
        ReferenceRun::with_table(&ReferenceBeam::new(p).elements(elements), beam.section(), Plane::InPlane)
            .unwrap();
    peak_tip_inplane(&run.spinup(&SpinProfile::KANE, [0.0; 3], DT, T_END).unwrap())
}

#[test]
fn a_uniform_table_is_the_uniform_second_order_beam() {
    let p = KANE;
    let table = SectionBeam::new(Section::uniform(1.2, 14000.0, 14000.0).unwrap(), 10.0, 0.0, 0.0).unwrap();
    let uniform = p.builder().model(Model::SecondOrder).modes(4).allow_divergence(true).build().unwrap();
    let a = spinup_of(uniform, &SpinProfile::KANE, [0.0; 3], DT, T_END).unwrap();
    let b = SectionBuilder::new(&table)
        .model(Model::SecondOrder)
        .modes(4)
        .allow_divergence(true)
        .build()
        .unwrap();
    let b = spinup_of(b, &SpinProfile::KANE, [0.0; 3], DT, T_END).unwrap();
    // The tables agree to round-off (the tension tails are integrated, not
    // closed forms); the conservative step carries it over 2e4 steps with
    // at most linear growth: 2e4 * 1e-15 relative, bounded here by 1e-10.
    let worst = a.iter().zip(&b).map(|(x, y)| (x.tip_inplane - y.tip_inplane).abs()).fold(0.0, f64::max);
    let scale = a.iter().map(|r| r.tip_inplane.abs()).fold(0.0, f64::max);
    println!("uniform table vs uniform beam: largest difference {:.2e} of {scale:.4} m", worst);
    assert!(worst <= 1e-10 * scale, "{worst:e}");
}

#[test]
fn the_tapered_blade_follows_the_reference_in_second_order() {
    let beam = tapered();
    let r = [8, 16, 32].map(|n| reference(&beam, n));
    // Richardson in elements when the changes shrink (the crate's rule);
    // else the last value, with the last change as its error.
    let (d1, d2) = (r[1] - r[0], r[2] - r[1]);
    let (truth, e_ref) = if d1 / d2 > 1.0 {
        (r[2] + d2 / (d1 / d2 - 1.0), (d2 / (d1 / d2 - 1.0)).abs())
    } else {
        (r[2], d2.abs())
    };
    let so = [6, 8].map(|n| modal(&beam, Model::SecondOrder, n));
    let stiff = modal(&beam, Model::Stiffened, 8);
    let e_modal = (so[1] - so[0]).abs();
    let (gap, tol) = ((so[1] - truth).abs(), 2.0 * (e_ref + e_modal));
    println!(
        "reference N = 8, 16, 32: {r:?}, truth {truth:.9} +- {e_ref:.1e}; SecondOrder n = 6, 8: {so:?} \
         (gap {:.2e} relative, tolerance {:.2e}); Stiffened n = 8: {stiff:.8} ({:.2e})",
        gap / truth.abs(),
        tol / truth.abs(),
        (stiff - truth).abs() / truth.abs()
    );
    // Within both models' measured convergence (twice the sum of their
    // error estimates), which is itself below the 1e-4 ...
    assert!(gap <= tol && tol <= 1e-4 * truth.abs(), "SecondOrder {so:?} vs {truth} +- {e_ref}");
    // ... where the Stiffened model is not: its dropped terms, not its basis.
    assert!((stiff - truth).abs() > 10.0 * tol, "Stiffened {stiff}");
}
