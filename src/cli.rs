//! The command line (`Cli`, one `Command` per subcommand, whose
//! arguments live with the command in `commands/`), the seed model's
//! shared arguments, and the CLI's error type.

use crate::commands::modal::ModalArgs;
use crate::commands::{advise::AdviseArgs, campbell::CampbellArgs, chain::ChainArgs, exact::ExactArgs};
use crate::commands::{report::ReportArgs, shape::ShapeArgs, simulate::SimulateArgs, spinup::SpinupArgs};
use crate::values::PlaneArg;
use clap::{Args, Parser, Subcommand};
use flexhub_exact::ExactError;
use thiserror::Error;

/// Top-level arguments.
#[derive(Debug, Parser)]
#[command(
    name = "flexhub",
    version,
    about = "Flexible beams on spinning hubs: exact solution, modal models, engine comparisons"
)]
pub struct Cli {
    #[command(subcommand)]
    pub command: Command,
}

/// Subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Exact natural frequencies (CSV `mode,omega`, or `eta,mode,omega` with --eta-range).
    Exact(ExactArgs),
    /// Exact mode shape (CSV `xi,phi`).
    Shape(ShapeArgs),
    /// Eigen-analysis of the modal beam model at constant spin (CSV `mode,omega,sigma`).
    Modal(ModalArgs),
    /// Spin-up of a scene (CSV `t,tip_inplane,tip_axial,tip_outofplane`, seconds and metres).
    Spinup(SpinupArgs),
    /// Frequencies of a rigid-link chain in an engine at constant spin (CSV `mode,omega`).
    Chain(ChainArgs),
    /// Exact flap and edge frequencies of a beam with a section table over rotor speeds
    /// (CSV `rpm,plane,mode,freq_hz`; plane `flap` = out of the plane of rotation, `edge` = in it).
    Campbell(CampbellArgs),
    /// Pick the cheapest beam model that meets a scene's accuracy (with reasons).
    Advise(AdviseArgs),
    /// Run a rapier scene with hooked beams from TOML (CSV: t, momenta, energy, beam tips, body states, warnings).
    Simulate(SimulateArgs),
    /// Regenerate the comparisons report (README.md, CSV, SVG).
    Report(ReportArgs),
}

/// Declares [`CliError`]: one variant per crate whose error passes through
/// with its own words (`#[error(transparent)]`, `#[from]` so that `?`
/// converts it), then the CLI's own variants.
macro_rules! cli_error {
    (passes { $($variant:ident: $ty:ty),+ $(,)? } own { $($own:tt)* }) => {
        /// Everything the CLI can fail with; printed as one line.
        #[derive(Debug, Error)]
        pub enum CliError {
            $(
                #[doc = concat!("`", stringify!($ty), "`, passed through with its own words.")]
                #[error(transparent)]
                $variant(#[from] $ty),
            )+
            $($own)*
        }
    };
}

cli_error! {
    passes {
        Exact: ExactError, Param: flexhub_check::ParamError, Beam: flexhub_beam::BeamError,
        Hook: flexhub_rapier::FlexBodyError, Rapier: flexhub_rapier_chain::RapierChainError,
        Mujoco: flexhub_mujoco::MujocoError, Advice: flexhub_advisor::AdviceError,
        Simulate: flexhub_scene::SimError, Reference: flexhub_reference::ReferenceError,
        Report: flexhub_comparisons::ReportError,
    }
    own {
        /// A malformed argument the parser could not reject by itself.
        #[error("invalid argument `{name}`: {reason}")]
        Argument { name: &'static str, reason: String },
        /// Writing the output failed.
        #[error("cannot write output: {0}")]
        Io(#[from] std::io::Error),
        /// CSV writer failure.
        #[error("cannot write CSV: {0}")]
        Csv(#[from] csv::Error),
    }
}

/// The seed model's nondimensional parameters, shared by several subcommands.
#[derive(Debug, Args)]
pub struct ModelArgs {
    /// Bending plane: `in` (chordwise, in the plane of rotation) or `out` (flapwise).
    #[arg(long, value_enum)]
    pub plane: PlaneArg,
    /// Hub radius over beam length, alpha = R/l, in [0, 10].
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub alpha: f64,
    /// Tip mass over beam mass, mu = M/(rhoA l), in [0, 100].
    #[arg(long, default_value_t = 0.0, allow_negative_numbers = true)]
    pub mu: f64,
}

impl ModelArgs {
    /// Refuses `--alpha` and `--mu` beside a `--section` scene, which gives
    /// the hub radius and tip mass itself.
    ///
    /// # Errors
    /// [`CliError::Argument`] naming the first one given.
    pub fn none_beside_a_section(&self) -> Result<(), CliError> {
        for (name, value) in [("alpha", self.alpha), ("mu", self.mu)] {
            if value != 0.0 {
                return Err(CliError::Argument {
                    name,
                    reason: "the --section scene gives the hub radius and tip mass".into(),
                });
            }
        }
        Ok(())
    }
}

/// The beam of a scene file ([`flexhub_beam::scene::section_of`]), after
/// a warning on stderr for each thing its reader does not apply
/// ([`flexhub_exact::section::scene_notes`]: the `Adj*` factors other than
/// 1 of an ElastoDyn blade file).
///
/// # Errors
/// As [`flexhub_beam::scene::section_of`].
pub fn section_scene(path: &std::path::Path) -> Result<flexhub_exact::SectionBeam, CliError> {
    let beam = flexhub_beam::scene::section_of(path)?;
    warn_scene_notes(path);
    Ok(beam)
}

/// [`flexhub_exact::section::scene_notes`] of `path`, each as a warning on stderr.
pub fn warn_scene_notes(path: &std::path::Path) {
    for note in flexhub_exact::section::scene_notes(path) {
        eprintln!("flexhub: warning: {note}");
    }
}

/// Formats a value with 15 significant digits: in plain decimal notation
/// from 1e-6 to below 1e15, else in exponent notation (a blow-up or a
/// round-off residual is not printed as an 80-digit integer or a row of
/// zeros); a zero of either sign is `0`.
pub fn sig15(x: f64) -> String {
    if x == 0.0 {
        return "0".into();
    }
    if !x.is_finite() {
        return format!("{x}");
    }
    let mag = x.abs().log10().floor() as i32;
    if !(-6..15).contains(&mag) {
        return format!("{x:.14e}");
    }
    let decimals = (14 - mag).clamp(0, 40) as usize;
    format!("{x:.decimals$}")
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn fifteen_significant_digits() {
        assert_eq!(sig15(11.20232776222133), "11.2023277622213");
        assert_eq!(sig15(0.001234), "0.00123400000000000");
        assert_eq!((sig15(-0.0), sig15(0.0)), ("0".to_string(), "0".to_string()));
        assert_eq!(sig15(6.85e-16), "6.85000000000000e-16");
        assert_eq!(sig15(-1.5e80), "-1.50000000000000e80");
        assert_eq!(sig15(123456789012345.6), "123456789012346");
    }
}
