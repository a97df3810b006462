//! [`compress`]: a database of recorded paths reduced to its modes, with the mode each
//! path went to.
//!
//! Every path is checked, optimized and merged in the mode database exactly as the
//! estimator's proposals are, with one shortcut that makes large databases cheap:
//!
//! 1. Paths are taken in batches, in input order (16 paths, then doubling up to 1024;
//!    the batches never depend on the number of threads).
//! 2. Within a batch, in parallel, each path is checked ([`check_recorded_path`]) and given
//!    a *probe*: `probe_iterations` optimizer iterations (1, as a proposal gets in the
//!    mode database). If the probed path is within ε of a mode that had converged before
//!    the batch began, and not cheaper than it by more than ε_E, it **joins** that mode:
//!    optimizing it further could only make it cheaper, and a cheaper path within ε of the
//!    mode would be dropped in the mode's favour anyway. (The equivalence test is the
//!    database's own; a linear-time Fréchet bound accepts most joins before the Hausdorff
//!    distance is computed.)
//! 3. Every other valid path is optimized to convergence (the database's rule: N_E
//!    iterations within ε_E), in parallel, each seeded from its index.
//! 4. Then, in input order, each optimized path is merged into the database: with the
//!    first mode within ε the cheaper of the two stays and the other's members go to it;
//!    otherwise it founds a new mode.
//!
//! Everything a path's fate depends on (its index, the modes converged before its batch,
//! the input order of merges) is independent of the thread count, so the result is too.

use super::RecordedPath;
use super::database::{comparison_step, equivalent, iteration_seed};
use super::{Mode, ModeRecord, check_recorded_path, densify, frechet_upper_bound};
use crate::optimize::PathOptimizer;
use crate::problem::{ModeDistance, Problem};
use crate::space::StateSpace;
use rayon::prelude::*;
use serde::{Deserialize, Serialize};
use std::collections::HashMap;
use std::time::Instant;

/// Knobs of [`compress`].
#[derive(Clone, Debug, PartialEq)]
pub struct CompressOptions {
    /// Optimizer iterations before a path is compared with the converged modes.
    pub probe_iterations: u64,
    /// Cap on the optimizer iterations of one path (it is kept, marked unconverged, when
    /// reached).
    pub max_iterations: u64,
    /// Size of the first batch (doubling from there).
    pub first_batch: usize,
    /// Largest batch.
    pub max_batch: usize,
}

impl Default for CompressOptions {
    fn default() -> Self {
        Self {
            probe_iterations: 1,
            max_iterations: 1000,
            first_batch: 16,
            max_batch: 1024,
        }
    }
}

/// A path of the input that was not used, and why.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct InvalidPath {
    /// Its index in the input (0-based).
    pub index: usize,
    /// Its line in a JSON-lines file (1-based), `null` for MCAP input.
    pub line: Option<usize>,
    /// Where it came from (`"line 12"`, `"mode 3"`).
    pub source: String,
    /// Why it was skipped.
    pub reason: String,
}

/// The result of [`compress`], as written by `pathmodes compress --json`.
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct Compression {
    /// Problem name.
    pub problem: String,
    /// Space kind.
    pub space: String,
    /// Seed of the optimizer's iterations.
    pub seed: u64,
    /// Paths in the input.
    pub paths: usize,
    /// Paths used.
    pub valid: usize,
    /// Paths skipped (listed in `invalid`).
    pub invalid_count: usize,
    /// The modes, cheapest first (the records of `pathmodes run`).
    pub modes: Vec<ModeRecord>,
    /// For each input path, in input order, the index in `modes` of the mode it went to;
    /// `null` for a skipped path.
    pub membership: Vec<Option<usize>>,
    /// Number of input paths in each mode.
    pub members: Vec<usize>,
    /// Valid paths per mode (`valid / modes`; 0 without modes).
    pub compression_ratio: f64,
    /// The skipped paths, in input order.
    pub invalid: Vec<InvalidPath>,
    /// Paths that joined a converged mode after the probe.
    pub joined_early: usize,
    /// Paths optimized to convergence.
    pub optimized: usize,
    /// Optimized paths merged with a mode (the cheaper stayed).
    pub merges: usize,
    /// Wall-clock time in seconds.
    pub time_s: f64,
}

enum Outcome<S: StateSpace> {
    Invalid(String),
    Joined(u64),
    Optimized(Mode<S>),
}

/// Compress `paths` (in input order) into the modes of `problem`, optimizing with
/// `optimizer`.
///
/// ```
/// use pathmodes::io::RecordedPath;
/// use pathmodes::modes::{CompressOptions, compress};
/// use pathmodes::optimize::Simplifier;
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::space::Plane;
/// use pathmodes::validity::{Circle, PlaneObstacles};
/// let world = PlaneObstacles {
///     circles: vec![Circle { center: [5.0, 5.0], radius: 1.0 }],
///     ..Default::default()
/// };
/// let plane = Plane::new([[0.0, 10.0], [0.0, 10.0]]).unwrap();
/// let p = Problem::new("disc", plane, world, [1.0, 5.0], [9.0, 5.0], PlannerParams::default())
///     .unwrap();
/// let path = |y: f64| RecordedPath {
///     source: String::new(),
///     line: None,
///     states: Ok(vec![vec![1.0, 5.0], vec![5.0, y], vec![9.0, 5.0]]),
/// };
/// let paths = vec![path(7.0), path(2.0), path(8.0), path(5.0)];
/// let c = compress(&p, &Simplifier::default(), &paths, &CompressOptions::default());
/// assert_eq!(c.modes.len(), 2); // above and below the disc
/// assert_eq!(c.membership[0], c.membership[2]);
/// assert_ne!(c.membership[0], c.membership[1]);
/// assert_eq!(c.membership[3], None); // straight through the disc
/// assert_eq!(c.invalid[0].index, 3);
/// ```
pub fn compress<S: StateSpace>(
    problem: &Problem<S>,
    optimizer: &dyn PathOptimizer<S>,
    paths: &[RecordedPath],
    options: &CompressOptions,
) -> Compression {
    let started = Instant::now();
    let mut modes: Vec<Mode<S>> = Vec::new();
    // Mode ids (the index of the path that founded the mode) per input path, and where
    // the members of a mode that lost a merge went.
    let mut member_of: Vec<Option<u64>> = vec![None; paths.len()];
    let mut moved: HashMap<u64, u64> = HashMap::new();
    let mut invalid = Vec::new();
    let (mut joined_early, mut optimized, mut merges) = (0, 0, 0);
    let mut begin = 0;
    let mut batch = options.first_batch.max(1);
    while begin < paths.len() {
        let end = (begin + batch).min(paths.len());
        let converged: Vec<&Mode<S>> = modes.iter().filter(|m| m.converged).collect();
        let outcomes: Vec<Outcome<S>> = (begin..end)
            .into_par_iter()
            .map(|index| {
                process(
                    problem,
                    optimizer,
                    &paths[index],
                    index,
                    &converged,
                    options,
                )
            })
            .collect();
        for (index, outcome) in (begin..end).zip(outcomes) {
            match outcome {
                Outcome::Invalid(reason) => invalid.push(InvalidPath {
                    index,
                    line: paths[index].line,
                    source: paths[index].source.clone(),
                    reason,
                }),
                Outcome::Joined(id) => {
                    joined_early += 1;
                    member_of[index] = Some(id);
                }
                Outcome::Optimized(candidate) => {
                    optimized += 1;
                    let id = candidate.id;
                    match modes
                        .iter()
                        .position(|m| equivalent(problem, &candidate, m))
                    {
                        Some(j) => {
                            merges += 1;
                            if candidate.cost < modes[j].cost {
                                moved.insert(modes[j].id, id);
                                member_of[index] = Some(id);
                                modes[j] = candidate;
                            } else {
                                member_of[index] = Some(modes[j].id);
                            }
                        }
                        None => {
                            member_of[index] = Some(id);
                            modes.push(candidate);
                        }
                    }
                }
            }
        }
        begin = end;
        batch = (batch * 2).min(options.max_batch.max(1));
    }
    modes.sort_by(|a, b| a.cost.total_cmp(&b.cost).then(a.id.cmp(&b.id)));
    let position: HashMap<u64, usize> = modes.iter().enumerate().map(|(k, m)| (m.id, k)).collect();
    let resolve = |mut id: u64| {
        while let Some(&next) = moved.get(&id) {
            id = next;
        }
        position.get(&id).copied()
    };
    let membership: Vec<Option<usize>> = member_of.iter().map(|m| m.and_then(resolve)).collect();
    let mut members = vec![0; modes.len()];
    for k in membership.iter().flatten() {
        members[*k] += 1;
    }
    let valid = paths.len() - invalid.len();
    let draw_step = 0.01 * problem.space.maximum_extent();
    Compression {
        problem: problem.name.clone(),
        space: problem.space.kind().to_string(),
        seed: problem.params.seed,
        paths: paths.len(),
        valid,
        invalid_count: invalid.len(),
        compression_ratio: if modes.is_empty() {
            0.0
        } else {
            valid as f64 / modes.len() as f64
        },
        modes: modes
            .iter()
            .map(|m| record(problem, m, draw_step))
            .collect(),
        membership,
        members,
        invalid,
        joined_early,
        optimized,
        merges,
        time_s: started.elapsed().as_secs_f64(),
    }
}

/// One path's fate within its batch: a pure function of the path, its index and the
/// modes converged before the batch.
fn process<S: StateSpace>(
    problem: &Problem<S>,
    optimizer: &dyn PathOptimizer<S>,
    recorded: &RecordedPath,
    index: usize,
    converged: &[&Mode<S>],
    options: &CompressOptions,
) -> Outcome<S> {
    let coordinates = match &recorded.states {
        Ok(c) => c,
        Err(reason) => return Outcome::Invalid(reason.clone()),
    };
    let mut path = match check_recorded_path(problem, coordinates) {
        Ok(p) => p,
        Err(reason) => return Outcome::Invalid(reason),
    };
    let (seed, id) = (problem.params.seed, index as u64);
    let step = comparison_step(problem);
    let probes = options.probe_iterations.min(options.max_iterations);
    for iteration in 0..probes {
        path = optimizer.iterate(problem, &path, iteration_seed(seed, id, iteration));
    }
    let mut mode = Mode::new(problem, id, path, step);
    mode.iterations = probes;
    let by_state =
        problem.params.mode_distance == ModeDistance::State || mode.dense_keypoints.is_none();
    for other in converged {
        if mode.cost < other.cost - problem.epsilon_e(other.cost) {
            continue; // a better representative: optimize it and let the merge decide
        }
        let close = (by_state
            && frechet_upper_bound(&problem.space, &mode.dense, &other.dense) < problem.epsilon())
            || equivalent(problem, &mode, other);
        if close {
            return Outcome::Joined(other.id);
        }
    }
    while !mode.converged && mode.iterations < options.max_iterations {
        let next = optimizer.iterate(
            problem,
            &mode.path,
            iteration_seed(seed, id, mode.iterations),
        );
        mode.update(problem, next, step);
    }
    Outcome::Optimized(mode)
}

/// The record of a mode as `pathmodes run` writes it (densified for drawing).
fn record<S: StateSpace>(problem: &Problem<S>, mode: &Mode<S>, step: f64) -> ModeRecord {
    let dense = densify(&problem.space, &mode.path, step);
    ModeRecord {
        cost: mode.cost,
        converged: mode.converged,
        iterations: mode.iterations,
        states: dense.iter().map(|s| problem.space.coordinates(s)).collect(),
        points: dense.iter().map(|s| problem.space.embed(s)).collect(),
        class: None,
        keypoints: super::ModeKeypoints::of(&problem.space, &dense),
    }
}

impl Compression {
    /// The modes as a [`ModeSet`](super::ModeSet) (for MCAP export): no roadmap, the
    /// optimizer iterations of the modes as its iterations, `converged` when every mode
    /// converged.
    pub fn to_mode_set(&self) -> super::ModeSet {
        let converged = self.modes.iter().all(|m| m.converged);
        super::ModeSet {
            problem: self.problem.clone(),
            space: self.space.clone(),
            seed: self.seed,
            termination: if converged {
                super::Termination::Converged
            } else {
                super::Termination::Iterations
            },
            converged,
            time_s: self.time_s,
            roadmap: Default::default(),
            iterations: self.modes.iter().map(|m| m.iterations).sum(),
            modes: self.modes.clone(),
            scene: None,
            joint_names: None,
            first_path_s: None,
            classes: None,
            collision: None,
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::problem::{Path, PlannerParams};
    use crate::space::Plane;

    /// Leaves paths as they are, so that the order of merges is known.
    struct Keep;
    impl PathOptimizer<Plane> for Keep {
        fn iterate(&self, _: &Problem<Plane>, path: &[[f64; 2]], _: u64) -> Path<Plane> {
            path.to_vec()
        }
    }

    fn above(y: f64) -> RecordedPath {
        RecordedPath {
            source: String::new(),
            line: None,
            states: Ok(vec![vec![1.0, 5.0], vec![5.0, y], vec![9.0, 5.0]]),
        }
    }

    #[test]
    fn members_of_a_mode_that_loses_a_merge_go_to_the_winner() {
        let p = crate::problem::fixtures::disc(1.0, PlannerParams::default());
        let options = CompressOptions {
            first_batch: 1,
            max_batch: 1,
            ..Default::default()
        };
        // 0 founds the mode; 1 joins it (within ε, not cheaper); 2 is within ε but
        // cheaper, so it is optimized and wins the merge; 3 joins the winner.
        let paths = [above(7.6), above(7.62), above(7.45), above(7.5)];
        let c = compress(&p, &Keep, &paths, &options);
        assert_eq!(c.modes.len(), 1);
        assert_eq!(c.membership, vec![Some(0); 4]);
        assert_eq!((c.joined_early, c.optimized, c.merges), (2, 2, 1));
        let top = c.modes[0].states.iter().map(|s| s[1]).fold(0.0, f64::max);
        assert_eq!(top, 7.45, "the cheapest path represents the mode");
        assert_eq!(c.members, vec![4]);
    }
}
