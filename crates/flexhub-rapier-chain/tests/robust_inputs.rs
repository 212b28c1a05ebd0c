//! Invariant: no public entry point of flexhub-rapier-chain panics or
//! yields NaN on adversarial numbers (NaN, +-inf, +-0, subnormals,
//! +-1e300): chain descriptions (built directly, and through the MJCF they
//! write, read back), MJCF text whose numbers are replaced by adversarial
//! literals, chain steps under any spin, and spin-ups of absurd length.
//! Each call returns a typed error or finite results. Seeded proptest,
//! bounded case counts.

use flexhub_chain::{ChainError, ChainSpec, MjcfModel, MjcfOptions, ParamError, Plane, Section};
use flexhub_rapier_chain::{RapierChain, RapierChainError, SpinProfile};
use flexhub_test_support::{config, mixed, within};
use proptest::prelude::*;

fn finite_tip(chain: &RapierChain) -> bool {
    chain.tip_in_hub_frame().iter().all(|x| x.is_finite())
}

fn line(spec: ChainSpec) -> ChainSpec {
    spec.with_section(Section::Line)
}

proptest! {
    #![proptest_config(config(64, 101))]

    #[test]
    fn specs_are_typed_errors_or_buildable_chains(
        links in 0usize..6, eta in mixed(0.0..50.0), alpha in mixed(0.0..5.0), mu in mixed(0.0..5.0),
        inplane in any::<bool>(),
    ) {
        let plane = if inplane { Plane::InPlane } else { Plane::OutOfPlane };
        match ChainSpec::nondimensional(plane, links, alpha, mu) {
            Err(e) => prop_assert!(matches!(e, flexhub_chain::ChainError::InvalidParameter(_)), "{:?}", e),
            Ok(spec) => {
                prop_assert!(spec.validate().is_ok());
                match RapierChain::from_spec(&line(spec)) {
                    Ok(mut c) => {
                        prop_assert!(finite_tip(&c));
                        match c.step(1e-3, &SpinProfile::Constant { omega: eta }) {
                            Ok(()) => prop_assert!(finite_tip(&c)),
                            Err(e) => prop_assert!(matches!(e, RapierChainError::Diverged { .. }), "{:?}", e),
                        }
                    }
                    Err(e) => prop_assert!(matches!(e, RapierChainError::InvalidParameter(_)), "{:?}", e),
                }
            }
        }
    }

    #[test]
    fn physical_chains_write_mjcf_that_reads_back_or_is_refused(
        links in 0usize..5, length in mixed(0.1..20.0), rho_a in mixed(0.1..5.0), ei in mixed(1.0..1e5),
        hub in mixed(0.0..2.0), tip in mixed(0.0..2.0),
    ) {
        match ChainSpec::physical(Plane::InPlane, links, length, rho_a, ei, hub, tip) {
            Err(e) => prop_assert!(matches!(e, flexhub_chain::ChainError::InvalidParameter(_)), "{:?}", e),
            Ok(chain) => {
                let chain = line(chain);
                let text = match chain.to_mjcf(&MjcfOptions::for_chain(&chain)) {
                    Ok(t) => t,
                    Err(e) => {
                        prop_assert!(matches!(e, flexhub_chain::ChainError::InvalidParameter(_)), "{:?}", e);
                        return Ok(());
                    }
                };
                prop_assert!(!text.contains("NaN") && !text.contains("inf"), "{}", text);
                for built in [RapierChain::from_mjcf(&text), RapierChain::from_spec(&chain)] {
                    match built {
                        Ok(mut c) => {
                            prop_assert!(finite_tip(&c));
                            match c.step(1e-3, &SpinProfile::Constant { omega: 1.0 }) {
                                Ok(()) => prop_assert!(finite_tip(&c)),
                                Err(e) => prop_assert!(!matches!(e, RapierChainError::Chain(ChainError::Xml(_))), "{:?}", e),
                            }
                        }
                        Err(e) => prop_assert!(!matches!(e, RapierChainError::Chain(ChainError::Xml(_))), "{:?}", e),
                    }
                }
            }
        }
    }

    #[test]
    fn chain_steps_under_any_spin_are_typed_or_finite(
        dt in mixed(1e-4..0.05), omega in mixed(-5.0..5.0), omega_s in mixed(0.0..8.0), t_s in mixed(0.5..20.0),
        kane in any::<bool>(),
    ) {
        let spec = line(ChainSpec::nondimensional(Plane::InPlane, 3, 0.0, 0.0).unwrap());
        let mut chain = RapierChain::from_spec(&spec).unwrap();
        let result = if kane {
            chain.step(dt, &SpinProfile::KaneSpinUp { omega_s, t_s })
        } else {
            chain.step(dt, &SpinProfile::Constant { omega })
        };
        match result {
            Ok(()) => prop_assert!(finite_tip(&chain)),
            Err(e) => prop_assert!(
                matches!(e, RapierChainError::InvalidParameter(_) | RapierChainError::Diverged { .. }),
                "{:?}", e
            ),
        }
    }
}

/// Replaces the `k`-th number of `text` by `literal`.
fn replace_number(text: &str, k: usize, literal: &str) -> String {
    let bytes = text.as_bytes();
    let (mut i, mut seen) = (0, 0);
    while i < bytes.len() {
        let starts = bytes[i].is_ascii_digit()
            && (i == 0 || !(bytes[i - 1].is_ascii_alphanumeric() || bytes[i - 1] == b'_'));
        if starts {
            let mut j = i;
            while j < bytes.len() && (bytes[j].is_ascii_digit() || b".eE-+".contains(&bytes[j])) {
                j += 1;
            }
            if seen == k {
                return format!("{}{}{}", &text[..i], literal, &text[j..]);
            }
            seen += 1;
            i = j;
        } else {
            i += 1;
        }
    }
    text.to_string()
}

proptest! {
    #![proptest_config(config(160, 102))]

    #[test]
    fn mjcf_with_adversarial_numbers_never_panics(
        edits in proptest::collection::vec((0usize..200, prop_oneof![
            Just("nan"), Just("inf"), Just("-inf"), Just("-1"), Just("0"), Just("1e400"), Just("1e-400"),
            Just("1e39"), Just("-0"), Just("x"), Just(""),
        ]), 1..4),
    ) {
        let spec = line(ChainSpec::nondimensional(Plane::InPlane, 3, 0.5, 0.5).unwrap());
        let mut text = spec.to_mjcf(&MjcfOptions::for_chain(&spec)).unwrap();
        for (k, lit) in &edits {
            text = replace_number(&text, *k, lit);
        }
        if let Ok(model) = MjcfModel::parse(&text) {
            if let Ok(mut chain) = RapierChain::from_model(&model) {
                prop_assert!(finite_tip(&chain), "non-finite tip from\n{}", text);
                if chain.step(1e-3, &SpinProfile::Constant { omega: 1.0 }).is_ok() {
                    prop_assert!(finite_tip(&chain), "non-finite tip after a step from\n{}", text);
                }
            }
        }
    }
}

#[test]
fn absurdly_long_chain_spinups_are_refused_not_run() {
    let chain = line(ChainSpec::kane(4).unwrap());
    for (dt, t_end, name) in [(1e-300, 0.02, "dt"), (1e-3, 1e300, "t_end"), (1e-3, 1e12, "t_end")] {
        let chain = chain.clone();
        let r = within(30, move || {
            flexhub_rapier_chain::spinup(&chain, &SpinProfile::KANE, dt, t_end).map(|s| s.len())
        });
        match r {
            Some(Err(RapierChainError::InvalidParameter(ParamError { name: got, .. }))) => {
                assert_eq!(got, name)
            }
            other => panic!("dt {dt} t_end {t_end}: {other:?}"),
        }
    }
}
