//! Invariant: the second-order model with finite `EA` (`ea_ratio`, S7 of
//! `second_order`) predicts the frequency shifts of an extensible beam
//! about the stretched steady spin, its step conserves its energy, and bad
//! axial input is a typed error.
//!
//! The extensible beam checked against is independent of the model: the
//! steady stretch of a Green-strain bar, `(S (1 + e))' = -rhoA Omega^2 (R + X + u)`,
//! `S = EA (e + e^2/2)`, `u' = e`, `u(0) = 0`, `S (1 + e)(l) = M Omega^2 (R + l + u(l))`,
//! solved on a fine grid, and its linearisation (bending `EI v''^2`,
//! geometric stiffness `S`, axial stiffness `EA (1 + e)^2 + S`, the
//! centrifugal softening and Coriolis coupling of the rotating frame),
//! discretised by Galerkin on Legendre polynomials (`x^2 P_k` for the
//! bending, `x P_k` for the stretch), converged in their number.

use flexhub_beam::{modal_eigen, BaseMotion, BeamError, FlexBeamBuilder, ModalRequest, Model};
use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::Plane;
use nalgebra::{DMatrix, DVector};

/// Legendre polynomials `P_k(2x - 1)` and their `x`-derivatives up to the second.
fn legendre(x: f64, count: usize) -> Vec<[f64; 3]> {
    let y = 2.0 * x - 1.0;
    let mut p: Vec<[f64; 3]> = vec![[1.0, 0.0, 0.0], [y, 2.0, 0.0]];
    for k in 1..count {
        let kf = k as f64;
        let (a, b) = (p[k], p[k - 1]);
        let c = (2.0 * kf + 1.0) / (kf + 1.0);
        let d = kf / (kf + 1.0);
        p.push([
            c * y * a[0] - d * b[0],
            c * (2.0 * a[0] + y * a[1]) - d * b[1],
            c * (4.0 * a[1] + y * a[2]) - d * b[2],
        ]);
    }
    p.truncate(count);
    p
}

/// The steady Green-strain bar (module docs), nondimensional: `(S, e)` at
/// `grid + 1` equally spaced points.
fn steady_bar(eta: f64, alpha: f64, mu: f64, k: f64, grid: usize) -> (Vec<f64>, Vec<f64>) {
    let h = 1.0 / grid as f64;
    let x: Vec<f64> = (0..=grid).map(|i| i as f64 * h).collect();
    let (mut u, mut s, mut e) = (vec![0.0; grid + 1], vec![0.0; grid + 1], vec![0.0; grid + 1]);
    for _ in 0..200 {
        let load: Vec<f64> = (0..=grid).map(|i| eta * eta * (alpha + x[i] + u[i])).collect();
        let mut t = vec![0.0; grid + 1];
        t[grid] = mu * eta * eta * (alpha + 1.0 + u[grid]);
        for i in (0..grid).rev() {
            t[i] = t[i + 1] + 0.5 * h * (load[i] + load[i + 1]);
        }
        for i in 0..=grid {
            // K (e + e^2/2)(1 + e) = T by Newton from T / K.
            let mut z = t[i] / k;
            for _ in 0..30 {
                let g = k * (z + 0.5 * z * z) * (1.0 + z) - t[i];
                z -= g / (k * ((1.0 + z) * (1.0 + z) + z + 0.5 * z * z));
            }
            e[i] = z;
            s[i] = k * (z + 0.5 * z * z);
        }
        let mut next = vec![0.0; grid + 1];
        for i in 1..=grid {
            next[i] = next[i - 1] + 0.5 * h * (e[i] + e[i - 1]);
        }
        let change = next.iter().zip(&u).map(|(a, b)| (a - b).abs()).fold(0.0, f64::max);
        u = next;
        if change <= 1e-17 {
            break;
        }
    }
    (s, e)
}

/// omega_1 of the independent extensible beam (module docs) in `plane`,
/// with `basis` functions per field; `k = None` is the inextensible beam.
fn independent(plane: Plane, eta: f64, alpha: f64, mu: f64, k: Option<f64>, basis: usize) -> f64 {
    let grid = 20_000;
    let (s, e) = match k {
        Some(k) => steady_bar(eta, alpha, mu, k, grid),
        None => {
            let xs = (0..=grid).map(|i| i as f64 / grid as f64);
            let s = xs
                .map(|x| eta * eta * (alpha * (1.0 - x) + 0.5 * (1.0 - x * x) + mu * (alpha + 1.0)))
                .collect();
            (s, vec![0.0; grid + 1])
        }
    };
    let at = |f: &[f64], x: f64| {
        let p = x * grid as f64;
        let i = (p as usize).min(grid - 1);
        f[i] + (p - i as f64) * (f[i + 1] - f[i])
    };
    let axial = plane == Plane::InPlane && k.is_some();
    let nb = basis;
    let size = if axial { 2 * nb } else { nb };
    let (mut m, mut kk, mut g) =
        (DMatrix::zeros(size, size), DMatrix::zeros(size, size), DMatrix::zeros(size, size));
    let soft = if plane == Plane::InPlane { eta * eta } else { 0.0 };
    // Bending x^2 P_j, stretch x P_j: values and x-derivatives.
    let shapes = |x: f64| {
        let p = legendre(x, nb);
        let v: Vec<[f64; 3]> = p
            .iter()
            .map(|q| {
                [x * x * q[0], 2.0 * x * q[0] + x * x * q[1], 2.0 * q[0] + 4.0 * x * q[1] + x * x * q[2]]
            })
            .collect();
        let u: Vec<[f64; 2]> = p.iter().map(|q| [x * q[0], q[0] + x * q[1]]).collect();
        (v, u)
    };
    let rule = GaussLegendre::new(60);
    let mut add = |x: f64, w: f64, tip: bool| {
        let (v, u) = shapes(x);
        let (sx, ex) = (at(&s, x), at(&e, x));
        let stiff = k.map_or(0.0, |k| k * (1.0 + ex) * (1.0 + ex)) + sx;
        for i in 0..nb {
            for j in 0..nb {
                m[(i, j)] += w * v[i][0] * v[j][0];
                kk[(i, j)] -= w * soft * v[i][0] * v[j][0];
                if !tip {
                    kk[(i, j)] += w * (v[i][2] * v[j][2] + sx * v[i][1] * v[j][1]);
                }
                if axial {
                    let (a, b) = (nb + i, nb + j);
                    m[(a, b)] += w * u[i][0] * u[j][0];
                    kk[(a, b)] -= w * eta * eta * u[i][0] * u[j][0];
                    if !tip {
                        kk[(a, b)] += w * stiff * u[i][1] * u[j][1];
                    }
                    // v'' + 2 Omega u' (y), u'' - 2 Omega v' (x).
                    g[(i, b)] += w * 2.0 * eta * v[i][0] * u[j][0];
                    g[(b, i)] -= w * 2.0 * eta * v[i][0] * u[j][0];
                }
            }
        }
    };
    for (&x, &w) in rule.nodes.iter().zip(&rule.weights) {
        add(x, w, false);
    }
    add(1.0, mu, true);
    let lu = m.lu();
    let (mk, mg) = (lu.solve(&kk).unwrap(), lu.solve(&g).unwrap());
    let mut a = DMatrix::zeros(2 * size, 2 * size);
    a.view_mut((0, size), (size, size)).fill_with_identity();
    a.view_mut((size, 0), (size, size)).copy_from(&(-mk));
    a.view_mut((size, size), (size, size)).copy_from(&(-mg));
    a.complex_eigenvalues().iter().map(|z| z.im).filter(|w| *w > 1e-6).fold(f64::INFINITY, f64::min)
}

/// omega_1 of the second-order model with `n` bending and `m` axial modes.
fn second_order(plane: Plane, eta: f64, alpha: f64, mu: f64, k: Option<f64>, n: usize, m: usize) -> f64 {
    let mut r = ModalRequest::new(plane, eta);
    r.model = Model::SecondOrder;
    (r.n, r.alpha, r.mu, r.modes, r.ea_ratio, r.axial_modes) = (n, alpha, mu, 1, k, m);
    modal_eigen(&r).unwrap()[0].omega
}

/// The shift `omega_1(K) - omega_1(inf)` relative to `omega_1(inf)` of both
/// models, each at two resolutions (its error estimate: their difference).
#[test]
fn frequency_shifts_are_those_of_an_extensible_beam() {
    let cases = [(Plane::InPlane, 0.0, 0.0), (Plane::InPlane, 0.5, 0.5), (Plane::OutOfPlane, 0.0, 0.0)];
    for (plane, alpha, mu) in cases {
        let so0 = [
            second_order(plane, 10.0, alpha, mu, None, 10, 1),
            second_order(plane, 10.0, alpha, mu, None, 12, 1),
        ];
        let ind0 =
            [independent(plane, 10.0, alpha, mu, None, 10), independent(plane, 10.0, alpha, mu, None, 12)];
        for k in [1e3, 1e4, 1e5] {
            let so = [
                second_order(plane, 10.0, alpha, mu, Some(k), 10, 8) / so0[0] - 1.0,
                second_order(plane, 10.0, alpha, mu, Some(k), 12, 10) / so0[1] - 1.0,
            ];
            let ind = [
                independent(plane, 10.0, alpha, mu, Some(k), 10) / ind0[0] - 1.0,
                independent(plane, 10.0, alpha, mu, Some(k), 12) / ind0[1] - 1.0,
            ];
            let (e_so, e_ind) = ((so[1] - so[0]).abs(), (ind[1] - ind[0]).abs());
            let diff = (so[1] - ind[1]).abs();
            println!(
                "{plane:?} alpha {alpha} mu {mu} K {k:e}: second-order shift {:.9e} (+-{e_so:.1e}), \
                 extensible beam {:.9e} (+-{e_ind:.1e}), difference {diff:.1e}",
                so[1], ind[1]
            );
            assert!(diff <= 2.0 * (e_so + e_ind) + 1e-9, "{diff} vs {e_so} + {e_ind}");
            assert!(diff <= 1e-5);
        }
    }
}

/// The shift is `c_1 / K + c_2 / K^2 + ...`: `K shift` changes by a factor
/// ~10 less per decade of `K` (first order in `1/K`).
#[test]
fn the_shift_falls_like_one_over_k() {
    for (plane, alpha, mu) in
        [(Plane::InPlane, 0.0, 0.0), (Plane::InPlane, 0.5, 0.5), (Plane::OutOfPlane, 0.0, 0.0)]
    {
        let w0 = second_order(plane, 10.0, alpha, mu, None, 8, 1);
        let ks = [1e3, 1e4, 1e5, 1e6];
        let c: Vec<f64> = ks
            .iter()
            .map(|&k| k * (second_order(plane, 10.0, alpha, mu, Some(k), 8, 6) / w0 - 1.0))
            .collect();
        let ratios = [(c[0] - c[1]) / (c[1] - c[2]), (c[1] - c[2]) / (c[2] - c[3])];
        println!("{plane:?} alpha {alpha} mu {mu}: K shift {c:.5?}, ratios of differences {ratios:.2?}");
        for r in ratios {
            assert!((5.0..20.0).contains(&r), "{r}");
        }
    }
}

/// At constant spin (with gravity, tip mass, hub radius) the step keeps
/// `jacobi_energy` (with the axial strain energy and kinetic energy) to
/// the Newton tolerance: drift bounded by `steps x 64 eps |E|`, as the
/// inextensible test in `second_order.rs`.
#[test]
fn the_step_conserves_the_energy_with_finite_ea() {
    let motion = BaseMotion::spin_z(6.0, 0.0).with_gravity(nalgebra::Vector3::new(-2.0, 1.0, -9.81));
    let mut beam = FlexBeamBuilder::new(10.0, 1.2, 14000.0)
        .tip_mass(0.5)
        .hub_radius(1.0)
        .modes(6)
        .model(Model::SecondOrder)
        .ea_ratio(1e4)
        .axial_modes(4)
        .build()
        .unwrap();
    let n = beam.modes();
    let mut q = DVector::zeros(2 * n);
    q[0] = 1.0;
    q[1] = 0.05;
    q[n] = 0.5;
    beam.set_state(0.0, q, DVector::zeros(2 * n), &motion).unwrap();
    let e0 = beam.jacobi_energy(&motion);
    let (mut worst, mut scale, mut stretch): (f64, f64, f64) = (0.0, e0.abs(), 0.0);
    for _ in 0..3000 {
        beam.step(1e-3, &motion).unwrap();
        let e = beam.jacobi_energy(&motion);
        worst = worst.max((e - e0).abs());
        scale = scale.max(e.abs());
        stretch = stretch.max(beam.axial_coordinates()[0].abs());
    }
    let bound = 3000.0 * 64.0 * f64::EPSILON * scale;
    println!("E0 = {e0:.6} J, drift {worst:.3e} J (bound {bound:.1e}), largest tip stretch {stretch:.3e} m");
    assert!(worst <= bound, "{worst} > {bound}");
    assert!(stretch > 1e-4, "the bar must stretch: {stretch}");
}

#[test]
fn bad_axial_input_is_a_typed_error() {
    let b = || FlexBeamBuilder::new(1.0, 1.0, 1.0).model(Model::SecondOrder);
    for k in [0.0, -1.0, f64::NAN, f64::INFINITY] {
        let e = b().ea_ratio(k).build().unwrap_err();
        assert!(matches!(e, BeamError::InvalidParameter(ref p) if p.name == "ea_ratio"), "{e}");
    }
    for m in [0, 13] {
        let e = b().ea_ratio(1e4).axial_modes(m).build().unwrap_err();
        assert!(matches!(e, BeamError::InvalidCount { name: "axial_modes", .. }), "{e}");
    }
    let e = FlexBeamBuilder::new(1.0, 1.0, 1.0).ea_ratio(1e4).build().unwrap_err();
    assert!(e.to_string().contains("SecondOrder"), "{e}");
    // Unset, the model is the inextensible one: no axial coordinates.
    let beam = b().build().unwrap();
    assert!(beam.extensible().is_none() && beam.axial_coordinates().is_empty());
}
