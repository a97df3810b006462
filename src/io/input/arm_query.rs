//! [`ArmQuery`]: start and goal of a planning group, and where every other joint is held.

use super::MotionPlanRequest;
use crate::error::{Result, invalid};
use crate::robot::{ArmGroup, Robot};
use std::collections::BTreeMap;

/// Start and goal over a planning group's joints (in the group's order), and the full
/// configuration (one value per movable joint of the robot, in URDF order) whose
/// non-group values hold the other joints still.
#[derive(Clone, Debug, PartialEq)]
pub struct ArmQuery {
    /// A full configuration; the group's entries are overwritten by every state.
    pub template: Vec<f64>,
    /// Start positions of the group's joints.
    pub start: Vec<f64>,
    /// Goal positions of the group's joints.
    pub goal: Vec<f64>,
}

/// How far (rad or m) a start or goal value may lie outside its joint's limits and be
/// clamped onto them with a warning, as MoveIt accepts states within a small tolerance
/// of the bounds (URDF limits of ±3.14159 with states at ±π are 2.65e-6 out).
pub const JOINT_TOLERANCE: f64 = 1e-5;

impl ArmQuery {
    /// Clamp the start and goal values within [`JOINT_TOLERANCE`] outside their joint's
    /// limits onto the limits, one warning per value naming the joint; a value farther
    /// out is an [`Error::JointOutOfLimits`](crate::Error::JointOutOfLimits).
    pub fn fit_to_limits(&mut self, robot: &Robot, group: &ArmGroup) -> Result<Vec<String>> {
        let mut warnings = Vec::new();
        for (what, values) in [("start", &mut self.start), ("goal", &mut self.goal)] {
            for (value, &j) in values.iter_mut().zip(&group.joints) {
                let joint = &robot.joints()[j];
                let Some(l) = joint.limits else { continue };
                let x = *value;
                if !x.is_finite() || (l.lower..=l.upper).contains(&x) {
                    continue;
                }
                let bound = x.clamp(l.lower, l.upper);
                if (x - bound).abs() > JOINT_TOLERANCE {
                    return Err(crate::Error::JointOutOfLimits {
                        what: what.into(),
                        joint: joint.name.clone(),
                        value: x,
                        lower: l.lower,
                        upper: l.upper,
                    });
                }
                warnings.push(format!(
                    "{what} joint {:?} at {x} is {:.3e} outside its limits [{}, {}] (within the tolerance {JOINT_TOLERANCE}); clamped to {bound}",
                    joint.name,
                    (x - bound).abs(),
                    l.lower,
                    l.upper
                ));
                *value = bound;
            }
        }
        Ok(warnings)
    }

    /// The query of a problem file: `start` and `goal` over the group, `hold` the values
    /// of movable joints outside it (the others at 0, clamped into their limits).
    pub fn from_file(
        robot: &Robot,
        group: &ArmGroup,
        hold: &BTreeMap<String, f64>,
        start: &[f64],
        goal: &[f64],
    ) -> Result<Self> {
        let mut template = robot.neutral_configuration();
        for (name, &value) in hold {
            let variable = held_variable(robot, group, name)
                .map_err(|why| invalid(format!("robot.hold.{name}: {why}")))?;
            check_limits(robot, name, value)
                .map_err(|why| invalid(format!("robot.hold.{name}: {why}")))?;
            template[variable] = value;
        }
        Ok(Self {
            template,
            start: start.to_vec(),
            goal: goal.to_vec(),
        })
    }

    /// The values held outside the group, by joint name.
    pub fn held(&self, robot: &Robot, group: &ArmGroup) -> BTreeMap<String, f64> {
        robot
            .movable_joints()
            .iter()
            .enumerate()
            .filter(|(_, j)| !group.joints.contains(j))
            .map(|(v, &j)| (robot.joints()[j].name.clone(), self.template[v]))
            .collect()
    }
}

/// The configuration index of movable joint `name` outside the group, or why not.
fn held_variable(robot: &Robot, group: &ArmGroup, name: &str) -> Result<usize, String> {
    let Some(j) = robot.joint_index(name) else {
        return Err(format!("robot {:?} has no joint {name:?}", robot.name()));
    };
    if group.joints.contains(&j) {
        return Err(format!(
            "joint {name:?} is in the planning group {:?}; give it in query.start/goal",
            group.name
        ));
    }
    robot
        .movable_joints()
        .iter()
        .position(|&m| m == j)
        .ok_or_else(|| format!("joint {name:?} does not move (fixed or mimic)"))
}

fn check_limits(robot: &Robot, name: &str, value: f64) -> Result<(), String> {
    let limits = robot.joint(name).and_then(|j| j.limits);
    match limits {
        _ if !value.is_finite() => Err(format!("{value} is not a finite number")),
        Some(l) if value < l.lower || value > l.upper => Err(format!(
            "{value} is outside the joint's limits [{}, {}]",
            l.lower, l.upper
        )),
        _ => Ok(()),
    }
}

/// The query of a MoveIt request: the group's start from the start state, its goal from
/// the joint constraints; movable joints outside the group are held at the start state's
/// values (0 where it gives none). Joints the robot does not move (fixed ones, like the
/// Panda's fingers in its MotionBenchMaker URDF) or does not have are ignored.
///
/// Errors ([`Error::InvalidProblem`](crate::Error::InvalidProblem)) name the joint: a group
/// joint missing from the start state or from the goal, a goal for a joint outside the
/// group that differs from where it is held, a held value outside its limits.
pub fn query_from_request(
    robot: &Robot,
    group: &ArmGroup,
    request: &MotionPlanRequest,
) -> Result<ArmQuery> {
    let mut template = robot.neutral_configuration();
    for (name, value) in &request.start {
        if let Ok(v) = held_variable(robot, group, name) {
            check_limits(robot, name, *value)
                .map_err(|why| invalid(format!("start_state joint {name:?}: {why}")))?;
            template[v] = *value;
        }
    }
    let names = group.joint_names(robot);
    let mut start = Vec::with_capacity(names.len());
    let mut goal = Vec::with_capacity(names.len());
    for name in &names {
        start.push(request.start_position(name).ok_or_else(|| {
            invalid(format!(
                "start_state has no position for joint {name:?} of planning group {:?}",
                group.name
            ))
        })?);
        goal.push(request.goal_position(name).ok_or_else(|| {
            invalid(format!(
                "goal_constraints have no joint constraint for joint {name:?} of planning group {:?}",
                group.name
            ))
        })?);
    }
    for (name, value) in &request.goal {
        if let Ok(v) = held_variable(robot, group, name)
            && (template[v] - value).abs() > 1e-9
        {
            return Err(invalid(format!(
                "goal_constraints move joint {name:?} (to {value}), which is outside planning group {:?} and held at {}",
                group.name, template[v]
            )));
        }
    }
    Ok(ArmQuery {
        template,
        start,
        goal,
    })
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::io::parse_moveit_request;
    use std::path::Path;

    const URDF: &str = r#"<robot name="r">
      <link name="base"/><link name="upper"/><link name="tool"/><link name="finger"/>
      <link name="cap"/>
      <joint name="shoulder" type="revolute"><parent link="base"/><child link="upper"/>
        <axis xyz="0 0 1"/><limit lower="-2" upper="2" effort="1" velocity="1"/></joint>
      <joint name="wrist" type="continuous"><parent link="upper"/><child link="tool"/>
        <origin xyz="1 0 0"/><axis xyz="0 0 1"/></joint>
      <joint name="grip" type="prismatic"><parent link="tool"/><child link="finger"/>
        <axis xyz="1 0 0"/><limit lower="0" upper="0.1" effort="1" velocity="1"/></joint>
      <joint name="weld" type="fixed"><parent link="tool"/><child link="cap"/></joint>
    </robot>"#;

    fn setup() -> (Robot, ArmGroup) {
        let robot = Robot::from_urdf_str(URDF, Path::new(".")).unwrap();
        let group = ArmGroup::from_joint_names(&robot, &["shoulder", "wrist"]).unwrap();
        (robot, group)
    }

    fn request(text: &str) -> MotionPlanRequest {
        parse_moveit_request(text, Path::new("r.yaml")).unwrap()
    }

    #[test]
    fn joints_outside_the_group_are_held_at_the_request_values() {
        let (robot, group) = setup();
        let r = request(
            "start_state: {joint_state: {name: [grip, wrist, shoulder, weld, other], position: [0.05, 0.2, 0.1, 9, 9]}}\n\
             goal_constraints: [{joint_constraints: [{joint_name: shoulder, position: 1}, {joint_name: wrist, position: -1}]}]",
        );
        let q = query_from_request(&robot, &group, &r).unwrap();
        assert_eq!(q.start, [0.1, 0.2]);
        assert_eq!(q.goal, [1.0, -1.0]);
        assert_eq!(q.template[2], 0.05);
        assert_eq!(q.held(&robot, &group).get("grip"), Some(&0.05));
    }

    #[test]
    fn missing_group_joints_and_moved_held_joints_are_named() {
        let (robot, group) = setup();
        let r = request(
            "start_state: {joint_state: {name: [shoulder], position: [0.1]}}\n\
             goal_constraints: [{joint_constraints: [{joint_name: shoulder, position: 1}, {joint_name: wrist, position: 1}]}]",
        );
        let e = query_from_request(&robot, &group, &r).unwrap_err();
        assert!(e.to_string().contains("\"wrist\""), "{e}");
        let r = request(
            "start_state: {joint_state: {name: [shoulder, wrist, grip], position: [0.1, 0, 0]}}\n\
             goal_constraints: [{joint_constraints: [{joint_name: shoulder, position: 1}, {joint_name: wrist, position: 1}, {joint_name: grip, position: 0.1}]}]",
        );
        let e = query_from_request(&robot, &group, &r).unwrap_err();
        assert!(e.to_string().contains("\"grip\""), "{e}");
        let r = request(
            "start_state: {joint_state: {name: [shoulder, wrist, grip], position: [0.1, 0, 0.5]}}\n\
             goal_constraints: [{joint_constraints: [{joint_name: shoulder, position: 1}, {joint_name: wrist, position: 1}]}]",
        );
        let e = query_from_request(&robot, &group, &r).unwrap_err();
        assert!(e.to_string().contains("limits"), "{e}");
    }

    #[test]
    fn problem_file_holds_are_checked() {
        let (robot, group) = setup();
        let hold = |name: &str, v: f64| BTreeMap::from([(name.to_string(), v)]);
        let q = ArmQuery::from_file(
            &robot,
            &group,
            &hold("grip", 0.02),
            &[0.0, 0.0],
            &[1.0, 1.0],
        )
        .unwrap();
        assert_eq!(q.template, [0.0, 0.0, 0.02]);
        for (name, v, why) in [
            ("shoulder", 0.0, "planning group"),
            ("weld", 0.0, "does not move"),
            ("elbow", 0.0, "no joint"),
            ("grip", 1.0, "limits"),
        ] {
            let e = ArmQuery::from_file(&robot, &group, &hold(name, v), &[0.0; 2], &[1.0; 2])
                .unwrap_err();
            assert!(e.to_string().contains(why), "{name}: {e}");
        }
    }
}
