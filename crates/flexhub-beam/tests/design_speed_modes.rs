//! At its design speed a [`Basis::Rotating`] basis consists of the exact
//! modes of the spinning beam, so the beam's modal matrices are diagonal to
//! round-off and `plane_modes` must return, as its `j`-th eigenvector, the
//! `j`-th basis function (scaled to unit modal mass) paired with the `j`-th
//! eigenvalue. A nearly diagonal reduced matrix is exactly the input on
//! which nalgebra 0.33's `SymmetricEigen` can swap eigenvalues against
//! their eigenvectors (dimforge/nalgebra#1109); the case below (length
//! 10 m, rhoA 1.2 kg/m, EI 14000 N m^2, 3 modes, design eta 2.5) is one
//! where it did.

use flexhub_beam::{BaseMotion, Basis, FlexBeamBuilder, Plane};

#[test]
fn each_design_speed_mode_is_its_own_basis_function() {
    let (length, rho_a, ei, design_eta) = (10.0_f64, 1.2_f64, 14000.0_f64, 2.5_f64);
    let beam = FlexBeamBuilder::new(length, rho_a, ei)
        .modes(3)
        .basis(Basis::Rotating { design_eta })
        .build()
        .unwrap();
    // eta = Omega sqrt(rhoA l^4 / EI).
    let spin = design_eta / (rho_a * length.powi(4) / ei).sqrt();
    let mass = &beam.matrices().mass;
    for plane in [Plane::InPlane, Plane::OutOfPlane] {
        let (s, x) = beam.plane_modes(plane, &BaseMotion::spin_z(spin, 0.0)).unwrap();
        for j in 0..3 {
            // Unit modal mass: x_jj^2 M_jj = 1 up to the off-diagonal
            // coupling, which is round-off (relative 1e-13 here); 1e-9
            // leaves a wide margin yet is 1e8 below a swapped vector's miss.
            let own = x[(j, j)] * x[(j, j)] * mass[(j, j)];
            assert!((own - 1.0).abs() < 1e-9, "{plane:?} mode {j}: eigenvalue {} with vector {}", s[j], x);
        }
        assert!(s.windows(2).all(|w| w[0] < w[1]), "{plane:?}: eigenvalues not ascending: {s:?}");
    }
}
