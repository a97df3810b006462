//! Hausdorff distance between paths, on densely interpolated points.

use crate::space::StateSpace;

/// How two paths are compared for equivalence.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, serde::Serialize, serde::Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Equivalence {
    /// The symmetric Hausdorff distance `max(h(A, B), h(B, A))`: a true metric on paths,
    /// so "closer than ε" means every point of each path is near the other.
    #[default]
    Symmetric,
    /// The original code's looser test, `min(h(A, B), h(B, A))`: a path that stays near
    /// part of another counts as the same, which merges more (and can merge distinct
    /// modes that share a long stretch).
    MinDirected,
}

/// Points along `path` with consecutive points at most `step` apart (end points kept).
pub fn densify<S: StateSpace>(space: &S, path: &[S::State], step: f64) -> Vec<S::State> {
    let mut out = Vec::with_capacity(path.len() * 2);
    if let Some(first) = path.first() {
        out.push(first.clone());
    }
    for w in path.windows(2) {
        let d = space.distance(&w[0], &w[1]);
        let n = (d / step).ceil().max(1.0) as usize;
        for k in 1..=n {
            out.push(space.interpolate(&w[0], &w[1], k as f64 / n as f64));
        }
    }
    out
}

/// Directed Hausdorff distance `h(A, B) = max_a min_b d(a, b)`, stopping early once it is
/// known to be at least `cutoff` (it then returns a value ≥ `cutoff`).
pub fn directed_hausdorff<S: StateSpace>(
    space: &S,
    a: &[S::State],
    b: &[S::State],
    cutoff: f64,
) -> f64 {
    let mut worst = 0.0f64;
    // Visit the points of `a` in bisection order: paths with shared end points diverge in
    // the middle, so the cutoff is usually reached after a few points.
    for p in BisectionOrder::new(a.len()).map(|i| &a[i]) {
        let mut best = f64::INFINITY;
        for q in b {
            let d = space.distance(p, q);
            if d < best {
                best = d;
                if best <= worst {
                    break; // cannot raise the maximum
                }
            }
        }
        worst = worst.max(best);
        if worst >= cutoff {
            return worst;
        }
    }
    worst
}

/// An upper bound on the Hausdorff distance between two curves with common end points,
/// in `O(|a| + |b|)`: the largest distance met while walking both point sequences from
/// start to end, each step advancing whichever side keeps the pair closer (a monotone
/// matching, so the bound holds for the Fréchet distance and hence the Hausdorff
/// distance).
///
/// ```
/// use pathmodes::modes::{densify, frechet_upper_bound};
/// use pathmodes::space::Plane;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let a = densify(&plane, &[[0.0, 0.0], [4.0, 0.0]], 0.01);
/// let b = densify(&plane, &[[0.0, 0.0], [2.0, 0.5], [4.0, 0.0]], 0.01);
/// let bound = frechet_upper_bound(&plane, &a, &b);
/// assert!(bound >= 0.5 - 1e-9 && bound < 0.52);
/// ```
pub fn frechet_upper_bound<S: StateSpace>(space: &S, a: &[S::State], b: &[S::State]) -> f64 {
    if a.is_empty() || b.is_empty() {
        return f64::INFINITY;
    }
    let (mut i, mut j) = (0, 0);
    let mut worst = space.distance(&a[0], &b[0]);
    while i + 1 < a.len() || j + 1 < b.len() {
        let step_a = (i + 1 < a.len()).then(|| space.distance(&a[i + 1], &b[j]));
        let step_b = (j + 1 < b.len()).then(|| space.distance(&a[i], &b[j + 1]));
        let d = match (step_a, step_b) {
            (Some(da), Some(db)) if da <= db => {
                i += 1;
                da
            }
            (_, Some(db)) => {
                j += 1;
                db
            }
            (Some(da), None) => {
                i += 1;
                da
            }
            (None, None) => break,
        };
        worst = worst.max(d);
    }
    worst
}

/// Indices `0..n` with the middle first, then the quarter points, and so on.
struct BisectionOrder {
    queue: std::collections::VecDeque<(usize, usize)>,
    ends: [Option<usize>; 2],
}

impl BisectionOrder {
    fn new(n: usize) -> Self {
        let mut queue = std::collections::VecDeque::new();
        if n > 2 {
            queue.push_back((0, n - 1));
        }
        let ends = match n {
            0 => [None, None],
            1 => [Some(0), None],
            _ => [Some(0), Some(n - 1)],
        };
        Self { queue, ends }
    }
}

impl Iterator for BisectionOrder {
    type Item = usize;

    fn next(&mut self) -> Option<usize> {
        while let Some((lo, hi)) = self.queue.pop_front() {
            if hi - lo >= 2 {
                let mid = (lo + hi) / 2;
                self.queue.push_back((lo, mid));
                self.queue.push_back((mid, hi));
                return Some(mid);
            }
        }
        self.ends.iter_mut().find_map(Option::take)
    }
}

/// Hausdorff distance of the chosen kind between two densified paths, exact below
/// `cutoff` (a value ≥ `cutoff` means "at least `cutoff`").
///
/// ```
/// use pathmodes::modes::{Equivalence, densify, hausdorff};
/// use pathmodes::space::Plane;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let a = densify(&plane, &[[0.0, 0.0], [4.0, 0.0]], 0.01);
/// let b = densify(&plane, &[[0.0, 1.0], [4.0, 1.0]], 0.01);
/// let h = hausdorff(&plane, &a, &b, Equivalence::Symmetric, f64::INFINITY);
/// assert!((h - 1.0).abs() < 1e-9);
/// ```
pub fn hausdorff<S: StateSpace>(
    space: &S,
    a: &[S::State],
    b: &[S::State],
    kind: Equivalence,
    cutoff: f64,
) -> f64 {
    match kind {
        Equivalence::Symmetric => {
            let ab = directed_hausdorff(space, a, b, cutoff);
            if ab >= cutoff {
                return ab;
            }
            ab.max(directed_hausdorff(space, b, a, cutoff))
        }
        Equivalence::MinDirected => {
            let ab = directed_hausdorff(space, a, b, f64::INFINITY);
            ab.min(directed_hausdorff(space, b, a, ab))
        }
    }
}

/// The positions of a rigid body along a path, or `None` for spaces without positions
/// (see [`StateSpace::position`]).
pub(crate) fn positions<S: StateSpace>(space: &S, path: &[S::State]) -> Option<Vec<[f64; 3]>> {
    path.iter().map(|s| space.position(s)).collect()
}

/// The paths of the keypoints (see [`StateSpace::keypoints`]) along `path`: one track per
/// keypoint, each with one point per state; `None` for spaces without keypoints. For a
/// pose space the one track is [`positions`].
pub(crate) fn keypoint_tracks<S: StateSpace>(
    space: &S,
    path: &[S::State],
) -> Option<Vec<Vec<[f64; 3]>>> {
    let mut points = Vec::new();
    let mut tracks: Vec<Vec<[f64; 3]>> = Vec::new();
    for (i, s) in path.iter().enumerate() {
        points.clear();
        space.keypoints(s, &mut points);
        if i == 0 {
            tracks = vec![Vec::with_capacity(path.len()); points.len()];
        }
        if points.is_empty() || points.len() != tracks.len() {
            return None;
        }
        for (track, p) in tracks.iter_mut().zip(&points) {
            track.push(*p);
        }
    }
    (!tracks.is_empty()).then_some(tracks)
}

/// The largest [`point_hausdorff`] of `kind` between the matching tracks of `a` and `b`
/// (keypoint by keypoint), exact up to `cutoff`: two paths are within ε when every
/// keypoint's two polylines are. Stops at the first track above `cutoff`.
pub(crate) fn tracks_hausdorff(
    a: &[Vec<[f64; 3]>],
    b: &[Vec<[f64; 3]>],
    kind: Equivalence,
    cutoff: f64,
) -> f64 {
    let mut worst = 0.0f64;
    for (ta, tb) in a.iter().zip(b) {
        worst = worst.max(point_hausdorff(ta, tb, kind, cutoff));
        if worst > cutoff {
            break;
        }
    }
    worst
}

/// The Hausdorff distance of `kind` between two point sequences in R³, exact up to
/// `cutoff` (above it, some value above `cutoff`).
pub(crate) fn point_hausdorff(
    a: &[[f64; 3]],
    b: &[[f64; 3]],
    kind: Equivalence,
    cutoff: f64,
) -> f64 {
    // As `directed_hausdorff`: bisection order, and an inner loop that stops once the
    // point cannot raise the maximum (squared distances throughout).
    let cutoff2 = cutoff * cutoff;
    let directed = |a: &[[f64; 3]], b: &[[f64; 3]]| {
        let mut worst2 = 0.0f64;
        for p in BisectionOrder::new(a.len()).map(|i| &a[i]) {
            let mut best2 = f64::INFINITY;
            for q in b {
                let d2 = (p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2);
                if d2 < best2 {
                    best2 = d2;
                    if best2 <= worst2 {
                        break;
                    }
                }
            }
            worst2 = worst2.max(best2);
            if worst2 > cutoff2 {
                break;
            }
        }
        worst2.sqrt()
    };
    let ab = directed(a, b);
    match kind {
        Equivalence::Symmetric if ab > cutoff => ab,
        Equivalence::Symmetric => ab.max(directed(b, a)),
        Equivalence::MinDirected => ab.min(directed(b, a)),
    }
}

#[cfg(test)]
mod tests {
    use super::BisectionOrder;

    #[test]
    fn bisection_order_visits_every_index_once() {
        for n in 0..40 {
            let mut seen: Vec<usize> = BisectionOrder::new(n).collect();
            seen.sort_unstable();
            assert_eq!(seen, (0..n).collect::<Vec<_>>(), "n = {n}");
        }
    }
}
