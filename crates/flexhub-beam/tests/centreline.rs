//! The centreline table (C1 of `flexhub_beam::centreline`) against an
//! independent quadrature of the foreshortening and against the beam's own
//! tip deflection, for exact shapes (n <= 10) and Ritz shapes (n > 10).

use flexhub_beam::{BaseMotion, BeamError, CentrelineTable, FlexBeamBuilder};
use nalgebra::DVector;

/// A beam of `modes` per plane with a deflection in every mode of both planes.
fn deflected(modes: usize) -> flexhub_beam::FlexBeam {
    let mut beam =
        FlexBeamBuilder::new(2.0, 1.5, 40.0).tip_mass(0.3).hub_radius(0.2).modes(modes).build().unwrap();
    let q = DVector::from_fn(2 * modes, |i, _| 0.05 / (1.0 + i as f64) * if i % 3 == 0 { -1.0 } else { 1.0 });
    beam.set_state(0.0, q, DVector::zeros(2 * modes), &BaseMotion::default()).unwrap();
    beam
}

#[test]
fn nodes_match_an_independent_foreshortening_quadrature_and_the_tip() {
    for modes in [3, 12] {
        let beam = deflected(modes);
        let segments = 16;
        let table = CentrelineTable::new(&beam, segments).unwrap();
        let q = beam.state().q.as_slice();
        let (l, r) = (beam.parameters().length, beam.parameters().hub_radius);
        // Independent: Simpson's rule on 1000 sub-intervals per segment
        // (error O(h^4), below 1e-14 of s here; the sum's rounding is
        // about 1e4 eps of s): 1e-10 relative.
        let mut shapes = beam.shape_functions().unwrap();
        let mut out = Vec::new();
        let mut slope2 = |xi: f64| {
            shapes.eval(xi, &mut out);
            let dv: f64 = (0..modes).map(|k| out[k][1] * q[k] / l).sum();
            let dw: f64 = (0..modes).map(|k| out[k][1] * q[modes + k] / l).sum();
            dv * dv + dw * dw
        };
        let sub = 1000;
        let h = l / (segments * sub) as f64;
        let mut s = 0.0;
        for j in 1..=segments {
            let xi0 = (j - 1) as f64 / segments as f64;
            let at = |i: usize| xi0 + i as f64 * h / l;
            let mut acc = slope2(at(0)) + slope2(at(sub));
            for i in 1..sub {
                acc += if i % 2 == 1 { 4.0 } else { 2.0 } * slope2(at(i));
            }
            s += 0.5 * acc * h / 3.0;
            let node = table.node(j, q);
            let x = l * j as f64 / segments as f64;
            assert!(
                (node.x - (r + x - s)).abs() <= 1e-10 * s,
                "n={modes} node {j}: {} vs {}",
                node.x,
                r + x - s
            );
        }
        let tip = table.node(segments, q);
        let [axial, inplane, out_of_plane] = beam.tip_deflection();
        // The matrices' foreshortening and tip values come from the basis' own quadrature.
        assert!((tip.x - (r + l + axial)).abs() <= 1e-9 * axial.abs(), "n={modes}: tip x");
        assert!(
            (tip.y - inplane).abs() <= 1e-9 * inplane.abs()
                && (tip.z - out_of_plane).abs() <= 1e-9 * out_of_plane.abs()
        );
        assert_eq!(beam.centreline(segments + 1).unwrap(), table.nodes(q));
    }
}

#[test]
fn bad_segment_counts_are_refused() {
    let beam = deflected(2);
    for s in [0, flexhub_beam::MAX_CENTRELINE_SEGMENTS + 1] {
        assert!(matches!(
            CentrelineTable::new(&beam, s),
            Err(BeamError::InvalidCount { name: "segments", .. })
        ));
    }
}
