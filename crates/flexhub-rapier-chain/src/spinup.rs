//! The Kane, Ryan & Banerjee (1987) spin-up manoeuvre on a rapier chain.

use flexhub_chain::{ChainSpec, ParamError};
use flexhub_check::{non_negative, positive};

use crate::chain::{KaneSpinUp, RapierChain};
use crate::RapierChainError;

impl KaneSpinUp {
    /// Kane's manoeuvre: `Omega_s` \[rad/s\] reached in `T_s = 15 s`.
    #[must_use]
    pub fn kane(omega_s: f64) -> Self {
        Self { omega_s, t_s: 15.0 }
    }
}

/// Tip deflection time series of a spin-up, hub frame.
#[derive(Debug, Clone, PartialEq, Default)]
pub struct SpinUpSeries {
    /// Sample times \[s\].
    pub t: Vec<f64>,
    /// Tip lateral deflection in the plane of rotation (hub-frame `y`) \[m\].
    pub tip_inplane: Vec<f64>,
    /// Tip axial (radial) displacement, hub-frame `x` minus `R + L` \[m\]
    /// (the foreshortening of the bent chain; rigid links do not stretch).
    pub tip_axial: Vec<f64>,
}

/// Most steps one [`spinup`] run may take; longer requests (a `dt` of
/// 1e-300, a `t_end` of 1e300) are refused instead of running for ever.
pub const MAX_SPINUP_STEPS: u64 = flexhub_beam::SPINUP_MAX_STEPS;

/// Runs `spin` on `chain` from rest for `t_end` seconds with step `dt`,
/// sampling every `sample_every` steps (and at `t = 0`).
///
/// # Errors
/// Invalid inputs ([`RapierChainError::InvalidParameter`], including a run of
/// more than [`MAX_SPINUP_STEPS`] steps), or divergence.
pub fn spinup(
    chain: &ChainSpec,
    spin: &KaneSpinUp,
    dt: f64,
    t_end: f64,
    sample_every: usize,
) -> Result<SpinUpSeries, RapierChainError> {
    chain.validate()?;
    positive("dt", dt)?;
    positive("t_end", t_end)?;
    non_negative("omega_s", spin.omega_s.abs())?;
    positive("t_s", spin.t_s)?;
    if sample_every == 0 {
        return Err(ParamError::rule("sample_every", 0.0, "must be >= 1").into());
    }
    let mut c = RapierChain::from_spec(chain)?;
    let x0 = chain.hub_radius + chain.length;
    let mut out = SpinUpSeries::default();
    let record = |c: &RapierChain, out: &mut SpinUpSeries| {
        let p = c.tip_in_hub_frame();
        out.t.push(c.time());
        out.tip_inplane.push(p[1]);
        out.tip_axial.push(p[0] - x0);
    };
    record(&c, &mut out);
    let steps = (t_end / dt).round();
    if steps > MAX_SPINUP_STEPS as f64 {
        let (name, value) = if dt < 1e-3 { ("dt", dt) } else { ("t_end", t_end) };
        return Err(ParamError::rule(
            name,
            value,
            "the run would take more than MAX_SPINUP_STEPS = 1e8 steps",
        )
        .into());
    }
    let steps = steps as usize;
    for k in 0..steps {
        c.step(dt, spin)?;
        if (k + 1) % sample_every == 0 {
            record(&c, &mut out);
        }
    }
    Ok(out)
}
