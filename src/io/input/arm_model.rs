//! [`ArmModel`]: a robot's collision model by name, and the arm space and validity
//! checker built from it (the one place the problem inputs meet the robot model).

use super::RobotFiles;
use crate::collision::World;
use crate::error::{Result, invalid};
use crate::robot::{ArmGroup, CollisionModel, Robot, RobotCollider, Srdf};
use crate::space::Arm;
use crate::validity::ArmValidity;
use std::sync::Arc;

/// The collision model names a problem may use.
pub const MODEL_NAMES: &str =
    "convex-parts (default), convex (\"mesh\" is the same), exact, spheres, spheres-scalar";

/// A robot's collision geometry, built once and shared by every problem.
pub(super) struct ArmModel {
    name: &'static str,
    collider: Arc<RobotCollider>,
}

impl ArmModel {
    /// The model `name` (see [`MODEL_NAMES`]) of `robot`; `"spheres"` reads the
    /// spherized URDF of `files`.
    pub(super) fn load(
        robot: &Robot,
        srdf: Option<&Srdf>,
        files: &RobotFiles,
        name: Option<&str>,
    ) -> Result<Self> {
        let (name, collider) = match name.unwrap_or("convex-parts") {
            "convex" | "mesh" => (
                "convex",
                RobotCollider::new(robot, CollisionModel::Meshes { exact: false }, srdf)?,
            ),
            "convex-parts" => (
                "convex-parts",
                RobotCollider::new(robot, CollisionModel::ConvexParts, srdf)?,
            ),
            "exact" => (
                "exact",
                RobotCollider::new(robot, CollisionModel::Meshes { exact: true }, srdf)?,
            ),
            "spheres" | "spheres-scalar" => {
                let path = files.spherized.as_ref().ok_or_else(|| {
                    invalid(format!(
                        "model \"spheres\" needs a spherized URDF (robot.spherized, or {} beside {})",
                        "<name>_spherized.urdf",
                        files.urdf.display()
                    ))
                })?;
                let spheres = Robot::from_urdf_file(path)?;
                (
                    if name == Some("spheres-scalar") {
                        "spheres-scalar"
                    } else {
                        "spheres"
                    },
                    RobotCollider::with_geometry(robot, &spheres, CollisionModel::Spheres, srdf)?,
                )
            }
            other => {
                return Err(invalid(format!(
                    "unknown collision model {other:?}; models: {MODEL_NAMES}"
                )));
            }
        };
        Ok(Self {
            name,
            collider: Arc::new(collider),
        })
    }

    /// `"convex"`, `"convex-parts"`, `"exact"`, `"spheres"` (the SIMD sphere path where it
    /// applies) or `"spheres-scalar"` (the same spheres on the scalar collider only).
    pub(super) fn name(&self) -> &'static str {
        self.name
    }

    /// Warnings from building the collision model (SRDF entries naming unknown links).
    pub(super) fn notes(&self) -> &[String] {
        self.collider.notes()
    }

    /// The joint space of `group`, the other joints held at `template`.
    pub(super) fn space(
        &self,
        robot: &Arc<Robot>,
        group: ArmGroup,
        template: Vec<f64>,
    ) -> Result<Arm> {
        Arm::new(robot.clone(), group)?.with_template(template)
    }

    /// Self- and world-collision checks of `arm` among `world`.
    pub(super) fn validity(&self, arm: &Arm, world: Arc<World>) -> Result<ArmValidity> {
        let validity = ArmValidity::new(Arc::new(arm.clone()), self.collider.clone(), world);
        Ok(if self.name == "spheres-scalar" {
            validity.without_simd()
        } else {
            validity
        })
    }
}
