//! The Klein bottle ("bottle shape" immersion) with the flat coordinate metric.

use super::area::{wrap_angle, wrap_counting, wrap_difference};
use super::{AreaSampler, Parametrization, Point2, point2_from};
use crate::error::Result;
use crate::space::{Measure, PlannerRng, StateSpace, Tolerances};
use rand::RngExt;
use std::f64::consts::{FRAC_PI_2, PI, TAU};

/// The Klein bottle in coordinates `u ∈ [0, π)`, `v ∈ [0, 2π)`, immersed in 3-D by the
/// "bottle shape" formula of Wikipedia's *Klein bottle* article (the one OMPL and the
/// paper draw):
///
/// ```text
/// x = -2/15 cos u (3 cos v - 30 sin u + 90 cos⁴u sin u - 60 cos⁶u sin u + 5 cos u cos v sin u)
/// y = -1/15 sin u (3 cos v - 3 cos²u cos v - 48 cos⁴u cos v + 48 cos⁶u cos v - 60 sin u
///                  + 5 cos u cos v sin u - 5 cos³u cos v sin u - 80 cos⁵u cos v sin u
///                  + 80 cos⁷u cos v sin u)
/// z = 2/15 (3 + 5 cos u sin u) sin v
/// ```
///
/// The formula satisfies `p(u + π, v) = p(u, π - v)` for all `u, v`, so the seam glues
/// `(π, v)` to `(0, π - v)` (crossing it flips `v`), and `v` is periodic with period 2π.
/// Distance is Euclidean in the coordinates, taken over the images of the other state
/// under these identifications (a flat Klein bottle of size π × 2π).
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Klein;
/// let k = Klein::paper();
/// let pi = std::f64::consts::PI;
/// // Crossing the seam u = π ~ 0 maps v to π - v.
/// assert!((k.distance(&[pi - 0.1, 1.0], &[0.1, pi - 1.0]) - 0.2).abs() < 1e-12);
/// let (p, q) = (k.embed(&[pi - 1e-9, 1.0]), k.embed(&[0.0, pi - 1.0]));
/// assert!(p.iter().zip(q).all(|(a, b)| (a - b).abs() < 1e-7));
/// assert!((k.maximum_extent() - pi * 5f64.sqrt() / 2.0).abs() < 1e-12);
/// // The paper's goal (0, 0.5, 0) lies 0.12 off the surface, at v = 0.
/// let [u, v] = k.project([0.0, 0.5, 0.0]);
/// assert!((u - 2.7789).abs() < 1e-3 && v.min(std::f64::consts::TAU - v) < 1e-6);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Klein {
    sampler: AreaSampler,
}

/// The immersion, separate from the sampler built from it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Geometry;

impl Klein {
    /// The Klein bottle at the formula's own (unit) scale.
    pub fn new() -> Self {
        Self {
            sampler: AreaSampler::new(&Geometry),
        }
    }

    /// The Klein bottle of the paper: the same unit-scale immersion as [`Klein::new`].
    ///
    /// The paper's start `(2.0, 1.2, -1.03)` and goal `(0, 0.5, 0)` are not on the
    /// surface (0.95 and 0.12 away); like the paper, give them to [`Klein::project`].
    pub fn paper() -> Self {
        Self::new()
    }

    /// The state whose point is closest to `p` (grid search and refinement).
    pub fn project(&self, p: [f64; 3]) -> Point2 {
        let mut s = Geometry.closest_parameter(p);
        self.enforce_bounds(&mut s);
        s
    }

    /// The offsets from `a` to the two nearest images of `b`: the one with
    /// `|du| ≤ π/2` and its neighbour across the seam (with `v` flipped), `dv` reduced
    /// into `[-π, π]`.
    #[inline]
    fn offsets(a: &Point2, b: &Point2) -> ([f64; 2], [f64; 2]) {
        let raw = b[0] - a[0];
        let du = wrap_difference(raw, PI);
        let flipped = ((raw - du) / PI).round() as i64 % 2 != 0;
        let vb = if flipped { PI - b[1] } else { b[1] };
        let step = if du >= 0.0 { PI } else { -PI };
        (
            [du, wrap_difference(vb - a[1], TAU)],
            [du - step, wrap_difference(PI - vb - a[1], TAU)],
        )
    }

    /// The offset from `a` to the nearest image of `b`.
    #[inline]
    fn shortest(a: &Point2, b: &Point2) -> [f64; 2] {
        let (near, far) = Self::offsets(a, b);
        if far[0] * far[0] + far[1] * far[1] < near[0] * near[0] + near[1] * near[1] {
            far
        } else {
            near
        }
    }
}

impl Default for Klein {
    fn default() -> Self {
        Self::new()
    }
}

impl StateSpace for Klein {
    type State = Point2;

    fn kind(&self) -> &'static str {
        "klein"
    }

    fn dimension(&self) -> usize {
        2
    }

    fn distance(&self, a: &Point2, b: &Point2) -> f64 {
        let [du, dv] = Self::shortest(a, b);
        (du * du + dv * dv).sqrt()
    }

    fn interpolate(&self, a: &Point2, b: &Point2, t: f64) -> Point2 {
        let [du, dv] = Self::shortest(a, b);
        let mut s = [a[0] + t * du, a[1] + t * dv];
        self.enforce_bounds(&mut s);
        s
    }

    fn sample_uniform(&self, rng: &mut PlannerRng) -> Point2 {
        self.sampler.sample(&Geometry, rng)
    }

    fn sample_near(&self, near: &Point2, distance: f64, rng: &mut PlannerRng) -> Point2 {
        let angle = rng.random_range(0.0..TAU);
        let rho = distance * rng.random::<f64>().sqrt();
        let (s, c) = angle.sin_cos();
        let mut x = [near[0] + rho * c, near[1] + rho * s];
        self.enforce_bounds(&mut x);
        x
    }

    /// The diameter `π √5 / 2`: `|du| = π/2` and `|dv| = π` on both images, e.g.
    /// between `(0, π/2)` and `(π/2, 3π/2)`.
    fn maximum_extent(&self) -> f64 {
        FRAC_PI_2 * 5f64.sqrt()
    }

    /// The paper's absolute ε = 0.3 and ε_E = 0.01: its table was measured with them.
    fn default_tolerances(&self, _by_keypoints: bool) -> Tolerances {
        Tolerances::PAPER
    }

    fn enforce_bounds(&self, s: &mut Point2) {
        let (u, k) = wrap_counting(s[0], PI);
        let v = if k % 2 != 0 { PI - s[1] } else { s[1] };
        *s = [u, wrap_angle(v)];
    }

    fn satisfies_bounds(&self, s: &Point2) -> bool {
        (0.0..PI).contains(&s[0]) && (0.0..TAU).contains(&s[1])
    }

    fn embed(&self, s: &Point2) -> [f64; 3] {
        Geometry.point(s[0], s[1])
    }

    fn coordinates(&self, s: &Point2) -> Vec<f64> {
        s.to_vec()
    }

    fn state_from_coordinates(&self, c: &[f64]) -> Result<Point2> {
        point2_from(self.kind(), c)
    }
}

impl Measure for Klein {
    fn measure(&self) -> f64 {
        self.sampler.area()
    }
}

impl Parametrization for Geometry {
    fn domain(&self) -> [[f64; 2]; 2] {
        [[0.0, PI], [0.0, TAU]]
    }

    fn point(&self, u: f64, v: f64) -> [f64; 3] {
        let (su, cu) = u.sin_cos();
        let (sv, cv) = v.sin_cos();
        let c2 = cu * cu;
        let c3 = c2 * cu;
        let c4 = c2 * c2;
        let c5 = c4 * cu;
        let c6 = c4 * c2;
        let c7 = c6 * cu;
        let x = -2.0 / 15.0
            * cu
            * (3.0 * cv - 30.0 * su + 90.0 * c4 * su - 60.0 * c6 * su + 5.0 * cu * cv * su);
        let y = -1.0 / 15.0
            * su
            * (3.0 * cv - 3.0 * c2 * cv - 48.0 * c4 * cv + 48.0 * c6 * cv - 60.0 * su
                + 5.0 * cu * cv * su
                - 5.0 * c3 * cv * su
                - 80.0 * c5 * cv * su
                + 80.0 * c7 * cv * su);
        let z = 2.0 / 15.0 * (3.0 + 5.0 * cu * su) * sv;
        [x, y, z]
    }
}

impl Parametrization for Klein {
    fn domain(&self) -> [[f64; 2]; 2] {
        Geometry.domain()
    }

    fn point(&self, u: f64, v: f64) -> [f64; 3] {
        Geometry.point(u, v)
    }

    fn area_element(&self, u: f64, v: f64) -> f64 {
        Geometry.area_element(u, v)
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    fn gap(a: [f64; 3], b: [f64; 3]) -> f64 {
        a.iter()
            .zip(b)
            .map(|(x, y)| (x - y).powi(2))
            .sum::<f64>()
            .sqrt()
    }

    #[test]
    fn immersion_respects_the_gluing() {
        for i in 0..50 {
            let v = 0.13 * i as f64;
            for u in [0.0, 0.4, 1.7, 2.9] {
                assert!(gap(Geometry.point(u + PI, v), Geometry.point(u, PI - v)) < 1e-13);
                assert!(gap(Geometry.point(u, v + TAU), Geometry.point(u, v)) < 1e-13);
            }
            // Not the other flips one might guess.
            assert!(gap(Geometry.point(PI, 1.0), Geometry.point(0.0, -1.0)) > 0.5);
            assert!(gap(Geometry.point(PI, 1.0), Geometry.point(0.0, 1.0)) > 0.4);
        }
    }

    #[test]
    fn bounding_box_of_the_unit_immersion() {
        let mut lo = [f64::INFINITY; 3];
        let mut hi = [f64::NEG_INFINITY; 3];
        for i in 0..200 {
            for j in 0..200 {
                let p = Geometry.point(PI * i as f64 / 200.0, TAU * j as f64 / 200.0);
                for c in 0..3 {
                    lo[c] = lo[c].min(p[c]);
                    hi[c] = hi[c].max(p[c]);
                }
            }
        }
        // |z| ≤ 11/15: the paper's start (2.0, 1.2, -1.03) is off the surface.
        assert!((hi[2] - 11.0 / 15.0).abs() < 1e-3 && (lo[2] + 11.0 / 15.0).abs() < 1e-3);
        assert!(hi[0] < 1.83 && lo[0] > -1.52 && lo[1] > -1e-9 && hi[1] < 4.21);
    }

    #[test]
    fn paper_points_project() {
        let k = Klein::paper();
        // Start: 0.95 off the surface; the closest point is at (0.7625, 3.8258).
        let start = k.project([2.0, 1.2, -1.03]);
        assert!((start[0] - 0.7625).abs() < 1e-3 && (start[1] - 3.8258).abs() < 1e-3);
        assert!((gap(k.embed(&start), [2.0, 1.2, -1.03]) - 0.9536).abs() < 1e-3);
        // The hole's centre (0, 1.3, 0.8) is 0.19 off the surface, so the ball of
        // radius 0.5 around it punctures it, around (0.5534, 1.1219).
        let hole = k.project([0.0, 1.3, 0.8]);
        assert!((hole[0] - 0.5534).abs() < 1e-3 && (hole[1] - 1.1219).abs() < 1e-3);
        assert!((gap(k.embed(&hole), [0.0, 1.3, 0.8]) - 0.1902).abs() < 1e-3);
    }

    #[test]
    fn extent_is_the_diameter() {
        let k = Klein::paper();
        let mut far = 0.0_f64;
        // u-translations are isometries, v-translations (but by π) are not.
        for i in 0..60 {
            let a = [0.0, TAU * i as f64 / 60.0];
            for j in 0..=120 {
                for l in 0..120 {
                    let b = [PI * j as f64 / 120.0, TAU * l as f64 / 120.0];
                    far = far.max(k.distance(&a, &b));
                }
            }
        }
        let extent = k.maximum_extent();
        assert!(
            far <= extent + 1e-12 && far > extent - 1e-12,
            "{far} vs {extent}"
        );
        let [a, b] = [[0.0, FRAC_PI_2], [FRAC_PI_2, 1.5 * PI]];
        assert!((k.distance(&a, &b) - extent).abs() < 1e-12);
    }

    #[test]
    fn enforce_bounds_flips_across_the_seam() {
        let k = Klein::paper();
        let mut s = [PI + 0.25, 1.0];
        k.enforce_bounds(&mut s);
        assert!((s[0] - 0.25).abs() < 1e-15 && (s[1] - (PI - 1.0)).abs() < 1e-15);
        let mut s = [-0.25, 3.0];
        k.enforce_bounds(&mut s);
        assert!((s[0] - (PI - 0.25)).abs() < 1e-15 && (s[1] - (PI - 3.0)).abs() < 1e-15);
        let mut s = [2.0 * PI + 0.25, -1.0];
        k.enforce_bounds(&mut s);
        assert!((s[0] - 0.25).abs() < 1e-14 && (s[1] - (TAU - 1.0)).abs() < 1e-15);
    }

    #[test]
    fn numeric_area_is_stable() {
        let coarse = AreaSampler::with_resolution(&Geometry, 128).area();
        let fine = AreaSampler::new(&Geometry).area();
        assert!((coarse / fine - 1.0).abs() < 1e-6, "{coarse} vs {fine}");
    }
}
