//! The sphere of radius `r` with the great-circle metric.

use super::{Parametrization, point2_from};
use crate::error::{Error, Result};
use crate::space::{Measure, PlannerRng, StateSpace, Tolerances};
use rand::RngExt;
use std::f64::consts::{PI, TAU};

/// The sphere of radius `r` in spherical coordinates `(θ, φ)`: azimuth `θ ∈ [-π, π)`,
/// polar angle `φ ∈ [0, π]`, embedded as `(r sinφ cosθ, r sinφ sinθ, r cosφ)`.
///
/// Unlike the other surfaces, distance is the great-circle distance (`r` times the angle
/// between the two points) and interpolation follows the great circle (slerp). A state is
/// a [`SpherePoint`], a unit vector: distances then cost one `atan2` instead of six
/// trigonometric calls, and the planner computes millions of them. Problem and result
/// files still use `(θ, φ)`.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::space::{Sphere, SpherePoint};
/// let s = Sphere::paper();
/// let north = SpherePoint::from_angles(0.0, 0.0);
/// let equator = SpherePoint::from_angles(1.0, std::f64::consts::FRAC_PI_2);
/// assert!((s.distance(&north, &equator) - std::f64::consts::FRAC_PI_2).abs() < 1e-12);
/// assert!((s.maximum_extent() - std::f64::consts::PI).abs() < 1e-12);
/// assert!((s.measure() - 4.0 * std::f64::consts::PI).abs() < 1e-12);
/// let [theta, phi] = s.project([0.5, 0.7, -0.5]).angles();
/// assert!((theta - 0.9505).abs() < 1e-4 && (phi - 2.0973).abs() < 1e-4);
/// assert!(Sphere::new(0.0).is_err());
/// ```
/// A point of a sphere, stored as the unit vector from the centre.
///
/// ```
/// use pathmodes::space::SpherePoint;
/// let p = SpherePoint::from_angles(0.9505, 2.0973);
/// let [theta, phi] = p.angles();
/// assert!((theta - 0.9505).abs() < 1e-12 && (phi - 2.0973).abs() < 1e-12);
/// assert!((p.direction().iter().map(|c| c * c).sum::<f64>() - 1.0).abs() < 1e-12);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct SpherePoint([f64; 3]);

impl SpherePoint {
    /// The point at azimuth `theta` and polar angle `phi`.
    pub fn from_angles(theta: f64, phi: f64) -> Self {
        let (st, ct) = theta.sin_cos();
        let (sp, cp) = phi.sin_cos();
        Self([sp * ct, sp * st, cp])
    }

    /// The point in the direction of `p` (the origin maps to the north pole).
    pub fn from_direction(p: [f64; 3]) -> Self {
        let n = norm(p);
        if n > 0.0 && n.is_finite() {
            Self(p.map(|c| c / n))
        } else {
            Self([0.0, 0.0, 1.0])
        }
    }

    /// The unit vector.
    pub fn direction(&self) -> [f64; 3] {
        self.0
    }

    /// `[θ, φ]`: azimuth in `[-π, π)`, polar angle in `[0, π]`.
    pub fn angles(&self) -> [f64; 2] {
        let [x, y, z] = self.0;
        let theta = y.atan2(x);
        [if theta >= PI { -PI } else { theta }, x.hypot(y).atan2(z)]
    }
}

#[inline]
fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

#[inline]
fn norm(a: [f64; 3]) -> f64 {
    dot(a, a).sqrt()
}

#[inline]
fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

/// A unit vector orthogonal to `a` (for antipodal interpolation).
fn orthogonal(a: [f64; 3]) -> [f64; 3] {
    let helper = if a[2].abs() < 0.9 {
        [0.0, 0.0, 1.0]
    } else {
        [1.0, 0.0, 0.0]
    };
    let c = cross(a, helper);
    let n = norm(c);
    c.map(|x| x / n)
}

/// The sphere of radius `r`; see the module documentation.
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

    /// The state in the direction of the 3-D point `p` (its closest surface point).
    pub fn project(&self, p: [f64; 3]) -> SpherePoint {
        SpherePoint::from_direction(p)
    }
}

impl StateSpace for Sphere {
    type State = SpherePoint;

    fn kind(&self) -> &'static str {
        "sphere"
    }

    fn dimension(&self) -> usize {
        2
    }

    fn distance(&self, a: &SpherePoint, b: &SpherePoint) -> f64 {
        // atan2(|a × b|, a · b): accurate for near and antipodal points alike.
        self.radius * norm(cross(a.0, b.0)).atan2(dot(a.0, b.0))
    }

    fn interpolate(&self, a: &SpherePoint, b: &SpherePoint, t: f64) -> SpherePoint {
        if t == 0.0 {
            return *a;
        }
        if t == 1.0 {
            return *b;
        }
        let (pa, pb) = (a.0, b.0);
        let d = dot(pa, pb);
        let w = [pb[0] - d * pa[0], pb[1] - d * pa[1], pb[2] - d * pa[2]];
        let wn = norm(w);
        if wn > 1e-12 {
            // Slerp: rotate a toward b in their common plane.
            let (s, c) = (t * wn.atan2(d)).sin_cos();
            SpherePoint::from_direction(std::array::from_fn(|i| c * pa[i] + s * w[i] / wn))
        } else if d > 0.0 {
            // (Nearly) the same point: the chord is as good as the arc.
            SpherePoint::from_direction(std::array::from_fn(|i| pa[i] + t * (pb[i] - pa[i])))
        } else {
            // Antipodal: every great circle is shortest; take a fixed one.
            let e = orthogonal(pa);
            let (s, c) = (t * PI).sin_cos();
            SpherePoint::from_direction(std::array::from_fn(|i| c * pa[i] + s * e[i]))
        }
    }

    fn sample_uniform(&self, rng: &mut PlannerRng) -> SpherePoint {
        // Archimedes: the height cos φ of a uniform point is uniform in [-1, 1].
        let theta = rng.random_range(-PI..PI);
        let phi = (1.0 - 2.0 * rng.random::<f64>()).acos();
        SpherePoint::from_angles(theta, phi)
    }

    fn sample_near(&self, near: &SpherePoint, distance: f64, rng: &mut PlannerRng) -> SpherePoint {
        // Uniform in the spherical cap of angular radius α around `near`: 1 - cos β is
        // uniform in [0, 1 - cos α], i.e. sin(β/2) = √U sin(α/2).
        let alpha = (distance / self.radius).clamp(0.0, PI);
        let beta = 2.0 * (rng.random::<f64>().sqrt() * (0.5 * alpha).sin()).asin();
        let psi = rng.random_range(0.0..TAU);
        let n = near.0;
        let e1 = orthogonal(n);
        let e2 = cross(n, e1);
        let (sb, cb) = beta.sin_cos();
        let (sp, cp) = psi.sin_cos();
        SpherePoint::from_direction(std::array::from_fn(|i| {
            cb * n[i] + sb * (cp * e1[i] + sp * e2[i])
        }))
    }

    fn maximum_extent(&self) -> f64 {
        PI * self.radius
    }

    /// The paper's absolute ε = 0.3 and ε_E = 0.01: its table was measured with them.
    fn default_tolerances(&self, _by_keypoints: bool) -> Tolerances {
        Tolerances::PAPER
    }

    fn enforce_bounds(&self, s: &mut SpherePoint) {
        // Renormalize only when needed, so that in-bounds states stay bit-identical.
        if !self.satisfies_bounds(s) {
            *s = SpherePoint::from_direction(s.0);
        }
    }

    fn satisfies_bounds(&self, s: &SpherePoint) -> bool {
        (norm(s.0) - 1.0).abs() < 1e-9
    }

    fn embed(&self, s: &SpherePoint) -> [f64; 3] {
        s.0.map(|c| self.radius * c)
    }

    fn coordinates(&self, s: &SpherePoint) -> Vec<f64> {
        s.angles().to_vec()
    }

    fn state_from_coordinates(&self, c: &[f64]) -> Result<SpherePoint> {
        let [theta, phi] = point2_from(self.kind(), c)?;
        Ok(SpherePoint::from_angles(theta, phi))
    }
}

impl Measure for Sphere {
    fn measure(&self) -> f64 {
        4.0 * PI * self.radius * self.radius
    }
}

impl Parametrization for Sphere {
    fn domain(&self) -> [[f64; 2]; 2] {
        [[-PI, PI], [0.0, PI]]
    }

    fn point(&self, u: f64, v: f64) -> [f64; 3] {
        self.embed(&SpherePoint::from_angles(u, v))
    }

    fn area_element(&self, _u: f64, v: f64) -> f64 {
        self.radius * self.radius * v.sin()
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::space::surface::AreaSampler;

    fn at(theta: f64, phi: f64) -> SpherePoint {
        SpherePoint::from_angles(theta, phi)
    }

    #[test]
    fn paper_start_converts_both_ways() {
        let s = Sphere::paper();
        let [theta, phi] = s.project([0.5, 0.7, -0.5]).angles();
        assert!((theta - 0.950_546_840_812_075_1).abs() < 1e-12, "{theta}");
        assert!((phi - 2.097_306_136_766_966).abs() < 1e-12, "{phi}");
        let p = s.embed(&at(theta, phi));
        let n = (0.99f64).sqrt();
        for (a, b) in p.iter().zip([0.5, 0.7, -0.5]) {
            assert!((a - b / n).abs() < 1e-12);
        }
    }

    #[test]
    fn poles_and_antipodes() {
        let s = Sphere::new(2.0).unwrap();
        let north = at(0.3, 0.0);
        let south = at(-2.0, PI);
        assert!((s.distance(&north, &south) - 2.0 * PI).abs() < 1e-12);
        let m = s.interpolate(&north, &south, 0.5);
        assert!((s.distance(&north, &m) - PI).abs() < 1e-12);
        let a = at(1.0, 1.0);
        let b = at(1.0 - PI, PI - 1.0);
        assert!((s.distance(&a, &b) - 2.0 * PI).abs() < 1e-9);
        let q = s.interpolate(&a, &b, 0.25);
        assert!((s.distance(&a, &q) - 0.5 * PI).abs() < 1e-9);
    }

    #[test]
    fn coordinates_cross_poles() {
        let s = Sphere::paper();
        let x = s.state_from_coordinates(&[0.5, -0.25]).unwrap();
        let [theta, phi] = x.angles();
        assert!((theta - (0.5 - PI)).abs() < 1e-12 && (phi - 0.25).abs() < 1e-12);
        let y = s.state_from_coordinates(&[3.0, PI + 0.5]).unwrap();
        let [theta, phi] = y.angles();
        assert!((theta - (3.0 - PI)).abs() < 1e-12 && (phi - (PI - 0.5)).abs() < 1e-12);
    }

    #[test]
    fn numeric_area_matches_closed_form() {
        let s = Sphere::new(1.5).unwrap();
        let sampler = AreaSampler::new(&s);
        assert!((sampler.area() / s.measure() - 1.0).abs() < 1e-9);
    }
}
