//! `flexhub advise`: the cheapest beam model that meets a scene's accuracy
//! (a uniform beam, or a beam with a section table: `flexhub_advisor::section`).

use crate::cli::CliError;
use crate::values::QuantityArg;
use clap::Args;
use std::io::Write;

/// `flexhub advise`.
#[derive(Debug, Args)]
pub struct AdviseArgs {
    /// Scene file (TOML, e.g. models/kane.toml; or a beam with a section table,
    /// e.g. models/advise_tapered_blade.toml: its `[beam]` and `[section]` as for
    /// `flexhub exact --section`).
    pub scene: std::path::PathBuf,
    /// Relative tolerance on the quantity (overrides the accuracy section of the scene).
    #[arg(long, allow_negative_numbers = true)]
    pub tolerance: Option<f64>,
    /// The quantity the tolerance bounds (overrides the scene's).
    #[arg(long, value_enum)]
    pub quantity: Option<QuantityArg>,
}

pub fn run(args: &AdviseArgs, out: &mut impl Write) -> Result<(), CliError> {
    let scene = flexhub_advisor::AdviceScene::from_path(&args.scene)?;
    crate::cli::warn_scene_notes(&args.scene);
    let request = scene.request(args.tolerance, args.quantity.map(Into::into))?;
    let advice = flexhub_advisor::advise(&scene, &request)?;
    write!(out, "{advice}")?;
    Ok(())
}
