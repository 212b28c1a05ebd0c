//! From an [`Advice`] to a beam: the `FlexBeamBuilder`-ready output.

use crate::advice::{Advice, Choice};
use crate::scene::{AdviceScene, Host};
use crate::AdviceError;
use flexhub_beam::{FlexBeam, FlexBeamBuilder, SceneBeam, SectionBuilder};
use flexhub_exact::SectionBeam;

/// The builder for `choice` on `beam` stepped as `host`; `None` for [`Choice::Rigid`].
pub fn builder_for(choice: &Choice, beam: &SceneBeam, host: &Host) -> Option<FlexBeamBuilder> {
    let (model, basis) = (choice.model()?, choice.basis()?);
    Some(
        FlexBeamBuilder::new(beam.length, beam.rho_a, beam.ei)
            .ei_out(beam.ei_out)
            .tip_mass(beam.tip_mass)
            .hub_radius(beam.hub_radius)
            .modes(choice.modes())
            .basis(basis)
            .model(model)
            .integrator(host.integrator),
    )
}

/// The [`SectionBuilder`] for `choice` on the table `section` stepped as
/// `host`; `None` for [`Choice::Rigid`].
#[must_use]
pub fn section_builder_for(choice: &Choice, section: &SectionBeam, host: &Host) -> Option<SectionBuilder> {
    let (model, basis) = (choice.model()?, choice.basis()?);
    Some(
        SectionBuilder::new(section)
            .modes(choice.modes())
            .basis(basis)
            .model(model)
            .integrator(host.integrator),
    )
}

/// The beam of `choice` in `scene` (on its table, if it has one); `None` for rigid.
pub(crate) fn beam_for(choice: &Choice, scene: &AdviceScene) -> Result<Option<FlexBeam>, AdviceError> {
    Ok(match &scene.section {
        Some(s) => section_builder_for(choice, s, &scene.host).map(SectionBuilder::build).transpose()?,
        None => builder_for(choice, &scene.beam, &scene.host).map(FlexBeamBuilder::build).transpose()?,
    })
}

impl Advice {
    /// The `FlexBeamBuilder` of the chosen model (`None` for rigid, and
    /// for a scene with a section table: see [`Advice::section_builder`]):
    /// the rapier hook takes it as it is on a kinematic or fixed host. A
    /// dynamic (two-way coupled) host steps [`flexhub_beam::Model::Linear`] and
    /// [`flexhub_beam::Model::Stiffened`] only, so write its scene with
    /// `[accuracy] models = ["rigid", "linear", "stiffened"]`; every host,
    /// free or jointed, takes either integrator. `tests/advice_on_rapier.rs`
    /// of the workspace runs these cases.
    #[must_use]
    pub fn builder(&self) -> Option<FlexBeamBuilder> {
        if self.section.is_some() {
            return None;
        }
        builder_for(&self.choice, &self.beam, &self.host)
    }

    /// The [`SectionBuilder`] of the chosen model on the scene's section
    /// table (`None` for rigid or a uniform scene).
    #[must_use]
    pub fn section_builder(&self) -> Option<SectionBuilder> {
        section_builder_for(&self.choice, self.section.as_ref()?, &self.host)
    }

    /// Builds the chosen beam (`None` for rigid). All modes are integrated
    /// (the beam crate has no quasi-static condensation yet; see
    /// [`Advice::modes`] for which modes a host may condense).
    ///
    /// # Errors
    /// The beam crate's build errors.
    pub fn build_beam(&self) -> Result<Option<FlexBeam>, AdviceError> {
        if self.section.is_some() {
            return Ok(self.section_builder().map(SectionBuilder::build).transpose()?);
        }
        Ok(self.builder().map(FlexBeamBuilder::build).transpose()?)
    }
}
