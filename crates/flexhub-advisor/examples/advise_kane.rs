//! Prints the advice for `models/kane.toml` at a 1e-3 frequency tolerance.
use flexhub_advisor::{advise, AdviceScene, Quantity};

fn main() -> Result<(), flexhub_advisor::AdviceError> {
    let path = concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml");
    let scene = AdviceScene::from_path(path)?;
    for q in [Quantity::Frequency, Quantity::TipDeflection] {
        let request = scene.request(Some(1e-3), Some(q))?;
        println!("== {q:?}\n{}", advise(&scene, &request)?);
    }
    Ok(())
}
