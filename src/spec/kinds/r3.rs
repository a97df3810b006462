//! `kind = "r3"`: a rigid body of shapes that translates only, among rigid obstacles.

pub use crate::space::R3;

use super::rigid::rigid_parts;
use super::values::bounds_of;
use crate::error::{Result, invalid};
use crate::problem::{MotionCheck, Problem};
use crate::space::{R3State, Se3State};
use crate::spec::{BuildContext, ProblemFile, RobotRule, SpaceKind, SpaceTable};
use crate::validity::{RigidValidity, StateValidity};
use serde::{Deserialize, Serialize};

/// `kind = "r3"`.
///
/// ```
/// let text = r#"
/// name = "drone"
/// [space]
/// kind = "r3"
/// bounds = [[0.0, 10.0], [0.0, 4.0], [0.0, 3.0]]
/// [robot]
/// shapes = [{ type = "sphere", radius = 0.3 }]
/// [[obstacles]]
/// type = "box"
/// size = [1.0, 4.0, 3.0]
/// pose = { xyz = [5.0, 2.0, 1.5] }
/// [query]
/// start = [1.0, 2.0, 1.5]
/// goal = [9.0, 2.0, 1.5]
/// "#;
/// // A wall across the whole room: no way round it.
/// let loaded = pathmodes::io::parse_problem(text, "drone.toml".as_ref()).unwrap();
/// assert_eq!(loaded.problem.kind(), "r3");
/// let pathmodes::io::AnyProblem::R3(p) = &loaded.problem else { panic!() };
/// assert!(p.validity.is_valid(&[1.0, 2.0, 1.5]));
/// assert!(!p.validity.is_valid(&[5.0, 1.0, 1.0]));
/// let quaternion = text.replace("goal = [9.0, 2.0, 1.5]", "goal = [9.0, 2.0, 1.5, 0.0, 0.0, 0.0, 1.0]");
/// let err = pathmodes::io::parse_problem(&quaternion, "q.toml".as_ref()).err().unwrap();
/// assert!(err.to_string().contains("query.goal"), "{err}");
/// ```
#[derive(Clone, Debug, PartialEq, Serialize, Deserialize)]
pub struct R3Spec {
    /// `[[x_min, x_max], [y_min, y_max], [z_min, z_max]]`.
    pub bounds: [[f64; 2]; 3],
}

impl SpaceKind for R3 {
    type Spec = R3Spec;
    const KEYS: &'static [&'static str] = &["bounds"];
    const ROBOT: RobotRule = RobotRule::Shapes;

    fn read(table: &SpaceTable) -> Result<R3Spec> {
        Ok(R3Spec {
            bounds: bounds_of(&table.kind, table.bounds.as_deref())?,
        })
    }

    fn write(spec: &R3Spec) -> SpaceTable {
        SpaceTable {
            bounds: Some(spec.bounds.to_vec()),
            ..Default::default()
        }
    }

    fn build(spec: &R3Spec, file: ProblemFile, cx: &mut BuildContext) -> Result<Problem<Self>> {
        if file.planner.motion == MotionCheck::Continuous {
            return Err(invalid(
                "planner.motion = \"continuous\" is for plane, se2 and se3; an r3 space checks motions discretely"
                    .into(),
            ));
        }
        let (body, world) = rigid_parts(&file, "r3", cx)?;
        let space = R3::new(spec.bounds)?;
        let validity = Translating(RigidValidity::r3(&space, body, world));
        super::finish::finish(file, space, validity)
    }

    fn bounds(spec: &R3Spec) -> Option<&[[f64; 2]]> {
        Some(&spec.bounds)
    }
}

/// The rigid-body check of a body that keeps the identity orientation.
struct Translating(RigidValidity);

/// The pose of an R³ state: its position, the identity rotation.
fn pose(s: &R3State) -> Se3State {
    [s[0], s[1], s[2], 0.0, 0.0, 0.0, 1.0]
}

impl StateValidity<R3State> for Translating {
    fn is_valid(&self, s: &R3State) -> bool {
        StateValidity::<Se3State>::is_valid(&self.0, &pose(s))
    }

    fn collision_report(&self, s: &R3State) -> Option<String> {
        StateValidity::<Se3State>::collision_report(&self.0, &pose(s))
    }
}
