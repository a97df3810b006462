//! [`tauten`]: the stronger local check behind a mode's convergence — pull the path taut
//! and see whether that gains anything.
//!
//! The simplifier's iterations work on a path subdivided into short segments, so each
//! vertex move changes little: a path that crosses a window of a 3-D wall off its
//! taut line (high in the window where the shortest crossing is at its lower edge) is
//! straight between the walls, and lowering the crossing needs a rotation of a whole
//! straight stretch, which moves of single vertices between close neighbours make by
//! tiny amounts. Such a path changes by less than ε_E per iteration long before it is
//! taut, and would be reported as converged (and, beside the taut path of its class,
//! as a second mode). `tauten` works on the path's bends only: it drops the vertices that
//! lie on straight stretches, so that each bend's neighbours are the next bends, then
//! smooths, string-pulls and cuts corners in rounds until a round gains nothing.

use super::deadline::past_deadline;
use super::passes::{
    Stuck, cut_corners_remembering, improves, reduce, smooth_remembering, within_deviation,
};
use crate::problem::{Path, Problem};
use crate::space::StateSpace;

/// Rounds at most; each round runs the passes below once.
const MAX_ROUNDS: usize = 200;

/// A round that gains less than this fraction of the path's cost ends the tautening.
const ROUND_GAIN: f64 = 1e-6;

/// A vertex is on a straight stretch when its two segments are longer than the segment
/// joining its neighbours by at most this fraction of them.
const STRAIGHT: f64 = 1e-9;

/// `path` pulled taut within its class, as far as local moves get: the result is valid,
/// keeps the end points, is not costlier, and no edit moved the path by more than
/// `max_deviation` (see [`within_deviation`](super::passes::within_deviation)).
/// Deterministic; it returns `path` itself when nothing was gained.
///
/// Vertices are capped at `max_vertices` (corner cuts along curved obstacles add them).
///
/// ```
/// use pathmodes::optimize::tauten;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::AlwaysValid;
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("free", plane, AlwaysValid, [0.0, 5.0], [10.0, 5.0], PlannerParams::default())
///     .unwrap();
/// // A straight stretch to a bend 1 high, subdivided: moving one vertex at a time gains
/// // little; the taut path is the straight line.
/// let mut path: Vec<[f64; 2]> = (0..=10).map(|i| [i as f64, 5.0 + 0.2 * i.min(10 - i) as f64]).collect();
/// let taut = tauten(&p, &path, f64::INFINITY, 100);
/// assert!(p.path_cost(&taut) < 10.0 + 1e-6);
/// ```
pub fn tauten<S: StateSpace>(
    problem: &Problem<S>,
    path: &[S::State],
    max_deviation: f64,
    max_vertices: usize,
) -> Path<S> {
    if path.len() < 3 {
        return path.to_vec();
    }
    let extent = problem.space.maximum_extent();
    let original = problem.path_cost(path);
    let mut out = path.to_vec();
    // Run slides first, on the path as it comes (subdivided): a straight stretch pressed
    // along a face (through a window, against its side) has no vertex where the contact
    // begins, so once the straight vertices are dropped, no move of the bend before it
    // can turn it without cutting into the face; on the subdivided path a run ending
    // there can.
    //
    // Not in joint space: a run translated along one joint is no rigid slide along a
    // face, and there the slides cost more than they give. On the UR5 (`box_ur5` 0001,
    // spheres) they were 44 % of the last quarter of a run, and one uninterruptible taut
    // check overran a 0.5 s time limit by 0.25 s; no arm world needed them.
    let slides = problem.space.kind() != "arm";
    let slide = |out: &mut Path<S>, step: f64| {
        if slides {
            slide_runs(problem, out, step, max_deviation)
        } else {
            0
        }
    };
    let mut step = FIRST_STEP * extent;
    while slides && step >= LAST_STEP * extent && !past_deadline() {
        let mut sweeps = 0;
        while sweeps < MAX_SLIDE_SWEEPS && slide(&mut out, step) > 0 {
            sweeps += 1;
        }
        step *= 0.5;
    }
    drop_straight(problem, &mut out);
    let mut step = FIRST_STEP * extent;
    // The vertices smoothing and corner cuts could not move (see `Stuck`): the rounds
    // retry every bend, most of them unchanged since the last round.
    let (mut stuck, mut uncut) = (Stuck::default(), Stuck::default());
    let cut_options = (1e-7 * extent, 1e-5 * extent, max_deviation);
    for _ in 0..MAX_ROUNDS {
        // A time limit reached: the caller discards what this check would give.
        if past_deadline() {
            return path.to_vec();
        }
        let before = problem.path_cost(&out);
        reduce(problem, &mut out, max_deviation);
        smooth_remembering(problem, &mut out, 4, 8, max_deviation, &mut stuck);
        let slid = compass(problem, &mut out, step, max_deviation) + slide(&mut out, step);
        cut_corners_remembering(problem, &mut out, cut_options, max_vertices, &mut uncut);
        drop_straight(problem, &mut out);
        let after = problem.path_cost(&out);
        if slid == 0 {
            step *= 0.5;
        }
        if before - after <= ROUND_GAIN * before && step < LAST_STEP * extent {
            break;
        }
    }
    // Every pass keeps the invariants; this guard only makes the contract unconditional.
    let kept = out.first() == path.first() && out.last() == path.last();
    if kept && problem.path_cost(&out) < original && problem.check_path(&out) {
        out
    } else {
        path.to_vec()
    }
}

/// The compass moves start at this fraction of the space's extent, halve after each round
/// in which none succeeded, and stop below [`LAST_STEP`].
const FIRST_STEP: f64 = 0.02;
const LAST_STEP: f64 = 1e-5;

/// Sweeps of [`slide_runs`] at most per step size, before the rounds.
const MAX_SLIDE_SWEEPS: usize = 20;

/// `v` moved by about `step` in the space's metric along coordinate `k / 2`, forward for
/// even `k` and backward for odd: a probe step measures how far one unit of that
/// coordinate moves the state there. `None` where the coordinate does not move it.
fn coordinate_step<S: StateSpace>(
    space: &S,
    v: &S::State,
    k: usize,
    step: f64,
) -> Option<S::State> {
    let base = space.coordinates(v);
    let probe = 1e-3 * step;
    let mut c = base.clone();
    c[k / 2] += probe;
    let scale = space.distance(v, &space.state_from_coordinates(&c).ok()?);
    if !(scale.is_finite() && scale > 0.0) {
        return None;
    }
    let mut c = base;
    let sign = if k.is_multiple_of(2) { 1.0 } else { -1.0 };
    c[k / 2] += sign * step * probe / scale;
    space.state_from_coordinates(&c).ok()
}

/// One sweep of compass moves: each bend vertex, in turn, tries a step of about `step`
/// (in the space's metric) along each of its coordinates, both ways, and keeps each move
/// that shortens its two segments and leaves them valid. Where a vertex is pressed
/// against an obstacle, the move toward its neighbours' midpoint is blocked though a
/// move along the obstacle would shorten the path (a crossing of a wall's window that
/// touches the window's side but not its bottom); the coordinate directions include
/// such a slide. Returns the number of moves.
fn compass<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    step: f64,
    max_deviation: f64,
) -> usize {
    let space = &problem.space;
    let mut moves = 0;
    for i in 1..path.len().saturating_sub(1) {
        let (a, b) = (path[i - 1].clone(), path[i + 1].clone());
        let bend = |v: &S::State| space.distance(&a, v) + space.distance(v, &b);
        if !improves(space.distance(&a, &b), bend(&path[i])) {
            continue; // straight: no move of this vertex shortens the path
        }
        let dimension = space.coordinates(&path[i]).len();
        for k in 0..2 * dimension {
            let v = path[i].clone();
            let Some(moved) = coordinate_step(space, &v, k, step) else {
                continue;
            };
            if space.satisfies_bounds(&moved)
                && improves(bend(&moved), bend(&v))
                && problem.check_motion(&a, &moved)
                && problem.check_motion(&moved, &b)
                && within_deviation(
                    problem,
                    &[a.clone(), v.clone(), b.clone()],
                    &[a.clone(), moved.clone(), b.clone()],
                    max_deviation,
                )
            {
                path[i] = moved;
                moves += 1;
            }
        }
    }
    moves
}

/// One sweep of run slides: each run of 2, 4, 8, … consecutive inner vertices (runs
/// overlapping by half their length) tries a translation by about `step` along each
/// coordinate, both ways, and keeps each one that shortens the run's two end segments and
/// leaves the path valid and within `max_deviation`. Some paths are shortened only by
/// moving many vertices together: in `r3-walls-gaps`, a path over the gap above the first
/// wall and on through a window of the second, pressed against that window's side along
/// its whole depth, shortens by sliding its crossing of the gap along the wall's top
/// toward the window, but each vertex moved alone bends the path against its close
/// neighbours or pushes the stretch through the window into its side. With single-vertex
/// moves only, such modes stopped 1.4 to 6.3 % above their class's optimum, beside the
/// taut mode of the same class (13 or 14 modes for 12 classes in 5 seeds of 10). A run
/// moves as a whole, its inner segments unchanged. Returns the number of moves.
fn slide_runs<S: StateSpace>(
    problem: &Problem<S>,
    path: &mut Path<S>,
    step: f64,
    max_deviation: f64,
) -> usize {
    let space = &problem.space;
    let inner = path.len().saturating_sub(2);
    let mut moves = 0;
    let mut length = 2;
    while length <= inner {
        let stride = (length / 2).max(1);
        let mut first = 1;
        while first + length <= inner + 1 {
            let last = first + length - 1;
            let (a, b) = (path[first - 1].clone(), path[last + 1].clone());
            let ends = |run: &[S::State]| {
                space.distance(&a, &run[0]) + space.distance(&run[run.len() - 1], &b)
            };
            let dimension = space.coordinates(&path[first]).len();
            for k in 0..2 * dimension {
                let run = &path[first..=last];
                let moved: Option<Vec<S::State>> = run
                    .iter()
                    .map(|v| {
                        let moved = coordinate_step(space, v, k, step)?;
                        space.satisfies_bounds(&moved).then_some(moved)
                    })
                    .collect();
                let Some(moved) = moved else {
                    continue;
                };
                if !improves(ends(&moved), ends(run)) {
                    continue;
                }
                let with_ends = |run: &[S::State]| {
                    let mut piece = vec![a.clone()];
                    piece.extend_from_slice(run);
                    piece.push(b.clone());
                    piece
                };
                let (old, new) = (with_ends(run), with_ends(&moved));
                // Motion checks first: see the smoothing pass.
                if new.windows(2).all(|w| problem.check_motion(&w[0], &w[1]))
                    && within_deviation(problem, &old, &new, max_deviation)
                {
                    path[first..=last].clone_from_slice(&moved);
                    moves += 1;
                }
            }
            first += stride;
        }
        length *= 2;
    }
    moves
}

/// Drop the vertices that lie on the segment of their neighbours (up to [`STRAIGHT`]),
/// where that segment is valid.
fn drop_straight<S: StateSpace>(problem: &Problem<S>, path: &mut Path<S>) {
    let space = &problem.space;
    let mut i = 1;
    while i + 1 < path.len() {
        let (a, v, b) = (&path[i - 1], &path[i], &path[i + 1]);
        let bent = space.distance(a, v) + space.distance(v, b);
        if space.distance(a, b) >= bent * (1.0 - STRAIGHT) && problem.check_motion(a, b) {
            path.remove(i);
        } else {
            i += 1;
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::passes::fixtures::world;

    #[test]
    fn a_subdivided_detour_above_the_disc_becomes_taut() {
        let p = world();
        // Above the disc of radius 1 at (5, 5), far off the tangents, subdivided finely.
        let mut path = vec![[1.0, 5.0]];
        path.extend((1..40).map(|i| [1.0 + 0.2 * i as f64, 7.5]));
        path.push([9.0, 5.0]);
        assert!(p.check_path(&path));
        let taut = tauten(&p, &path, f64::INFINITY, 100);
        assert!(p.check_path(&taut));
        assert_eq!(taut.first(), path.first());
        assert_eq!(taut.last(), path.last());
        let shortest = 2.0 * 15f64.sqrt() + std::f64::consts::PI - 2.0 * 0.25f64.acos();
        let cost = p.path_cost(&taut);
        assert!(cost < 1.002 * shortest, "{cost} against {shortest}");
    }

    #[test]
    fn a_taut_path_comes_back_unchanged() {
        let p = world();
        let straight = vec![[1.0, 1.0], [5.0, 1.0], [9.0, 1.0]];
        assert_eq!(tauten(&p, &straight, f64::INFINITY, 100), straight);
    }
}
