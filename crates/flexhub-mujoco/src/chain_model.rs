//! A chain as MuJoCo runs it: the engine-independent description
//! ([`flexhub_chain::ChainSpec`]) and the options its MJCF carries
//! ([`MjcfOptions`]: time step, integrator, hub armature, gravity).
//!
//! # Nesting limit
//! MuJoCo 2.2.2's MJCF reader rejects bodies nested deeper than a fixed
//! depth: tinyxml2's element depth limit of 100 leaves 96 nested bodies
//! under `<mujoco><worldbody>` (the deepest body still holds `<joint>` and
//! `<inertial>`). The chain nests the hub and `N` links, so `N` is limited
//! to [`MAX_LINKS`] = 95 (measured: `tests/nesting.rs`); above it
//! [`ChainModel`] returns [`MujocoError::TooManyLinks`] instead of an XML
//! that would not load.

use std::ops::Deref;

use flexhub_chain::mjcf::{default_timestep, nested_bodies};
use flexhub_chain::{ChainSpec, Discretisation, Integrator, MjcfOptions};

use crate::MujocoError;

/// Largest `N` this crate runs on MuJoCo 2.2.2 (hub + `N` links must fit
/// the 96 nested bodies MuJoCo's XML parser accepts).
pub const MAX_LINKS: usize = 95;

/// A chain and its MuJoCo options; reads as its [`ChainSpec`] (`Deref`).
#[derive(Debug, Clone, PartialEq)]
#[non_exhaustive]
pub struct ChainModel {
    /// The chain.
    pub chain: ChainSpec,
    /// What the MJCF carries besides the chain.
    pub options: MjcfOptions,
}

impl Deref for ChainModel {
    type Target = ChainSpec;
    fn deref(&self) -> &ChainSpec {
        &self.chain
    }
}

impl ChainModel {
    /// `chain` with the default options ([`MjcfOptions::for_chain`]: a
    /// quarter of the Euler stability limit, Euler, hub armature `1e8 J`,
    /// no gravity).
    ///
    /// # Errors
    /// See [`ChainModel::validate`].
    pub fn new(chain: ChainSpec) -> Result<Self, MujocoError> {
        check_nesting(&chain)?;
        chain.validate()?;
        let options = MjcfOptions::for_chain(&chain);
        let model = Self { chain, options };
        model.validate()?;
        Ok(model)
    }

    /// Builder-style time step override.
    ///
    /// # Errors
    /// If `dt` is not finite and positive.
    pub fn with_timestep(mut self, dt: f64) -> Result<Self, MujocoError> {
        self.options.timestep = dt;
        self.validate()?;
        Ok(self)
    }

    /// Builder-style integrator override.
    #[must_use]
    pub fn with_integrator(mut self, integrator: Integrator) -> Self {
        self.options.integrator = integrator;
        self
    }

    /// Builder-style discretisation override (the time step is kept).
    #[must_use]
    pub fn with_discretisation(mut self, discretisation: Discretisation) -> Self {
        self.chain.discretisation = discretisation;
        self
    }

    /// `DT_SAFETY` (1/4) of semi-implicit Euler's limit `2 / omega_max` \[s\].
    #[must_use]
    pub fn default_timestep(&self) -> f64 {
        default_timestep(&self.chain)
    }

    /// Checks every field.
    ///
    /// # Errors
    /// [`MujocoError::InvalidParameter`] as [`ChainSpec::validate`] and
    /// [`MjcfOptions::validate`]; [`MujocoError::TooManyLinks`] above
    /// [`MAX_LINKS`].
    pub fn validate(&self) -> Result<(), MujocoError> {
        check_nesting(&self.chain)?;
        self.chain.validate()?;
        self.options.validate(&self.chain)?;
        Ok(())
    }

    /// The MJCF document ([`ChainSpec::to_mjcf`]).
    ///
    /// # Errors
    /// As [`ChainModel::validate`].
    pub fn to_mjcf(&self) -> Result<String, MujocoError> {
        check_nesting(&self.chain)?;
        Ok(self.chain.to_mjcf(&self.options)?)
    }
}

fn check_nesting(chain: &ChainSpec) -> Result<(), MujocoError> {
    if nested_bodies(chain) > MAX_LINKS + 1 {
        return Err(MujocoError::TooManyLinks { links: chain.links, max: MAX_LINKS });
    }
    Ok(())
}

/// The canonical models checked into `models/` ([`flexhub_chain::mjcf::canonical_models`]).
#[must_use]
pub fn canonical_models() -> Vec<(&'static str, ChainModel)> {
    flexhub_chain::mjcf::canonical_models()
        .into_iter()
        .map(|(name, chain)| {
            let options = MjcfOptions::for_chain(&chain);
            (name, ChainModel { chain, options })
        })
        .collect()
}

#[cfg(test)]
mod tests {
    use super::*;
    use flexhub_chain::Plane;

    #[test]
    fn rejects_bad_input() {
        assert!(matches!(
            ChainSpec::kane(MAX_LINKS + 1).map_err(MujocoError::from).and_then(ChainModel::new),
            Err(MujocoError::TooManyLinks { .. })
        ));
        assert!(ChainSpec::nondimensional(Plane::InPlane, 0, 0.0, 0.0)
            .map_err(MujocoError::from)
            .and_then(ChainModel::new)
            .is_err());
        let ok = ChainModel::new(ChainSpec::kane(10).unwrap()).unwrap();
        assert!(ok.clone().with_timestep(0.0).is_err());
        assert!(ok.clone().with_timestep(f64::NAN).is_err());
    }
}
