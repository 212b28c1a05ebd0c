//! Bad input never panics and always comes back as a typed error:
//! ChainModel constructors and field edits, chain_frequencies and
//! spinup with NaN, infinities, negatives, zero or too many links and
//! absurd time steps. Only inputs that must be rejected before MuJoCo runs
//! are generated, except the absurd-but-finite time steps, which are run
//! for a few steps (32 cases each, so the suite stays fast).

use flexhub_chain::Section;
use flexhub_exact::Plane;
use flexhub_mujoco::{
    chain_frequencies, spinup, ChainModel, ChainSpec, Method, MujocoError, SpinProfile, MAX_LINKS,
};
use flexhub_test_support::{bad_non_negative, bad_positive};
use proptest::prelude::*;

fn typed(e: &MujocoError) -> bool {
    matches!(e, MujocoError::InvalidParameter(_) | MujocoError::TooManyLinks { .. })
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 64, ..ProptestConfig::default() })]

    #[test]
    fn bad_physical_parameters(field in 0usize..5, bad in bad_positive(), badz in bad_non_negative()) {
        let mut p = [1.0, 1.0, 1.0, 0.0, 0.0];
        p[field] = if field < 3 { bad } else { badz };
        let r = ChainSpec::physical(Plane::InPlane, 10, p[0], p[1], p[2], p[3], p[4]).map_err(MujocoError::from).and_then(ChainModel::new);
        prop_assert!(matches!(&r, Err(e) if typed(e)), "{:?}", r);
    }

    #[test]
    fn link_counts(links in prop_oneof![Just(0usize), (MAX_LINKS + 1)..10_000usize]) {
        let r = ChainSpec::nondimensional(Plane::OutOfPlane, links, 0.0, 0.0).map_err(MujocoError::from).and_then(ChainModel::new);
        prop_assert!(matches!(&r, Err(e) if typed(e)), "{:?}", r);
    }

    #[test]
    fn edited_fields_are_caught_downstream(which in 0usize..6, bad in bad_positive()) {
        let mut spec = ChainModel::new(ChainSpec::nondimensional(Plane::InPlane, 5, 0.0, 0.0).unwrap()).unwrap();
        match which {
            0 => spec.chain.links = 0,
            1 => spec.chain.links = MAX_LINKS + 1,
            2 => spec.chain.section = Section::Cylinder { radius: bad },
            3 => spec.options.armature_ratio = bad,
            4 => spec.options.timestep = bad,
            _ => spec.options.gravity[2] = f64::NAN,
        }
        let f = chain_frequencies(&spec, 1.0, 1, Method::Linearise);
        prop_assert!(matches!(&f, Err(e) if typed(e)), "{:?}", f);
        let r = spinup(&spec, &SpinProfile::KANE, 0.1);
        prop_assert!(matches!(&r, Err(e) if typed(e)), "{:?}", r.map(|r| r.len()));
    }

    #[test]
    fn bad_timesteps(dt in bad_positive()) {
        let spec = ChainModel::new(ChainSpec::kane(5).unwrap()).unwrap();
        prop_assert!(spec.with_timestep(dt).is_err());
    }

    #[test]
    fn bad_run_arguments(eta in bad_non_negative(), t in bad_non_negative(), every in bad_positive(), modes in prop_oneof![Just(0usize), 6usize..100]) {
        let spec = ChainModel::new(ChainSpec::nondimensional(Plane::InPlane, 5, 0.0, 0.0).unwrap()).unwrap();
        for m in [Method::Linearise, Method::FIT, Method::Fit { duration: every }] {
            let f = chain_frequencies(&spec, eta, 1, m);
            prop_assert!(matches!(&f, Err(e) if typed(e)), "{:?}", f);
            let f = chain_frequencies(&spec, 1.0, modes, m);
            prop_assert!(matches!(&f, Err(e) if typed(e)), "{:?}", f);
        }
        let f = chain_frequencies(&spec, 1.0, 1, Method::Fit { duration: every });
        prop_assert!(matches!(&f, Err(e) if typed(e)), "{:?}", f);
        let r = spinup(&spec, &SpinProfile::KANE, t);
        prop_assert!(matches!(&r, Err(e) if typed(e)), "t_end");
        let r = spinup(&spec, &SpinProfile::Constant { omega: f64::NAN }, 1.0);
        prop_assert!(matches!(&r, Err(e) if typed(e)), "omega");
        let r = spinup(&spec, &SpinProfile::KaneSpinUp { omega_s: 6.0, t_s: every }, 1.0);
        prop_assert!(matches!(&r, Err(e) if typed(e)), "t_s");
    }
}

proptest! {
    #![proptest_config(ProptestConfig { cases: 32, ..ProptestConfig::default() })]

    /// Absurd but valid-looking steps: tiny ones (< 1e-8 s) ask for more
    /// steps than SPINUP_MAX_STEPS / MAX_FIT_STEPS and are refused at once; large
    /// ones (1e-4 s .. 1e6 s, at most 1e4 steps) run and either finish or
    /// come back as Unstable / UnstableStepMap, never a panic. (The range in
    /// between is valid and merely slow, so it is not sampled.)
    #[test]
    fn absurd_timesteps(exp in prop_oneof![-300.0..-8.5f64, -4.0..6.0f64]) {
        let dt = 10f64.powf(exp);
        let spec = ChainModel::new(ChainSpec::kane(5).unwrap()).unwrap().with_timestep(dt).unwrap();
        let r = spinup(&spec, &SpinProfile::KANE, 1.0);
        match &r {
            Ok(_) => prop_assert!(dt >= 1e-4, "dt {}", dt),
            Err(MujocoError::InvalidParameter(_)) => prop_assert!(dt < 1e-8, "dt {}", dt),
            Err(MujocoError::Unstable { .. }) => {}
            Err(e) => prop_assert!(false, "dt {}: {}", dt, e),
        }
        let f = chain_frequencies(&spec, 3.0, 1, Method::Linearise);
        prop_assert!(matches!(&f, Ok(_) | Err(MujocoError::Unstable { .. }) | Err(MujocoError::UnstableStepMap { .. }) | Err(MujocoError::MissingModes { .. }) | Err(MujocoError::EigenSolver { .. })), "dt {}: {:?}", dt, f);
        let f = chain_frequencies(&spec, 3.0, 1, Method::Fit { duration: 2.0 });
        prop_assert!(matches!(&f, Ok(_) | Err(MujocoError::Unstable { .. }) | Err(MujocoError::InvalidParameter(_)) | Err(MujocoError::MissingModes { .. })), "dt {}: {:?}", dt, f);
    }
}
