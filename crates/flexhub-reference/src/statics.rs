//! Theory T8: the steady state at constant spin, the equilibrium in the
//! rotating frame under the centrifugal load (and a constant rotating-frame
//! gravity),
//!
//! ```text
//! dU_b/dd + dU_a/dd - Omega^2 M P (q_ref + d) - F = 0,
//! ```
//!
//! by Newton's method with the tangent `K_T = d^2U_b/dd^2 + d^2U_a/dd^2 - Omega^2 M (x) P`
//! from the straight beam.

use crate::band::{free_dofs, CLAMPED};
use crate::mesh::{Mesh, PLANE};
use crate::step::{MAX_NEWTON_ITERATIONS, NEWTON_TOLERANCE};
use crate::ReferenceError;

/// The steady displacement `d` (full vector) at spin `omega` \[rad/s\]
/// under rotating-frame gravity `gravity` \[m/s^2\].
///
/// # Errors
/// [`ReferenceError::NoConvergence`] or [`ReferenceError::Singular`] (no
/// stable steady state near the straight beam: an extensible beam spun
/// past its axial limit, a buckled one).
pub fn steady_state(mesh: &Mesh, omega: f64, gravity: [f64; 3]) -> Result<Vec<f64>, ReferenceError> {
    let n = mesh.dofs();
    let scale = mesh.length + mesh.hub_radius;
    let om2 = omega * omega;
    let mut d = vec![0.0; n];
    let mut r = vec![0.0; n];
    let mut pq = vec![0.0; n];
    let mut band = mesh.band();
    let mut rhs = vec![0.0; n - CLAMPED];
    let mut increment = f64::INFINITY;
    for _ in 0..MAX_NEWTON_ITERATIONS {
        r.fill(0.0);
        mesh.bending(&d, Some((&mut r, 1.0)), None);
        mesh.axial(&d, Some((&mut r, 1.0)), None);
        for i in 0..n {
            pq[i] = if i % 3 == 2 { 0.0 } else { -om2 * (mesh.q_ref[i] + d[i]) };
        }
        mesh.mass_apply(&pq, &mut r);
        pq.fill(0.0);
        mesh.gravity_load(gravity, &mut pq);
        band.clear();
        mesh.add_bending_tangent(&d, 1.0, &mut band);
        mesh.add_axial_tangent(&d, 1.0, &mut band);
        mesh.add_mass(PLANE, -om2, &mut band);
        for (b, i) in rhs.iter_mut().zip(free_dofs(n)) {
            *b = pq[i] - r[i];
        }
        band.solve_in_place(&mut rhs).map_err(|pivot| ReferenceError::Singular {
            stage: "steady spin",
            t: 0.0,
            pivot,
        })?;
        increment = 0.0;
        for (i, x) in free_dofs(n).zip(&rhs) {
            d[i] += x;
            increment = increment.max(x.abs());
        }
        if !increment.is_finite() {
            break;
        }
        if increment <= NEWTON_TOLERANCE * scale {
            return Ok(d);
        }
    }
    Err(ReferenceError::NoConvergence {
        stage: "steady spin",
        t: 0.0,
        iterations: MAX_NEWTON_ITERATIONS,
        increment: increment / scale,
    })
}
