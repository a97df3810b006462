//! The Möbius strip with the flat coordinate metric.

use super::area::{wrap_counting, wrap_difference};
use super::{AreaSampler, Parametrization, Point2, point2_from};
use crate::error::{Error, Result};
use crate::space::{Measure, PlannerRng, StateSpace, Tolerances};
use rand::RngExt;
use std::f64::consts::{PI, TAU};

/// Tries of the rejection step in [`Mobius::sample_near`] before it clamps instead.
const NEAR_TRIES: usize = 32;

/// The Möbius strip of the given radius and half-width `w`, in coordinates
/// `u ∈ [0, 2π)` around the strip and `v ∈ [-w, w]` across it, embedded as
/// `(R' cos u, R' sin u, v sin(u/2))` with `R' = radius + v cos(u/2)`.
///
/// The seam glues `(u + 2π, v)` to `(u, -v)`; distance is Euclidean in the coordinates,
/// taken over both sides of the seam. The strip has a boundary, so `v` is clamped.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Mobius;
/// let m = Mobius::paper();
/// let tau = std::f64::consts::TAU;
/// // Crossing the seam flips v: (2π - 0.1, 0.3) is next to (0.1, -0.3).
/// assert!((m.distance(&[tau - 0.1, 0.3], &[0.1, -0.3]) - 0.2).abs() < 1e-12);
/// assert!((m.distance(&[tau - 0.1, 0.3], &[0.1, 0.3]) - 0.2f64.hypot(0.6)).abs() < 1e-12);
/// let pi = std::f64::consts::PI;
/// assert!((m.maximum_extent() - (pi + 0.25 / pi)).abs() < 1e-12);
/// assert!(Mobius::new(1.0, 1.5).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Mobius {
    geometry: Geometry,
    sampler: AreaSampler,
}

/// The embedding, separate from the sampler built from it.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Geometry {
    radius: f64,
    half_width: f64,
}

impl Mobius {
    /// The strip of the given radius and half-width; fails unless
    /// `0 < half_width < radius` and `half_width ≤ π` (finite).
    ///
    /// A strip at least as wide as its radius would pass through its own axis; one
    /// wider than π has a different diameter formula (see
    /// [`maximum_extent`](StateSpace::maximum_extent)).
    pub fn new(radius: f64, half_width: f64) -> Result<Self> {
        let valid = radius.is_finite()
            && half_width.is_finite()
            && 0.0 < half_width
            && half_width < radius
            && half_width <= PI;
        if !valid {
            return Err(Error::InvalidProblem {
                message: format!(
                    "Möbius strip radius {radius}, half-width {half_width}: need finite numbers with 0 < half-width < radius and half-width ≤ π"
                ),
            });
        }
        let geometry = Geometry { radius, half_width };
        Ok(Self {
            geometry,
            sampler: AreaSampler::new(&geometry),
        })
    }

    /// The strip of the paper: radius 1, half-width 0.5.
    pub fn paper() -> Self {
        Self::new(1.0, 0.5).expect("the paper's Möbius strip is valid")
    }

    /// The radius of the centre circle.
    pub fn radius(&self) -> f64 {
        self.geometry.radius
    }

    /// The half-width `w`.
    pub fn half_width(&self) -> f64 {
        self.geometry.half_width
    }

    /// The state whose point is closest to `p` (grid search and refinement).
    pub fn project(&self, p: [f64; 3]) -> Point2 {
        let mut s = self.geometry.closest_parameter(p);
        self.enforce_bounds(&mut s);
        s
    }

    /// The offsets from `a` to the two nearest images of `b`: the one with `|du| ≤ π`
    /// and its neighbour across the seam (with `v` flipped).
    #[inline]
    fn offsets(a: &Point2, b: &Point2) -> ([f64; 2], [f64; 2]) {
        let raw = b[0] - a[0];
        let du = wrap_difference(raw, TAU);
        let flipped = ((raw - du) / TAU).round() as i64 % 2 != 0;
        let vb = if flipped { -b[1] } else { b[1] };
        let step = if du >= 0.0 { TAU } else { -TAU };
        ([du, vb - a[1]], [du - step, -vb - a[1]])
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

impl StateSpace for Mobius {
    type State = Point2;

    fn kind(&self) -> &'static str {
        "mobius"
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
        self.sampler.sample(&self.geometry, rng)
    }

    /// Uniform in the disc of radius `distance` around `near` (in the universal cover),
    /// by rejection of points beyond the boundary; after 32 misses, the last point is
    /// clamped onto the boundary instead.
    fn sample_near(&self, near: &Point2, distance: f64, rng: &mut PlannerRng) -> Point2 {
        let mut centre = *near;
        self.enforce_bounds(&mut centre);
        let w = self.geometry.half_width;
        let mut s = centre;
        for _ in 0..NEAR_TRIES {
            let angle = rng.random_range(0.0..TAU);
            let rho = distance * rng.random::<f64>().sqrt();
            let (sa, ca) = angle.sin_cos();
            s = [centre[0] + rho * ca, centre[1] + rho * sa];
            if s[1].abs() <= w {
                break;
            }
        }
        self.enforce_bounds(&mut s);
        s
    }

    /// The diameter `π + w²/π`, reached between `(0, w)` and `(π + w²/π, w)`, where the
    /// direct segment and the one across the seam are equally long.
    fn maximum_extent(&self) -> f64 {
        let w = self.geometry.half_width;
        PI + w * w / PI
    }

    /// The paper's absolute ε = 0.3 and ε_E = 0.01: its table was measured with them.
    fn default_tolerances(&self, _by_keypoints: bool) -> Tolerances {
        Tolerances::PAPER
    }

    fn enforce_bounds(&self, s: &mut Point2) {
        let (u, k) = wrap_counting(s[0], TAU);
        let v = if k % 2 != 0 { -s[1] } else { s[1] };
        let w = self.geometry.half_width;
        *s = [u, v.clamp(-w, w)];
    }

    fn satisfies_bounds(&self, s: &Point2) -> bool {
        let w = self.geometry.half_width;
        (0.0..TAU).contains(&s[0]) && (-w..=w).contains(&s[1])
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

impl Measure for Mobius {
    fn measure(&self) -> f64 {
        self.sampler.area()
    }
}

impl Parametrization for Geometry {
    fn domain(&self) -> [[f64; 2]; 2] {
        [[0.0, TAU], [-self.half_width, self.half_width]]
    }

    fn point(&self, u: f64, v: f64) -> [f64; 3] {
        let (su, cu) = u.sin_cos();
        let (sh, ch) = (0.5 * u).sin_cos();
        let ring = self.radius + v * ch;
        [ring * cu, ring * su, v * sh]
    }

    /// `∂p/∂u ⟂ ∂p/∂v`, `|∂p/∂v| = 1`, `|∂p/∂u|² = R'² + v²/4`.
    fn area_element(&self, u: f64, v: f64) -> f64 {
        (self.radius + v * (0.5 * u).cos()).hypot(0.5 * v)
    }
}

impl Parametrization for Mobius {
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

    fn close(a: [f64; 3], b: [f64; 3]) -> bool {
        a.iter().zip(b).all(|(x, y)| (x - y).abs() < 1e-12)
    }

    #[test]
    fn embedding_respects_the_seam() {
        let m = Mobius::paper();
        for v in [-0.5, -0.2, 0.0, 0.3, 0.5] {
            for u in [0.0, 1.0, 4.0] {
                assert!(close(m.geometry.point(u + TAU, v), m.geometry.point(u, -v)));
            }
        }
    }

    #[test]
    fn analytic_area_element_matches_differences() {
        let g = Mobius::paper().geometry;
        struct Numeric(Geometry);
        impl Parametrization for Numeric {
            fn domain(&self) -> [[f64; 2]; 2] {
                self.0.domain()
            }
            fn point(&self, u: f64, v: f64) -> [f64; 3] {
                self.0.point(u, v)
            }
        }
        for (u, v) in [(0.0, 0.5), (1.0, -0.3), (3.0, 0.1), (5.5, -0.5)] {
            assert!((g.area_element(u, v) - Numeric(g).area_element(u, v)).abs() < 1e-8);
        }
    }

    #[test]
    fn extent_is_the_diameter() {
        // Brute force over a grid of pairs (by symmetry a can stay at u = 0).
        let m = Mobius::paper();
        let w = m.half_width();
        let mut far = 0.0_f64;
        for i in 0..=40 {
            let a = [0.0, -w + 2.0 * w * i as f64 / 40.0];
            for j in 0..=400 {
                for k in 0..=40 {
                    let b = [TAU * j as f64 / 401.0, -w + 2.0 * w * k as f64 / 40.0];
                    far = far.max(m.distance(&a, &b));
                }
            }
        }
        let extent = m.maximum_extent();
        // The maximum is a kink (two equal candidates), so the grid misses it at first order.
        assert!(
            far <= extent + 1e-12 && far > extent - 1e-2,
            "{far} vs {extent}"
        );
        let [a, b] = [[0.0, w], [PI + w * w / PI, w]];
        assert!((m.distance(&a, &b) - extent).abs() < 1e-12);
    }

    #[test]
    fn enforce_bounds_flips_across_the_seam() {
        let m = Mobius::paper();
        let mut s = [TAU + 0.5, 0.25];
        m.enforce_bounds(&mut s);
        assert!((s[0] - 0.5).abs() < 1e-15 && s[1] == -0.25);
        let mut s = [-2.0 * TAU - 0.5, 0.25];
        m.enforce_bounds(&mut s);
        assert!((s[0] - (TAU - 0.5)).abs() < 1e-14 && s[1] == -0.25);
        let mut s = [1.0, 0.75];
        m.enforce_bounds(&mut s);
        assert_eq!(s, [1.0, 0.5]);
    }

    #[test]
    fn project_inverts_embed() {
        let m = Mobius::paper();
        for s in [[0.0, 0.0], [1.0, 0.4], [3.5, -0.3], [6.2, 0.45]] {
            let q = m.project(m.embed(&s));
            assert!(m.distance(&q, &s) < 1e-9, "{s:?} -> {q:?}");
        }
    }
}
