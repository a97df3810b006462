//! [`finish`]: a problem file's problem in its space and world, start and goal read.

use crate::error::Result;
use crate::problem::Problem;
use crate::space::StateSpace;
use crate::spec::ProblemFile;
use crate::validity::StateValidity;

/// The problem of `file` in `space` among `world`: its start and goal read in `space`
/// (errors name `query.start` and `query.goal`), its `[planner]` parameters.
pub(crate) fn finish<S, V>(file: ProblemFile, space: S, world: V) -> Result<Problem<S>>
where
    S: StateSpace,
    V: StateValidity<S::State> + 'static,
{
    let start = space
        .state_from_coordinates(&file.query.start)
        .map_err(|e| e.of_state("query.start"))?;
    let goal = space
        .state_from_coordinates(&file.query.goal)
        .map_err(|e| e.of_state("query.goal"))?;
    Problem::new(file.name, space, world, start, goal, file.planner)
}
