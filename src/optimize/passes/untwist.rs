//! The untwist pass: straightens the orientation of a rigid body along its path.

use super::improves;
use crate::optimize::{Pass, PassContext};
use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// Re-interpolate the orientation along pieces of the path, keeping every position, for
/// spaces whose states are poses ([`StateSpace::with_rotation_of`]; other spaces are left
/// alone and 0 is returned).
///
/// For a piece `path[i..=j]`, vertex `k` keeps its position and gets the orientation a
/// fraction `s_k` along the shortest rotation from `path[i]` to `path[j]`, with `s_k` the
/// fraction of the piece's positional arc length before `k` (so the body turns at a
/// constant rate per distance travelled). In a metric that adds translation and weighted
/// rotation (SE(2), SE(3)) this makes the piece's rotation cost the angle between its end
/// orientations, its minimum: turns out and back, and whole windings (θ going once round
/// 2π), disappear. The new piece replaces the old one when it is cheaper (by more than
/// [`MIN_GAIN`](super::MIN_GAIN)) and every new vertex and segment is valid.
///
/// Pieces are tried top-down, as in [`reduce`](super::reduce)'s bisection: the whole
/// path first; a piece that gains but collides (the body must turn somewhere in
/// particular, e.g. before a slot) is split at its middle vertex and both halves are
/// tried. A piece with nothing to gain is not split (its rotation is already
/// geodesic, so its halves are too), which makes the pass cost almost nothing on
/// converged paths.
///
/// The positions do not move, so the edit is local in the sense of
/// [`within_deviation`](super::within_deviation) (which measures positions for pose
/// spaces) and needs no deviation test. Other passes straighten rotation only together
/// with positions, and so only within the allowed deviation: a piece of path that turns
/// by 2 rad and back is unwound by them a little at a time, which is slow and also fools
/// the convergence test (each iteration gains less than ε_E). Returns the number of
/// pieces replaced.
///
/// ```
/// use pathmodes::optimize::passes::untwist;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Se2;
/// use pathmodes::validity::AlwaysValid;
/// let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, 0.5).unwrap();
/// let (start, goal) = ([1.0, 5.0, 0.0], [9.0, 5.0, 0.0]);
/// let p = Problem::new("free", se2, AlwaysValid, start, goal, PlannerParams::default())
///     .unwrap();
/// // Turning out to 1.5 rad and back on the way.
/// let mut path = vec![start, [3.0, 5.0, 1.0], [5.0, 5.0, 1.5], [7.0, 5.0, 0.7], goal];
/// assert_eq!(untwist(&p, &mut path), 1);
/// assert!(path.iter().all(|s| s[2] == 0.0));
/// assert!((p.path_cost(&path) - 8.0).abs() < 1e-12);
/// ```
pub fn untwist<S: StateSpace>(problem: &Problem<S>, path: &mut Path<S>) -> usize {
    let n = path.len();
    if n < 3 || problem.space.with_rotation_of(&path[0], &path[0]).is_none() {
        return 0;
    }
    let mut replaced = 0;
    let mut stack = vec![(0, n - 1)];
    while let Some((i, j)) = stack.pop() {
        if j < i + 2 {
            continue;
        }
        match try_piece(problem, path, i, j) {
            Outcome::Replaced => replaced += 1,
            Outcome::NoGain => {}
            Outcome::Invalid => {
                let mid = (i + j) / 2;
                // Depth first, start side first (the stack is last in, first out).
                stack.push((mid, j));
                stack.push((i, mid));
            }
        }
    }
    replaced
}

/// The [`untwist`] pass's options.
#[derive(Clone, Debug, PartialEq)]
pub struct Untwist {
    /// Whether to run it (it is a no-op outside pose spaces anyway): it straightens the
    /// body's orientation along the path without moving its positions.
    pub enabled: bool,
}

impl Default for Untwist {
    fn default() -> Self {
        Self { enabled: true }
    }
}

impl Pass for Untwist {
    fn run<S: StateSpace>(&self, cx: &mut PassContext<'_, S>, path: &mut Path<S>) -> usize {
        if self.enabled {
            untwist(cx.problem, path)
        } else {
            0
        }
    }
}

enum Outcome {
    Replaced,
    NoGain,
    Invalid,
}

/// Try the re-interpolated orientation on `path[i..=j]`.
fn try_piece<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    i: usize,
    j: usize,
) -> Outcome {
    let space = &problem.space;
    let positions: Option<Vec<[f64; 3]>> = path[i..=j].iter().map(|s| space.position(s)).collect();
    let Some(positions) = positions else {
        return Outcome::NoGain;
    };
    let mut cum = Vec::with_capacity(positions.len());
    let mut total = 0.0;
    cum.push(0.0);
    for w in positions.windows(2) {
        let d = (0..3)
            .map(|c| (w[1][c] - w[0][c]).powi(2))
            .sum::<f64>()
            .sqrt();
        total += d;
        cum.push(total);
    }
    let count = (j - i) as f64;
    let mut piece = Vec::with_capacity(j - i + 1);
    piece.push(path[i].clone());
    for k in 1..j - i {
        let s = if total > 0.0 {
            cum[k] / total
        } else {
            k as f64 / count
        };
        let turned = space.interpolate(&path[i], &path[j], s);
        match space.with_rotation_of(&path[i + k], &turned) {
            Some(state) => piece.push(state),
            None => return Outcome::NoGain,
        }
    }
    piece.push(path[j].clone());
    let cost = |p: &[S::State]| -> f64 { p.windows(2).map(|w| space.distance(&w[0], &w[1])).sum() };
    if !improves(cost(&piece), cost(&path[i..=j])) {
        return Outcome::NoGain;
    }
    let valid = (1..piece.len()).all(|k| {
        (k == piece.len() - 1 || problem.is_valid(&piece[k]))
            && problem.check_motion(&piece[k - 1], &piece[k])
    });
    if !valid {
        return Outcome::Invalid;
    }
    path.splice(i..=j, piece);
    Outcome::Replaced
}

#[cfg(test)]
mod tests {
    use super::super::fixtures::{world, zigzag};
    use super::*;
    use crate::problem::PlannerParams;
    use crate::space::Se2;
    use std::f64::consts::{PI, TAU};

    #[test]
    fn leaves_spaces_without_rotation_alone() {
        let p = world();
        let mut path = zigzag();
        assert_eq!(untwist(&p, &mut path), 0);
        assert_eq!(path, zigzag());
    }

    #[test]
    fn removes_a_full_winding() {
        let se2 = Se2::new([[0.0, 10.0], [0.0, 10.0]], 0.0, 0.5).unwrap();
        // Valid everywhere but in a band where the heading must stay within 1 rad of 0.
        let band = |s: &[f64; 3]| !(s[0] > 4.0 && s[0] < 4.5) || s[2].abs() < 1.0;
        let (start, goal) = ([1.0, 5.0, 0.0], [9.0, 5.0, 0.0]);
        let p = Problem::new("band", se2, band, start, goal, PlannerParams::default()).unwrap();
        let mut path = vec![start];
        for k in 1..16 {
            let x = 1.0 + 0.5 * k as f64;
            // One full turn before the band, none in it.
            let theta = if x < 4.0 {
                (x / 4.0 * TAU + PI).rem_euclid(TAU) - PI
            } else {
                0.0
            };
            path.push([x, 5.0, theta]);
        }
        path.push(goal);
        assert!(p.check_path(&path));
        let before = p.path_cost(&path);
        assert!(untwist(&p, &mut path) > 0);
        assert!(p.check_path(&path));
        assert!(
            (p.path_cost(&path) - 8.0).abs() < 1e-9,
            "{} from {before}",
            p.path_cost(&path)
        );
    }
}
