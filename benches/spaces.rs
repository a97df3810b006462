//! State-space arithmetic: `distance` and `interpolate` on every kind of space, over
//! 1024 random pairs (`cargo bench --bench spaces`).

mod common;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use pathmodes::prelude::*;
use pathmodes::space::PlannerRng;
use pathmodes::with_problem;
use rand::SeedableRng;
use std::hint::black_box;

const PAIRS: usize = 1024;

fn bench_spaces(c: &mut Criterion) {
    let mut distance = c.benchmark_group("distance");
    distance.throughput(Throughput::Elements(PAIRS as u64));
    for name in common::WORLDS {
        let problem = common::world(name);
        with_problem!(&problem, p => {
            let mut rng = PlannerRng::seed_from_u64(1);
            let pairs: Vec<_> = (0..PAIRS)
                .map(|_| (p.space.sample_uniform(&mut rng), p.space.sample_uniform(&mut rng)))
                .collect();
            distance.bench_function(BenchmarkId::from_parameter(p.space.kind()), |b| {
                b.iter(|| pairs.iter().map(|(x, y)| p.space.distance(black_box(x), y)).sum::<f64>())
            });
        });
    }
    distance.finish();
    let mut interpolate = c.benchmark_group("interpolate");
    interpolate.throughput(Throughput::Elements(PAIRS as u64));
    for name in common::WORLDS {
        let problem = common::world(name);
        with_problem!(&problem, p => {
            let mut rng = PlannerRng::seed_from_u64(2);
            let pairs: Vec<_> = (0..PAIRS)
                .map(|_| (p.space.sample_uniform(&mut rng), p.space.sample_uniform(&mut rng)))
                .collect();
            interpolate.bench_function(BenchmarkId::from_parameter(p.space.kind()), |b| {
                b.iter(|| {
                    for (x, y) in &pairs {
                        black_box(p.space.interpolate(black_box(x), y, 0.37));
                    }
                })
            });
        });
    }
    interpolate.finish();
}

criterion_group!(benches, bench_spaces);
criterion_main!(benches);
