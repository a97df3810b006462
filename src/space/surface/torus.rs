//! The torus of revolution with the flat coordinate metric.

use super::area::{wrap_angle, wrap_difference};
use super::{AreaSampler, Parametrization, Point2, point2_from};
use crate::error::{Error, Result};
use crate::space::{Measure, PlannerRng, StateSpace, Tolerances};
use rand::RngExt;
use std::f64::consts::{PI, SQRT_2, TAU};

/// The torus with major radius `R` and minor radius `r`, in angles `(u, v) ∈ [0, 2π)²`,
/// embedded as `((R + r cos v) cos u, (R + r cos v) sin u, r sin v)`.
///
/// The metric is the flat one of the coordinates: Euclidean in `(u, v)`, both angles
/// wrapping. Uniform samples are uniform in surface area (area element `r (R + r cos v)`).
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Torus;
/// let t = Torus::paper();
/// // Across the seam u = 0 ~ 2π.
/// let d = t.distance(&[0.1, 1.0], &[std::f64::consts::TAU - 0.1, 1.0]);
/// assert!((d - 0.2).abs() < 1e-12);
/// assert!((t.maximum_extent() - std::f64::consts::PI * 2f64.sqrt()).abs() < 1e-12);
/// let area = 4.0 * std::f64::consts::PI.powi(2) * 1.0 * 0.6;
/// assert!((t.measure() - area).abs() < 1e-12);
/// assert!(Torus::new(1.0, 1.5).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Torus {
    geometry: Geometry,
    sampler: AreaSampler,
}

/// The embedding, separate from the sampler built from it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Geometry {
    major: f64,
    minor: f64,
}

impl Torus {
    /// The torus with major radius `major` and minor radius `minor`; fails unless
    /// `0 < minor < major` (finite).
    pub fn new(major: f64, minor: f64) -> Result<Self> {
        if !major.is_finite() || !minor.is_finite() || minor <= 0.0 || minor >= major {
            return Err(Error::InvalidProblem {
                message: format!(
                    "torus radii are R = {major}, r = {minor}; need finite numbers with 0 < r < R"
                ),
            });
        }
        let geometry = Geometry { major, minor };
        Ok(Self {
            geometry,
            sampler: AreaSampler::new(&geometry),
        })
    }

    /// The torus of the paper: `R = 1`, `r = 0.6`.
    pub fn paper() -> Self {
        Self::new(1.0, 0.6).expect("the paper's torus is valid")
    }

    /// The major radius `R`.
    pub fn major_radius(&self) -> f64 {
        self.geometry.major
    }

    /// The minor radius `r`.
    pub fn minor_radius(&self) -> f64 {
        self.geometry.minor
    }

    /// The state whose point is closest to `p` (exact; `p` on the axis maps to `u = 0`).
    pub fn project(&self, [x, y, z]: [f64; 3]) -> Point2 {
        let u = y.atan2(x);
        let v = z.atan2(x.hypot(y) - self.geometry.major);
        [wrap_angle(u), wrap_angle(v)]
    }

    /// The shortest coordinate offset from `a` to `b`.
    #[inline]
    fn offset(a: &Point2, b: &Point2) -> [f64; 2] {
        [
            wrap_difference(b[0] - a[0], TAU),
            wrap_difference(b[1] - a[1], TAU),
        ]
    }
}

impl StateSpace for Torus {
    type State = Point2;

    fn kind(&self) -> &'static str {
        "torus"
    }

    fn dimension(&self) -> usize {
        2
    }

    fn distance(&self, a: &Point2, b: &Point2) -> f64 {
        let [du, dv] = Self::offset(a, b);
        (du * du + dv * dv).sqrt()
    }

    fn interpolate(&self, a: &Point2, b: &Point2, t: f64) -> Point2 {
        let [du, dv] = Self::offset(a, b);
        [wrap_angle(a[0] + t * du), wrap_angle(a[1] + t * dv)]
    }

    fn sample_uniform(&self, rng: &mut PlannerRng) -> Point2 {
        self.sampler.sample(&self.geometry, rng)
    }

    fn sample_near(&self, near: &Point2, distance: f64, rng: &mut PlannerRng) -> Point2 {
        let angle = rng.random_range(0.0..TAU);
        let rho = distance * rng.random::<f64>().sqrt();
        let (s, c) = angle.sin_cos();
        [wrap_angle(near[0] + rho * c), wrap_angle(near[1] + rho * s)]
    }

    fn maximum_extent(&self) -> f64 {
        PI * SQRT_2
    }

    /// The paper's absolute ε = 0.3 and ε_E = 0.01: its table was measured with them.
    fn default_tolerances(&self, _by_keypoints: bool) -> Tolerances {
        Tolerances::PAPER
    }

    fn enforce_bounds(&self, s: &mut Point2) {
        *s = [wrap_angle(s[0]), wrap_angle(s[1])];
    }

    fn satisfies_bounds(&self, s: &Point2) -> bool {
        s.iter().all(|c| (0.0..TAU).contains(c))
    }

    fn embed(&self, s: &Point2) -> [f64; 3] {
        self.geometry.point(s[0], s[1])
    }

    fn coordinates(&self, s: &Point2) -> Vec<f64> {
        s.to_vec()
    }

    fn state_from_coordinates(&self, c: &[f64]) -> Result<Point2> {
        point2_from(self.kind(), c)
    }
}

impl Measure for Torus {
    fn measure(&self) -> f64 {
        4.0 * PI * PI * self.geometry.major * self.geometry.minor
    }
}

impl Parametrization for Geometry {
    fn domain(&self) -> [[f64; 2]; 2] {
        [[0.0, TAU], [0.0, TAU]]
    }

    fn point(&self, u: f64, v: f64) -> [f64; 3] {
        let (su, cu) = u.sin_cos();
        let (sv, cv) = v.sin_cos();
        let ring = self.major + self.minor * cv;
        [ring * cu, ring * su, self.minor * sv]
    }

    fn area_element(&self, _u: f64, v: f64) -> f64 {
        self.minor * (self.major + self.minor * v.cos())
    }
}

impl Parametrization for Torus {
    fn domain(&self) -> [[f64; 2]; 2] {
        self.geometry.domain()
    }

    fn point(&self, u: f64, v: f64) -> [f64; 3] {
        self.geometry.point(u, v)
    }

    fn area_element(&self, u: f64, v: f64) -> f64 {
        self.geometry.area_element(u, v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn numeric_area_and_bound() {
        let t = Torus::paper();
        assert!((t.sampler.area() / t.measure() - 1.0).abs() < 1e-9);
        // The largest area element r (R + r) sits on the outer equator v = 0.
        assert!((t.sampler.bound() - AreaSampler::MARGIN * 0.6 * 1.6).abs() < 1e-12);
    }

    #[test]
    fn project_inverts_embed() {
        let t = Torus::new(2.0, 0.5).unwrap();
        for s in [[0.0, 0.0], [1.0, 2.0], [6.0, 4.5], [3.0, 6.2]] {
            let q = t.project(t.embed(&s));
            assert!(t.distance(&q, &s) < 1e-12, "{s:?} -> {q:?}");
        }
        // The paper's start (3, 0, -0.03) is off the surface; it projects to its outside.
        let [u, v] = Torus::paper().project([3.0, 0.0, -0.03]);
        assert!(u == 0.0 && (v - (TAU - 0.015)).abs() < 1e-4);
    }

    #[test]
    fn diagonal_is_the_diameter() {
        let t = Torus::paper();
        let d = t.distance(&[0.0, 0.0], &[PI, PI]);
        assert!((d - t.maximum_extent()).abs() < 1e-12);
    }
}
