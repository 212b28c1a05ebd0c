//! Building a modal beam from a section table (`SectionBuilder::build`:
//! shapes, the table's matrices with their tension weights, the planes'
//! whitening): the NREL 5 MW blade's 49 stations, 4 and 8 modes per plane.
use criterion::{criterion_group, criterion_main, BenchmarkId, Criterion};
use flexhub_beam::{Model, SectionBuilder};
use flexhub_exact::SectionBeam;

fn bench(c: &mut Criterion) {
    let dir = std::path::Path::new(env!("CARGO_MANIFEST_DIR")).join("../../models");
    let blade = SectionBeam::from_file(&dir.join("nrel5mw_blade.toml")).expect("reads");
    let mut group = c.benchmark_group("section_build_nrel5mw");
    group.sample_size(20);
    for modes in [4, 8] {
        group.bench_with_input(BenchmarkId::from_parameter(modes), &modes, |b, &modes| {
            b.iter(|| {
                SectionBuilder::new(std::hint::black_box(&blade))
                    .modes(modes)
                    .model(Model::Stiffened)
                    .build()
                    .expect("builds")
            });
        });
    }
    group.finish();
}

criterion_group!(benches, bench);
criterion_main!(benches);
