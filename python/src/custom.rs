//! `Problem.custom`: a problem whose validity checker is a Python callable.

use crate::callback::{Callback, PyValidity};
use pathmodes::io::AnyProblem;
use pathmodes::problem::{MotionCheck, PlannerParams};
use pathmodes::space::StateSpace;
use pathmodes::spec::{PlaneSpec, Se2Spec, Se3Spec};
use pathmodes::{Error, Problem, Result};
use std::sync::Arc;

/// The space kinds `Problem.custom` builds (those given by bounds alone).
pub(crate) const CUSTOM_SPACE_KINDS: &str = "plane, se2, se3";

/// What `Problem.custom` was given, Python objects already converted.
pub(crate) struct CustomSpec {
    pub(crate) name: String,
    pub(crate) space: String,
    pub(crate) bounds: Vec<[f64; 2]>,
    pub(crate) rotation_weight: Option<f64>,
    pub(crate) start: Vec<f64>,
    pub(crate) goal: Vec<f64>,
    pub(crate) params: PlannerParams,
}

/// The problem of `spec` with `callback` as its validity checker. Building it checks
/// start and goal, so `callback` has been called (and may have raised) when this returns.
pub(crate) fn custom_problem(spec: CustomSpec, callback: &Arc<Callback>) -> Result<AnyProblem> {
    let kind = spec.space.as_str();
    if spec.params.motion == MotionCheck::Continuous {
        return Err(invalid(
            "planner.motion = \"continuous\" needs the built-in rigid-body checker; \
             Problem.custom checks motions discretely"
                .into(),
        ));
    }
    if spec.rotation_weight.is_some() && kind == "plane" {
        return Err(invalid(
            "rotation_weight does not apply to a plane space (it takes: bounds)".into(),
        ));
    }
    // Without a body there is no reach to default to: one distance unit per radian.
    const REACH: f64 = 1.0;
    let rotation_weight = spec.rotation_weight;
    // The spaces are made by their specs, as those of problem files are.
    match kind {
        "plane" => {
            let b = bounds(kind, &spec.bounds, 2)?;
            let space = PlaneSpec {
                bounds: [b[0], b[1]],
            }
            .build()?;
            build(spec, space, callback).map(AnyProblem::Plane)
        }
        "se2" => {
            let b = bounds(kind, &spec.bounds, 2)?;
            let space = Se2Spec {
                bounds: [b[0], b[1]],
                height: 0.0,
                rotation_weight,
            }
            .build(REACH)?;
            build(spec, space, callback).map(AnyProblem::Se2)
        }
        "se3" => {
            let b = bounds(kind, &spec.bounds, 3)?;
            let space = Se3Spec {
                bounds: [b[0], b[1], b[2]],
                rotation_weight,
            }
            .build(REACH)?;
            build(spec, space, callback).map(AnyProblem::Se3)
        }
        _ => Err(Error::UnknownSpace {
            kind: kind.into(),
            known: CUSTOM_SPACE_KINDS.into(),
        }),
    }
}

fn build<S: StateSpace + Clone + 'static>(
    spec: CustomSpec,
    space: S,
    callback: &Arc<Callback>,
) -> Result<Problem<S>> {
    let start = state(&space, &spec.start, "start")?;
    let goal = state(&space, &spec.goal, "goal")?;
    let validity = PyValidity::new(space.clone(), Arc::clone(callback));
    Problem::new(spec.name, space, validity, start, goal, spec.params)
}

fn state<S: StateSpace>(space: &S, coordinates: &[f64], what: &str) -> Result<S::State> {
    space
        .state_from_coordinates(coordinates)
        .map_err(|e| e.of_state(what))
}

fn bounds(kind: &str, bounds: &[[f64; 2]], axes: usize) -> Result<Vec<[f64; 2]>> {
    if bounds.len() == axes {
        return Ok(bounds.to_vec());
    }
    let example = if axes == 2 {
        "[[x_min, x_max], [y_min, y_max]]"
    } else {
        "[[x_min, x_max], [y_min, y_max], [z_min, z_max]]"
    };
    Err(invalid(format!(
        "bounds of a {kind} space has {} axes, need {axes}: {example}",
        bounds.len()
    )))
}

fn invalid(message: String) -> Error {
    Error::InvalidProblem { message }
}
