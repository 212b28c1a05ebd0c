//! The beam scene parser never panics, and a scene it accepts holds only
//! finite values of the right sign (`Scene::from_toml_str`'s contract).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(scene) = flexhub_beam::Scene::from_toml_str(text) {
        let b = scene.beam;
        for v in [b.length, b.rho_a, b.ei, b.ei_out] {
            assert!(v.is_finite() && v > 0.0, "accepted a non-positive beam value {v}");
        }
        for v in [b.tip_mass, b.hub_radius] {
            assert!(v.is_finite() && v >= 0.0, "accepted a negative beam value {v}");
        }
        let s = scene.spinup;
        assert!(s.omega_s.is_finite() && s.t_s.is_finite() && s.t_s > 0.0);
        assert!(s.t_end.is_finite() && s.t_end >= 0.0);
    }
});
