//! [`Arm`]: the joint space of a planning group of a URDF robot.

use crate::error::{Error, Result};
use crate::robot::{ArmGroup, JointKind, Robot, forward_kinematics, forward_kinematics_into};
use crate::space::se2::{check_coordinates, wrap_pi};
use crate::space::{
    ARM_EPSILON_FRACTION, ARM_STATE_EPSILON_FRACTION, Measure, PlannerRng, StateSpace, Tolerance,
    Tolerances,
};
use nalgebra::Isometry3;
use rand::RngExt;
use std::cell::RefCell;
use std::f64::consts::{PI, TAU};
use std::sync::Arc;

/// An arm state: one value per joint of the group, in the group's order.
pub type ArmState = Vec<f64>;

/// Joint vectors of a planning group, within the joints' limits.
///
/// Revolute and prismatic joints keep their URDF limits; continuous joints range over
/// `[-π, π)` and wrap, so that distance and interpolation go the short way round.
/// Distance is weighted Euclidean, `sqrt(Σ (wᵢ·Δᵢ)²)` (all weights 1 unless set).
/// Joints outside the group stay at the values of a full configuration *template*
/// (e.g. the Panda's fingers at the request's values). `embed` is the world position of
/// the group's tip link, so the points of arm results trace the end effector; it is
/// also the arm's [`position`](StateSpace::position). Modes are told apart by the
/// [`keypoints`](StateSpace::keypoints): by default the group's tips (a dual arm's two
/// hands) and the origin of the child link of each group joint (shoulder, elbow, ...),
/// or the links of [`Arm::with_keypoints`], so that elbow-up and elbow-down round a post
/// are two modes though the end effector goes the same way.
///
/// ```
/// use pathmodes::prelude::*;
/// use pathmodes::robot::{ArmGroup, Robot};
/// use pathmodes::space::Arm;
/// use std::sync::Arc;
/// let urdf = r#"<robot name="r">
///   <link name="base"/><link name="tool"/>
///   <joint name="turn" type="continuous"><parent link="base"/><child link="tool"/>
///     <axis xyz="0 0 1"/></joint>
/// </robot>"#;
/// let robot = Arc::new(Robot::from_urdf_str(urdf, std::path::Path::new(".")).unwrap());
/// let arm = Arm::new(robot.clone(), ArmGroup::all(&robot)).unwrap();
/// // From 3 to -3 rad the short way is through ±π.
/// let d = arm.distance(&vec![3.0], &vec![-3.0]);
/// assert!((d - (std::f64::consts::TAU - 6.0)).abs() < 1e-12);
/// assert_eq!(arm.kind(), "arm");
/// // The tool is the arm's point: at angle 0 it sits on the base.
/// assert_eq!(arm.position(&vec![0.0]), Some(arm.embed(&vec![0.0])));
/// // Its one keypoint: the tool is both the tip and the turn joint's child link.
/// assert_eq!(arm.keypoint_names(), ["tool"]);
/// assert!(arm.clone().with_keypoints(&["base", "tool"]).is_ok());
/// assert!(arm.with_keypoints(&["hand"]).is_err());
/// ```
#[derive(Clone, Debug)]
pub struct Arm {
    robot: Arc<Robot>,
    group: ArmGroup,
    /// Configuration-vector index of each state coordinate.
    variables: Vec<usize>,
    bounds: Vec<[f64; 2]>,
    wraps: Vec<bool>,
    weights: Vec<f64>,
    template: Vec<f64>,
    /// The links whose origins are the keypoints, in order.
    keypoint_links: Vec<usize>,
    /// The diameter of the keypoints' reach ([`keypoint_reach`], the trait's `keypoint_extent`), kept up to date by
    /// the builders: ε scales with it, and the database asks for ε at every comparison.
    keypoint_extent: f64,
}

thread_local! {
    static SCRATCH: RefCell<(Vec<f64>, Vec<Isometry3<f64>>)> = const { RefCell::new((Vec::new(), Vec::new())) };
}

impl Arm {
    /// The space of `group`'s joints, the other joints held at the robot's neutral
    /// configuration (zero, clamped into the limits) until [`Arm::with_template`].
    pub fn new(robot: Arc<Robot>, group: ArmGroup) -> Result<Arm> {
        let variables = group.variables(&robot);
        if variables.len() != group.joints.len() || variables.is_empty() {
            return Err(Error::InvalidProblem {
                message: format!(
                    "planning group {:?} must name movable joints only, at least one",
                    group.name
                ),
            });
        }
        let mut bounds = Vec::with_capacity(variables.len());
        let mut wraps = Vec::with_capacity(variables.len());
        for &j in &group.joints {
            let joint = &robot.joints()[j];
            let (b, w) = match (joint.kind, joint.limits) {
                (JointKind::Continuous, _) => ([-PI, PI], true),
                (_, Some(l)) if l.upper > l.lower => ([l.lower, l.upper], false),
                _ => {
                    return Err(Error::BadJoint {
                        robot: robot.name().into(),
                        joint: joint.name.clone(),
                        message: "a planning joint needs limits with lower < upper".into(),
                    });
                }
            };
            bounds.push(b);
            wraps.push(w);
        }
        let weights = vec![1.0; variables.len()];
        let template = robot.neutral_configuration();
        let keypoint_links = default_keypoints(&robot, &group);
        let mut arm = Arm {
            robot,
            group,
            variables,
            bounds,
            wraps,
            weights,
            template,
            keypoint_links,
            keypoint_extent: 0.0,
        };
        arm.keypoint_extent = keypoint_reach(&arm);
        Ok(arm)
    }

    /// Tell modes apart by the origins of the links called `links` (in this order) in
    /// place of the default keypoints; a name that is not a link of the robot is an
    /// error naming it.
    pub fn with_keypoints<S: AsRef<str>>(mut self, links: &[S]) -> Result<Arm> {
        if links.is_empty() {
            return Err(Error::InvalidProblem {
                message: "planner.keypoints needs at least one link".into(),
            });
        }
        let mut chosen = Vec::with_capacity(links.len());
        for name in links {
            let name = name.as_ref();
            let link = self
                .robot
                .link_index(name)
                .ok_or_else(|| Error::MissingLink {
                    robot: self.robot.name().into(),
                    referrer: "planner.keypoints".into(),
                    link: name.into(),
                })?;
            if !chosen.contains(&link) {
                chosen.push(link);
            }
        }
        self.keypoint_links = chosen;
        self.keypoint_extent = keypoint_reach(&self);
        Ok(self)
    }

    /// Hold the joints outside the group at the values of `configuration` (one value per
    /// movable joint of the robot, see [`Robot::movable_joints`]).
    pub fn with_template(mut self, configuration: Vec<f64>) -> Result<Arm> {
        self.robot.check_configuration(&configuration)?;
        self.template = configuration;
        // The joints outside the group place the group's first joints.
        self.keypoint_extent = keypoint_reach(&self);
        Ok(self)
    }

    /// Weight each joint's difference in the distance (one positive weight per group
    /// joint).
    pub fn with_weights(mut self, weights: Vec<f64>) -> Result<Arm> {
        if weights.len() != self.variables.len()
            || weights.iter().any(|w| !(w.is_finite() && *w > 0.0))
        {
            return Err(Error::InvalidProblem {
                message: format!(
                    "arm weights {weights:?}: need {} positive numbers",
                    self.variables.len()
                ),
            });
        }
        self.weights = weights;
        Ok(self)
    }

    /// The robot.
    pub fn robot(&self) -> &Arc<Robot> {
        &self.robot
    }

    /// The planning group.
    pub fn group(&self) -> &ArmGroup {
        &self.group
    }

    /// The names of the state's joints, in order.
    pub fn joint_names(&self) -> Vec<String> {
        self.group
            .joint_names(&self.robot)
            .into_iter()
            .map(String::from)
            .collect()
    }

    /// `[lower, upper]` of every state coordinate.
    pub fn bounds(&self) -> &[[f64; 2]] {
        &self.bounds
    }

    /// Whether each state coordinate wraps (continuous joints).
    pub fn wraps(&self) -> &[bool] {
        &self.wraps
    }

    /// Whether `state` has one finite value per coordinate, each within its joint's
    /// limits (wrapping joints always are): the limits part of an arm's state check.
    pub fn within_limits(&self, state: &[f64]) -> bool {
        state.len() == self.dimension()
            && state
                .iter()
                .zip(&self.bounds)
                .zip(&self.wraps)
                .all(|((x, [lo, hi]), wraps)| x.is_finite() && (*wraps || (lo..=hi).contains(&x)))
    }

    /// The full configuration template (values of the joints outside the group).
    pub fn template(&self) -> &[f64] {
        &self.template
    }

    /// The robot's full configuration at `state`: the template with the group's joints
    /// set from `state`.
    pub fn configuration(&self, state: &[f64]) -> Vec<f64> {
        let mut q = Vec::with_capacity(self.template.len());
        self.configuration_into(state, &mut q);
        q
    }

    /// [`Arm::configuration`] into `q`, allocating nothing once it has the capacity.
    pub fn configuration_into(&self, state: &[f64], q: &mut Vec<f64>) {
        q.clear();
        q.extend_from_slice(&self.template);
        for (&v, &x) in self.variables.iter().zip(state) {
            q[v] = x;
        }
    }

    /// The group's values in a full configuration (one value per movable joint of the
    /// robot): the state of the arm at that configuration.
    pub fn state_of(&self, configuration: &[f64]) -> ArmState {
        self.variables.iter().map(|&v| configuration[v]).collect()
    }

    /// World poses of every link at `state`, into `poses`.
    pub fn link_poses_into(
        &self,
        state: &[f64],
        q: &mut Vec<f64>,
        poses: &mut Vec<Isometry3<f64>>,
    ) {
        self.configuration_into(state, q);
        forward_kinematics_into(&self.robot, q, poses);
    }

    /// The signed difference `b - a` of coordinate `i`, the short way for wrapping joints.
    fn delta(&self, i: usize, a: f64, b: f64) -> f64 {
        if self.wraps[i] { wrap_pi(b - a) } else { b - a }
    }
}

impl StateSpace for Arm {
    type State = ArmState;

    fn kind(&self) -> &'static str {
        "arm"
    }

    fn dimension(&self) -> usize {
        self.variables.len()
    }

    fn distance(&self, a: &ArmState, b: &ArmState) -> f64 {
        let mut sum = 0.0;
        for i in 0..self.variables.len() {
            let d = self.weights[i] * self.delta(i, a[i], b[i]);
            sum += d * d;
        }
        sum.sqrt()
    }

    fn interpolate(&self, a: &ArmState, b: &ArmState, t: f64) -> ArmState {
        (0..self.variables.len())
            .map(|i| {
                let x = a[i] + t * self.delta(i, a[i], b[i]);
                if self.wraps[i] {
                    wrap_pi(x)
                } else {
                    x.clamp(self.bounds[i][0], self.bounds[i][1])
                }
            })
            .collect()
    }

    fn sample_uniform(&self, rng: &mut PlannerRng) -> ArmState {
        self.bounds
            .iter()
            .map(|&[lo, hi]| rng.random_range(lo..hi))
            .collect()
    }

    fn sample_near(&self, near: &ArmState, distance: f64, rng: &mut PlannerRng) -> ArmState {
        // A point of the weighted ball: a Gaussian direction, radius r·U^(1/n).
        let n = self.variables.len();
        let dir: Vec<f64> = (0..n)
            .map(|_| {
                // Box–Muller from two uniforms.
                let u1: f64 = 1.0 - rng.random::<f64>();
                let u2: f64 = rng.random();
                (-2.0 * u1.ln()).sqrt() * (TAU * u2).cos()
            })
            .collect();
        let norm = dir.iter().map(|x| x * x).sum::<f64>().sqrt().max(1e-300);
        let radius = distance * rng.random::<f64>().powf(1.0 / n as f64);
        let mut s: ArmState = (0..n)
            .map(|i| near[i] + dir[i] / norm * radius / self.weights[i])
            .collect();
        // Clamping toward bounds that contain `near` and wrapping only shorten the way.
        self.enforce_bounds(&mut s);
        s
    }

    fn maximum_extent(&self) -> f64 {
        (0..self.variables.len())
            .map(|i| {
                let [lo, hi] = self.bounds[i];
                let span = if self.wraps[i] { PI } else { hi - lo };
                (self.weights[i] * span).powi(2)
            })
            .sum::<f64>()
            .sqrt()
    }

    fn enforce_bounds(&self, s: &mut ArmState) {
        for (i, x) in s.iter_mut().enumerate() {
            *x = if self.wraps[i] {
                wrap_pi(*x)
            } else {
                x.clamp(self.bounds[i][0], self.bounds[i][1])
            };
        }
    }

    fn satisfies_bounds(&self, s: &ArmState) -> bool {
        s.len() == self.variables.len()
            && s.iter().enumerate().all(|(i, x)| {
                let [lo, hi] = self.bounds[i];
                if self.wraps[i] {
                    (lo..hi).contains(x)
                } else {
                    (lo..=hi).contains(x)
                }
            })
    }

    fn embed(&self, s: &ArmState) -> [f64; 3] {
        SCRATCH.with(|cell| {
            let mut guard = cell.borrow_mut();
            let (q, poses) = &mut *guard;
            self.link_poses_into(s, q, poses);
            let p = poses[self.group.tip].translation.vector;
            [p.x, p.y, p.z]
        })
    }

    /// The origins of the keypoint links, from one forward-kinematics pass.
    fn keypoints(&self, s: &ArmState, out: &mut Vec<[f64; 3]>) {
        SCRATCH.with(|cell| {
            let mut guard = cell.borrow_mut();
            let (q, poses) = &mut *guard;
            self.link_poses_into(s, q, poses);
            out.extend(self.keypoint_links.iter().map(|&l| {
                let p = poses[l].translation.vector;
                [p.x, p.y, p.z]
            }));
        })
    }

    /// ε: [`ARM_EPSILON_FRACTION`] of the keypoints' reach under the position distance,
    /// [`ARM_STATE_EPSILON_FRACTION`] of the joint space's extent under the state
    /// metric; ε_E the default share of the cost.
    fn default_tolerances(&self, by_keypoints: bool) -> Tolerances {
        let fraction = if by_keypoints {
            ARM_EPSILON_FRACTION
        } else {
            ARM_STATE_EPSILON_FRACTION
        };
        Tolerances {
            epsilon: Tolerance::Fraction(fraction),
            ..Tolerances::default()
        }
    }

    /// [`RoadmapDefaults::HIGH_DIMENSIONAL_ARM`] for groups of
    /// [`HIGH_DIMENSIONAL_JOINTS`] joints or more, else the paper's.
    ///
    /// [`RoadmapDefaults::HIGH_DIMENSIONAL_ARM`]: super::RoadmapDefaults::HIGH_DIMENSIONAL_ARM
    /// [`HIGH_DIMENSIONAL_JOINTS`]: super::HIGH_DIMENSIONAL_JOINTS
    fn default_roadmap(&self) -> super::RoadmapDefaults {
        if self.variables.len() >= super::HIGH_DIMENSIONAL_JOINTS {
            super::RoadmapDefaults::HIGH_DIMENSIONAL_ARM
        } else {
            super::RoadmapDefaults::PAPER
        }
    }

    /// The diameter of the region the keypoints can reach, in metres: what ε is a
    /// fraction of under `mode_distance = "position"`. Each keypoint moves about its
    /// *pivot*, the origin of the first group joint on its way from the root (fixed
    /// while the group moves; placed by the template), and stays within its *reach* of
    /// it: the sum of the origin offsets of the joints between the pivot and the
    /// keypoint, plus the travel of the prismatic ones. The diameter is the largest
    /// `|pivotᵢ − pivotⱼ| + reachᵢ + reachⱼ` over pairs of keypoints (`2 × reach` for
    /// one chain): a bound that holds at every configuration, computed once.
    ///
    /// ```
    /// use pathmodes::prelude::*;
    /// use pathmodes::robot::{ArmGroup, Robot};
    /// use pathmodes::space::Arm;
    /// use std::sync::Arc;
    /// // Two links of 0.5 m: the tip reaches 1 m from the shoulder, 2 m across; the
    /// // shoulder's own 0.3 m above the base does not move.
    /// let urdf = r#"<robot name="r">
    ///   <link name="base"/><link name="upper"/><link name="fore"/><link name="tip"/>
    ///   <joint name="shoulder" type="continuous"><parent link="base"/><child link="upper"/>
    ///     <origin xyz="0 0 0.3"/><axis xyz="0 0 1"/></joint>
    ///   <joint name="elbow" type="continuous"><parent link="upper"/><child link="fore"/>
    ///     <origin xyz="0.5 0 0"/><axis xyz="0 0 1"/></joint>
    ///   <joint name="wrist" type="fixed"><parent link="fore"/><child link="tip"/>
    ///     <origin xyz="0.5 0 0"/></joint>
    /// </robot>"#;
    /// let robot = Arc::new(Robot::from_urdf_str(urdf, std::path::Path::new(".")).unwrap());
    /// let group = ArmGroup::from_joint_names(&robot, &["shoulder", "elbow"]).unwrap();
    /// let arm = Arm::new(robot, group).unwrap();
    /// // The default keypoints end at the forearm's origin (the elbow), 0.5 m out.
    /// assert_eq!(arm.keypoint_names(), ["fore", "upper"]);
    /// assert!((arm.keypoint_extent().unwrap() - 1.0).abs() < 1e-12);
    /// let arm = arm.with_keypoints(&["fore", "tip"]).unwrap();
    /// assert!((arm.keypoint_extent().unwrap() - 2.0).abs() < 1e-12);
    /// ```
    fn keypoint_extent(&self) -> Option<f64> {
        Some(self.keypoint_extent)
    }

    /// The keypoint links' names.
    fn keypoint_names(&self) -> Vec<String> {
        self.keypoint_links
            .iter()
            .map(|&l| self.robot.links()[l].name.clone())
            .collect()
    }

    /// The end effector's point, [`embed`](StateSpace::embed): the optimizer's locality
    /// test measures an edit by how far it moves the end effector, as rigid bodies are
    /// measured by their origins. (Modes are told apart by the
    /// [`keypoints`](StateSpace::keypoints), of which this is the first by default.)
    fn position(&self, s: &ArmState) -> Option<[f64; 3]> {
        Some(self.embed(s))
    }

    fn coordinates(&self, s: &ArmState) -> Vec<f64> {
        s.clone()
    }

    fn state_from_coordinates(&self, c: &[f64]) -> Result<ArmState> {
        check_coordinates(self.kind(), c, self.variables.len())?;
        Ok(c.to_vec())
    }
}

impl Measure for Arm {
    fn measure(&self) -> f64 {
        (0..self.variables.len())
            .map(|i| self.weights[i] * (self.bounds[i][1] - self.bounds[i][0]))
            .product()
    }
}

/// The diameter of the region `arm`'s keypoints can reach (the `keypoint_extent` of [`Arm`]: see there).
fn keypoint_reach(arm: &Arm) -> f64 {
    let robot = &*arm.robot;
    let poses = forward_kinematics(robot, &arm.template);
    let in_group = |j: usize| arm.group.joints.contains(&j);
    // Each keypoint's pivot (a world point) and reach.
    let spheres: Vec<([f64; 3], f64)> = arm
        .keypoint_links
        .iter()
        .map(|&link| {
            // Walk to the root, summing the offsets below the highest group joint seen.
            let (mut sum, mut reach) = (0.0, 0.0);
            let p = poses[link].translation.vector;
            let mut pivot = [p.x, p.y, p.z];
            let mut at = link;
            while let Some(j) = robot.links()[at].parent_joint {
                let joint = &robot.joints()[j];
                if in_group(j) {
                    // Offsets above this joint do not move with it.
                    reach = sum + travel(joint);
                    let origin = nalgebra::Point3::from(joint.origin.translation.vector);
                    let o = poses[joint.parent] * origin;
                    pivot = [o.x, o.y, o.z];
                }
                sum += joint.origin.translation.vector.norm() + travel(joint);
                at = joint.parent;
            }
            (pivot, reach)
        })
        .collect();
    let mut diameter: f64 = 0.0;
    for (a, ra) in &spheres {
        for (b, rb) in &spheres {
            let d = ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt();
            diameter = diameter.max(d + ra + rb);
        }
    }
    diameter
}

/// How far a prismatic joint can move its child from the joint's origin (0 for the
/// other kinds).
fn travel(joint: &crate::robot::Joint) -> f64 {
    match (joint.kind, joint.limits) {
        (JointKind::Prismatic, Some(l)) => l.lower.abs().max(l.upper.abs()),
        _ => 0.0,
    }
}

/// The default keypoints of `group`: its tips (the arm's point first), then the child link
/// of each of its joints, each link once. A link's origin is where the joint that moves
/// it sits, so these trace the whole arm: shoulder, elbow, wrist and hand(s).
fn default_keypoints(robot: &Robot, group: &ArmGroup) -> Vec<usize> {
    let children = group.joints.iter().map(|&j| robot.joints()[j].child);
    let mut links = Vec::new();
    for link in std::iter::once(group.tip)
        .chain(group.tips.iter().copied())
        .chain(children)
    {
        if !links.contains(&link) {
            links.push(link);
        }
    }
    links
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A base, a prismatic lift (travel 0.4 m, 0.2 m up) and a 0.5 m link on a revolute
    /// joint; a second, fixed branch 3 m away.
    const URDF: &str = r#"<robot name="r">
      <link name="base"/><link name="carriage"/><link name="arm"/><link name="tip"/>
      <link name="post"/>
      <joint name="lift" type="prismatic"><parent link="base"/><child link="carriage"/>
        <origin xyz="0 0 0.2"/><axis xyz="0 0 1"/><limit lower="0" upper="0.4" effort="1" velocity="1"/></joint>
      <joint name="turn" type="continuous"><parent link="carriage"/><child link="arm"/>
        <origin xyz="0 0 0.1"/><axis xyz="0 0 1"/></joint>
      <joint name="end" type="fixed"><parent link="arm"/><child link="tip"/>
        <origin xyz="0.5 0 0"/></joint>
      <joint name="mount" type="fixed"><parent link="base"/><child link="post"/>
        <origin xyz="3 0 0"/></joint>
    </robot>"#;

    fn reach(arm: &Arm) -> f64 {
        StateSpace::keypoint_extent(arm).expect("arms have keypoints")
    }

    fn arm() -> Arm {
        let robot = Arc::new(Robot::from_urdf_str(URDF, std::path::Path::new(".")).unwrap());
        let group = ArmGroup::from_joint_names(&robot, &["lift", "turn"]).unwrap();
        Arm::new(robot, group).unwrap()
    }

    /// The tip reaches 0.4 (travel) + 0.1 + 0.5 from the lift's origin: 2 m across;
    /// the lift's own offset below it does not move. (The default keypoints, the
    /// carriage and the arm link, reach 0.4 + 0.1.)
    #[test]
    fn the_reach_counts_offsets_and_travel_below_the_first_group_joint() {
        assert!((reach(&arm()) - 1.0).abs() < 1e-12);
        let arm = arm().with_keypoints(&["tip"]).unwrap();
        assert!((reach(&arm) - 2.0).abs() < 1e-12, "{}", reach(&arm));
        // Every configuration's keypoints lie within the bound.
        let mut rng = <PlannerRng as rand::SeedableRng>::seed_from_u64(3);
        let (mut points, mut widest) = (Vec::new(), 0.0f64);
        for _ in 0..200 {
            arm.keypoints(&arm.sample_uniform(&mut rng), &mut points);
        }
        for p in &points {
            for q in &points {
                let d =
                    ((p[0] - q[0]).powi(2) + (p[1] - q[1]).powi(2) + (p[2] - q[2]).powi(2)).sqrt();
                widest = widest.max(d);
            }
        }
        // A bound, not the exact diameter: the offsets need not line up (here 1.08 m).
        assert!(widest <= reach(&arm) + 1e-12, "{widest}");
        assert!(widest > 1.0, "{widest}");
    }

    /// ε is 15 % of the reach under the position distance, 4 % of the joint space under
    /// the state metric (the share of the reach would merge distinct windings).
    #[test]
    fn arms_default_to_their_own_fractions() {
        let arm = arm();
        assert_eq!(
            arm.default_tolerances(true).epsilon,
            Tolerance::Fraction(0.15)
        );
        assert_eq!(
            arm.default_tolerances(false).epsilon,
            Tolerance::Fraction(0.04)
        );
        assert_eq!(
            arm.default_tolerances(true).epsilon_e,
            Tolerance::Fraction(1e-3)
        );
    }

    /// Other keypoints change the extent: a fixed post 3 m from the lift's axis.
    #[test]
    fn chosen_keypoints_set_the_extent() {
        let arm = arm().with_keypoints(&["tip", "post"]).unwrap();
        // From the post (3, 0, 0) to the far side of the tip's sphere round the lift's
        // origin (0, 0, 0.2), of radius 1.
        let expected = (9.0f64 + 0.04).sqrt() + 1.0;
        assert!((reach(&arm) - expected).abs() < 1e-12, "{}", reach(&arm));
    }
}
