//! [`ModeSet`]: the result of a run, as written to JSON.

use super::{Mode, Termination, densify, keypoint_tracks};
use crate::problem::Problem;
use crate::roadmap::RoadmapStats;
use crate::space::StateSpace;
use serde::{Deserialize, Serialize};

/// One mode as reported: its cost, whether it converged, its states (coordinates of the
/// space, densely interpolated) and their 3-D points.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeRecord {
    /// Path length in the space's metric.
    pub cost: f64,
    /// Whether the optimizer had converged on it.
    pub converged: bool,
    /// Optimizer iterations applied.
    pub iterations: u64,
    /// State coordinates along the path.
    pub states: Vec<Vec<f64>>,
    /// The 3-D embedding of each state (z = 0 on the plane).
    pub points: Vec<[f64; 3]>,
    /// The mode's homotopy class label where it can be computed exactly; `null` otherwise.
    #[serde(default)]
    pub class: Option<String>,
    /// For spaces with named keypoints (arms): the path of each keypoint, state by state,
    /// by which modes are told apart; absent otherwise (and in results written before
    /// keypoints existed).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub keypoints: Option<ModeKeypoints>,
}

/// The keypoint paths of one mode (see [`StateSpace::keypoints`]): for an arm its tips
/// and link origins, each a polyline with one point per state of the mode.
///
/// ```
/// use pathmodes::modes::ModeKeypoints;
/// let k = ModeKeypoints {
///     names: vec!["tool".into(), "elbow".into()],
///     points: vec![vec![[1.0, 0.0, 0.0]], vec![[0.5, 0.0, 0.0]]],
/// };
/// assert_eq!(k.track("elbow"), Some(&[[0.5, 0.0, 0.0]][..]));
/// assert_eq!(k.track("wrist"), None);
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeKeypoints {
    /// The keypoints' names (for an arm, its links), in order.
    pub names: Vec<String>,
    /// One polyline per keypoint, in the order of `names`, each with one point per state
    /// of the mode's `states`.
    pub points: Vec<Vec<[f64; 3]>>,
}

impl ModeKeypoints {
    /// The keypoint paths along `dense`, when `space` names its keypoints.
    pub(crate) fn of<S: StateSpace>(space: &S, dense: &[S::State]) -> Option<ModeKeypoints> {
        let names = space.keypoint_names();
        if names.is_empty() {
            return None;
        }
        let points = keypoint_tracks(space, dense)?;
        (points.len() == names.len()).then_some(ModeKeypoints { names, points })
    }

    /// The polyline of the keypoint called `name`.
    pub fn track(&self, name: &str) -> Option<&[[f64; 3]]> {
        let i = self.names.iter().position(|n| n == name)?;
        self.points.get(i).map(Vec::as_slice)
    }
}

/// The result of one estimation run: the JSON written by `pathmodes run --json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct ModeSet {
    /// Problem name.
    pub problem: String,
    /// Space kind.
    pub space: String,
    /// Seed used.
    pub seed: u64,
    /// What stopped the run.
    pub termination: Termination,
    /// Whether roadmap and every mode converged.
    pub converged: bool,
    /// Wall-clock time of the run in seconds (the estimator's, which its time limit
    /// bounds; a certification after it reports its own in `collision`).
    pub time_s: f64,
    /// Final roadmap size.
    pub roadmap: RoadmapStats,
    /// Estimator iterations (roadmap samples plus database steps).
    pub iterations: u64,
    /// Seconds from the start of the run to the first valid start→goal path, from any
    /// source (seed planner or roadmap); `null` when none was found.
    #[serde(default)]
    pub first_path_s: Option<f64>,
    /// The modes, cheapest first.
    pub modes: Vec<ModeRecord>,
    /// What the problem looks like (obstacles, start, goal, parameters), for `render` and
    /// `export`; set by whoever knows the problem file.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub scene: Option<crate::spec::Scene>,
    /// For arms: the names of the joints a state's coordinates are positions of, in order.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub joint_names: Option<Vec<String>>,
    /// How many distinct class labels the modes carry and which modes share one; set by
    /// [`label_modes`](crate::homotopy::label_modes).
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub classes: Option<super::Classes>,
    /// For problems that name their collision models (arms): which searched, which
    /// certified the modes, and what certification repaired or dropped.
    #[serde(default, skip_serializing_if = "Option::is_none")]
    pub collision: Option<super::CollisionCheck>,
}

/// The full result of a run, with the modes' paths in the space's own state type.
pub struct Estimate<S: StateSpace> {
    /// The modes, cheapest first.
    pub modes: Vec<Mode<S>>,
    /// What stopped the run.
    pub termination: Termination,
    /// Wall-clock time in seconds.
    pub time_s: f64,
    /// Final roadmap size.
    pub roadmap: RoadmapStats,
    /// Estimator iterations.
    pub iterations: u64,
    /// Seconds to the first valid start→goal path (seed planner or roadmap), if any.
    pub first_path_s: Option<f64>,
    /// The collision models and the certification of the modes (see
    /// [`certify_modes`](super::certify_modes)); `None` when the problem names none.
    pub collision: Option<super::CollisionCheck>,
}

impl<S: StateSpace> Estimate<S> {
    /// The serializable summary; each path is interpolated so that consecutive states are
    /// at most 1% of the space's extent apart (for drawing).
    pub fn to_mode_set(&self, problem: &Problem<S>) -> ModeSet {
        let step = 0.01 * problem.space.maximum_extent();
        let modes = self
            .modes
            .iter()
            .map(|m| {
                let dense = densify(&problem.space, &m.path, step);
                ModeRecord {
                    cost: m.cost,
                    converged: m.converged,
                    iterations: m.iterations,
                    states: dense.iter().map(|s| problem.space.coordinates(s)).collect(),
                    points: dense.iter().map(|s| problem.space.embed(s)).collect(),
                    class: None,
                    keypoints: ModeKeypoints::of(&problem.space, &dense),
                }
            })
            .collect();
        ModeSet {
            problem: problem.name.clone(),
            space: problem.space.kind().to_string(),
            seed: problem.params.seed,
            termination: self.termination,
            converged: self.termination == Termination::Converged,
            time_s: self.time_s,
            roadmap: self.roadmap,
            iterations: self.iterations,
            first_path_s: self.first_path_s,
            modes,
            scene: None,
            joint_names: None,
            classes: None,
            collision: self.collision.clone(),
        }
    }
}
