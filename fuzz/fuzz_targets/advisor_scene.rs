//! The advice-scene parser never panics, and a scene it accepts holds only
//! finite values (`AdviceScene::from_toml_str`'s contract): everything
//! `AdviceScene::validate` checks (the beam's `SceneBeam::validate`, finite
//! `alpha` and `mu`, a finite non-negative envelope, a positive `dt`).
#![no_main]

use libfuzzer_sys::fuzz_target;

fuzz_target!(|data: &[u8]| {
    let Ok(text) = std::str::from_utf8(data) else { return };
    if let Ok(scene) = flexhub_advisor::AdviceScene::from_toml_str(text) {
        if let Err(e) = scene.validate() {
            panic!("the parser accepted what validate() refuses: {e}");
        }
    }
});
