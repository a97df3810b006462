//! The sphere of radius `r` with the great-circle metric.

use super::area::wrap_pi;
use super::{Parametrization, Point2, point2_from};
use crate::error::{Error, Result};
use crate::space::{PlannerRng, StateSpace};
use rand::RngExt;
use std::f64::consts::{PI, TAU};

/// The sphere of radius `r` in spherical coordinates `(θ, φ)`: azimuth `θ ∈ [-π, π)`,
/// polar angle `φ ∈ [0, π]`, embedded as `(r sinφ cosθ, r sinφ sinθ, r cosφ)`.
///
/// Unlike the other surfaces, distance is the great-circle distance (`r` times the angle
/// between the two points) and interpolation follows the great circle (slerp).
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::Sphere;
/// let s = Sphere::paper();
/// let north = [0.0, 0.0];
/// let equator = [1.0, std::f64::consts::FRAC_PI_2];
/// assert!((s.distance(&north, &equator) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// assert!((s.maximum_extent() - std::f64::consts::PI).abs() < 1e-12);
/// assert!((s.measure() - 4.0 * std::f64::consts::PI).abs() < 1e-12);
/// let [theta, phi] = s.project([0.5, 0.7, -0.5]);
/// assert!((theta - 0.9505).abs() < 1e-4 && (phi - 2.0973).abs() < 1e-4);
/// assert!(Sphere::new(0.0).is_err());
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct Sphere {
    radius: f64,
}

impl Sphere {
    /// The sphere of the given radius; fails unless the radius is finite and positive.
    pub fn new(radius: f64) -> Result<Self> {
        if !radius.is_finite() || radius <= 0.0 {
            return Err(Error::InvalidProblem {
                message: format!("sphere radius is {radius}; need a finite number > 0"),
            });
        }
        Ok(Self { radius })
    }

    /// The unit sphere of the paper.
    pub fn paper() -> Self {
        Self { radius: 1.0 }
    }

    /// The radius.
    pub fn radius(&self) -> f64 {
        self.radius
    }

    /// The state whose point is the central projection of `p` onto the sphere (exact).
    /// The origin maps to the north pole.
    pub fn project(&self, p: [f64; 3]) -> Point2 {
        from_direction(p)
    }

    /// The unit vector of a state.
    #[inline]
    fn direction(s: &Point2) -> [f64; 3] {
        let (st, ct) = s[0].sin_cos();
        let (sp, cp) = s[1].sin_cos();
        [sp * ct, sp * st, cp]
    }

    /// The unit vector along increasing `φ` at a state (tangent, orthogonal to it).
    #[inline]
    fn meridian(s: &Point2) -> [f64; 3] {
        let (st, ct) = s[0].sin_cos();
        let (sp, cp) = s[1].sin_cos();
        [cp * ct, cp * st, -sp]
    }
}

/// The state in canonical range of a (not necessarily unit) direction.
#[inline]
fn from_direction([x, y, z]: [f64; 3]) -> Point2 {
    let theta = y.atan2(x);
    [if theta >= PI { -PI } else { theta }, x.hypot(y).atan2(z)]
}

impl StateSpace for Sphere {
    type State = Point2;

    fn kind(&self) -> &'static str {
        "sphere"
    }

    fn dimension(&self) -> usize {
        2
    }

    fn distance(&self, a: &Point2, b: &Point2) -> f64 {
        // Vincenty's formula: accurate for near and for antipodal points alike.
        let (s1, c1) = a[1].sin_cos();
        let (s2, c2) = b[1].sin_cos();
        let (sd, cd) = (b[0] - a[0]).sin_cos();
        let across = s2 * sd;
        let along = s1 * c2 - c1 * s2 * cd;
        let cosine = c1 * c2 + s1 * s2 * cd;
        self.radius * (across * across + along * along).sqrt().atan2(cosine)
    }

    fn interpolate(&self, a: &Point2, b: &Point2, t: f64) -> Point2 {
        if t == 0.0 {
            let mut s = *a;
            self.enforce_bounds(&mut s);
            return s;
        }
        let pa = Self::direction(a);
        let pb = Self::direction(b);
        let dot = pa[0] * pb[0] + pa[1] * pb[1] + pa[2] * pb[2];
        let w = [
            pb[0] - dot * pa[0],
            pb[1] - dot * pa[1],
            pb[2] - dot * pa[2],
        ];
        let wn = (w[0] * w[0] + w[1] * w[1] + w[2] * w[2]).sqrt();
        let p = if wn > 1e-12 {
            // Slerp: rotate a toward b in their common plane.
            let (s, c) = (t * wn.atan2(dot)).sin_cos();
            [
                c * pa[0] + s * w[0] / wn,
                c * pa[1] + s * w[1] / wn,
                c * pa[2] + s * w[2] / wn,
            ]
        } else if dot > 0.0 {
            // (Nearly) the same point: any chord is as good as the arc.
            [
                pa[0] + t * (pb[0] - pa[0]),
                pa[1] + t * (pb[1] - pa[1]),
                pa[2] + t * (pb[2] - pa[2]),
            ]
        } else {
            // Antipodal: every great circle is shortest; take the meridian through a.
            let e = Self::meridian(a);
            let (s, c) = (t * PI).sin_cos();
            [
                c * pa[0] + s * e[0],
                c * pa[1] + s * e[1],
                c * pa[2] + s * e[2],
            ]
        };
        from_direction(p)
    }

    fn sample_uniform(&self, rng: &mut PlannerRng) -> Point2 {
        // Archimedes: the height cos φ of a uniform point is uniform in [-1, 1].
        let theta = rng.random_range(-PI..PI);
        let phi = (1.0 - 2.0 * rng.random::<f64>()).acos();
        [theta, phi]
    }

    fn sample_near(&self, near: &Point2, distance: f64, rng: &mut PlannerRng) -> Point2 {
        // Uniform in the spherical cap of angular radius α around `near`: 1 - cos β is
        // uniform in [0, 1 - cos α], i.e. sin(β/2) = √U sin(α/2).
        let alpha = (distance / self.radius).clamp(0.0, PI);
        let beta = 2.0 * (rng.random::<f64>().sqrt() * (0.5 * alpha).sin()).asin();
        let psi = rng.random_range(0.0..TAU);
        let n = Self::direction(near);
        let e1 = Self::meridian(near);
        let e2 = [-near[0].sin(), near[0].cos(), 0.0];
        let (sb, cb) = beta.sin_cos();
        let (sp, cp) = psi.sin_cos();
        let p: [f64; 3] = std::array::from_fn(|i| cb * n[i] + sb * (cp * e1[i] + sp * e2[i]));
        from_direction(p)
    }

    fn maximum_extent(&self) -> f64 {
        PI * self.radius
    }

    fn measure(&self) -> f64 {
        4.0 * PI * self.radius * self.radius
    }

    fn enforce_bounds(&self, s: &mut Point2) {
        let mut theta = s[0];
        let mut phi = s[1];
        if !(0.0..=PI).contains(&phi) {
            // Going over a pole continues down the opposite meridian.
            phi = phi.rem_euclid(TAU);
            if phi > PI {
                phi = TAU - phi;
                theta += PI;
            }
        }
        *s = [wrap_pi(theta), phi];
    }

    fn satisfies_bounds(&self, s: &Point2) -> bool {
        (-PI..PI).contains(&s[0]) && (0.0..=PI).contains(&s[1])
    }

    fn embed(&self, s: &Point2) -> [f64; 3] {
        Self::direction(s).map(|c| self.radius * c)
    }

    fn coordinates(&self, s: &Point2) -> Vec<f64> {
        s.to_vec()
    }

    fn state_from_coordinates(&self, c: &[f64]) -> Result<Point2> {
        point2_from(self.kind(), c)
    }
}

impl Parametrization for Sphere {
    fn domain(&self) -> [[f64; 2]; 2] {
        [[-PI, PI], [0.0, PI]]
    }

    fn point(&self, u: f64, v: f64) -> [f64; 3] {
        self.embed(&[u, v])
    }

    fn area_element(&self, _u: f64, v: f64) -> f64 {
        self.radius * self.radius * v.sin()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::surface::AreaSampler;

    #[test]
    fn paper_start_converts_both_ways() {
        let s = Sphere::paper();
        let [theta, phi] = s.project([0.5, 0.7, -0.5]);
        assert!((theta - 0.950_546_840_812_075_1).abs() < 1e-12, "{theta}");
        assert!((phi - 2.097_306_136_766_966).abs() < 1e-12, "{phi}");
        let p = s.embed(&[theta, phi]);
        let n = (0.99f64).sqrt();
        for (a, b) in p.iter().zip([0.5, 0.7, -0.5]) {
            assert!((a - b / n).abs() < 1e-12);
        }
    }

    #[test]
    fn poles_and_antipodes() {
        let s = Sphere::new(2.0).unwrap();
        let north = [0.3, 0.0];
        let south = [-2.0, PI];
        assert!((s.distance(&north, &south) - 2.0 * PI).abs() < 1e-12);
        let m = s.interpolate(&north, &south, 0.5);
        assert!((s.distance(&north, &m) - PI).abs() < 1e-12);
        let a = [1.0, 1.0];
        let b = [1.0 - PI, PI - 1.0];
        assert!((s.distance(&a, &b) - 2.0 * PI).abs() < 1e-9);
        let q = s.interpolate(&a, &b, 0.25);
        assert!((s.distance(&a, &q) - 0.5 * PI).abs() < 1e-9);
    }

    #[test]
    fn enforce_bounds_crosses_poles() {
        let s = Sphere::paper();
        let mut x = [0.5, -0.25];
        s.enforce_bounds(&mut x);
        assert!((x[0] - (0.5 - PI)).abs() < 1e-15 && (x[1] - 0.25).abs() < 1e-15);
        let mut y = [3.0, PI + 0.5];
        s.enforce_bounds(&mut y);
        assert!((y[0] - (3.0 - PI)).abs() < 1e-15 && (y[1] - (PI - 0.5)).abs() < 1e-15);
    }

    #[test]
    fn numeric_area_matches_closed_form() {
        let s = Sphere::new(1.5).unwrap();
        let sampler = AreaSampler::new(&s);
        assert!((sampler.area() / s.measure() - 1.0).abs() < 1e-9);
    }
}
