//! [`verify`]: a run's modes against the taut-path ground truth of its plane problem.

use super::taut::polyline_distance;
use super::{Labeller, plane_class, taut_paths, taut_paths_near};
use crate::ModeSet;
use crate::distance::{Equivalence, densify, hausdorff};
use crate::error::Result;
use crate::space::Plane;
use crate::spec::Scene;
use serde::Serialize;

/// How much longer than its class's taut path a mode may be and still count as that
/// taut path (the optimizer stops within its tolerance, on a discretized path).
pub const LENGTH_TOLERANCE: f64 = 0.01;

/// Which ground-truth paths a run must find: those no longer than this many times the
/// shortest (and isolated, see [`TruthPath::required`]).
pub const REQUIRED_RATIO: f64 = 1.5;

/// One taut path of the ground truth and what the run made of it.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct TruthPath {
    /// Its length.
    pub length: f64,
    /// Its class label (as [`label`](super::label) gives it).
    pub class: Option<String>,
    /// Start, wrapped vertices, goal.
    pub points: Vec<[f64; 2]>,
    /// Hausdorff distance to the nearest other taut path of the ground truth; for a path
    /// that could be required, also to any longer one within ε (a sibling that winds once
    /// more round an obstacle it winds round may be longer than every path enumerated).
    pub nearest_other: f64,
    /// Whether the run must find it: no longer than [`REQUIRED_RATIO`] × the shortest,
    /// and every other taut path farther than ε (the estimator merges paths within ε).
    pub required: bool,
    /// The mode that is this path, if any.
    pub found_by: Option<usize>,
}

/// One mode of the run, checked.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct ModeCheck {
    /// The mode's cost.
    pub cost: f64,
    /// Its class label.
    pub class: Option<String>,
    /// The taut path of its class, if the ground truth has one.
    pub truth: Option<usize>,
    /// Hausdorff distance to that taut path (infinite without one).
    pub distance: f64,
    /// Whether the mode is that taut path: same class, within ε, and at most
    /// [`LENGTH_TOLERANCE`] longer.
    pub taut: bool,
}

/// The comparison of a run with the ground truth.
#[derive(Clone, Debug, PartialEq, Serialize)]
pub struct Verification {
    /// The problem's ε.
    pub epsilon: f64,
    /// The length bound the ground truth was enumerated to.
    pub bound: f64,
    /// The ground truth, shortest first.
    pub truth: Vec<TruthPath>,
    /// The run's modes, in their order.
    pub modes: Vec<ModeCheck>,
}

impl Verification {
    /// Required taut paths no mode is.
    pub fn missed_required(&self) -> Vec<usize> {
        (0..self.truth.len())
            .filter(|&i| self.truth[i].required && self.truth[i].found_by.is_none())
            .collect()
    }

    /// Modes that are not taut paths.
    pub fn false_modes(&self) -> Vec<usize> {
        (0..self.modes.len())
            .filter(|&i| !self.modes[i].taut)
            .collect()
    }

    /// No false mode and no required path missed.
    pub fn passed(&self) -> bool {
        self.missed_required().is_empty() && self.false_modes().is_empty()
    }
}

/// Compare `set`'s modes with every taut path of `scene` no longer than the longer of
/// [`REQUIRED_RATIO`] × the shortest and the longest mode (plus tolerance), with the
/// problem's `epsilon`. Which paths are required depends on the scene and ε alone (not
/// on the run's longest mode): see [`TruthPath::nearest_other`].
pub fn verify(set: &ModeSet, scene: &Scene, epsilon: f64) -> Result<Verification> {
    let plane = plane_of(scene);
    let labeller = Labeller::new(scene);
    let longest = set.modes.iter().map(|m| m.cost).fold(0.0, f64::max);
    let straight = match (scene.start.as_slice(), scene.goal.as_slice()) {
        ([a, b], [c, d]) => (a - c).hypot(b - d),
        _ => 0.0,
    };
    // Grow the bound until it holds the shortest path and 1.5 × its length.
    let mut bound = (longest * (1.0 + 2.0 * LENGTH_TOLERANCE)).max(REQUIRED_RATIO * straight);
    let mut truth = taut_paths(scene, bound)?;
    for _ in 0..8 {
        let need = truth
            .first()
            .map_or(2.0 * bound, |s| REQUIRED_RATIO * s.length * 1.001);
        if need <= bound {
            break;
        }
        bound = need;
        truth = taut_paths(scene, bound)?;
    }
    let shortest = truth.first().map_or(f64::INFINITY, |t| t.length);
    let step = 0.05 * epsilon;
    let dense_truth: Vec<Vec<[f64; 2]>> = truth
        .iter()
        .map(|t| densify(&plane, &t.points, step))
        .collect();
    let mut records: Vec<TruthPath> = truth
        .iter()
        .enumerate()
        .map(|(i, t)| {
            // The exact minimum, cheaply: candidates in the order of a lower bound (how
            // far a corner of one is from the other polyline), each compared only while
            // it could beat the best so far, and with that best as the cutoff.
            let mut order: Vec<(f64, usize)> = (0..truth.len())
                .filter(|&j| j != i)
                .map(|j| (corner_gap(&t.points, &truth[j].points), j))
                .collect();
            order.sort_by(|a, b| a.0.total_cmp(&b.0));
            let mut enumerated = f64::INFINITY;
            for (gap, j) in order {
                if gap >= enumerated {
                    break;
                }
                let h = hausdorff(
                    &plane,
                    &dense_truth[i],
                    &dense_truth[j],
                    Equivalence::Symmetric,
                    enumerated,
                );
                enumerated = enumerated.min(h);
            }
            let short = t.length <= REQUIRED_RATIO * shortest * (1.0 + 1e-9);
            // Isolation must not depend on how far the run made the enumeration reach:
            // a short path's siblings within ε are searched for among its own corners.
            let siblings = if short && enumerated > epsilon {
                nearest_sibling(scene, &plane, t, epsilon, step, &dense_truth[i])?
            } else {
                f64::INFINITY
            };
            let nearest_other = enumerated.min(siblings);
            Ok(TruthPath {
                length: t.length,
                class: labeller.label(&to_states(&t.points)),
                points: t.points.clone(),
                nearest_other,
                required: short && nearest_other > epsilon,
                found_by: None,
            })
        })
        .collect::<Result<_>>()?;
    let mut modes = Vec::new();
    for (mi, m) in set.modes.iter().enumerate() {
        let states: Vec<[f64; 2]> = m
            .states
            .iter()
            .filter(|s| s.len() == 2)
            .map(|s| [s[0], s[1]])
            .collect();
        let class = plane_class(scene, &states);
        let matched = class
            .as_ref()
            .and_then(|c| truth.iter().position(|t| &t.class == c));
        let dense = densify(&plane, &states, step);
        let distance = matched.map_or(f64::INFINITY, |ti| {
            hausdorff(
                &plane,
                &dense,
                &dense_truth[ti],
                Equivalence::Symmetric,
                f64::INFINITY,
            )
        });
        let taut = matched.is_some_and(|ti| {
            distance <= epsilon && m.cost <= truth[ti].length * (1.0 + LENGTH_TOLERANCE)
        });
        if let (true, Some(ti)) = (taut, matched) {
            records[ti].found_by.get_or_insert(mi);
        }
        modes.push(ModeCheck {
            cost: m.cost,
            class: labeller.label(&m.states),
            truth: matched,
            distance,
            taut,
        });
    }
    Ok(Verification {
        epsilon,
        bound,
        truth: records,
        modes,
    })
}

/// A lower bound on the Hausdorff distance of two polylines: the farthest any corner of
/// one is from the other (corners are points of the paths, and a densified polyline's
/// points lie on it).
fn corner_gap(a: &[[f64; 2]], b: &[[f64; 2]]) -> f64 {
    let directed = |a: &[[f64; 2]], b: &[[f64; 2]]| {
        a.iter()
            .map(|&p| polyline_distance(b, p))
            .fold(0.0, f64::max)
    };
    directed(a, b).max(directed(b, a))
}

/// The Hausdorff distance from `path` to its nearest other taut path, when that is within
/// `epsilon` (infinite when no other path is). Such a path wraps only corners within ε
/// of `path`; it bends round the same corners (and is about as long) or winds once more
/// round an obstacle that `path` winds round, and that extra loop runs within ε of `path`,
/// so it is no longer than `path` plus a few ε: twice its length bounds the search.
fn nearest_sibling(
    scene: &Scene,
    plane: &Plane,
    path: &super::TautPath,
    epsilon: f64,
    step: f64,
    dense: &[[f64; 2]],
) -> Result<f64> {
    let near = taut_paths_near(
        scene,
        2.0 * path.length + 4.0 * epsilon,
        &path.points,
        epsilon,
    )?;
    // Every corner of `path` must be near the other one too: a cheap test that leaves
    // few for the dense comparison, which stops at ε (only "within ε or not" matters).
    let within = |other: &super::TautPath| {
        path.points
            .iter()
            .all(|&p| polyline_distance(&other.points, p) <= epsilon)
    };
    Ok(near
        .iter()
        .filter(|other| other.class != path.class && within(other))
        .map(|other| {
            hausdorff(
                plane,
                dense,
                &densify(plane, &other.points, step),
                Equivalence::Symmetric,
                epsilon * (1.0 + 1e-9),
            )
        })
        .filter(|&d| d <= epsilon)
        .fold(f64::INFINITY, f64::min))
}

fn plane_of(scene: &Scene) -> Plane {
    let bounds = scene
        .space
        .as_ref()
        .and_then(|s| s.bounds())
        .filter(|b| b.len() == 2)
        .map(|b| [b[0], b[1]]);
    bounds
        .and_then(|b| Plane::new(b).ok())
        .unwrap_or_else(|| Plane::new([[-1e9, 1e9], [-1e9, 1e9]]).expect("finite bounds"))
}

fn to_states(points: &[[f64; 2]]) -> Vec<Vec<f64>> {
    points.iter().map(|p| p.to_vec()).collect()
}
