//! URDF arm kinematics and collision checks on the repository's Panda (robots/panda, benches/mbm).
//!
//! - `arm/panda_fk`: forward kinematics of every link at one configuration
//!   (target ≤ 1 µs).
//! - `arm/panda_check/{meshes,exact_meshes,spheres}/{start,random}`: one state check
//!   (limits, self-collision, world collision) of a Panda configuration in the
//!   MotionBenchMaker scene `bookshelf_small_panda/scene0001` — its start state (free, so
//!   every pair is looked at), and random configurations (a mix of free and colliding).
//!   Targets: ≤ 20 µs with meshes, ≤ 2 µs with spheres. `spheres` is the SIMD sphere
//!   path (`f32`; target ≤ 0.3 µs), `spheres_sse2` the same with its batches held to
//!   the build's SSE2 baseline, `spheres_scalar` the same spheres on the scalar
//!   collider (`f64` kinematics, parry).
//! - `arm/panda_fk8`: the SIMD sphere path's kinematics of 8 configurations at once
//!   (`f32x8` lanes on SSE2; target ≤ 0.5 µs); `arm/panda_fk8/avx2` the same compiled
//!   for AVX2 (`PlainF32x8` lanes), as the path runs where the processor has it.
//! - `arm/panda_motion/{spheres,spheres_sse2,spheres_scalar}/{start,random}`: one
//!   motion check of a Δ-long segment (Δ = 0.1 of the extent, 10 states at the default
//!   resolution) out of the start state or a random free state — batched over 8 lanes
//!   on `spheres` (the rake, AVX2 where available; target ≤ 3 µs) and `spheres_sse2`,
//!   one by one on `spheres_scalar`.
//!
//! Times are the benchmark thread's **CPU time** (`CLOCK_THREAD_CPUTIME_ID`), not wall
//! time, so that other processes on a loaded machine do not count. Run with
//! `cargo bench --bench arm`.

use criterion::measurement::{Measurement, ValueFormatter};
use criterion::{Criterion, Throughput, criterion_group, criterion_main};
use pathmodes::collision::{PlainF32x8, World};
use pathmodes::io::load_moveit_scene;
use pathmodes::prelude::*;
use pathmodes::robot::{
    ArmGroup, CollisionModel, Robot, RobotCollider, SimdKinematics, Srdf, forward_kinematics_into,
};
use pathmodes::space::{Arm, PlannerRng};
use pathmodes::validity::{ArmValidity, MotionValidator, MotionValidity, RakeMotion};
use rand::SeedableRng;
use std::hint::black_box;
use std::path::{Path, PathBuf};
use std::sync::Arc;
use wide::f32x8;

/// The calling thread's CPU time in nanoseconds.
fn thread_cpu_ns() -> u64 {
    let mut t = libc::timespec {
        tv_sec: 0,
        tv_nsec: 0,
    };
    // SAFETY: `t` is a valid timespec for the call to fill.
    unsafe { libc::clock_gettime(libc::CLOCK_THREAD_CPUTIME_ID, &mut t) };
    t.tv_sec as u64 * 1_000_000_000 + t.tv_nsec as u64
}

/// Criterion measurement of thread CPU time.
struct CpuTime;

impl Measurement for CpuTime {
    type Intermediate = u64;
    type Value = u64;
    fn start(&self) -> u64 {
        thread_cpu_ns()
    }
    fn end(&self, start: u64) -> u64 {
        thread_cpu_ns() - start
    }
    fn add(&self, a: &u64, b: &u64) -> u64 {
        a + b
    }
    fn zero(&self) -> u64 {
        0
    }
    fn to_f64(&self, v: &u64) -> f64 {
        *v as f64
    }
    fn formatter(&self) -> &dyn ValueFormatter {
        &Nanoseconds
    }
}

/// Formats nanoseconds as ns / µs / ms.
struct Nanoseconds;

impl ValueFormatter for Nanoseconds {
    fn scale_values(&self, typical: f64, values: &mut [f64]) -> &'static str {
        let (factor, unit) = if typical < 1e3 {
            (1.0, "ns (cpu)")
        } else if typical < 1e6 {
            (1e-3, "µs (cpu)")
        } else {
            (1e-6, "ms (cpu)")
        };
        values.iter_mut().for_each(|v| *v *= factor);
        unit
    }
    fn scale_throughputs(&self, _: f64, _: &Throughput, values: &mut [f64]) -> &'static str {
        values.iter_mut().for_each(|v| *v = 1e9 / *v);
        "elements/s"
    }
    fn scale_for_machines(&self, _: &mut [f64]) -> &'static str {
        "ns"
    }
}

/// A file or folder of the repository (the Panda and the MotionBenchMaker problems).
fn data(relative: &str) -> PathBuf {
    // The benchmarks are a package in `benches/`: the repository is one folder up.
    let path = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("..")
        .join(relative);
    assert!(path.exists(), "{} is missing", path.display());
    path
}

/// The start joint values of the request (Panda joints 1–7, in order).
fn start_state(request: &Path) -> Vec<f64> {
    let text = std::fs::read_to_string(request).unwrap();
    let yaml: serde_yaml_ng::Value = serde_yaml_ng::from_str(&text).unwrap();
    let positions = &yaml["start_state"]["joint_state"]["position"];
    (0..7).map(|i| positions[i].as_f64().unwrap()).collect()
}

fn bench_arm(c: &mut Criterion<CpuTime>) {
    let dir = data("robots/panda");
    let problem = data("benches/mbm/panda/bookshelf_small_panda");
    let robot = Arc::new(Robot::from_urdf_file(&dir.join("panda.urdf")).unwrap());
    let spheres = Robot::from_urdf_file(&dir.join("panda_spherized.urdf")).unwrap();
    let srdf = Srdf::from_file(&dir.join("panda.srdf")).unwrap();
    let group = ArmGroup::from_srdf(&robot, &srdf, "panda_arm").unwrap();
    let arm = Arc::new(Arm::new(robot.clone(), group).unwrap());
    let scene = load_moveit_scene(&problem.join("scene0001.yaml")).unwrap();
    let world = Arc::new(World::from_specs(&scene.obstacles, Path::new(".")).unwrap());
    let start = start_state(&problem.join("request0001.yaml"));
    let mut rng = PlannerRng::seed_from_u64(1);
    let random: Vec<Vec<f64>> = (0..1024).map(|_| arm.sample_uniform(&mut rng)).collect();

    let mut group = c.benchmark_group("arm");
    let mut poses = Vec::new();
    let mut k = 0;
    group.bench_function("panda_fk", |b| {
        b.iter(|| {
            k = (k + 1) % random.len();
            forward_kinematics_into(&robot, black_box(&random[k]), &mut poses);
            black_box(&poses);
        })
    });
    let fk = SimdKinematics::new(&robot, &arm.group().variables(&robot), arm.template());
    let lanes: Vec<Vec<f32x8>> = random
        .chunks(8)
        .map(|c| {
            (0..7)
                .map(|d| f32x8::from(std::array::from_fn::<f32, 8, _>(|l| c[l][d] as f32)))
                .collect()
        })
        .collect();
    let mut frames = Vec::new();
    let mut k = 0;
    group.bench_function("panda_fk8", |b| {
        b.iter(|| {
            k = (k + 1) % lanes.len();
            fk.forward(black_box(&lanes[k]), &mut frames);
            black_box(&frames);
        })
    });
    // The same on AVX2 (as the sphere path's batches run where the processor has it).
    #[cfg(target_arch = "x86_64")]
    if let Some(avx2) = pulp::x86::V3::try_new() {
        let plain: Vec<Vec<PlainF32x8>> = lanes
            .iter()
            .map(|q| q.iter().map(|l| PlainF32x8(l.to_array())).collect())
            .collect();
        let mut frames = Vec::new();
        let mut k = 0;
        group.bench_function("panda_fk8/avx2", |b| {
            b.iter(|| {
                k = (k + 1) % plain.len();
                avx2.vectorize(Forward8 {
                    fk: &fk,
                    q: black_box(&plain[k]),
                    frames: &mut frames,
                });
                black_box(&frames);
            })
        });
    }
    let models = [
        ("meshes", CollisionModel::Meshes { exact: false }),
        ("exact_meshes", CollisionModel::Meshes { exact: true }),
        ("spheres", CollisionModel::Spheres),
        ("spheres_sse2", CollisionModel::Spheres),
        ("spheres_scalar", CollisionModel::Spheres),
    ];
    let delta = 0.1 * arm.maximum_extent();
    let resolution = 0.01 * arm.maximum_extent();
    for (name, model) in models {
        let geometry = if model == CollisionModel::Spheres {
            &spheres
        } else {
            &robot
        };
        let collider = RobotCollider::with_geometry(&robot, geometry, model, Some(&srdf)).unwrap();
        let mut validity = ArmValidity::new(arm.clone(), Arc::new(collider), world.clone());
        if name == "spheres_scalar" {
            validity = validity.without_simd();
        }
        if name == "spheres_sse2" {
            validity = validity.without_avx2();
        }
        assert_eq!(
            validity.simd().is_some(),
            name.starts_with("spheres") && name != "spheres_scalar",
            "{name}: the SIMD path"
        );
        assert!(validity.is_valid(&start), "{name}: the start state is free");
        let free = random.iter().filter(|s| validity.is_valid(s)).count();
        eprintln!("{name}: {free} of {} random states free", random.len());
        group.bench_function(format!("panda_check/{name}/start"), |b| {
            b.iter(|| black_box(validity.is_valid(black_box(&start))))
        });
        let mut k = 0;
        group.bench_function(format!("panda_check/{name}/random"), |b| {
            b.iter(|| {
                k = (k + 1) % random.len();
                black_box(validity.is_valid(black_box(&random[k])))
            })
        });
        if model != CollisionModel::Spheres {
            continue;
        }
        let motion: Box<dyn MotionValidity<Arm>> = match validity.simd() {
            Some(simd) => Box::new(RakeMotion::new(simd.clone(), resolution)),
            None => Box::new(MotionValidator::new(resolution)),
        };
        // Δ-long segments out of the start state and out of random free states.
        let free: Vec<&Vec<f64>> = random.iter().filter(|s| validity.is_valid(s)).collect();
        let segment = |a: &Vec<f64>, rng: &mut PlannerRng| {
            let towards = arm.sample_uniform(rng);
            let d = arm.distance(a, &towards);
            (
                a.clone(),
                arm.interpolate(a, &towards, (delta / d).min(1.0)),
            )
        };
        let mut rng = PlannerRng::seed_from_u64(2);
        let from_start: Vec<_> = (0..256).map(|_| segment(&start, &mut rng)).collect();
        let from_random: Vec<_> = (0..256)
            .map(|i| segment(free[i % free.len()], &mut rng))
            .collect();
        for (what, segments) in [("start", &from_start), ("random", &from_random)] {
            let ok = segments
                .iter()
                .filter(|(a, b)| motion.check(&arm, &validity, a, b))
                .count();
            eprintln!(
                "{name}: {ok} of {} Δ-long motions from {what} free",
                segments.len()
            );
            let mut k = 0;
            group.bench_function(format!("panda_motion/{name}/{what}"), |b| {
                b.iter(|| {
                    k = (k + 1) % segments.len();
                    let (a, s) = &segments[k];
                    black_box(motion.check(&arm, &validity, black_box(a), black_box(s)))
                })
            });
        }
    }
    group.finish();
}

/// Forward kinematics of eight configurations as a call compiled for AVX2.
#[cfg(target_arch = "x86_64")]
struct Forward8<'a> {
    fk: &'a SimdKinematics,
    q: &'a [PlainF32x8],
    frames: &'a mut Vec<pathmodes::robot::LanePose<PlainF32x8>>,
}

#[cfg(target_arch = "x86_64")]
impl pulp::NullaryFnOnce for Forward8<'_> {
    type Output = ();

    #[inline(always)]
    fn call(self) {
        self.fk.forward(self.q, self.frames);
    }
}

criterion_group! {
    name = benches;
    config = Criterion::default().with_measurement(CpuTime).sample_size(50).measurement_time(std::time::Duration::from_secs(3));
    targets = bench_arm
}
criterion_main!(benches);
