//! The load of one contact: penalty force (C1-C2, theory page) from the
//! effective mass of beam, host and other body, and its generalised
//! impulse on the modes (G2).

use super::set::Raw;
use super::{FlexBodyLocation, FlexContact, FlexContactSet};
use crate::convert::{vec_in, vec_out};
use crate::flex_body::{FlexBodyError, FlexBodySet};
use crate::rapier::dynamics::{RigidBody, RigidBodySet, RigidBodyType};
use crate::rapier::geometry::ColliderSet;
use nalgebra::Vector3;

impl FlexContactSet {
    /// Loads of one contact (C1-C2, G2), shared by `pair` contacts of the same beam-collider pair.
    #[allow(clippy::needless_range_loop)] // index loops mirror (G2)
    pub(super) fn resolve(
        &mut self,
        h: f64,
        raw: &Raw,
        pair: usize,
        beams: &FlexBodySet,
        bodies: &RigidBodySet,
        colliders: &ColliderSet,
    ) -> Result<(), FlexBodyError> {
        let g = &self.entries[raw.entry];
        let n = g.modes;
        let hooked = beams.get(g.handle).ok_or(FlexBodyError::MissingBeam(g.handle))?;
        let host = hooked.body();
        let host_rb = bodies.get(host).ok_or(FlexBodyError::MissingBody { body: host })?;
        let other = colliders
            .get(raw.collider)
            .and_then(|c| c.parent())
            .and_then(|b| bodies.get(b).map(|rb| (b, rb)));
        let p = raw.point;
        let (t, xi) = g.locate(raw.segment, vec_out(&p));
        let st = hooked.beam().state();
        let (phi_bar, rest) = self.scratch.split_at_mut(n);
        let (dqy, rest) = rest.split_at_mut(n);
        let (dqz, rest) = rest.split_at_mut(n);
        let (tmp, rest) = rest.split_at_mut(n);
        let (rate_y, rest) = rest.split_at_mut(n);
        let (rate_z, _) = rest.split_at_mut(n);
        g.drift_rates(h, st, rate_y, rate_z);
        g.interpolate(raw.segment, t, st.q.as_slice(), phi_bar, [dqy, dqz], tmp);
        let rot = g.base.rotation;
        let nb = rot.inverse() * raw.normal;
        let mut mphi = 0.0;
        for a in 0..n {
            for b in 0..n {
                mphi += phi_bar[a] * g.mass_inverse[(a, b)] * phi_bar[b];
            }
        }
        let w_beam = (nb.y * nb.y + nb.z * nb.z) * mphi;
        let w_host = if host_rb.is_dynamic() { mobility(host_rb, &p, &raw.normal) } else { 0.0 };
        let w_other = match other {
            Some((_, rb)) if rb.is_dynamic() => mobility(rb, &p, &raw.normal),
            _ => 0.0,
        };
        let w = w_beam + w_host + w_other;
        if !(w.is_finite() && w > 0.0) {
            // Nothing can move along the normal: no load.
            return Ok(());
        }
        let m_eff = 1.0 / w;
        let npair = pair as f64;
        let s = &self.settings;
        let k = s.stiffness.unwrap_or(s.frequency_ratio * s.frequency_ratio * m_eff / (h * h * npair));
        let c = 2.0 * s.damping_ratio * (k * m_eff / npair).sqrt();
        // Velocities of the beam's material point at P and of the other body there.
        let dot = |a: &[f64], b: &[f64]| a.iter().zip(b).map(|(x, y)| x * y).sum::<f64>();
        let elastic =
            Vector3::new(-(dot(dqy, rate_y) + dot(dqz, rate_z)), dot(phi_bar, rate_y), dot(phi_bar, rate_z));
        let v_beam = point_velocity(host_rb, &p, h) + rot * elastic;
        let v_other = other.map_or_else(Vector3::zeros, |(_, rb)| point_velocity(rb, &p, h));
        let rate = raw.normal.dot(&(v_other - v_beam));
        let f = k * raw.depth + c * rate;
        if !(f > 0.0 && f.is_finite()) {
            return Ok(());
        }
        let force = raw.normal * f;
        let fb = rot.inverse() * force;
        let off = self.offsets[raw.entry];
        for kk in 0..n {
            self.impulses[off + kk] += h * (fb.y * phi_bar[kk] - fb.x * dqy[kk]);
            self.impulses[off + n + kk] += h * (fb.z * phi_bar[kk] - fb.x * dqz[kk]);
        }
        if host_rb.is_dynamic() {
            self.body_impulses.push((host, force * h, p));
        }
        if let Some((b, rb)) = other {
            if rb.is_dynamic() {
                self.body_impulses.push((b, -force * h, p));
            }
        }
        self.contacts.push(FlexContact {
            location: FlexBodyLocation { beam: g.handle, segment: raw.segment, xi, point: p },
            collider: raw.collider,
            normal: raw.normal,
            depth: raw.depth,
            force: f,
            stiffness: k,
            damping: c,
            effective_mass: m_eff,
            frequency_ratio: h * (npair * k * w).sqrt(),
        });
        Ok(())
    }
}

/// Mobility `n . m^{-1} n + (r x n) . I^{-1} (r x n)` of a rigid body at `p` along `n` \[1/kg\].
fn mobility(rb: &RigidBody, p: &Vector3<f64>, n: &Vector3<f64>) -> f64 {
    let mp = rb.mass_properties();
    let inv_m = vec_in(mp.effective_inv_mass);
    let r = p - vec_in(mp.world_com);
    let rn = r.cross(n);
    let irn = vec_in(mp.effective_world_inv_inertia * vec_out(&rn));
    n.component_mul(&inv_m).dot(n) + rn.dot(&irn)
}

/// Velocity of the body's material point at `p` (world) \[m/s\]; a
/// position-based kinematic body from its pose and next pose over `h`.
fn point_velocity(rb: &RigidBody, p: &Vector3<f64>, h: f64) -> Vector3<f64> {
    if rb.body_type() == RigidBodyType::KinematicPositionBased {
        let local = rb.position().inverse_transform_point(vec_out(p));
        let next = rb.next_position().transform_point(local);
        (vec_in(next) - p) / h
    } else {
        vec_in(rb.velocity_at_point(vec_out(p)))
    }
}
