//! Import of a MoveIt motion-plan request (YAML, as `moveit_msgs/MotionPlanRequest`).
//!
//! Read: `group_name`, `start_state.joint_state` (`name` and `position`, same length) and
//! the first entry of `goal_constraints` with its `joint_constraints` (`joint_name`,
//! `position`; tolerances and weights are ignored: the goal is the exact joint vector).
//! Everything else (planner id, workspace, time limits) is ignored. A request with
//! several goal-constraint sets uses the first and says so in
//! [`MotionPlanRequest::notes`]; goals given as position or orientation constraints are
//! refused (they need inverse kinematics).
//!
//! ```
//! use pathmodes::io::parse_moveit_request;
//! let yaml = r#"
//! group_name: arm
//! start_state:
//!   joint_state:
//!     name: [j1, j2, finger]
//!     position: [0.1, 0.2, 0.04]
//! goal_constraints:
//!   - joint_constraints:
//!       - {joint_name: j1, position: 1.0}
//!       - {joint_name: j2, position: -1.0}
//! "#;
//! let request = parse_moveit_request(yaml, "request.yaml".as_ref()).unwrap();
//! assert_eq!(request.group_name.as_deref(), Some("arm"));
//! assert_eq!(request.start_position("finger"), Some(0.04));
//! assert_eq!(request.goal_position("j2"), Some(-1.0));
//! assert_eq!(request.goal_position("finger"), None);
//!
//! let err = parse_moveit_request("start_state: [", "bad.yaml".as_ref()).unwrap_err();
//! assert!(err.to_string().starts_with("bad.yaml: "));
//! assert!(err.to_string().contains("line"));
//! ```

use crate::error::{Error, Result};
use serde::Deserialize;
use std::path::Path;

/// The parts of a motion-plan request that define a joint-space query.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct MotionPlanRequest {
    /// The planning group the request names (`group_name`), if any.
    pub group_name: Option<String>,
    /// Start joint positions, `(joint name, position)` in the file's order.
    pub start: Vec<(String, f64)>,
    /// Goal joint positions from the first goal-constraint set, in the file's order.
    pub goal: Vec<(String, f64)>,
    /// Things the import ignored that a user may want to know about.
    pub notes: Vec<String>,
}

impl MotionPlanRequest {
    /// The start position of `joint`, if the request names it.
    pub fn start_position(&self, joint: &str) -> Option<f64> {
        lookup(&self.start, joint)
    }

    /// The goal position of `joint`, if the goal constrains it.
    pub fn goal_position(&self, joint: &str) -> Option<f64> {
        lookup(&self.goal, joint)
    }
}

fn lookup(list: &[(String, f64)], joint: &str) -> Option<f64> {
    list.iter().find(|(n, _)| n == joint).map(|&(_, v)| v)
}

/// Read the motion-plan-request YAML file at `path`.
pub fn load_moveit_request(path: &Path) -> Result<MotionPlanRequest> {
    let text = crate::io::read_text(path)?;
    parse_moveit_request(&text, path)
}

/// Parse motion-plan-request YAML; `path` is only used in error messages.
pub fn parse_moveit_request(text: &str, path: &Path) -> Result<MotionPlanRequest> {
    let parse = |message: String| Error::Parse {
        path: path.to_path_buf(),
        message,
    };
    let msg: RequestMsg = serde_yaml_ng::from_str(text).map_err(|e| parse(e.to_string()))?;
    let mut out = MotionPlanRequest {
        group_name: msg.group_name.filter(|g| !g.is_empty()),
        ..Default::default()
    };
    let Some(state) = msg.start_state.and_then(|s| s.joint_state) else {
        return Err(parse(
            "no start_state.joint_state (name and position lists) in the request".into(),
        ));
    };
    if state.name.len() != state.position.len() {
        return Err(parse(format!(
            "start_state.joint_state has {} names but {} positions",
            state.name.len(),
            state.position.len()
        )));
    }
    out.start = state.name.into_iter().zip(state.position).collect();
    let Some(first) = msg.goal_constraints.first() else {
        return Err(parse(
            "no goal_constraints in the request (need joint_constraints)".into(),
        ));
    };
    if msg.goal_constraints.len() > 1 {
        out.notes.push(format!(
            "the request has {} goal-constraint sets; the first is used",
            msg.goal_constraints.len()
        ));
    }
    if first.joint_constraints.is_empty() {
        let other =
            if first.position_constraints.is_empty() && first.orientation_constraints.is_empty() {
                ""
            } else {
                " (position and orientation goals need inverse kinematics, which is not supported)"
            };
        return Err(parse(format!(
            "goal_constraints[0] has no joint_constraints{other}"
        )));
    }
    for c in &first.joint_constraints {
        if lookup(&out.goal, &c.joint_name).is_some() {
            return Err(parse(format!(
                "goal_constraints[0] constrains joint {:?} twice",
                c.joint_name
            )));
        }
        out.goal.push((c.joint_name.clone(), c.position));
    }
    for (name, v) in out.start.iter().chain(&out.goal) {
        if !v.is_finite() {
            return Err(parse(format!(
                "joint {name:?} has a non-finite position {v}"
            )));
        }
    }
    Ok(out)
}

#[derive(Deserialize)]
struct RequestMsg {
    group_name: Option<String>,
    start_state: Option<RobotStateMsg>,
    #[serde(default)]
    goal_constraints: Vec<ConstraintsMsg>,
}

#[derive(Deserialize)]
struct RobotStateMsg {
    joint_state: Option<JointStateMsg>,
}

#[derive(Deserialize)]
struct JointStateMsg {
    #[serde(default)]
    name: Vec<String>,
    #[serde(default)]
    position: Vec<f64>,
}

#[derive(Deserialize)]
struct ConstraintsMsg {
    #[serde(default)]
    joint_constraints: Vec<JointConstraintMsg>,
    #[serde(default)]
    position_constraints: Vec<serde_yaml_ng::Value>,
    #[serde(default)]
    orientation_constraints: Vec<serde_yaml_ng::Value>,
}

#[derive(Deserialize)]
struct JointConstraintMsg {
    joint_name: String,
    position: f64,
}

#[cfg(test)]
mod tests {
    use super::*;

    fn parse(text: &str) -> Result<MotionPlanRequest> {
        parse_moveit_request(text, Path::new("r.yaml"))
    }

    #[test]
    fn mismatched_start_lists_are_an_error() {
        let e = parse(
            "start_state: {joint_state: {name: [a, b], position: [1]}}\n\
             goal_constraints: [{joint_constraints: [{joint_name: a, position: 0}]}]",
        )
        .unwrap_err();
        assert!(e.to_string().contains("2 names but 1 positions"), "{e}");
        assert_eq!(e.exit_code(), 3);
    }

    #[test]
    fn missing_goal_is_an_error() {
        let e = parse("start_state: {joint_state: {name: [a], position: [1]}}").unwrap_err();
        assert!(e.to_string().contains("no goal_constraints"), "{e}");
    }

    #[test]
    fn pose_goals_are_refused_by_name() {
        let e = parse(
            "start_state: {joint_state: {name: [a], position: [1]}}\n\
             goal_constraints: [{position_constraints: [{link_name: tip}]}]",
        )
        .unwrap_err();
        assert!(e.to_string().contains("inverse kinematics"), "{e}");
    }

    #[test]
    fn a_wrong_type_names_its_line() {
        let e = parse(
            "group_name: arm\nstart_state:\n  joint_state:\n    name: [a]\n    position: [x]\n",
        )
        .unwrap_err();
        assert!(e.to_string().contains("line 5"), "{e}");
    }

    #[test]
    fn several_goal_sets_use_the_first_with_a_note() {
        let r = parse(
            "start_state: {joint_state: {name: [a], position: [1]}}\n\
             goal_constraints:\n\
             - {joint_constraints: [{joint_name: a, position: 2}]}\n\
             - {joint_constraints: [{joint_name: a, position: 3}]}",
        )
        .unwrap();
        assert_eq!(r.goal_position("a"), Some(2.0));
        assert_eq!(r.notes.len(), 1);
    }
}
