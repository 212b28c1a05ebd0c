//! The independent extensible beam the finite-`EA` frequency shifts are
//! checked against (`extensible.rs` here, for the second-order model, and
//! `flexhub-reference/tests/axial_shift.rs`, for the reference): the
//! steady stretch of a Green-strain bar,
//! `(S (1 + e))' = -rhoA Omega^2 (R + X + u)`, `S = EA (e + e^2/2)`,
//! `u' = e`, `u(0) = 0`, `S (1 + e)(l) = M Omega^2 (R + l + u(l))`, solved
//! on a fine grid, and its linearisation (bending, geometric stiffness
//! `S`, axial stiffness `EA (1 + e)^2 + S`, the centrifugal softening and
//! Coriolis coupling of the rotating frame), discretised by Galerkin on
//! Legendre polynomials (`x^2 P_k` for the bending, `x P_k` for the
//! stretch), converged in their number. The bending energy is one of two
//! laws ([`BendingLaw`]), which differ at first order in `1/K`.
// Shared by two test targets, each using part of it.
#![allow(dead_code)]

use flexhub_exact::quadrature::GaussLegendre;
use flexhub_exact::Plane;
use nalgebra::DMatrix;

/// How the bending energy depends on the stretch `lambda = 1 + e` about
/// the straight stretched beam, `EI/2 int b^2 dX`.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
pub enum BendingLaw {
    /// `b = v''`: the transverse curvature, not scaled by the stretch
    /// (the second-order model's law before issue 16; kept to show the
    /// law is resolved, `flexhub-reference/tests/axial_shift.rs`).
    Transverse,
    /// `b = (v' / lambda)'`: the rate of turn of the tangent per unit
    /// reference length, linearised (the reference's `|t'|`,
    /// `flexhub_reference::curvature`; Reissner's rod; the second-order
    /// model's S7, `flexhub_beam::axial`).
    Rotation,
}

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

/// The steady Green-strain bar (module docs), nondimensional: `(S, e, e')`
/// at `grid + 1` equally spaced points (`e'` from the tension's gradient,
/// `T' = -eta^2 (alpha + X + u)` with `T = K (e + e^2/2)(1 + e)`).
fn steady_bar(eta: f64, alpha: f64, mu: f64, k: f64, grid: usize) -> [Vec<f64>; 3] {
    let h = 1.0 / grid as f64;
    let x: Vec<f64> = (0..=grid).map(|i| i as f64 * h).collect();
    let (mut u, mut s, mut e) = (vec![0.0; grid + 1], vec![0.0; grid + 1], vec![0.0; grid + 1]);
    let mut ep = vec![0.0; grid + 1];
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
            ep[i] = -load[i] / (k * ((1.0 + z) * (1.0 + z) + z + 0.5 * z * z));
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
    [s, e, ep]
}

/// omega_1 of the independent extensible beam (module docs) in `plane`,
/// with `basis` functions per field and the bending `law`; `k = None` is
/// the inextensible beam.
pub fn independent(
    plane: Plane,
    eta: f64,
    alpha: f64,
    mu: f64,
    k: Option<f64>,
    basis: usize,
    law: BendingLaw,
) -> f64 {
    let grid = 20_000;
    let [s, e, ep] = match k {
        Some(k) => steady_bar(eta, alpha, mu, k, grid),
        None => {
            let xs = (0..=grid).map(|i| i as f64 / grid as f64);
            let s = xs
                .map(|x| eta * eta * (alpha * (1.0 - x) + 0.5 * (1.0 - x * x) + mu * (alpha + 1.0)))
                .collect();
            [s, vec![0.0; grid + 1], vec![0.0; grid + 1]]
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
        let (sx, lambda, lp) = (at(&s, x), 1.0 + at(&e, x), at(&ep, x));
        let bend = |q: &[f64; 3]| match law {
            BendingLaw::Transverse => q[2],
            BendingLaw::Rotation => q[2] / lambda - q[1] * lp / (lambda * lambda),
        };
        let stiff = k.map_or(0.0, |k| k * lambda * lambda) + sx;
        for i in 0..nb {
            for j in 0..nb {
                m[(i, j)] += w * v[i][0] * v[j][0];
                kk[(i, j)] -= w * soft * v[i][0] * v[j][0];
                if !tip {
                    kk[(i, j)] += w * (bend(&v[i]) * bend(&v[j]) + sx * v[i][1] * v[j][1]);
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
