//! Parametrized surfaces and area-uniform sampling of their parameter domain.
//!
//! A [`Parametrization`] maps a parameter rectangle `(u, v)` into 3-D. Drawing `(u, v)`
//! uniformly in the rectangle over-samples where the surface is compressed (the inner
//! ring of a torus, say); [`AreaSampler`] corrects this by rejection, so that samples are
//! uniform with respect to surface area.

use super::Point2;
use crate::space::PlannerRng;
use rand::RngExt;
use std::f64::consts::TAU;

/// Step of the central differences in [`Parametrization::area_element`].
const DIFFERENCE_STEP: f64 = 1e-5;

/// A smooth map from a parameter rectangle `(u, v)` to a surface in 3-D.
///
/// ```
/// use pathmodes::space::surface::Parametrization;
/// /// The cylinder of radius 2 and height 1.
/// struct Cylinder;
/// impl Parametrization for Cylinder {
///     fn domain(&self) -> [[f64; 2]; 2] {
///         [[0.0, std::f64::consts::TAU], [0.0, 1.0]]
///     }
///     fn point(&self, u: f64, v: f64) -> [f64; 3] {
///         [2.0 * u.cos(), 2.0 * u.sin(), v]
///     }
/// }
/// // The default area element uses central differences: here |∂p/∂u × ∂p/∂v| = 2.
/// assert!((Cylinder.area_element(1.0, 0.5) - 2.0).abs() < 1e-8);
/// let [u, v] = Cylinder.closest_parameter([0.0, 5.0, 0.25]);
/// assert!((u - std::f64::consts::FRAC_PI_2).abs() < 1e-6 && (v - 0.25).abs() < 1e-6);
/// ```
pub trait Parametrization {
    /// The parameter rectangle `[[u_min, u_max], [v_min, v_max]]`.
    fn domain(&self) -> [[f64; 2]; 2];

    /// The point of the surface at parameters `(u, v)`.
    fn point(&self, u: f64, v: f64) -> [f64; 3];

    /// The area element `|∂p/∂u × ∂p/∂v|` at `(u, v)`.
    ///
    /// The default uses central differences of [`point`](Self::point) (relative error
    /// about 1e-10); override it where the surface has a closed form.
    fn area_element(&self, u: f64, v: f64) -> f64 {
        let h = DIFFERENCE_STEP;
        let pu = sub(self.point(u + h, v), self.point(u - h, v));
        let pv = sub(self.point(u, v + h), self.point(u, v - h));
        norm(cross(pu, pv)) / (4.0 * h * h)
    }

    /// The parameters of the surface point closest to `p`: a grid search over the domain,
    /// then a compass search refining to about 1e-12.
    ///
    /// The refinement is unconstrained, so the result may lie slightly outside the
    /// domain; a state space brings it back with its `enforce_bounds`.
    fn closest_parameter(&self, p: [f64; 3]) -> Point2 {
        const GRID: usize = 256;
        let [[u0, u1], [v0, v1]] = self.domain();
        let (hu, hv) = ((u1 - u0) / GRID as f64, (v1 - v0) / GRID as f64);
        let gap = |u: f64, v: f64| squared_norm(sub(self.point(u, v), p));
        let mut best = ([u0, v0], f64::INFINITY);
        for i in 0..=GRID {
            for j in 0..=GRID {
                let q = [u0 + i as f64 * hu, v0 + j as f64 * hv];
                let g = gap(q[0], q[1]);
                if g < best.1 {
                    best = (q, g);
                }
            }
        }
        let ([mut u, mut v], mut g) = best;
        let (mut su, mut sv) = (hu, hv);
        while su > 1e-12 * (u1 - u0) || sv > 1e-12 * (v1 - v0) {
            let moves = [(su, 0.0), (-su, 0.0), (0.0, sv), (0.0, -sv)];
            match moves
                .iter()
                .map(|&(du, dv)| (u + du, v + dv))
                .map(|(a, b)| (a, b, gap(a, b)))
                .find(|&(_, _, h)| h < g)
            {
                Some((a, b, h)) => (u, v, g) = (a, b, h),
                None => (su, sv) = (su / 2.0, sv / 2.0),
            }
        }
        [u, v]
    }
}

/// Area-uniform rejection sampling in the parameter domain of a [`Parametrization`].
///
/// A proposal `(u, v)` uniform in the domain rectangle is accepted with probability
/// `area_element(u, v) / bound`, where `bound` is the largest area element found on a
/// fine grid (refined locally), times a safety margin of [`MARGIN`](Self::MARGIN).
/// The sampler also integrates the area element over the domain, giving the surface's
/// total area.
///
/// ```
/// use pathmodes::space::surface::{AreaSampler, Parametrization};
/// use pathmodes::space::PlannerRng;
/// use rand::SeedableRng;
/// /// The upper hemisphere over (azimuth, polar angle), area element sin(v).
/// struct Hemisphere;
/// impl Parametrization for Hemisphere {
///     fn domain(&self) -> [[f64; 2]; 2] {
///         [[0.0, std::f64::consts::TAU], [0.0, std::f64::consts::FRAC_PI_2]]
///     }
///     fn point(&self, u: f64, v: f64) -> [f64; 3] {
///         [v.sin() * u.cos(), v.sin() * u.sin(), v.cos()]
///     }
///     fn area_element(&self, _u: f64, v: f64) -> f64 {
///         v.sin()
///     }
/// }
/// let sampler = AreaSampler::new(&Hemisphere);
/// assert!((sampler.area() - std::f64::consts::TAU).abs() < 1e-4);
/// let mut rng = PlannerRng::seed_from_u64(1);
/// // Half of the hemisphere's area lies above height 1/2.
/// let n = 20_000;
/// let high = (0..n)
///     .filter(|_| Hemisphere.point(0.0, sampler.sample(&Hemisphere, &mut rng)[1])[2] > 0.5)
///     .count();
/// assert!((high as f64 / n as f64 - 0.5).abs() < 0.02);
/// ```
#[derive(Clone, Debug, PartialEq)]
pub struct AreaSampler {
    domain: [[f64; 2]; 2],
    bound: f64,
    area: f64,
}

impl AreaSampler {
    /// Grid cells per axis used to find the bound and to integrate the area.
    pub const RESOLUTION: usize = 256;

    /// Factor by which the bound exceeds the largest area element found.
    pub const MARGIN: f64 = 1.02;

    /// A sampler for `surface`, with [`RESOLUTION`](Self::RESOLUTION) cells per axis.
    pub fn new<P: Parametrization + ?Sized>(surface: &P) -> Self {
        Self::with_resolution(surface, Self::RESOLUTION)
    }

    /// A sampler for `surface`, scanning `resolution` cells per axis (at least 2).
    ///
    /// The bound is the largest area element on the `(resolution + 1)²` grid nodes,
    /// refined by a local climb; the area is the midpoint rule on `resolution²` and on
    /// `(resolution / 2)²` cells, Richardson-extrapolated (exact to rounding for smooth
    /// periodic area elements, fourth order otherwise).
    pub fn with_resolution<P: Parametrization + ?Sized>(surface: &P, resolution: usize) -> Self {
        let n = resolution.max(2);
        let domain = surface.domain();
        let [[u0, u1], [v0, v1]] = domain;
        let (hu, hv) = ((u1 - u0) / n as f64, (v1 - v0) / n as f64);
        let mut peak = ([u0, v0], 0.0_f64);
        for i in 0..=n {
            for j in 0..=n {
                let (u, v) = (u0 + i as f64 * hu, v0 + j as f64 * hv);
                let node = surface.area_element(u, v);
                if node > peak.1 {
                    peak = ([u, v], node);
                }
            }
        }
        let peak = refine_peak(surface, domain, peak, [hu, hv]);
        let (fine, coarse) = (
            midpoint(surface, domain, n),
            midpoint(surface, domain, n / 2),
        );
        Self {
            domain,
            bound: peak * Self::MARGIN,
            area: (4.0 * fine - coarse) / 3.0,
        }
    }

    /// The parameter rectangle samples are drawn from.
    pub fn domain(&self) -> [[f64; 2]; 2] {
        self.domain
    }

    /// The rejection bound on the area element.
    pub fn bound(&self) -> f64 {
        self.bound
    }

    /// The total area of the surface (numerical integral of the area element).
    pub fn area(&self) -> f64 {
        self.area
    }

    /// The fraction of proposals accepted on average.
    pub fn acceptance(&self) -> f64 {
        let [[u0, u1], [v0, v1]] = self.domain;
        self.area / (self.bound * (u1 - u0) * (v1 - v0))
    }

    /// Parameters `(u, v)` drawn uniformly with respect to the area of `surface`, in
    /// `[u_min, u_max) × [v_min, v_max)`. `surface` must be the one the sampler was
    /// built for.
    pub fn sample<P: Parametrization + ?Sized>(&self, surface: &P, rng: &mut PlannerRng) -> Point2 {
        let [[u0, u1], [v0, v1]] = self.domain;
        loop {
            let (u, v) = (rng.random_range(u0..u1), rng.random_range(v0..v1));
            if rng.random::<f64>() * self.bound < surface.area_element(u, v) {
                return [u, v];
            }
        }
    }
}

/// The midpoint rule for the area element on `n × n` cells.
fn midpoint<P: Parametrization + ?Sized>(
    surface: &P,
    [[u0, u1], [v0, v1]]: [[f64; 2]; 2],
    n: usize,
) -> f64 {
    let (hu, hv) = ((u1 - u0) / n as f64, (v1 - v0) / n as f64);
    let mut sum = 0.0;
    for i in 0..n {
        for j in 0..n {
            sum += surface.area_element(u0 + (i as f64 + 0.5) * hu, v0 + (j as f64 + 0.5) * hv);
        }
    }
    sum * hu * hv
}

/// Climb from the best grid node to the nearby local maximum of the area element.
fn refine_peak<P: Parametrization + ?Sized>(
    surface: &P,
    [[u0, u1], [v0, v1]]: [[f64; 2]; 2],
    ([mut u, mut v], mut best): (Point2, f64),
    [mut su, mut sv]: [f64; 2],
) -> f64 {
    for _ in 0..200 {
        let moves = [(su, 0.0), (-su, 0.0), (0.0, sv), (0.0, -sv)];
        let better = moves
            .iter()
            .map(|&(du, dv)| ((u + du).clamp(u0, u1), (v + dv).clamp(v0, v1)))
            .map(|(a, b)| (a, b, surface.area_element(a, b)))
            .find(|&(_, _, e)| e > best);
        match better {
            Some((a, b, e)) => (u, v, best) = (a, b, e),
            None => (su, sv) = (su / 2.0, sv / 2.0),
        }
    }
    best
}

/// `d` reduced modulo `period` into `[-period/2, period/2]` (cheap when already there).
#[inline]
pub(super) fn wrap_difference(d: f64, period: f64) -> f64 {
    if d.abs() <= 0.5 * period {
        d
    } else {
        d - period * (d / period).round()
    }
}

/// An angle reduced into `[0, 2π)`, untouched (and cheap) when already there.
#[inline]
pub(super) fn wrap_angle(x: f64) -> f64 {
    if (0.0..TAU).contains(&x) {
        x
    } else {
        super::wrap_two_pi(x)
    }
}

/// `x` reduced into `[0, period)` and the number of periods taken off (`x = w + k·period`),
/// for seams that flip the other coordinate on odd `k`.
#[inline]
pub(super) fn wrap_counting(x: f64, period: f64) -> (f64, i64) {
    if (0.0..period).contains(&x) {
        return (x, 0);
    }
    let k = (x / period).floor();
    let mut w = x - k * period;
    let mut k = k as i64;
    if w >= period {
        w -= period;
        k += 1;
    }
    if w < 0.0 {
        w += period;
        k -= 1;
    }
    (w, k)
}

fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

fn squared_norm(a: [f64; 3]) -> f64 {
    a[0] * a[0] + a[1] * a[1] + a[2] * a[2]
}

fn norm(a: [f64; 3]) -> f64 {
    squared_norm(a).sqrt()
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    #[test]
    fn wrapping_helpers() {
        assert_eq!(wrap_difference(0.5, TAU), 0.5);
        assert!((wrap_difference(TAU - 0.5, TAU) + 0.5).abs() < 1e-15);
        assert!((wrap_difference(-3.0 * TAU + 0.25, TAU) - 0.25).abs() < 1e-14);
        assert_eq!(wrap_angle(1.0), 1.0);
        assert!((wrap_angle(-1.0) - (TAU - 1.0)).abs() < 1e-15);
        assert_eq!(wrap_counting(1.0, PI), (1.0, 0));
        let (w, k) = wrap_counting(-0.5, PI);
        assert!((w - (PI - 0.5)).abs() < 1e-15 && k == -1);
        let (w, k) = wrap_counting(2.0 * PI + 0.5, PI);
        assert!((w - 0.5).abs() < 1e-14 && k == 2);
        let (w, k) = wrap_counting(-1e-18, PI);
        assert!((0.0..PI).contains(&w) && (k == -1 || (k == 0 && w == 0.0)));
    }
}
