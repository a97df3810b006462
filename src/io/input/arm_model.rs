//! [`ArmModel`]: a robot's collision model by name, and the arm space and validity
//! checker built from it (the one place the problem inputs meet the robot model).
//!
//! Without a model name a robot with a spherized URDF searches on its spheres (the SIMD
//! path) and every returned mode is certified on its `convex-parts` meshes; a robot
//! without one searches on `convex-parts`. A named model searches and returns on that
//! model alone, as it always did.

use super::RobotFiles;
use crate::collision::World;
use crate::error::{Result, invalid};
use crate::problem::Certifier;
use crate::robot::{ArmGroup, CollisionModel, Robot, RobotCollider, Srdf};
use crate::space::Arm;
use crate::validity::{ArmValidity, MotionValidator};
use std::sync::Arc;

/// The collision model names a problem may use.
pub const MODEL_NAMES: &str = "convex-parts, convex (\"mesh\" is the same), exact, spheres, \
     spheres-scalar (default: spheres certified on convex-parts with a spherized URDF, \
     else convex-parts)";

/// The model that certifies the modes of a default sphere search.
const CERTIFYING_MODEL: &str = "convex-parts";

/// A robot's collision geometry, built once and shared by every problem.
pub(super) struct ArmModel {
    name: &'static str,
    collider: Arc<RobotCollider>,
    /// The `convex-parts` collider that certifies the modes of a default sphere search.
    certify: Option<Arc<RobotCollider>>,
    /// Whether the model was named (a problem file's `robot.model`, `--model`).
    explicit: bool,
}

impl ArmModel {
    /// The model `name` (see [`MODEL_NAMES`]) of `robot`; `"spheres"` reads the
    /// spherized URDF of `files`. Without a name: spheres certified on convex parts when
    /// `files` has a spherized URDF, else convex parts.
    pub(super) fn load(
        robot: &Robot,
        srdf: Option<&Srdf>,
        files: &RobotFiles,
        name: Option<&str>,
    ) -> Result<Self> {
        if name.is_none() && files.spherized.is_some() {
            let mut model = Self::load(robot, srdf, files, Some("spheres"))?;
            model.explicit = false;
            model.certify = Some(Arc::new(RobotCollider::new(
                robot,
                CollisionModel::ConvexParts,
                srdf,
            )?));
            return Ok(model);
        }
        let explicit = name.is_some();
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
            certify: None,
            explicit,
        })
    }

    /// `"convex"`, `"convex-parts"`, `"exact"`, `"spheres"` (the SIMD sphere path where it
    /// applies) or `"spheres-scalar"` (the same spheres on the scalar collider only).
    pub(super) fn name(&self) -> &'static str {
        self.name
    }

    /// The model's name when it was named (what a result's scene records, so that the
    /// problem is rebuilt the same way); `None` when chosen by default.
    pub(super) fn explicit_name(&self) -> Option<&'static str> {
        self.explicit.then_some(self.name)
    }

    /// The model that certifies the returned modes (`"convex-parts"` after a default
    /// sphere search), if any.
    pub(super) fn certified_by(&self) -> Option<&'static str> {
        self.certify.as_ref().map(|_| CERTIFYING_MODEL)
    }

    /// Warnings from building the collision model (SRDF entries naming unknown links).
    pub(super) fn notes(&self) -> &[String] {
        self.collider.notes()
    }

    /// The certifying model's own checker of `arm` among `world` (to search on it where
    /// the search model cannot start), when this model certifies.
    pub(super) fn certifying_validity(&self, arm: &Arm, world: Arc<World>) -> Option<ArmValidity> {
        let collider = self.certify.as_ref()?;
        Some(ArmValidity::new(
            Arc::new(arm.clone()),
            collider.clone(),
            world,
        ))
    }

    /// The certifier of `arm`'s modes among `world` (state checks on the certifying
    /// collider, segments every `resolution`), when this model certifies.
    pub(super) fn certifier(
        &self,
        arm: &Arm,
        world: Arc<World>,
        resolution: f64,
    ) -> Option<Certifier<Arm>> {
        let collider = self.certify.as_ref()?;
        Some(Certifier {
            model: CERTIFYING_MODEL.into(),
            validity: Arc::new(ArmValidity::new(
                Arc::new(arm.clone()),
                collider.clone(),
                world,
            )),
            motion: Arc::new(MotionValidator::new(resolution)),
        })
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
