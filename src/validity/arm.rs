//! [`ArmValidity`]: joint limits, self-collision and world collision of a URDF arm.

use super::{SimdArm, StateValidity};
use crate::collision::World;
use crate::robot::{CollisionModel, CollisionScratch, Contact, RobotCollider};
use crate::space::{Arm, ArmState, StateSpace};
use nalgebra::Isometry3;
use std::cell::RefCell;
use std::sync::Arc;

/// A state of an [`Arm`] is free when every joint is within its limits and the robot,
/// posed by forward kinematics, touches neither itself (see [`RobotCollider`] for the
/// pairs checked) nor an obstacle of the world.
///
/// With the `spheres` model among a world of primitives the states are checked on the
/// SIMD sphere path ([`SimdArm`], `f32`); [`ArmValidity::contact`] and the reports stay
/// on the scalar collider (`f64` kinematics, parry).
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::collision::{PlacedShape, PoseSpec, ShapeSpec, World};
/// use pathmodes::robot::{ArmGroup, CollisionModel, Robot, RobotCollider};
/// use pathmodes::space::Arm;
/// use pathmodes::validity::ArmValidity;
/// use std::{path::Path, sync::Arc};
/// let urdf = r#"<robot name="stick">
///   <link name="base"/>
///   <link name="stick"><collision><origin xyz="0.5 0 0"/>
///     <geometry><box size="1 0.1 0.1"/></geometry></collision></link>
///   <joint name="turn" type="revolute"><parent link="base"/><child link="stick"/>
///     <axis xyz="0 0 1"/><limit lower="-3" upper="3" effort="1" velocity="1"/></joint>
/// </robot>"#;
/// let robot = Arc::new(Robot::from_urdf_str(urdf, Path::new(".")).unwrap());
/// let collider = RobotCollider::new(&robot, CollisionModel::default(), None).unwrap();
/// let pole = PlacedShape::new(ShapeSpec::Sphere { radius: 0.1 },
///     PoseSpec { xyz: [0.8, 0.0, 0.0], ..Default::default() }).named("pole");
/// let world = World::from_specs(&[pole], Path::new(".")).unwrap();
/// let arm = Arm::new(robot.clone(), ArmGroup::all(&robot)).unwrap();
/// let v = ArmValidity::new(Arc::new(arm), Arc::new(collider), Arc::new(world));
/// assert!(!v.is_valid(&vec![0.0]));
/// assert!(v.is_valid(&vec![1.0]));
/// assert_eq!(v.collision_report(&vec![0.0]).unwrap(), "stick with sphere \"pole\"");
/// assert!(v.collision_report(&vec![3.5]).unwrap().contains("limits"));
/// ```
#[derive(Clone, Debug)]
pub struct ArmValidity {
    arm: Arc<Arm>,
    collider: Arc<RobotCollider>,
    world: Arc<World>,
    simd: Option<Arc<SimdArm>>,
}

/// Per-thread buffers: configuration, link poses, shape poses.
type Scratch = (Vec<f64>, Vec<Isometry3<f64>>, CollisionScratch);

thread_local! {
    static SCRATCH: RefCell<Scratch> = const { RefCell::new((Vec::new(), Vec::new(), CollisionScratch::new())) };
}

impl ArmValidity {
    /// The checker of `arm`'s states with `collider`'s shapes among `world`'s obstacles,
    /// on the SIMD sphere path when the collider's model is [`CollisionModel::Spheres`]
    /// and that path applies (see [`SimdArm::new`]).
    pub fn new(arm: Arc<Arm>, collider: Arc<RobotCollider>, world: Arc<World>) -> Self {
        let simd = (collider.model() == CollisionModel::Spheres)
            .then(|| SimdArm::new(arm.clone(), &collider, &world))
            .flatten()
            .map(Arc::new);
        Self {
            arm,
            collider,
            world,
            simd,
        }
    }

    /// The same checker on the scalar collider only (to compare the two paths).
    pub fn without_simd(mut self) -> Self {
        self.simd = None;
        self
    }

    /// The same checks with the SIMD path's batches on the build's baseline instructions
    /// ([`SimdArm::without_avx2`]): the same answers, to measure one against the other.
    pub fn without_avx2(mut self) -> Self {
        self.simd = self.simd.map(|s| Arc::new(s.without_avx2()));
        self
    }

    /// The SIMD sphere path, when states are checked on it.
    pub fn simd(&self) -> Option<&Arc<SimdArm>> {
        self.simd.as_ref()
    }

    /// The space.
    pub fn arm(&self) -> &Arc<Arm> {
        &self.arm
    }

    /// The robot's collision shapes.
    pub fn collider(&self) -> &Arc<RobotCollider> {
        &self.collider
    }

    /// The obstacles.
    pub fn world(&self) -> &Arc<World> {
        &self.world
    }

    /// The first contact of the robot at `state` (self or world), ignoring limits.
    pub fn contact(&self, state: &ArmState) -> Option<Contact> {
        SCRATCH.with(|cell| {
            let mut guard = cell.borrow_mut();
            let (q, poses, shapes) = &mut *guard;
            self.arm.link_poses_into(state, q, poses);
            self.collider.first_contact(poses, &self.world, shapes)
        })
    }

    /// The joint of `state` outside its limits, if any, as a message.
    pub fn limit_violation(&self, state: &ArmState) -> Option<String> {
        if state.len() != self.arm.dimension() {
            return Some(format!(
                "{} joint values for {} joints",
                state.len(),
                self.arm.dimension()
            ));
        }
        let names = self.arm.joint_names();
        state
            .iter()
            .zip(self.arm.bounds())
            .zip(&names)
            .zip(self.arm.wraps())
            .find(|&(((x, [lo, hi]), _), wraps)| {
                !wraps && !(lo..=hi).contains(&x) || !x.is_finite()
            })
            .map(|(((x, [lo, hi]), name), _)| {
                format!("joint {name} at {x} is outside its limits [{lo}, {hi}]")
            })
    }

    /// What `state` hits, in words (`"panda_link5 with box \"shelf_top\""`), or `None`
    /// when it is free.
    pub fn describe(&self, state: &ArmState) -> Option<String> {
        if let Some(why) = self.limit_violation(state) {
            return Some(why);
        }
        self.contact(state)
            .map(|c| self.collider.describe(c, &self.world))
    }
}

impl StateValidity<ArmState> for ArmValidity {
    fn is_valid(&self, state: &ArmState) -> bool {
        self.arm.within_limits(state)
            && match &self.simd {
                Some(simd) => simd.state_free(state),
                None => self.contact(state).is_none(),
            }
    }

    fn collision_report(&self, state: &ArmState) -> Option<String> {
        self.describe(state)
    }
}
