//! The advice-scene parser never panics, and a scene it accepts holds only
//! finite values (`AdviceScene::from_toml_str`'s contract).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(scene) = flexhub_advisor::AdviceScene::from_toml_str(text) {
        let b = scene.beam;
        for v in [b.length, b.rho_a, b.ei, b.ei_out] {
            assert!(v.is_finite() && v > 0.0, "accepted a non-positive beam value {v}");
        }
        for v in [b.tip_mass, b.hub_radius] {
            assert!(v.is_finite() && v >= 0.0, "accepted a negative beam value {v}");
        }
        assert!(scene.alpha().is_finite() && scene.mu().is_finite());
        assert!(scene.host.dt.is_finite() && scene.host.dt > 0.0);
        let m = scene.motion;
        for v in [m.min_spin_rate, m.max_spin_rate, m.max_angular_acceleration, m.gravity, m.bandwidth] {
            assert!(v.is_finite() && v >= 0.0, "accepted a non-finite envelope {m:?}");
        }
        assert!(scene.validate().is_ok(), "the parser accepted what validate() refuses");
    }
});
