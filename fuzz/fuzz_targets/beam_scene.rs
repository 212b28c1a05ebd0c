//! The beam scene parser never panics, and a scene it accepts holds only
//! finite values of the right sign (`Scene::from_toml_str`'s contract):
//! what `SceneBeam::validate` and `SceneSpinup::validate` check.
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(scene) = flexhub_beam::Scene::from_toml_str(text) {
        if let Err(e) = scene.beam.validate().and(scene.spinup.validate()) {
            panic!("the parser accepted an invalid value: {e}");
        }
    }
});
