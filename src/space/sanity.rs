//! Reusable consistency checks for [`StateSpace`] implementations (and their
//! [`Measure`]).
//!
//! [`check_space`] tests the metric axioms, interpolation, sampling, bounds and the
//! coordinate round trip on random states; [`check_gluing`] tests that states a space
//! identifies (across a seam, by a full period) really are the same state. Both return
//! the first failure as a message naming the states and numbers involved.
//!
//! ```
//! use pathmodes::space::{Torus, sanity};
//! let torus = Torus::paper();
//! sanity::check_space(&torus, 7, 200).unwrap();
//! let tau = std::f64::consts::TAU;
//! sanity::check_gluing(&torus, &[(vec![0.0, 1.0], vec![tau, 1.0], 0.0)], 1e-12).unwrap();
//! // A pair that is not identified fails, with the distance found.
//! assert!(sanity::check_gluing(&torus, &[(vec![0.0, 1.0], vec![1.0, 1.0], 0.0)], 1e-12).is_err());
//! ```

use crate::space::{Measure, PlannerRng, StateSpace};
use rand::{RngExt, SeedableRng};

/// Relative tolerance of the checks, as a fraction of the space's maximum extent.
pub const RELATIVE_TOLERANCE: f64 = 1e-9;

/// Fail with a message unless `ok`.
macro_rules! ensure {
    ($ok:expr, $($message:tt)+) => {{
        let ok: bool = $ok;
        if !ok {
            return Err(format!($($message)+));
        }
    }};
}

/// Check `space` on `trials` random triples of states drawn with `seed`.
///
/// With `tol = 1e-9 · maximum_extent` (see [`RELATIVE_TOLERANCE`]), it checks:
///
/// - the extent and measure are finite and positive, `dimension` matches `coordinates`;
/// - uniform samples satisfy the bounds and are left alone by `enforce_bounds`;
/// - distances are finite, `d ≥ 0`, `d(a, a) ≤ tol`, `d(a, b) = d(b, a)`,
///   `d(a, c) ≤ d(a, b) + d(b, c)` and `d ≤ maximum_extent`, each within `tol`;
/// - `interpolate(a, b, 0)` is at distance 0 from `a` and `interpolate(a, b, 1)` from
///   `b`; for `t` in {¼, ½, ¾, random}, `m = interpolate(a, b, t)` is in bounds with
///   `d(a, m) = t·d(a, b)` and `d(m, b) = (1 - t)·d(a, b)`;
/// - `enforce_bounds` brings far-out coordinates (shifted by many extents) into bounds
///   and is idempotent;
/// - `sample_near(a, r)` is in bounds and within `r` of `a`, for small and large `r`;
/// - `state_from_coordinates(coordinates(a))` is `a` up to rounding; a wrong count or a NaN is rejected.
pub fn check_space<S: Measure>(space: &S, seed: u64, trials: usize) -> Result<(), String> {
    let kind = space.kind();
    let extent = space.maximum_extent();
    let measure = space.measure();
    ensure!(
        extent.is_finite() && extent > 0.0,
        "{kind}: maximum_extent is {extent}"
    );
    ensure!(
        measure.is_finite() && measure > 0.0,
        "{kind}: measure is {measure}"
    );
    let tol = RELATIVE_TOLERANCE * extent;
    let mut rng = PlannerRng::seed_from_u64(seed);
    for trial in 0..trials {
        let a = sample(space, &mut rng, trial)?;
        let b = sample(space, &mut rng, trial)?;
        let c = sample(space, &mut rng, trial)?;
        check_metric(space, [&a, &b, &c], tol, trial)?;
        check_interpolation(space, &a, &b, rng.random(), tol, trial)?;
        check_far_bounds(space, &a, &mut rng, trial)?;
        check_near(space, &a, &mut rng, tol, trial)?;
        check_coordinates(space, &a, trial)?;
    }
    Ok(())
}

/// Check that each `(a, b, distance)` of `pairs`, given by coordinates (possibly outside
/// the canonical range), is at `distance` after `enforce_bounds`, within `tolerance`.
///
/// Both states must come out in bounds and stay put under a second `enforce_bounds`.
/// Pairs with `distance == 0` must also embed to the same 3-D point (within
/// `tolerance` times the size of the point), so that the gluing agrees with the
/// picture.
pub fn check_gluing<S: StateSpace>(
    space: &S,
    pairs: &[(Vec<f64>, Vec<f64>, f64)],
    tolerance: f64,
) -> Result<(), String> {
    let kind = space.kind();
    for (i, (ca, cb, expected)) in pairs.iter().enumerate() {
        let mut states = Vec::with_capacity(2);
        for c in [ca, cb] {
            let mut s = space
                .state_from_coordinates(c)
                .map_err(|e| format!("{kind}: gluing pair {i}: {c:?} rejected: {e}"))?;
            space.enforce_bounds(&mut s);
            ensure!(
                space.satisfies_bounds(&s),
                "{kind}: gluing pair {i}: {c:?} enforced to {s:?}, which is out of bounds"
            );
            let mut again = s.clone();
            space.enforce_bounds(&mut again);
            ensure!(
                again == s,
                "{kind}: gluing pair {i}: enforce_bounds not idempotent on {c:?}: {s:?} then {again:?}"
            );
            states.push(s);
        }
        let d = space.distance(&states[0], &states[1]);
        ensure!(
            (d - expected).abs() <= tolerance,
            "{kind}: gluing pair {i}: {ca:?} ~> {:?} and {cb:?} ~> {:?} are at distance {d}, expected {expected} ± {tolerance}",
            states[0],
            states[1]
        );
        if *expected == 0.0 {
            let (p, q) = (space.embed(&states[0]), space.embed(&states[1]));
            let gap = p
                .iter()
                .zip(q)
                .map(|(x, y)| (x - y).powi(2))
                .sum::<f64>()
                .sqrt();
            let size = p.iter().map(|x| x * x).sum::<f64>().sqrt();
            ensure!(
                gap <= tolerance * (1.0 + size),
                "{kind}: gluing pair {i}: {ca:?} and {cb:?} are identified but embed to {p:?} and {q:?}"
            );
        }
    }
    Ok(())
}

/// A uniform sample, checked to be in bounds and fixed by `enforce_bounds`.
fn sample<S: StateSpace>(
    space: &S,
    rng: &mut PlannerRng,
    trial: usize,
) -> Result<S::State, String> {
    let kind = space.kind();
    let s = space.sample_uniform(rng);
    ensure!(
        space.satisfies_bounds(&s),
        "{kind}: trial {trial}: uniform sample {s:?} is out of bounds"
    );
    let mut e = s.clone();
    space.enforce_bounds(&mut e);
    ensure!(
        e == s,
        "{kind}: trial {trial}: enforce_bounds moved the in-bounds sample {s:?} to {e:?}"
    );
    Ok(s)
}

fn check_metric<S: StateSpace>(
    space: &S,
    [a, b, c]: [&S::State; 3],
    tol: f64,
    trial: usize,
) -> Result<(), String> {
    let kind = space.kind();
    let extent = space.maximum_extent();
    let (ab, ba, bc, ac) = (
        space.distance(a, b),
        space.distance(b, a),
        space.distance(b, c),
        space.distance(a, c),
    );
    for (d, x, y) in [(ab, a, b), (bc, b, c), (ac, a, c)] {
        ensure!(
            d.is_finite() && d >= 0.0,
            "{kind}: trial {trial}: d({x:?}, {y:?}) = {d}"
        );
        ensure!(
            d <= extent + tol,
            "{kind}: trial {trial}: d({x:?}, {y:?}) = {d} exceeds the maximum extent {extent}"
        );
    }
    let aa = space.distance(a, a);
    ensure!(
        aa.abs() <= tol,
        "{kind}: trial {trial}: d(a, a) = {aa} for a = {a:?}"
    );
    ensure!(
        (ab - ba).abs() <= tol,
        "{kind}: trial {trial}: asymmetric: d(a, b) = {ab}, d(b, a) = {ba} for a = {a:?}, b = {b:?}"
    );
    ensure!(
        ac <= ab + bc + tol,
        "{kind}: trial {trial}: triangle inequality fails: d(a, c) = {ac} > d(a, b) + d(b, c) = {ab} + {bc} for a = {a:?}, b = {b:?}, c = {c:?}"
    );
    Ok(())
}

fn check_interpolation<S: StateSpace>(
    space: &S,
    a: &S::State,
    b: &S::State,
    random_t: f64,
    tol: f64,
    trial: usize,
) -> Result<(), String> {
    let kind = space.kind();
    let ab = space.distance(a, b);
    let start = space.interpolate(a, b, 0.0);
    let d0 = space.distance(a, &start);
    ensure!(
        d0 <= tol,
        "{kind}: trial {trial}: interpolate(a, b, 0) = {start:?} is {d0} from a = {a:?}"
    );
    let end = space.interpolate(a, b, 1.0);
    let d1 = space.distance(&end, b);
    ensure!(
        d1 <= tol,
        "{kind}: trial {trial}: interpolate(a, b, 1) = {end:?} is {d1} from b = {b:?} (a = {a:?})"
    );
    for t in [0.0, 0.25, 0.5, 0.75, random_t, 1.0] {
        let m = space.interpolate(a, b, t);
        ensure!(
            space.satisfies_bounds(&m),
            "{kind}: trial {trial}: interpolate({a:?}, {b:?}, {t}) = {m:?} is out of bounds"
        );
        let (am, mb) = (space.distance(a, &m), space.distance(&m, b));
        ensure!(
            (am - t * ab).abs() <= tol && (mb - (1.0 - t) * ab).abs() <= tol,
            "{kind}: trial {trial}: m = interpolate(a, b, {t}) = {m:?} for a = {a:?}, b = {b:?}: d(a, m) = {am}, d(m, b) = {mb}, expected {} and {} (d(a, b) = {ab})",
            t * ab,
            (1.0 - t) * ab
        );
    }
    Ok(())
}

fn check_far_bounds<S: StateSpace>(
    space: &S,
    a: &S::State,
    rng: &mut PlannerRng,
    trial: usize,
) -> Result<(), String> {
    let kind = space.kind();
    let extent = space.maximum_extent();
    let far: Vec<f64> = space
        .coordinates(a)
        .iter()
        .map(|c| c + rng.random_range(-10.0..10.0) * extent)
        .collect();
    let mut s = space.state_from_coordinates(&far).map_err(|e| {
        format!("{kind}: trial {trial}: state_from_coordinates({far:?}) failed: {e}")
    })?;
    space.enforce_bounds(&mut s);
    ensure!(
        space.satisfies_bounds(&s),
        "{kind}: trial {trial}: enforce_bounds({far:?}) = {s:?} is out of bounds"
    );
    let mut again = s.clone();
    space.enforce_bounds(&mut again);
    ensure!(
        again == s,
        "{kind}: trial {trial}: enforce_bounds not idempotent: {far:?} -> {s:?} -> {again:?}"
    );
    Ok(())
}

fn check_near<S: StateSpace>(
    space: &S,
    a: &S::State,
    rng: &mut PlannerRng,
    tol: f64,
    trial: usize,
) -> Result<(), String> {
    let kind = space.kind();
    let extent = space.maximum_extent();
    for radius in [1e-3 * extent, rng.random::<f64>() * extent, 2.0 * extent] {
        let s = space.sample_near(a, radius, rng);
        let d = space.distance(a, &s);
        ensure!(
            space.satisfies_bounds(&s),
            "{kind}: trial {trial}: sample_near({a:?}, {radius}) = {s:?} is out of bounds"
        );
        ensure!(
            d <= radius + tol,
            "{kind}: trial {trial}: sample_near({a:?}, {radius}) = {s:?} is {d} away"
        );
    }
    Ok(())
}

fn check_coordinates<S: StateSpace>(space: &S, a: &S::State, trial: usize) -> Result<(), String> {
    let kind = space.kind();
    let c = space.coordinates(a);
    ensure!(
        c.len() == space.dimension(),
        "{kind}: trial {trial}: {} coordinates for dimension {}",
        c.len(),
        space.dimension()
    );
    match space.state_from_coordinates(&c) {
        // Up to rounding: a space may store states differently from its coordinates.
        Ok(back) => ensure!(
            space.distance(&back, a) <= 1e-12 * space.maximum_extent(),
            "{kind}: trial {trial}: {a:?} -> {c:?} -> {back:?}"
        ),
        Err(e) => {
            return Err(format!(
                "{kind}: trial {trial}: state_from_coordinates({c:?}) failed: {e}"
            ));
        }
    }
    let mut longer = c.clone();
    longer.push(0.0);
    ensure!(
        space.state_from_coordinates(&longer).is_err(),
        "{kind}: state_from_coordinates accepted {} coordinates",
        longer.len()
    );
    if let Some(first) = c.first() {
        let mut nan = c.clone();
        nan[0] = f64::NAN;
        ensure!(
            space.state_from_coordinates(&nan).is_err(),
            "{kind}: state_from_coordinates accepted {nan:?} (from {first})"
        );
    }
    Ok(())
}
