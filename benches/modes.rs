//! The mode database's work: the Hausdorff distance between two modes, one optimizer
//! iteration on a path, and growing the sparse roadmap to M failures
//! (`cargo bench --bench modes`).

mod common;

use criterion::{BenchmarkId, Criterion, criterion_group, criterion_main};
use pathmodes::modes::{Equivalence, densify, hausdorff};
use pathmodes::optimize::Simplifier;
use pathmodes::planners::RrtConnect;
use pathmodes::prelude::*;
use pathmodes::roadmap::SparseRoadmap;
use pathmodes::space::PlannerRng;
use pathmodes::{Estimator, with_problem};
use rand::SeedableRng;
use std::hint::black_box;

/// Worlds with at least two modes, for the Hausdorff distance.
const MULTI_MODE: &[&str] = &["sphere", "torus", "klein", "se2-three-windows"];

fn bench_hausdorff(c: &mut Criterion) {
    let mut group = c.benchmark_group("hausdorff");
    for name in MULTI_MODE {
        let problem = common::world(name);
        with_problem!(&problem, p => {
            let modes = Estimator::new(p).run().modes;
            let step = p.epsilon() / 5.0;
            let a = densify(&p.space, &modes[0].path, step);
            let b = densify(&p.space, &modes[1].path, step);
            // Two different modes: the cutoff ε stops early; without it, the full distance.
            for (label, cutoff) in [("cutoff_eps", p.epsilon()), ("full", f64::INFINITY)] {
                group.bench_function(BenchmarkId::new(label, name), |bench| {
                    bench.iter(|| hausdorff(&p.space, black_box(&a), &b, Equivalence::Symmetric, cutoff))
                });
            }
        });
    }
    group.finish();
}

fn bench_optimizer(c: &mut Criterion) {
    let mut group = c.benchmark_group("optimizer_iteration");
    for name in common::WORLDS {
        let problem = common::world(name);
        with_problem!(&problem, p => {
            let path = RrtConnect::default()
                .plan(p, &mut PlannerRng::seed_from_u64(1))
                .expect("a path");
            let optimizer = Simplifier::default();
            // One iteration on a fresh RRT-Connect path (the database's first one).
            group.bench_function(BenchmarkId::from_parameter(name), |b| {
                let mut seed = 0;
                b.iter(|| {
                    seed += 1;
                    optimizer.iterate(p, black_box(&path), seed)
                })
            });
        });
    }
    group.finish();
}

fn bench_roadmap(c: &mut Criterion) {
    let mut group = c.benchmark_group("roadmap_growth");
    group.sample_size(10);
    for name in ["plane-maze", "sphere", "se2-three-windows"] {
        let mut problem = common::world(name);
        problem.params_mut().max_failures = Some(200);
        with_problem!(&problem, p => {
            // From start and goal alone to M = 200 consecutive failures.
            group.bench_function(BenchmarkId::new("to_200_failures", name), |b| {
                b.iter(|| {
                    let mut roadmap = SparseRoadmap::new(p);
                    let mut rng = PlannerRng::seed_from_u64(1);
                    while !roadmap.converged() {
                        roadmap.step(p, &mut rng);
                    }
                    roadmap.stats().vertices
                })
            });
        });
    }
    group.finish();
}

criterion_group!(benches, bench_hausdorff, bench_optimizer, bench_roadmap);
criterion_main!(benches);
