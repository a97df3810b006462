//! [`SimdKinematics`]: forward kinematics of a planning group in `f32`, for one
//! configuration or eight at once ([`Lanes`]).
//!
//! Every moving joint of the group becomes a turn about (or a slide along) the local
//! `z` axis of a *joint frame*: a joint with axis `a` is `Q·Rz(θ)·Qᵀ` with `Q` taking `z`
//! to `a`, so `Q` folds into the constant transform before the joint and `Qᵀ` into
//! everything after it. Fixed joints, joints held at the template and mimic joints of
//! held joints fold into those constants too; what is left per joint is one constant
//! pose product and a rotation about `z` (12 multiply-adds and a sine–cosine).

use super::kinematics::joint_transform;
use super::model::{JointKind, Robot};
use crate::collision::Lanes;
use nalgebra::{Isometry3, UnitQuaternion, Vector3};
use wide::f32x4;

/// A rigid pose with lane values: rotation `r` (row-major 3×3) and translation `t`.
#[derive(Clone, Copy, Debug)]
pub struct LanePose<T> {
    /// Rotation matrix, row-major.
    pub r: [T; 9],
    /// Translation.
    pub t: [T; 3],
}

impl<T: Lanes> LanePose<T> {
    /// The identity in every lane.
    #[inline(always)]
    pub fn identity() -> Self {
        let (o, l) = (T::splat(0.0), T::splat(1.0));
        Self {
            r: [l, o, o, o, l, o, o, o, l],
            t: [o; 3],
        }
    }

    /// A constant pose in every lane.
    #[inline(always)]
    fn splat(c: &Constant) -> Self {
        Self {
            r: c.r.map(T::splat),
            t: c.t.map(T::splat),
        }
    }

    /// The point `p` (given in this pose's frame) in the outer frame.
    #[inline(always)]
    pub fn apply(&self, p: [f32; 3]) -> [T; 3] {
        let r = &self.r;
        let [x, y, z] = p.map(T::splat);
        [
            r[0].mul_add(x, r[1].mul_add(y, r[2].mul_add(z, self.t[0]))),
            r[3].mul_add(x, r[4].mul_add(y, r[5].mul_add(z, self.t[1]))),
            r[6].mul_add(x, r[7].mul_add(y, r[8].mul_add(z, self.t[2]))),
        ]
    }

    /// `self · c` for a constant pose `c`.
    #[inline(always)]
    fn then(&self, c: &Constant) -> Self {
        let a = &self.r;
        let b = c.r.map(T::splat);
        let mut r = [T::splat(0.0); 9];
        for i in 0..3 {
            for k in 0..3 {
                r[3 * i + k] = a[3 * i].mul_add(
                    b[k],
                    a[3 * i + 1].mul_add(b[3 + k], a[3 * i + 2] * b[6 + k]),
                );
            }
        }
        let t = self.apply(c.t);
        Self { r, t }
    }
}

/// A constant rigid pose in `f32`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct Constant {
    r: [f32; 9],
    t: [f32; 3],
}

impl Constant {
    fn of(p: &Isometry3<f64>) -> Self {
        let m = p.rotation.to_rotation_matrix();
        let m = m.matrix();
        Self {
            r: std::array::from_fn(|k| m[(k / 3, k % 3)] as f32),
            t: std::array::from_fn(|k| p.translation.vector[k] as f32),
        }
    }
}

/// One moving joint: a new joint frame `frames[parent] · before · Jz(θ)`, where
/// `θ = multiplier · q[state] + offset` and `Jz` turns about or slides along `z`.
#[derive(Clone, Copy, Debug, PartialEq)]
struct MovingJoint {
    parent: usize,
    before: Constant,
    state: usize,
    multiplier: f32,
    offset: f32,
    prismatic: bool,
}

/// A rigid pose of one configuration as three rows `[r_i0, r_i1, r_i2, t_i]` of its
/// 3 × 4 matrix, four lanes each: the single-state path's form (a pose product is 12
/// vector operations instead of 45 scalar ones).
pub(crate) type RowPose = [f32x4; 3];

/// The identity as rows.
#[inline(always)]
fn row_identity() -> RowPose {
    [
        f32x4::from([1.0, 0.0, 0.0, 0.0]),
        f32x4::from([0.0, 1.0, 0.0, 0.0]),
        f32x4::from([0.0, 0.0, 1.0, 0.0]),
    ]
}

/// A [`MovingJoint`]'s constant pose in row form, with what its joint motion needs.
#[derive(Clone, Copy, Debug)]
struct RowJoint {
    /// `before` as rows.
    before: RowPose,
    /// Rows with their first two lanes swapped: a turn by `θ` about `z` is
    /// `before · Rz(θ)`, row `k` = `before_k · [c, c, 1, 1] + swapped_k · [s, −s, 0, 0]`.
    swapped: RowPose,
    /// Rows `[0, 0, 0, r_k2]`: a slide by `θ` along `z` adds `θ` times them.
    axis: RowPose,
}

impl RowJoint {
    fn of(c: &Constant) -> Self {
        let row = |k: usize| [c.r[3 * k], c.r[3 * k + 1], c.r[3 * k + 2], c.t[k]];
        Self {
            before: std::array::from_fn(|k| f32x4::from(row(k))),
            swapped: std::array::from_fn(|k| {
                let [a, b, z, t] = row(k);
                f32x4::from([b, a, z, t])
            }),
            axis: std::array::from_fn(|k| f32x4::from([0.0, 0.0, 0.0, row(k)[2]])),
        }
    }
}

/// `a · b` for poses in row form.
#[inline(always)]
fn compose_rows(a: &RowPose, b: &RowPose) -> RowPose {
    let e3 = f32x4::from([0.0, 0.0, 0.0, 1.0]);
    std::array::from_fn(|i| {
        let [a0, a1, a2, _] = a[i].to_array();
        // Two sums of two: a shorter chain of dependent additions.
        (f32x4::splat(a0) * b[0] + f32x4::splat(a1) * b[1]) + (f32x4::splat(a2) * b[2] + a[i] * e3)
    })
}

/// Forward kinematics of a planning group's joint frames (see the module docs), with
/// the pose of every link as a constant pose in one of them.
///
/// ```
/// use pathmodes::robot::{Robot, SimdKinematics, forward_kinematics};
/// use wide::f32x8;
/// let urdf = r#"<robot name="r">
///   <link name="a"/><link name="b"/><link name="c"/>
///   <joint name="turn" type="continuous">
///     <parent link="a"/><child link="b"/><axis xyz="0 1 1"/>
///   </joint>
///   <joint name="reach" type="fixed">
///     <parent link="b"/><child link="c"/><origin xyz="1 0 0"/>
///   </joint>
/// </robot>"#;
/// let robot = Robot::from_urdf_str(urdf, std::path::Path::new(".")).unwrap();
/// let fk = SimdKinematics::new(&robot, &[0], &[0.0]);
/// let c = robot.link_index("c").unwrap();
/// let (frame, local) = fk.link_frame(c).unwrap();
/// let mut frames = Vec::new();
/// fk.forward(&[f32x8::splat(0.7)], &mut frames);
/// let p = frames[frame].apply(local);
/// let want = forward_kinematics(&robot, &[0.7])[c].translation.vector;
/// for k in 0..3 {
///     assert!((p[k].to_array()[5] as f64 - want[k]).abs() < 1e-6);
/// }
/// ```
#[derive(Clone, Debug)]
pub struct SimdKinematics {
    joints: Vec<MovingJoint>,
    /// The joints' constant poses in row form (the single-state path).
    rows: Vec<RowJoint>,
    /// Per link: its joint frame (0 is the root's) and its pose in that frame.
    links: Vec<(usize, Isometry3<f64>)>,
    dimension: usize,
}

impl SimdKinematics {
    /// The kinematics of `robot` whose state coordinate `k` is configuration variable
    /// `variables[k]` (see [`Robot::movable_joints`]), every other movable joint held at
    /// its value in the full configuration `template`.
    ///
    /// # Panics
    /// When `template` is not one value per movable joint or a variable is out of range.
    /// Also when the group moves more than [`MAX_JOINTS`] joints (see
    /// [`SimdKinematics::try_new`]).
    pub fn new(robot: &Robot, variables: &[usize], template: &[f64]) -> Self {
        Self::try_new(robot, variables, template)
            .unwrap_or_else(|| panic!("at most {MAX_JOINTS} moving joints"))
    }

    /// [`SimdKinematics::new`], or `None` when the group moves more than [`MAX_JOINTS`]
    /// joints.
    ///
    /// # Panics
    /// When `template` is not one value per movable joint or a variable is out of range.
    pub fn try_new(robot: &Robot, variables: &[usize], template: &[f64]) -> Option<Self> {
        assert_eq!(
            template.len(),
            robot.dof(),
            "a template value per movable joint"
        );
        let mut anchors: Vec<Option<(usize, Isometry3<f64>)>> = vec![None; robot.links().len()];
        anchors[robot.root()] = Some((0, Isometry3::identity()));
        let mut joints = Vec::new();
        for &j in robot.joint_order() {
            let joint = &robot.joints()[j];
            let Some((frame, at_parent)) = anchors[joint.parent] else {
                continue;
            };
            let source = match (joint.variable, joint.mimic) {
                (Some(v), _) => Some((v, 1.0, 0.0)),
                (None, Some(m)) => Some((m.variable, m.multiplier, m.offset)),
                (None, None) => None,
            };
            let moving = source
                .filter(|_| joint.kind != JointKind::Fixed)
                .and_then(|(v, m, o)| variables.iter().position(|&x| x == v).map(|s| (s, m, o)));
            anchors[joint.child] = Some(match moving {
                None => {
                    let position = source.map_or(0.0, |(v, m, o)| m * template[v] + o);
                    (frame, at_parent * joint_transform(joint, position))
                }
                Some((state, multiplier, offset)) => {
                    let q = z_to(&joint.axis.into_inner());
                    let before =
                        at_parent * joint.origin * Isometry3::from_parts(Default::default(), q);
                    joints.push(MovingJoint {
                        parent: frame,
                        before: Constant::of(&before),
                        state,
                        multiplier: multiplier as f32,
                        offset: offset as f32,
                        prismatic: joint.kind == JointKind::Prismatic,
                    });
                    (
                        joints.len(),
                        Isometry3::from_parts(Default::default(), q.inverse()),
                    )
                }
            });
        }
        if joints.len() > MAX_JOINTS {
            return None;
        }
        let links = anchors
            .into_iter()
            .map(|a| a.unwrap_or((0, Isometry3::identity())))
            .collect();
        let rows = joints.iter().map(|j| RowJoint::of(&j.before)).collect();
        Some(Self {
            joints,
            rows,
            links,
            dimension: variables.len(),
        })
    }

    /// Number of state coordinates.
    pub fn dimension(&self) -> usize {
        self.dimension
    }

    /// Number of joint frames (the root's and one per moving joint).
    pub fn frames(&self) -> usize {
        self.joints.len() + 1
    }

    /// The joint frame link `link` is fixed in, and the position in that frame of the
    /// link-frame point `(0, 0, 0)`.
    pub fn link_frame(&self, link: usize) -> Option<(usize, [f32; 3])> {
        self.links.get(link).map(|(f, p)| {
            let t = p.translation.vector;
            (*f, [t.x as f32, t.y as f32, t.z as f32])
        })
    }

    /// The point `p` of link `link`'s frame in its joint frame, and that frame.
    pub fn in_frame(&self, link: usize, p: [f64; 3]) -> (usize, [f32; 3]) {
        let (f, pose) = &self.links[link];
        let w = pose * nalgebra::Point3::new(p[0], p[1], p[2]);
        (*f, [w.x as f32, w.y as f32, w.z as f32])
    }

    /// The world pose of every joint frame at the state `q` (one lane value per state
    /// coordinate), into `frames` (resized; no allocation once it has the capacity).
    ///
    /// # Panics
    /// When `q` is shorter than [`SimdKinematics::dimension`].
    #[inline(always)]
    pub fn forward<T: Lanes>(&self, q: &[T], frames: &mut Vec<LanePose<T>>) {
        assert!(q.len() >= self.dimension, "a value per state coordinate");
        // Every joint's angle first: their sines and cosines in one go.
        let n = self.joints.len();
        let zero = T::splat(0.0);
        let mut theta = [zero; MAX_JOINTS];
        let mut sin = [zero; MAX_JOINTS];
        let mut cos = [zero; MAX_JOINTS];
        for (k, j) in self.joints.iter().enumerate() {
            theta[k] = q[j.state].mul_add(T::splat(j.multiplier), T::splat(j.offset));
        }
        T::sin_cos_all(&theta[..n], &mut sin[..n], &mut cos[..n]);
        frames.clear();
        frames.push(LanePose::identity());
        for (k, j) in self.joints.iter().enumerate() {
            let mut p = if j.parent == 0 {
                LanePose::splat(&j.before)
            } else {
                frames[j.parent].then(&j.before)
            };
            if j.prismatic {
                for i in 0..3 {
                    p.t[i] = p.r[3 * i + 2].mul_add(theta[k], p.t[i]);
                }
            } else {
                let (s, c) = (sin[k], cos[k]);
                for i in 0..3 {
                    let (x, y) = (p.r[3 * i], p.r[3 * i + 1]);
                    p.r[3 * i] = c.mul_add(x, s * y);
                    p.r[3 * i + 1] = c.mul_add(y, -(s * x));
                }
            }
            frames.push(p);
        }
    }
}

impl SimdKinematics {
    /// The world pose of every joint frame at one configuration `q`, in row form, into
    /// `frames` (what [`SimdKinematics::forward`] gives with `f32` lanes, up to
    /// rounding).
    #[inline(always)]
    pub(crate) fn forward_rows(&self, q: &[f32], frames: &mut Vec<RowPose>) {
        assert!(q.len() >= self.dimension, "a value per state coordinate");
        let mut theta = [0.0f32; MAX_JOINTS];
        for (k, j) in self.joints.iter().enumerate() {
            theta[k] = q[j.state] * j.multiplier + j.offset;
        }
        // Sines and cosines eight at a time, on whole fixed-size blocks (a copy of a
        // slice of run-time length is a library call).
        let (mut sin, mut cos) = ([0.0f32; MAX_JOINTS], [0.0f32; MAX_JOINTS]);
        for block in 0..self.joints.len().div_ceil(8) {
            let at = 8 * block;
            let mut lanes = [0.0f32; 8];
            lanes.copy_from_slice(&theta[at..at + 8]);
            let (s, c) = sin_cos8(lanes);
            sin[at..at + 8].copy_from_slice(&s);
            cos[at..at + 8].copy_from_slice(&c);
        }
        frames.clear();
        frames.push(row_identity());
        for (k, (j, rows)) in self.joints.iter().zip(&self.rows).enumerate() {
            let moved: RowPose = if j.prismatic {
                let t = f32x4::splat(theta[k]);
                std::array::from_fn(|i| rows.before[i] + rows.axis[i] * t)
            } else {
                let (s, c) = (sin[k], cos[k]);
                let cc = f32x4::from([c, c, 1.0, 1.0]);
                let ss = f32x4::from([s, -s, 0.0, 0.0]);
                std::array::from_fn(|i| rows.before[i] * cc + rows.swapped[i] * ss)
            };
            let pose = if j.parent == 0 {
                moved
            } else {
                compose_rows(&frames[j.parent], &moved)
            };
            frames.push(pose);
        }
    }
}

/// Sine and cosine of eight angles (|x| < 10⁵), within 2·10⁻⁷ of the exact values:
/// Cephes' single-precision polynomials after a three-part reduction by π/2, written
/// as plain lane-wise loops without branches, so that the compiler vectorizes them for
/// the instructions of the function they are inlined into (one 256-bit pass on AVX2).
#[inline(always)]
fn sin_cos8(x: [f32; 8]) -> ([f32; 8], [f32; 8]) {
    // 1.5 · 2²³: adding it rounds to the nearest integer n, held in the low bits of the
    // sum's mantissa (so n mod 4, the quadrant, is its bits & 3).
    const ROUND: f32 = 12_582_912.0;
    let (mut sin, mut cos) = ([0.0f32; 8], [0.0f32; 8]);
    for l in 0..8 {
        let t = x[l] * std::f32::consts::FRAC_2_PI + ROUND;
        let quadrant = t.to_bits();
        let j = t - ROUND;
        let r = ((x[l] - j * 1.570_312_5) - j * 4.837_513e-4) - j * 7.549_79e-8;
        let z = r * r;
        let s = r + r * z * (-1.666_665_5e-1 + z * (8.332_161e-3 + z * -1.951_529_6e-4));
        let c =
            1.0 - 0.5 * z + z * z * (4.166_664_6e-2 + z * (-1.388_731_6e-3 + z * 2.443_315_7e-5));
        // Odd quadrants swap the two; quadrants 2, 3 negate the sine, 1, 2 the cosine:
        // bit operations, so that the loop has no branch.
        let swap = 0u32.wrapping_sub(quadrant & 1);
        let (sb, cb) = (s.to_bits(), c.to_bits());
        let (sb, cb) = ((sb & !swap) | (cb & swap), (cb & !swap) | (sb & swap));
        sin[l] = f32::from_bits(sb ^ ((quadrant & 2) << 30));
        cos[l] = f32::from_bits(cb ^ ((quadrant.wrapping_add(1) & 2) << 30));
    }
    (sin, cos)
}

/// The most moving joints a [`SimdKinematics`] takes (a planning group of a real arm has
/// fewer than 20).
pub const MAX_JOINTS: usize = 16;

/// A rotation taking `z` to the unit vector `axis`.
fn z_to(axis: &Vector3<f64>) -> UnitQuaternion<f64> {
    UnitQuaternion::rotation_between(&Vector3::z(), axis).unwrap_or_else(|| {
        // `axis` is −z: half a turn about x.
        UnitQuaternion::from_axis_angle(&Vector3::x_axis(), std::f64::consts::PI)
    })
}

#[cfg(test)]
mod tests {
    use super::sin_cos8;

    /// The eight-lane sine and cosine agree with the standard library's over the
    /// angles a joint takes and well beyond.
    #[test]
    fn sin_cos8_is_within_two_tenths_of_a_micro() {
        let mut worst = 0.0f64;
        for k in -40_000..40_000 {
            let base = k as f32 * 1e-3;
            let x = std::array::from_fn(|l| base + l as f32 * 1.3e-4);
            let (s, c) = sin_cos8(x);
            for l in 0..8 {
                let (es, ec) = f64::from(x[l]).sin_cos();
                worst = worst
                    .max((f64::from(s[l]) - es).abs())
                    .max((f64::from(c[l]) - ec).abs());
            }
        }
        assert!(worst < 2e-7, "worst error {worst:e}");
    }
}
