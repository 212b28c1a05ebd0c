//! The spin-up (Kane, Ryan & Banerjee 1987, or any [`SpinProfile`]) on a
//! rapier chain, on the shared spin-up clock ([`SpinUpClock`]).

use flexhub_beam::{SpinProfile, SpinUpClock, SpinUpRow};
use flexhub_chain::ChainSpec;

use crate::chain::RapierChain;
use crate::RapierChainError;

/// Runs `spin` on `chain` from rest to `t_end` seconds, one [`SpinUpRow`]
/// per [`flexhub_beam::SPINUP_OUTPUT_INTERVAL`] (the first at `t = 0`),
/// `dt` rounded down by the sub-step rule ([`SpinUpClock`], as every
/// backend's spin-up). The hub follows the profile's angle. Rows: tip
/// lateral deflection in the plane of rotation (hub-frame `y`) and axial
/// displacement, hub-frame `x` minus `R + L` (the foreshortening of the
/// bent chain; rigid links do not stretch).
///
/// # Errors
/// Invalid inputs ([`RapierChainError::InvalidParameter`], including a run of
/// more than [`flexhub_beam::SPINUP_MAX_STEPS`] steps), or divergence.
pub fn spinup(
    chain: &ChainSpec,
    spin: &SpinProfile,
    dt: f64,
    t_end: f64,
) -> Result<Vec<SpinUpRow>, RapierChainError> {
    spinup_observed(chain, spin, dt, t_end, |_| Ok(()))
}

/// [`spinup`], showing the chain to `observe` at every output row (the
/// first at `t = 0`): its hinge angles ([`RapierChain::hinge_angles`])
/// and radii ([`RapierChain::radii`]) give the deformed centreline.
///
/// # Errors
/// As [`spinup`], and the first error `observe` returns.
pub fn spinup_observed(
    chain: &ChainSpec,
    spin: &SpinProfile,
    dt: f64,
    t_end: f64,
    mut observe: impl FnMut(&RapierChain) -> Result<(), RapierChainError>,
) -> Result<Vec<SpinUpRow>, RapierChainError> {
    chain.validate()?;
    spin.validate()?;
    let clock = SpinUpClock::new(dt, t_end)?;
    let mut c = RapierChain::from_spec(chain)?;
    let x0 = chain.hub_radius + chain.length;
    clock.run(
        &mut c,
        |c, _| c.step(clock.h, spin),
        |c| {
            observe(c)?;
            let p = c.tip_in_hub_frame();
            Ok((p[1], p[0] - x0, p[2]))
        },
    )
}
