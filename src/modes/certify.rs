//! Certification of returned modes on a stricter collision model (search on spheres,
//! certify on meshes): [`certify_modes`] and the result's [`CollisionCheck`].

use super::Mode;
use super::database::comparison_step;
use crate::optimize::PathOptimizer;
use crate::planners::RrtConnect;
use crate::problem::{Path, Problem};
use crate::space::{PlannerRng, StateSpace};
use rand::SeedableRng;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::time::Instant;

/// Samples per search of the RRT-Connect that re-plans a colliding stretch. A count, not
/// a time, so that a repair is the same at any thread count and on any machine.
const REPAIR_SAMPLES: u64 = 4096;

/// Most optimizer iterations a repaired path gets on the certifying model (fewer when its
/// cost stays within ε_E for N_E iterations first).
const REPAIR_ITERATIONS: u64 = 200;

/// Which collision models a result was searched and certified with, and what the
/// certification did (the `"collision"` key of an arm's JSON result).
///
/// ```
/// use pathmodes::modes::CollisionCheck;
/// let c = CollisionCheck::searched_only("exact");
/// assert_eq!(c.certified, None);
/// let json = serde_json::to_value(&c).unwrap();
/// assert_eq!(json["searched"], "exact");
/// assert_eq!(json["repaired"], 0);
/// ```
#[derive(Clone, Debug, Default, PartialEq, Serialize, Deserialize)]
pub struct CollisionCheck {
    /// The model the search ran on (`"spheres"`, `"convex-parts"`, ...).
    pub searched: String,
    /// The model every returned mode was checked with, state by state and segment by
    /// segment; `None` when the modes are returned as searched.
    pub certified: Option<String>,
    /// Modes that collided under the certifying model and were repaired on it.
    pub repaired: usize,
    /// Modes that collided and could not be repaired: left out of the result.
    pub dropped: usize,
    /// Repaired modes left out because, repaired, they became the same mode as a
    /// cheaper one of the result.
    #[serde(default)]
    pub merged: usize,
    /// Paths planned afresh on the certifying model, start to goal, because every mode
    /// of the search was dropped (1 or 0): the problem is not reported unsolved for a
    /// gap only the search's model has.
    #[serde(default)]
    pub replanned: usize,
    /// Seconds the certification took (after the estimator's own run).
    #[serde(default)]
    pub time_s: f64,
    /// One line per dropped or merged mode: which, and what it collided with.
    #[serde(default, skip_serializing_if = "Vec::is_empty")]
    pub warnings: Vec<String>,
}

impl CollisionCheck {
    /// A result searched with `model` and returned as searched.
    pub fn searched_only(model: &str) -> Self {
        Self {
            searched: model.into(),
            ..Default::default()
        }
    }
}

/// What became of one mode.
enum Outcome<S: StateSpace> {
    /// Free under the certifying model as it was.
    Passed(Mode<S>),
    /// Repaired on the certifying model.
    Repaired(Mode<S>),
    /// Not repairable; its id and what the original path collides with.
    Dropped(u64, String),
}

/// Certify `modes` (cheapest first, as the estimator returns them) with `problem`'s
/// certifier (see [`Problem::with_collision_models`]): a mode whose every state and
/// segment passes the certifying model is kept as it is; one that collides is repaired
/// — each colliding stretch re-planned by RRT-Connect on the certifying model between
/// the last free waypoint before it and the next free one after, the whole path then
/// optimized with the certifying model's checks and checked whole again — or else
/// dropped, with a warning naming the mode and what it collides with. A repaired mode
/// that has become the same mode as a cheaper kept one is left out too. When every mode
/// was dropped, one path is planned start to goal on the certifying model itself (as a
/// repair of the bare segment) and returned instead, with a warning. The kept modes come
/// back cheapest first.
///
/// Modes are certified in parallel, each with random streams drawn from the problem's
/// seed and the mode's id, and the budgets are counts: the result is the same at any
/// thread count. `None` (and `modes` untouched) when nothing certifies the problem.
pub fn certify_modes<S: StateSpace>(
    problem: &Problem<S>,
    optimizer: &dyn PathOptimizer<S>,
    modes: &mut Vec<Mode<S>>,
) -> Option<CollisionCheck> {
    let models = problem.collision.as_ref()?;
    let Some(certifier) = &models.certifier else {
        return Some(CollisionCheck::searched_only(&models.searched));
    };
    let started = Instant::now();
    let strict = problem.certifying()?;
    let step = comparison_step(problem);
    let outcomes: Vec<Outcome<S>> = std::mem::take(modes)
        .into_par_iter()
        .map(|mode| {
            if strict.check_path(&mode.path) {
                return Outcome::Passed(mode);
            }
            let seed = problem.params.seed ^ mode.id.wrapping_mul(0x9e37_79b9_7f4a_7c15);
            match repair(&strict, optimizer, &mode.path, seed) {
                Some((path, iterations, converged)) => {
                    let mut repaired = Mode::new(problem, mode.id, path, step);
                    repaired.iterations = mode.iterations + iterations;
                    repaired.converged = converged;
                    Outcome::Repaired(repaired)
                }
                None => Outcome::Dropped(
                    mode.id,
                    first_collision(&strict, &mode.path)
                        .unwrap_or_else(|| "a collision the report could not place".into()),
                ),
            }
        })
        .collect();
    let mut check = CollisionCheck {
        searched: models.searched.clone(),
        certified: Some(certifier.model.clone()),
        ..Default::default()
    };
    let mut dropped_id = None;
    for (rank, outcome) in outcomes.into_iter().enumerate() {
        match outcome {
            Outcome::Passed(mode) => modes.push(mode),
            Outcome::Repaired(mode) => {
                check.repaired += 1;
                let twin = modes
                    .iter()
                    .position(|kept| super::database::equivalent(problem, kept, &mode));
                match twin {
                    Some(k) => {
                        check.merged += 1;
                        check.warnings.push(format!(
                            "mode {rank} of the search collides with the {} model; repaired, it is \
                             the same mode as another (costs {:.4} and {:.4}): the cheaper kept",
                            certifier.model, modes[k].cost, mode.cost
                        ));
                        if mode.cost < modes[k].cost {
                            modes[k] = mode;
                        }
                    }
                    None => modes.push(mode),
                }
            }
            Outcome::Dropped(id, what) => {
                dropped_id.get_or_insert(id);
                check.dropped += 1;
                check.warnings.push(format!(
                    "mode {rank} of the search (searched on {}) collides with the {} model \
                     ({what}) and could not be repaired: dropped",
                    models.searched, certifier.model
                ));
            }
        }
    }
    // Every mode dropped: rather than no path, one planned on the certifying model
    // itself (a repair of the bare start-goal segment: RRT-Connect, then the optimizer),
    // under the id of the cheapest dropped mode.
    if let (true, Some(id)) = (modes.is_empty(), dropped_id) {
        let ends = [problem.start.clone(), problem.goal.clone()];
        let seed = problem.params.seed ^ 0x0005_eed0_fa11_d40d;
        if let Some((path, iterations, converged)) = repair(&strict, optimizer, &ends, seed) {
            let mut mode = Mode::new(problem, id, path, step);
            mode.iterations = iterations;
            mode.converged = converged;
            check.replanned += 1;
            check.warnings.push(format!(
                "every mode of the search was dropped: planned one on the {} model instead \
                 (cost {:.4})",
                certifier.model, mode.cost
            ));
            modes.push(mode);
        }
    }
    modes.sort_by(|a, b| a.cost.total_cmp(&b.cost).then(a.id.cmp(&b.id)));
    check.time_s = started.elapsed().as_secs_f64();
    Some(check)
}

/// `path` made free under `strict` (the certifying problem), then optimized on it; the
/// path, the optimizer iterations it took and whether its cost settled (within ε_E for
/// N_E iterations). `None` when a stretch could not be mended within the budgets or the
/// result still collides.
///
/// The mending stays close to the path, so that the repaired path is the same mode: each
/// waypoint in collision is moved to a free state near it (samples at growing radii, from
/// the motion resolution up to [`LOCAL_RADII`] doublings), and each segment in collision
/// is bisected, its midpoint moved the same way, down to [`LOCAL_DEPTH`] levels. Only a
/// stretch that this cannot mend is re-planned by RRT-Connect between its free ends.
pub fn repair<S: StateSpace>(
    strict: &Problem<S>,
    optimizer: &dyn PathOptimizer<S>,
    path: &[S::State],
    seed: u64,
) -> Option<(Path<S>, u64, bool)> {
    let first = path.first()?;
    if !strict.is_valid(first) {
        return None;
    }
    let mut rng = PlannerRng::seed_from_u64(seed);
    // Every waypoint free: the ends are (start and goal are checked when the problem is
    // made), an interior one in collision moves to a free state near it, or is left out
    // (its neighbours are then joined by the segment repair).
    let last = path.len() - 1;
    let mut waypoints: Vec<S::State> = Vec::with_capacity(path.len());
    for (k, s) in path.iter().enumerate() {
        if k == 0 || k == last || strict.is_valid(s) {
            waypoints.push(s.clone());
        } else if let Some(q) = free_near(strict, s, &mut rng, &mut { LOCAL_BUDGET }) {
            waypoints.push(q);
        }
    }
    if !strict.is_valid(&waypoints[waypoints.len() - 1]) {
        return None;
    }
    let mut out = vec![waypoints[0].clone()];
    for (k, w) in waypoints.windows(2).enumerate() {
        let mut budget = LOCAL_BUDGET;
        let mended = match bridge(strict, &w[0], &w[1], LOCAL_DEPTH, &mut rng, &mut budget) {
            Some(states) => states,
            None => {
                let mut stretch: Problem<S> = strict.clone();
                stretch.start = w[0].clone();
                stretch.goal = w[1].clone();
                let rrt = RrtConnect {
                    max_samples: REPAIR_SAMPLES,
                    time_limit: None,
                    ..RrtConnect::default()
                };
                let mut rng =
                    PlannerRng::seed_from_u64(seed ^ (k as u64 + 1).wrapping_mul(0x2545_f491));
                rrt.plan(&stretch, &mut rng)?.into_iter().skip(1).collect()
            }
        };
        out.extend(mended);
    }
    let mut path = out;
    let mut anchor = strict.path_cost(&path);
    let mut stable = 0;
    let mut iterations = 0;
    let mut converged = false;
    while iterations < REPAIR_ITERATIONS {
        path = optimizer.iterate(strict, &path, seed.wrapping_add(iterations));
        iterations += 1;
        let cost = strict.path_cost(&path);
        if strict.cost_unchanged(anchor, cost) {
            stable += 1;
            if stable >= strict.params.n_e {
                converged = true;
                break;
            }
        } else {
            stable = 0;
            anchor = cost;
        }
    }
    strict
        .check_path(&path)
        .then_some((path, iterations, converged))
}

/// Levels of bisection of a colliding segment before it is handed to RRT-Connect.
const LOCAL_DEPTH: u32 = 5;

/// Doublings of the sampling radius around a colliding state (from the motion
/// resolution: up to 32 × it).
const LOCAL_RADII: u32 = 6;

/// Samples per radius around a colliding state.
const LOCAL_TRIES: u32 = 8;

/// Samples one waypoint's or one segment's local mending may draw in all.
const LOCAL_BUDGET: u32 = 2000;

/// A free state near `s` under `strict`: samples at radii doubling from the motion
/// resolution, [`LOCAL_TRIES`] at each; `None` once the radii or `budget` run out.
fn free_near<S: StateSpace>(
    strict: &Problem<S>,
    s: &S::State,
    rng: &mut PlannerRng,
    budget: &mut u32,
) -> Option<S::State> {
    let mut radius = strict.motion.resolution();
    for _ in 0..LOCAL_RADII {
        for _ in 0..LOCAL_TRIES {
            if *budget == 0 {
                return None;
            }
            *budget -= 1;
            let q = strict.space.sample_near(s, radius, rng);
            if strict.is_valid(&q) {
                return Some(q);
            }
        }
        radius *= 2.0;
    }
    None
}

/// Free states from `a` (free, not included) to `b` (free, included), each segment free
/// under `strict`: the segment itself, or its midpoint moved to a free state near it
/// and both halves bridged the same way, down to `depth` levels.
fn bridge<S: StateSpace>(
    strict: &Problem<S>,
    a: &S::State,
    b: &S::State,
    depth: u32,
    rng: &mut PlannerRng,
    budget: &mut u32,
) -> Option<Vec<S::State>> {
    if strict.check_motion(a, b) {
        return Some(vec![b.clone()]);
    }
    if depth == 0 {
        return None;
    }
    let mid = strict.space.interpolate(a, b, 0.5);
    let mut radius = strict.motion.resolution();
    for _ in 0..LOCAL_RADII {
        for _ in 0..LOCAL_TRIES {
            if *budget == 0 {
                return None;
            }
            *budget -= 1;
            let q = strict.space.sample_near(&mid, radius, rng);
            if !strict.is_valid(&q) {
                continue;
            }
            if let Some(mut left) = bridge(strict, a, &q, depth - 1, rng, budget)
                && let Some(right) = bridge(strict, &q, b, depth - 1, rng, budget)
            {
                left.extend(right);
                return Some(left);
            }
        }
        radius *= 2.0;
    }
    None
}

/// Where `path` first collides under `problem`'s checker (states every resolution along
/// each segment) and what it hits, e.g. `"segment 3 of 9: panda_link5 with box
/// \"shelf\""`.
pub fn first_collision<S: StateSpace>(problem: &Problem<S>, path: &[S::State]) -> Option<String> {
    let resolution = problem.motion.resolution();
    if let Some(what) = path
        .first()
        .and_then(|s| problem.validity.collision_report(s))
    {
        return Some(format!("its first state: {what}"));
    }
    let segments = path.len().saturating_sub(1);
    for (k, w) in path.windows(2).enumerate() {
        let n = (problem.space.distance(&w[0], &w[1]) / resolution)
            .ceil()
            .max(1.0) as usize;
        for step in 1..=n {
            let s = problem
                .space
                .interpolate(&w[0], &w[1], step as f64 / n as f64);
            if let Some(what) = problem.validity.collision_report(&s) {
                return Some(format!("segment {} of {segments}: {what}", k + 1));
            }
        }
    }
    None
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::optimize::Simplifier;
    use crate::problem::{Certifier, PlannerParams};
    use crate::space::Plane;
    use crate::validity::{Circle, MotionValidator, PlaneObstacles, StateValidity};
    use std::sync::Arc;

    fn disc(radius: f64) -> PlaneObstacles {
        PlaneObstacles {
            circles: vec![Circle {
                center: [5.0, 5.0],
                radius,
            }],
            ..Default::default()
        }
    }

    /// A plane searched around a disc of radius 0.8, without a certifier.
    fn searched() -> Problem<Plane> {
        let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
        Problem::new(
            "disc",
            plane,
            disc(0.8),
            [1.0, 5.0],
            [9.0, 5.0],
            PlannerParams::default(),
        )
        .unwrap()
    }

    /// A plane searched around a disc of radius 0.8 and certified around the same disc
    /// at radius 1.0 (the sphere model's shortfall, in small), or `strict` given.
    fn problem(strict: Arc<dyn StateValidity<[f64; 2]>>) -> Problem<Plane> {
        let p = searched();
        let resolution = p.motion.resolution();
        let certifier = Certifier {
            model: "strict".into(),
            validity: strict,
            motion: Arc::new(MotionValidator::new(resolution)),
        };
        p.with_collision_models("loose", Some(certifier)).unwrap()
    }

    /// Over the disc, 0.9 from its centre at the top: free around the search's disc,
    /// through the certifier's.
    fn over_the_top() -> Vec<[f64; 2]> {
        vec![[1.0, 5.0], [5.0, 5.9], [9.0, 5.0]]
    }

    #[test]
    fn a_path_that_passes_the_search_but_not_the_certifier_is_repaired_in_its_mode() {
        let p = problem(Arc::new(disc(1.0)));
        let path = over_the_top();
        assert!(p.check_path(&path));
        let strict = p.certifying().unwrap();
        assert!(!strict.check_path(&path));
        let step = comparison_step(&p);
        let mut modes = vec![Mode::new(&p, 0, path.clone(), step)];
        let check = certify_modes(&p, &Simplifier::default(), &mut modes).unwrap();
        assert_eq!(
            (check.repaired, check.dropped, check.merged),
            (1, 0, 0),
            "{check:?}"
        );
        assert_eq!(check.certified.as_deref(), Some("strict"));
        let repaired = &modes[0].path;
        assert!(strict.check_path(repaired), "{repaired:?}");
        assert_eq!(repaired.first(), path.first());
        assert_eq!(repaired.last(), path.last());
        // Still over the top of the disc (the same mode), and no longer than a detour
        // round the larger disc needs to be: the optimizer ran on the certifier.
        assert!(crate::modes::same_mode(&p, repaired, &path));
        assert!(repaired.iter().all(|s| s[1] >= 4.9), "{repaired:?}");
        assert!(
            modes[0].cost < 1.1 * p.path_cost(&path),
            "{}",
            modes[0].cost
        );
    }

    #[test]
    fn repair_is_the_same_for_a_seed_and_leaves_free_paths_alone() {
        let p = problem(Arc::new(disc(1.0)));
        let strict = p.certifying().unwrap();
        let a = repair(&strict, &Simplifier::default(), &over_the_top(), 7).unwrap();
        let b = repair(&strict, &Simplifier::default(), &over_the_top(), 7).unwrap();
        assert_eq!(a.0, b.0);
        let free = vec![[1.0, 5.0], [5.0, 7.0], [9.0, 5.0]];
        let step = comparison_step(&p);
        let mut modes = vec![Mode::new(&p, 0, free.clone(), step)];
        let check = certify_modes(&p, &Simplifier::default(), &mut modes).unwrap();
        assert_eq!((check.repaired, check.dropped), (0, 0));
        assert_eq!(modes[0].path, free);
    }

    #[test]
    fn a_mode_that_cannot_be_repaired_is_dropped_naming_what_it_hits() {
        // The certifier's wall splits the plane: no path from start to goal passes it.
        let wall = PlaneObstacles {
            polygons: vec![
                crate::validity::Polygon::new(vec![
                    [4.9, -1.0],
                    [5.1, -1.0],
                    [5.1, 11.0],
                    [4.9, 11.0],
                ])
                .unwrap(),
            ],
            ..Default::default()
        };
        let p = problem(Arc::new(wall));
        let step = comparison_step(&p);
        let mut modes = vec![Mode::new(&p, 0, over_the_top(), step)];
        let check = certify_modes(&p, &Simplifier::default(), &mut modes).unwrap();
        assert!(modes.is_empty());
        assert_eq!((check.repaired, check.dropped), (0, 1));
        let warning = &check.warnings[0];
        assert!(
            warning.contains("mode 0") && warning.contains("strict"),
            "{warning}"
        );
        assert!(warning.contains("polygon"), "{warning}");
    }

    #[test]
    fn problems_without_a_certifier_are_left_alone() {
        let p = searched();
        let step = comparison_step(&p);
        let mut modes = vec![Mode::new(&p, 0, over_the_top(), step)];
        assert!(certify_modes(&p, &Simplifier::default(), &mut modes).is_none());
        let q = p.with_collision_models("loose", None).unwrap();
        let check = certify_modes(&q, &Simplifier::default(), &mut modes).unwrap();
        assert_eq!(check, CollisionCheck::searched_only("loose"));
        assert_eq!(modes.len(), 1);
    }
}
