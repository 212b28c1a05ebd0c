//! One module per subcommand: its arguments and the function that runs it.

pub mod advise;
pub mod campbell;
pub mod chain;
pub mod exact;
pub mod modal;
pub mod report;
pub mod shape;
pub mod simulate;
pub mod spinup;

use crate::cli::CliError;

/// Refuses option `name` when it was `given` to a model other than `model`.
pub(crate) fn only_with(name: &'static str, given: bool, model: &str) -> Result<(), CliError> {
    if given {
        return Err(CliError::Argument { name, reason: format!("only meaningful with --model {model}") });
    }
    Ok(())
}
