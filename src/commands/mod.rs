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
