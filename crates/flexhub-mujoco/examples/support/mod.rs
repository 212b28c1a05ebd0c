//! What the table examples share: the chain sizes from the command line,
//! the integrators in table order, the chain they tabulate.

use flexhub_exact::Plane;
use flexhub_mujoco::engine::Integrator;
use flexhub_mujoco::{ChainModel, ChainSpec, MujocoError};

/// The three MuJoCo integrators, in the tables' order.
pub const INTEGRATORS: [Integrator; 3] = [Integrator::Euler, Integrator::Rk4, Integrator::Implicit];

/// The link counts given on the command line, or 10, 20, 50, 95.
pub fn link_counts() -> Result<Vec<usize>, std::num::ParseIntError> {
    let ns: Vec<usize> = std::env::args().skip(1).map(|s| s.parse()).collect::<Result<_, _>>()?;
    Ok(if ns.is_empty() { vec![10, 20, 50, 95] } else { ns })
}

/// Prints a Markdown table's header row and rule.
pub fn print_header(columns: &[&str]) {
    println!("| {} |", columns.join(" | "));
    println!("|{}", "---|".repeat(columns.len()));
}

/// The tabulated chain: `n` links, in-plane, nondimensional, no hub, no tip mass.
pub fn chain(n: usize) -> Result<ChainModel, flexhub_mujoco::MujocoError> {
    ChainSpec::nondimensional(Plane::InPlane, n, 0.0, 0.0)
        .map_err(MujocoError::from)
        .and_then(ChainModel::new)
}
