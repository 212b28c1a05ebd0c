//! Kane, Ryan & Banerjee spin-up from `models/kane.toml`: peak tip
//! deflection of the Linear and Stiffened models.
//!
//! `cargo run --release -p flexhub-beam --example kane_spinup`

use flexhub_beam::{spinup, Model, Scene};

fn main() -> Result<(), flexhub_beam::BeamError> {
    let scene = Scene::from_path(concat!(env!("CARGO_MANIFEST_DIR"), "/../../models/kane.toml"))?;
    for model in [Model::Linear, Model::Stiffened] {
        let rows = spinup(&scene, model, 1e-3, scene.spinup.t_end, 4)?;
        let peak =
            rows.iter().map(|r| r.tip_inplane).fold(0.0_f64, |a, v| if v.abs() > a.abs() { v } else { a });
        println!("{model:?}: peak in-plane tip deflection {peak:.6e} m");
    }
    Ok(())
}
