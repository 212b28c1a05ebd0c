//! What a chain is identified against, built once for every engine: the
//! beam's mode shapes (the exact ones of a uniform beam, a section
//! table's own from its Ritz model), its mass metric ([`BeamMass`]) and
//! its exact `omega_1`. Both engines' chains (rapier's step map over `K`
//! steps, MuJoCo's one-step transition matrix) go through
//! [`BeamReference::identify`]: one rule, one place.

use flexhub_beam::SectionModeShapes;
use flexhub_exact::{mode_shape, nonuniform, ModeShape, Problem, SectionBeam, SectionProblem};

use super::{identify_against, in_frequency_order, BeamMass, ChainGeometry, ChainMode, StepMap, MAC_MIN};
use crate::{ChainError, ChainSpec};

/// The beam a chain discretises, as its modes are identified against it:
/// mode shapes `1..=modes + 1` (the upper neighbour for the separation
/// test), the mass metric and the exact `omega_1` (nondimensional).
#[derive(Debug, Clone)]
pub struct BeamReference {
    omega_1: f64,
    shapes: Shapes,
    mass: BeamMass,
}

#[derive(Debug, Clone)]
enum Shapes {
    Exact(Vec<ModeShape>),
    Table(SectionModeShapes),
}

impl BeamReference {
    /// The uniform beam `problem`, for `modes` modes (its exact shapes).
    ///
    /// # Errors
    /// [`ChainError::Exact`] if the exact solver refuses the problem.
    pub fn of_problem(problem: &Problem, modes: usize) -> Result<Self, ChainError> {
        let shapes = (1..=(modes + 1).min(flexhub_exact::MAX_MODES))
            .map(|k| mode_shape(problem, k))
            .collect::<Result<Vec<_>, _>>()?;
        Ok(Self {
            omega_1: flexhub_exact::frequencies(problem, 1)?.omega[0],
            shapes: Shapes::Exact(shapes),
            mass: BeamMass::of_problem(problem)?,
        })
    }

    /// The beam of `spec` spinning at the nondimensional rate `eta`, for
    /// `modes` modes: with a section table, its nondimensional
    /// [`SectionProblem`] (root scales) and the table's own mode shapes at
    /// that spin ([`flexhub_beam::SectionModeShapes`]: flexhub-exact gives
    /// a table's frequencies, not its shapes); otherwise
    /// [`BeamReference::of_problem`].
    ///
    /// # Errors
    /// [`ChainError::Exact`] if the exact solver refuses the beam (`eta`,
    /// `alpha`, `mu` outside its validated ranges); [`ChainError::Beam`] if
    /// the table's mode shapes fail.
    pub fn of_spec(spec: &ChainSpec, eta: f64, modes: usize) -> Result<Self, ChainError> {
        let (alpha, mu) = (spec.hub_radius / spec.length, spec.tip_mass / (spec.rho_a * spec.length));
        let Some(table) = &spec.table else {
            return Self::of_problem(&Problem::new(spec.plane, eta, alpha, mu)?, modes);
        };
        let problem = SectionProblem::new(spec.plane, eta, alpha, mu, table)?;
        let m0 = table.mass()[0];
        let beam = SectionBeam::new((**table).clone(), 1.0, alpha, mu * m0)?;
        let spin = eta * beam.frequency_scale(spec.plane);
        let count = (modes + 1).min(flexhub_beam::MAX_BASIS);
        Ok(Self {
            omega_1: nonuniform::frequencies(&problem, 1)?.omega[0],
            shapes: Shapes::Table(SectionModeShapes::new(&beam, spec.plane, spin, count)?),
            mass: BeamMass::of_table(&problem)?,
        })
    }

    /// The beam's exact `omega_1` (nondimensional).
    #[must_use]
    pub fn omega_1(&self) -> f64 {
        self.omega_1
    }

    /// Modes `1..=modes` of the chain whose step map is `map` (in the
    /// beam's nondimensional time), each identified by its shape
    /// ([`identify_against`], module docs of [`crate::modes`]). Where two
    /// of the beam's shapes are too alike on the chain's links for the
    /// rule's separation test (the best eigenvector passed [`MAC_MIN`],
    /// the neighbours' MAC did not stay below the separation bound: links
    /// too coarse to tell the modes apart), the frequency order, unchecked
    /// ([`in_frequency_order`], [`ChainMode::mac`] 0).
    ///
    /// # Errors
    /// As [`identify_against`] (an eigenvector that matches no mode stays
    /// [`ChainError::ModeNotIdentified`]).
    pub fn identify(
        &self,
        map: &StepMap,
        geometry: &ChainGeometry,
        modes: usize,
    ) -> Result<Vec<ChainMode>, ChainError> {
        let phis = self.phis();
        let reference: Vec<&dyn Fn(f64) -> f64> = phis.iter().map(|phi| phi.as_ref()).collect();
        match identify_against(map, geometry, &reference, &self.mass, self.omega_1, modes) {
            Err(ChainError::ModeNotIdentified { best_mac, .. }) if best_mac >= MAC_MIN => {
                in_frequency_order(map, self.omega_1, modes)
            }
            other => other,
        }
    }

    /// The rule's separation measure for mode `mode` (1-based) on the links
    /// of `geometry` ([`super::separation`]): below
    /// [`super::MAC_MIN_SEPARATION`], the rule can certify that mode.
    ///
    /// # Errors
    /// As [`super::separation`] (`mode` beyond the shapes held).
    pub fn separation(&self, geometry: &ChainGeometry, mode: usize) -> Result<f64, ChainError> {
        let phis = self.phis();
        let reference: Vec<&dyn Fn(f64) -> f64> = phis.iter().map(|phi| phi.as_ref()).collect();
        super::separation(geometry, &reference, &self.mass, mode.wrapping_sub(1))
    }

    /// The shapes held, as functions of `xi`.
    fn phis(&self) -> Vec<Box<dyn Fn(f64) -> f64 + '_>> {
        match &self.shapes {
            Shapes::Exact(shapes) => {
                shapes.iter().map(|s| Box::new(move |xi: f64| s.phi(xi)) as Box<dyn Fn(f64) -> f64>).collect()
            }
            Shapes::Table(shapes) => (0..shapes.len())
                .map(|k| Box::new(move |xi: f64| shapes.phi(k, xi)) as Box<dyn Fn(f64) -> f64>)
                .collect(),
        }
    }
}
