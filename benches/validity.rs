//! Collision checks through the problems' own checkers: one state (surface balls, plane
//! polygons, rigid bodies against boxes and cylinders) and one motion of length Δ at the
//! problem's resolution, over random samples of each shipped world (`cargo bench --bench
//! validity`). benches/collision.rs has the rigid-body broad-phase comparisons.

mod common;

use criterion::{BenchmarkId, Criterion, Throughput, criterion_group, criterion_main};
use pathmodes::prelude::*;
use pathmodes::space::PlannerRng;
use pathmodes::with_problem;
use rand::SeedableRng;
use std::hint::black_box;

const STATES: usize = 1024;
const SEGMENTS: usize = 256;

fn bench_validity(c: &mut Criterion) {
    let mut state = c.benchmark_group("state_check");
    state.throughput(Throughput::Elements(STATES as u64));
    for name in common::WORLDS {
        let problem = common::world(name);
        with_problem!(&problem, p => {
            let mut rng = PlannerRng::seed_from_u64(1);
            let states: Vec<_> = (0..STATES).map(|_| p.space.sample_uniform(&mut rng)).collect();
            state.bench_function(BenchmarkId::from_parameter(name), |b| {
                b.iter(|| states.iter().filter(|s| p.is_valid(black_box(*s))).count())
            });
        });
    }
    state.finish();
    let mut motion = c.benchmark_group("motion_check");
    motion.throughput(Throughput::Elements(SEGMENTS as u64));
    for name in common::WORLDS {
        let problem = common::world(name);
        with_problem!(&problem, p => {
            // Segments as the roadmap checks them: from a free state to one within Δ.
            let mut rng = PlannerRng::seed_from_u64(2);
            let mut segments = Vec::with_capacity(SEGMENTS);
            while segments.len() < SEGMENTS {
                let a = p.space.sample_uniform(&mut rng);
                if p.is_valid(&a) {
                    let b = p.space.sample_near(&a, p.delta(), &mut rng);
                    segments.push((a, b));
                }
            }
            motion.bench_function(BenchmarkId::from_parameter(name), |b| {
                b.iter(|| segments.iter().filter(|(x, y)| p.check_motion(black_box(x), y)).count())
            });
        });
    }
    motion.finish();
}

criterion_group!(benches, bench_validity);
criterion_main!(benches);
