//! The small-deflection range of the hooked beams, measured: the
//! Stiffened modal beam's static tip deflection against the geometrically
//! exact reference (`flexhub-reference`, cubic ANCF elements, `EA l^2 /
//! EI = 1e7`, Newton to 1e-12) for the Kane blade (10 m, rhoA 1.2, EI
//! 14000) drooping under gravity normal to it, at rest and spinning at
//! 6 rad/s about the gravity's axis (centrifugally stiffened), with the
//! gravity scaled to put the tip at a given deflection over length `d/l`.
//!
//! The law ([`DEFLECTION_ERROR_CONSTANT`] `C`): the tip error over the
//! length is at most `C (d/l)^3` (the first term the second-order model
//! drops is of relative size `theta^2`, `theta ~ d/l` the tip slope).
//! Measured (`the_model_error_grows_as_the_cube_of_the_deflection`, its
//! output): `e / (d/l)^3` = 0.796-0.798 at rest for `d/l` = 0.02-0.1,
//! falling to 0.757 at 0.2 and 0.711 at 0.3 (the next term is negative);
//! 0.16-0.23 at 6 rad/s for `d/l` = 0.02-0.06 (past it the reference's
//! Newton from the straight beam does not converge). `C` = 0.8 is the
//! upper end. The modal beam's static state is reached by stepping it
//! critically damped (`zeta = 1` on every mode) under the constant motion
//! for 30 s: the state is bit for bit the same at 40 s.
//!
//! Asserted: `e <= C (d/l)^3 + e_ref + e_modes` at every sample, with the
//! reference's error by Richardson at its order 4 in the elements
//! (`|y_16 - y_32| / 15`) and the modes' by the change from 6 to 8 modes;
//! the law is tight at rest (`e / (d/l)^3 >= C / 2`); and
//! [`DEFLECTION_LIMIT`] is the deflection where `C (d/l)^3` reaches
//! [`DEFLECTION_ERROR_LEVEL`], rounded down to one digit.
use flexhub_beam::{BaseMotion, FlexBeamBuilder, Model};
use flexhub_rapier::flex_body::{DEFLECTION_ERROR_CONSTANT, DEFLECTION_ERROR_LEVEL, DEFLECTION_LIMIT};
use flexhub_reference::mesh::Mesh;
use flexhub_reference::statics::steady_state;
use flexhub_reference::ReferenceBeam;
use nalgebra::Vector3;

const L: f64 = 10.0;
const RHO_A: f64 = 1.2;
const EI: f64 = 14000.0;

/// The reference's static tip `[in-plane, out-of-plane]` \[m\] at spin
/// `omega` under gravity `g` along `-z` (the spin axis).
fn reference_tip(omega: f64, g: f64, elements: usize) -> [f64; 2] {
    let params = *FlexBeamBuilder::new(L, RHO_A, EI).build().unwrap().parameters();
    let beam = ReferenceBeam::new(params).elements(elements).ea_ratio(1e7).gravity([0.0, 0.0, -g]);
    let mesh = Mesh::new(&beam);
    let d = steady_state(&mesh, omega, [0.0, 0.0, -g]).unwrap();
    let t = mesh.tip_index();
    [d[t + 1], d[t + 2]]
}

/// The Stiffened modal beam's static tip with `n` modes (module docs).
fn modal_tip(omega: f64, g: f64, n: usize) -> [f64; 2] {
    let mut beam = FlexBeamBuilder::new(L, RHO_A, EI).modes(n).model(Model::Stiffened).build().unwrap();
    beam.set_modal_damping(&vec![1.0; n]).unwrap();
    let motion =
        BaseMotion::constant_spin(Vector3::new(0.0, 0.0, omega)).with_gravity(Vector3::new(0.0, 0.0, -g));
    for _ in 0..3000 {
        beam.step_with(0.01, |_| motion).unwrap();
    }
    let [_, y, z] = beam.tip_deflection();
    [y, z]
}

/// Largest component of `|a - b|` \[m\].
fn gap(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).abs().max((a[1] - b[1]).abs())
}

#[test]
fn the_model_error_grows_as_the_cube_of_the_deflection() {
    let c = DEFLECTION_ERROR_CONSTANT;
    for (omega, targets) in [(0.0, &[0.02, 0.05, 0.1, 0.2, 0.3][..]), (6.0, &[0.02, 0.04, 0.06][..])] {
        // The linear droop per unit gravity, to aim at `d/l`.
        let unit = modal_tip(omega, 1.0, 8)[1].abs() / L;
        for &target in targets {
            let g = target / unit;
            let (r16, r32) = (reference_tip(omega, g, 16), reference_tip(omega, g, 32));
            let (m6, m8) = (modal_tip(omega, g, 6), modal_tip(omega, g, 8));
            let ratio = m8[0].hypot(m8[1]) / L;
            let e = gap(m8, r32) / L;
            let (e_ref, e_modes) = (gap(r16, r32) / (15.0 * L), gap(m6, m8) / L);
            let bound = c * ratio.powi(3) + e_ref + e_modes;
            println!(
                "Omega {omega} rad/s, d/l {ratio:.3}: tip error / l {e:.3e} = {:.3} (d/l)^3 \
                 (reference {e_ref:.1e}, modes {e_modes:.1e}; bound {bound:.3e})",
                e / ratio.powi(3)
            );
            assert!(e <= bound, "d/l {ratio}: error {e:.3e} > {bound:.3e}");
            if omega == 0.0 {
                assert!(e >= 0.5 * c * ratio.powi(3), "d/l {ratio}: the law is loose ({e:.3e})");
            }
        }
    }
    let reach = (DEFLECTION_ERROR_LEVEL / c).cbrt();
    println!("C (d/l)^3 reaches {DEFLECTION_ERROR_LEVEL:e} at d/l = {reach:.4}");
    assert_eq!(DEFLECTION_LIMIT, (reach * 10.0).floor() / 10.0);
}
