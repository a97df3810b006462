//! The surfaces against the generic sanity checks, their gluings, and a chi-square test
//! that their uniform samplers are uniform in surface area.

use pathmodes::prelude::*;
use pathmodes::space::surface::Parametrization;
use pathmodes::space::{Klein, Mobius, Plane, PlannerRng, Sphere, Torus, sanity};
use rand::{RngExt, SeedableRng};
use std::f64::consts::{FRAC_PI_2, PI, TAU};

const TRIALS: usize = 2_000;

#[test]
fn plane_passes_the_sanity_checks() {
    let plane = Plane::new([[0.0, 10.0], [-2.0, 3.0]]).unwrap();
    sanity::check_space(&plane, 1, TRIALS).unwrap();
}

#[test]
fn sphere_passes_the_sanity_checks() {
    sanity::check_space(&Sphere::paper(), 2, TRIALS).unwrap();
    sanity::check_space(&Sphere::new(3.5).unwrap(), 3, TRIALS).unwrap();
}

#[test]
fn torus_passes_the_sanity_checks() {
    sanity::check_space(&Torus::paper(), 4, TRIALS).unwrap();
    sanity::check_space(&Torus::new(3.0, 0.5).unwrap(), 5, TRIALS).unwrap();
}

#[test]
fn mobius_passes_the_sanity_checks() {
    sanity::check_space(&Mobius::paper(), 6, TRIALS).unwrap();
    sanity::check_space(&Mobius::new(4.0, 2.0).unwrap(), 7, TRIALS).unwrap();
}

#[test]
fn klein_passes_the_sanity_checks() {
    sanity::check_space(&Klein::paper(), 8, TRIALS).unwrap();
}

/// A torus that forgets the seam in `distance` (but not in `interpolate`).
#[derive(Clone)]
struct SeamlessTorus(Torus);

impl StateSpace for SeamlessTorus {
    type State = [f64; 2];
    fn kind(&self) -> &'static str {
        "broken torus"
    }
    fn dimension(&self) -> usize {
        2
    }
    fn distance(&self, a: &[f64; 2], b: &[f64; 2]) -> f64 {
        (a[0] - b[0]).hypot(a[1] - b[1])
    }
    fn interpolate(&self, a: &[f64; 2], b: &[f64; 2], t: f64) -> [f64; 2] {
        self.0.interpolate(a, b, t)
    }
    fn sample_uniform(&self, rng: &mut PlannerRng) -> [f64; 2] {
        self.0.sample_uniform(rng)
    }
    fn sample_near(&self, near: &[f64; 2], d: f64, rng: &mut PlannerRng) -> [f64; 2] {
        self.0.sample_near(near, d, rng)
    }
    fn maximum_extent(&self) -> f64 {
        TAU * std::f64::consts::SQRT_2
    }
    fn enforce_bounds(&self, s: &mut [f64; 2]) {
        self.0.enforce_bounds(s)
    }
    fn satisfies_bounds(&self, s: &[f64; 2]) -> bool {
        self.0.satisfies_bounds(s)
    }
    fn embed(&self, s: &[f64; 2]) -> [f64; 3] {
        self.0.embed(s)
    }
    fn coordinates(&self, s: &[f64; 2]) -> Vec<f64> {
        self.0.coordinates(s)
    }
    fn state_from_coordinates(&self, c: &[f64]) -> pathmodes::Result<[f64; 2]> {
        self.0.state_from_coordinates(c)
    }
}

impl Measure for SeamlessTorus {
    fn measure(&self) -> f64 {
        self.0.measure()
    }
}

#[test]
fn sanity_checks_catch_a_missing_seam() {
    let broken = SeamlessTorus(Torus::paper());
    let message = sanity::check_space(&broken, 9, TRIALS).unwrap_err();
    assert!(message.contains("interpolate"), "{message}");
    let seam = [(vec![TAU - DELTA, 1.0], vec![DELTA, 1.0], 2.0 * DELTA)];
    assert!(sanity::check_gluing(&broken, &seam, 1e-9).is_err());
}

/// `(a, b, distance)` triples for [`sanity::check_gluing`].
type Pairs = Vec<(Vec<f64>, Vec<f64>, f64)>;

const DELTA: f64 = 0.01;

#[test]
fn sphere_gluing() {
    let mut pairs: Pairs = Vec::new();
    for phi in [0.3, 1.0, 2.5] {
        pairs.push((vec![-PI, phi], vec![PI, phi], 0.0));
        pairs.push((vec![0.5, phi], vec![0.5 + 3.0 * TAU, phi], 0.0));
        // Over the north pole onto the opposite meridian.
        pairs.push((vec![0.5, -phi], vec![0.5 - PI, phi], 0.0));
        let across = 2.0 * (phi.sin() * DELTA.sin()).asin();
        pairs.push((vec![PI - DELTA, phi], vec![-PI + DELTA, phi], across));
    }
    // Over the south pole.
    pairs.push((vec![1.0, PI + 0.2], vec![1.0 - PI, PI - 0.2], 0.0));
    // Straight over the pole: the great-circle distance is 2δ.
    pairs.push((vec![0.0, DELTA], vec![PI, DELTA], 2.0 * DELTA));
    sanity::check_gluing(&Sphere::paper(), &pairs, 1e-9).unwrap();
}

#[test]
fn torus_gluing() {
    let mut pairs: Pairs = Vec::new();
    for v in [0.0, 1.0, 4.0] {
        pairs.push((vec![0.0, v], vec![TAU, v], 0.0));
        pairs.push((vec![v, 0.0], vec![v, TAU], 0.0));
        pairs.push((vec![v, 1.0], vec![v - 2.0 * TAU, 1.0 + 5.0 * TAU], 0.0));
        pairs.push((vec![TAU - DELTA, v], vec![DELTA, v], 2.0 * DELTA));
        pairs.push((vec![v, TAU - DELTA], vec![v, DELTA], 2.0 * DELTA));
    }
    sanity::check_gluing(&Torus::paper(), &pairs, 1e-9).unwrap();
}

#[test]
fn mobius_gluing() {
    let mut pairs: Pairs = Vec::new();
    for v in [-0.5, -0.2, 0.0, 0.35, 0.5] {
        pairs.push((vec![TAU, v], vec![0.0, -v], 0.0));
        pairs.push((vec![1.0 + 2.0 * TAU, v], vec![1.0, v], 0.0));
        pairs.push((vec![1.0 - TAU, v], vec![1.0, -v], 0.0));
        pairs.push((vec![TAU - DELTA, v], vec![DELTA, -v], 2.0 * DELTA));
    }
    // Without the flip, the seam is far away across the strip.
    pairs.push((
        vec![TAU - DELTA, 0.4],
        vec![DELTA, 0.4],
        (2.0 * DELTA).hypot(0.8),
    ));
    sanity::check_gluing(&Mobius::paper(), &pairs, 1e-9).unwrap();
}

#[test]
fn klein_gluing() {
    let mut pairs: Pairs = Vec::new();
    for v in [0.0, 0.3, FRAC_PI_2, 2.0, 4.0, 6.0] {
        pairs.push((vec![PI, v], vec![0.0, PI - v], 0.0));
        pairs.push((vec![1.0, v], vec![1.0, v + TAU], 0.0));
        pairs.push((vec![1.0 + 2.0 * PI, v], vec![1.0, v], 0.0));
        pairs.push((vec![-1.0, v], vec![PI - 1.0, PI - v], 0.0));
        pairs.push((vec![PI - DELTA, v], vec![DELTA, PI - v], 2.0 * DELTA));
    }
    sanity::check_gluing(&Klein::paper(), &pairs, 1e-9).unwrap();
}

/// Samples per chi-square test.
const SAMPLES: usize = 200_000;
/// Cells per axis of the chi-square grid over the parameter domain.
const CELLS: usize = 8;
/// Triangulation sub-grid per cell and axis, for the cells' reference areas.
const SUB: usize = 48;
/// The 0.999 quantile of the chi-square distribution with `CELLS² - 1 = 63` degrees of
/// freedom (regularized incomplete gamma, inverted numerically: 103.442; tables give
/// 99.607 for 60 and 112.317 for 70).
const CHI2_999_DOF63: f64 = 103.442;

/// The area of each cell of the `CELLS × CELLS` grid over `domain`, measured by
/// triangulating the embedded surface (two triangles per sub-grid quad), independently of
/// any area-element formula.
fn triangulated_cell_areas<S: StateSpace>(space: &S, domain: [[f64; 2]; 2]) -> Vec<f64> {
    let [[u0, u1], [v0, v1]] = domain;
    let n = CELLS * SUB;
    let (hu, hv) = ((u1 - u0) / n as f64, (v1 - v0) / n as f64);
    let node = |i: usize, j: usize| {
        let coordinates = [u0 + i as f64 * hu, v0 + j as f64 * hv];
        let state = space
            .state_from_coordinates(&coordinates)
            .expect("grid nodes are finite");
        space.embed(&state)
    };
    let triangle = |a: [f64; 3], b: [f64; 3], c: [f64; 3]| {
        let (e, f) = (
            [b[0] - a[0], b[1] - a[1], b[2] - a[2]],
            [c[0] - a[0], c[1] - a[1], c[2] - a[2]],
        );
        let x = [
            e[1] * f[2] - e[2] * f[1],
            e[2] * f[0] - e[0] * f[2],
            e[0] * f[1] - e[1] * f[0],
        ];
        0.5 * (x[0] * x[0] + x[1] * x[1] + x[2] * x[2]).sqrt()
    };
    let mut areas = vec![0.0; CELLS * CELLS];
    for i in 0..n {
        for j in 0..n {
            let (p00, p10, p01, p11) = (
                node(i, j),
                node(i + 1, j),
                node(i, j + 1),
                node(i + 1, j + 1),
            );
            areas[(i / SUB) * CELLS + j / SUB] += triangle(p00, p10, p11) + triangle(p00, p11, p01);
        }
    }
    areas
}

/// Pearson's statistic of `samples` binned on the grid against the triangulated areas.
fn chi_square(samples: &[[f64; 2]], domain: [[f64; 2]; 2], areas: &[f64]) -> f64 {
    let [[u0, u1], [v0, v1]] = domain;
    let mut counts = vec![0usize; CELLS * CELLS];
    for [u, v] in samples {
        let i = (((u - u0) / (u1 - u0)) * CELLS as f64).floor() as usize;
        let j = (((v - v0) / (v1 - v0)) * CELLS as f64).floor() as usize;
        counts[i.min(CELLS - 1) * CELLS + j.min(CELLS - 1)] += 1;
    }
    let total: f64 = areas.iter().sum();
    counts
        .iter()
        .zip(areas)
        .map(|(&o, a)| {
            let e = samples.len() as f64 * a / total;
            (o as f64 - e).powi(2) / e
        })
        .sum()
}

/// Draw [`SAMPLES`] uniform samples and return the chi-square statistic; also check that
/// `measure` agrees with the triangulated total area.
fn uniformity<S: Measure + Parametrization>(space: &S, seed: u64) -> f64 {
    let domain = space.domain();
    let areas = triangulated_cell_areas(space, domain);
    let total: f64 = areas.iter().sum();
    let relative = (space.measure() / total - 1.0).abs();
    assert!(
        relative < 1e-3,
        "{}: measure {} vs triangulated {total}",
        space.kind(),
        space.measure()
    );
    let mut rng = PlannerRng::seed_from_u64(seed);
    let samples: Vec<[f64; 2]> = (0..SAMPLES)
        .map(|_| {
            let c = space.coordinates(&space.sample_uniform(&mut rng));
            [c[0], c[1]]
        })
        .collect();
    let chi2 = chi_square(&samples, domain, &areas);
    eprintln!(
        "{}: chi-square {chi2:.2} (63 dof, 0.999 quantile {CHI2_999_DOF63})",
        space.kind()
    );
    chi2
}

#[test]
fn sphere_samples_are_area_uniform() {
    let chi2 = uniformity(&Sphere::paper(), 11);
    assert!(chi2 < CHI2_999_DOF63, "sphere: chi-square {chi2}");
}

#[test]
fn torus_samples_are_area_uniform() {
    let chi2 = uniformity(&Torus::paper(), 12);
    assert!(chi2 < CHI2_999_DOF63, "torus: chi-square {chi2}");
}

#[test]
fn mobius_samples_are_area_uniform() {
    let chi2 = uniformity(&Mobius::paper(), 13);
    assert!(chi2 < CHI2_999_DOF63, "mobius: chi-square {chi2}");
}

#[test]
fn klein_samples_are_area_uniform() {
    let chi2 = uniformity(&Klein::paper(), 14);
    assert!(chi2 < CHI2_999_DOF63, "klein: chi-square {chi2}");
}

/// Negative control: uniform-in-parameters sampling of the torus fails the same test,
/// so the test can tell.
#[test]
fn naive_parameter_sampling_fails_on_the_torus() {
    let torus = Torus::paper();
    let domain = torus.domain();
    let areas = triangulated_cell_areas(&torus, domain);
    let mut rng = PlannerRng::seed_from_u64(12);
    let samples: Vec<[f64; 2]> = (0..SAMPLES)
        .map(|_| [rng.random_range(0.0..TAU), rng.random_range(0.0..TAU)])
        .collect();
    let chi2 = chi_square(&samples, domain, &areas);
    eprintln!("torus, naive sampling: chi-square {chi2:.2}");
    assert!(
        chi2 > 10.0 * CHI2_999_DOF63,
        "naive torus sampling passed: chi-square {chi2}"
    );
}

#[test]
fn projections_land_on_the_surface() {
    let mut rng = PlannerRng::seed_from_u64(15);
    let torus = Torus::paper();
    let mobius = Mobius::paper();
    let klein = Klein::paper();
    let sphere = Sphere::paper();
    for _ in 0..20 {
        let s = torus.sample_uniform(&mut rng);
        assert!(torus.distance(&torus.project(torus.embed(&s)), &s) < 1e-9);
        let s = mobius.sample_uniform(&mut rng);
        assert!(mobius.distance(&mobius.project(mobius.embed(&s)), &s) < 1e-6);
        let s = sphere.sample_uniform(&mut rng);
        assert!(sphere.distance(&sphere.project(sphere.embed(&s)), &s) < 1e-9);
        // The immersed Klein bottle crosses itself: compare 3-D points, not states.
        let s = klein.sample_uniform(&mut rng);
        let (p, q) = (
            klein.embed(&s),
            klein.embed(&klein.project(klein.embed(&s))),
        );
        assert!(p.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-6), "{s:?}");
    }
}
