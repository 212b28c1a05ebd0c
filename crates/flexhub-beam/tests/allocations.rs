//! Invariant: stepping a beam allocates no memory, so a run of any length
//! keeps a constant footprint. Measured with a counting global allocator
//! (per thread, so the harness' own threads do not interfere): after one
//! warm-up step, 10^4 steps of `step` and `step_with`, with both
//! integrators and the Linear and Stiffened models (the SecondOrder model
//! with its implicit midpoint rule, inextensible and with finite `EA`), at spin and with gravity, perform zero
//! heap allocations (exact count, no tolerance).

use flexhub_beam::{BaseMotion, FlexBeamBuilder, Integrator, Model};
use flexhub_test_support::{allocations, CountingAllocator};
use nalgebra::Vector3;

#[global_allocator]
static GLOBAL: CountingAllocator = CountingAllocator;

#[test]
fn stepping_allocates_nothing() {
    let motion = BaseMotion::spin_z(2.0, 0.1).with_gravity(Vector3::new(-9.81, 0.5, -1.0));
    let cases = [Model::Stiffened, Model::Linear]
        .into_iter()
        .flat_map(|m| [(m, Integrator::ImplicitMidpoint, None), (m, Integrator::game(), None)])
        .chain([
            (Model::SecondOrder, Integrator::ImplicitMidpoint, None),
            (Model::SecondOrder, Integrator::ImplicitMidpoint, Some(1e4)),
        ]);
    for (model, integrator, ea_ratio) in cases {
        {
            let mut builder =
                FlexBeamBuilder::new(10.0, 1.2, 14000.0).modes(6).model(model).integrator(integrator);
            if let Some(k) = ea_ratio {
                builder = builder.ea_ratio(k);
            }
            let mut beam = builder.build().unwrap();
            beam.step(1e-3, &motion).unwrap();
            beam.step_with(1e-3, |t| BaseMotion::spin_z(2.0 + 0.1 * t, 0.1)).unwrap();
            let before = allocations();
            for _ in 0..5_000 {
                beam.step(1e-3, &motion).unwrap();
                beam.step_with(1e-3, |t| BaseMotion::spin_z(2.0 + 0.1 * t, 0.1)).unwrap();
                std::hint::black_box(beam.tip_deflection());
                std::hint::black_box(beam.reaction());
            }
            let used = allocations() - before;
            println!("{model:?} {integrator:?} {ea_ratio:?}: {used} allocations in 10^4 steps");
            assert_eq!(used, 0, "{model:?} {integrator:?} {ea_ratio:?}");
        }
    }
}
