//! Building a modal beam, 4 and 8 modes per plane:
//! - `section_build_nrel5mw`: from a section table (`SectionBuilder::build`:
//!   the table's piecewise Ritz model (288 functions on the blade's 48
//!   pieces) with its tension weights, its eigen-solves for the table's own
//!   modes of each plane, the projected matrices, the planes' whitening),
//!   the NREL 5 MW blade's 49 stations;
//! - `basis_build_kane_mu0.5`: a uniform beam (`FlexBeamBuilder::build`:
//!   the basis' shapes, their integrals, the matrices) in each basis, static
//!   (exact non-rotating modes), rotating (exact modes at eta_d = 10) and
//!   enriched (Legendre-Ritz static modes plus their centrifugal
//!   corrections), the Kane beam with a tip mass (mu = 0.5).
use criterion::{criterion_group, criterion_main, BenchmarkGroup, BenchmarkId, Criterion};
use flexhub_beam::{Basis, FlexBeam, FlexBeamBuilder, Model, SectionBuilder};
use flexhub_exact::SectionBeam;

/// Times `build(modes)` for 4 and 8 modes under the id `name/modes`.
fn over_modes(
    group: &mut BenchmarkGroup<'_, criterion::measurement::WallTime>,
    name: &str,
    build: impl Fn(usize) -> FlexBeam,
) {
    for modes in [4, 8] {
        group.bench_with_input(BenchmarkId::new(name, modes), &modes, |b, &modes| {
            b.iter(|| build(std::hint::black_box(modes)));
        });
    }
}

fn bench(c: &mut Criterion) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
    let blade = SectionBeam::from_file(&dir.join("nrel5mw_blade.toml")).expect("reads");
    let mut group = c.benchmark_group("section_build_nrel5mw");
    group.sample_size(20);
    over_modes(&mut group, "stiffened", |modes| {
        SectionBuilder::new(&blade).modes(modes).model(Model::Stiffened).build().expect("builds")
    });
    group.finish();
    let mut group = c.benchmark_group("basis_build_kane_mu0.5");
    group.sample_size(20);
    let bases = [
        ("static", Basis::Static),
        ("rotating", Basis::Rotating { design_eta: 10.0 }),
        ("enriched", Basis::Enriched),
    ];
    for (name, basis) in bases {
        over_modes(&mut group, name, |modes| {
            FlexBeamBuilder::new(10.0, 1.2, 14000.0)
                .tip_mass(6.0)
                .modes(modes)
                .basis(basis)
                .model(Model::Stiffened)
                .build()
                .expect("builds")
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
