//! Unit quaternions in `f64`, stored `[x, y, z, w]`: the rotation math of the rigid-body
//! spaces and of shape poses.
//!
//! Angles are computed with `atan2` of chord lengths rather than `acos` of a dot product,
//! so that small rotations keep their full precision (the metric checks of
//! [`sanity`](crate::space::sanity) need `d(a, a) = 0` and `d(a, m) = t·d(a, b)` to about
//! 1e-12).
//!
//! ```
//! use pathmodes::collision::rotation::{angle_between, from_axis_angle, slerp};
//! let a = [0.0, 0.0, 0.0, 1.0];
//! let b = from_axis_angle([0.0, 0.0, 1.0], 1.0);
//! assert!((angle_between(&a, &b) - 1.0).abs() < 1e-15);
//! let m = slerp(&a, &b, 0.25);
//! assert!((angle_between(&a, &m) - 0.25).abs() < 1e-15);
//! // q and -q are the same rotation.
//! let minus_b = b.map(|c| -c);
//! assert!(angle_between(&b, &minus_b) < 1e-15);
//! ```

/// A quaternion `[x, y, z, w]` (unit when it stands for a rotation).
pub type Quat = [f64; 4];

/// The identity rotation.
pub const IDENTITY: Quat = [0.0, 0.0, 0.0, 1.0];

/// The 4-D dot product.
pub fn dot(a: &Quat, b: &Quat) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2] + a[3] * b[3]
}

/// The Euclidean norm of the four components.
pub fn norm(q: &Quat) -> f64 {
    dot(q, q).sqrt()
}

/// `q / |q|`; `None` for a zero or non-finite quaternion.
///
/// ```
/// use pathmodes::collision::rotation::normalized;
/// assert_eq!(normalized(&[0.0, 0.0, 0.0, 2.0]), Some([0.0, 0.0, 0.0, 1.0]));
/// assert_eq!(normalized(&[0.0; 4]), None);
/// ```
pub fn normalized(q: &Quat) -> Option<Quat> {
    let n = norm(q);
    (n.is_finite() && n > 1e-12).then(|| q.map(|c| c / n))
}

/// The Hamilton product `a ⊗ b` (rotate by `b`, then by `a`).
pub fn mul(a: &Quat, b: &Quat) -> Quat {
    let [ax, ay, az, aw] = *a;
    let [bx, by, bz, bw] = *b;
    [
        aw * bx + ax * bw + ay * bz - az * by,
        aw * by - ax * bz + ay * bw + az * bx,
        aw * bz + ax * by - ay * bx + az * bw,
        aw * bw - ax * bx - ay * by - az * bz,
    ]
}

/// The conjugate (the inverse of a unit quaternion).
pub fn conjugate(q: &Quat) -> Quat {
    [-q[0], -q[1], -q[2], q[3]]
}

/// The rotation of `angle` radians about `axis` (normalized here; a zero axis gives the
/// identity).
pub fn from_axis_angle(axis: [f64; 3], angle: f64) -> Quat {
    let n = (axis[0] * axis[0] + axis[1] * axis[1] + axis[2] * axis[2]).sqrt();
    if n <= 0.0 || !n.is_finite() {
        return IDENTITY;
    }
    let (s, c) = (angle / 2.0).sin_cos();
    [s * axis[0] / n, s * axis[1] / n, s * axis[2] / n, c]
}

/// The rotation of URDF roll–pitch–yaw angles: about fixed X by `roll`, then fixed Y by
/// `pitch`, then fixed Z by `yaw` (`R = Rz(yaw)·Ry(pitch)·Rx(roll)`).
///
/// ```
/// use pathmodes::collision::rotation::{from_rpy, rotate};
/// let q = from_rpy([0.0, 0.0, std::f64::consts::FRAC_PI_2]);
/// let v = rotate(&q, [1.0, 0.0, 0.0]);
/// assert!((v[0]).abs() < 1e-15 && (v[1] - 1.0).abs() < 1e-15);
/// ```
pub fn from_rpy([roll, pitch, yaw]: [f64; 3]) -> Quat {
    let rx = from_axis_angle([1.0, 0.0, 0.0], roll);
    let ry = from_axis_angle([0.0, 1.0, 0.0], pitch);
    let rz = from_axis_angle([0.0, 0.0, 1.0], yaw);
    mul(&rz, &mul(&ry, &rx))
}

/// Rotate the vector `v` by the unit quaternion `q`.
pub fn rotate(q: &Quat, v: [f64; 3]) -> [f64; 3] {
    let p = mul(&mul(q, &[v[0], v[1], v[2], 0.0]), &conjugate(q));
    [p[0], p[1], p[2]]
}

/// `b`, or `-b` when that is nearer to `a` in 4-D (the same rotation, on `a`'s side).
fn same_side(a: &Quat, b: &Quat) -> Quat {
    if dot(a, b) < 0.0 { b.map(|c| -c) } else { *b }
}

/// The angle in `[0, π/2]` between the 4-D unit vectors `a` and the nearer of `±b`: half
/// the rotation angle between them.
fn half_angle(a: &Quat, b: &Quat) -> f64 {
    let b = same_side(a, b);
    let diff = norm(&[a[0] - b[0], a[1] - b[1], a[2] - b[2], a[3] - b[3]]);
    let sum = norm(&[a[0] + b[0], a[1] + b[1], a[2] + b[2], a[3] + b[3]]);
    2.0 * diff.atan2(sum)
}

/// The angle in `[0, π]` of the rotation taking unit quaternion `a` to `b` (the geodesic
/// distance on SO(3)).
pub fn angle_between(a: &Quat, b: &Quat) -> f64 {
    2.0 * half_angle(a, b)
}

/// Spherical linear interpolation along the shorter arc from `a` (at `t = 0`) to `b` (at
/// `t = 1`, possibly as `-b`): the rotation angle from `a` grows linearly with `t`.
pub fn slerp(a: &Quat, b: &Quat, t: f64) -> Quat {
    let b = same_side(a, b);
    let phi = half_angle(a, &b);
    let (wa, wb) = if phi < 1e-9 {
        (1.0 - t, t)
    } else {
        let s = phi.sin();
        (((1.0 - t) * phi).sin() / s, (t * phi).sin() / s)
    };
    let q = [
        wa * a[0] + wb * b[0],
        wa * a[1] + wb * b[1],
        wa * a[2] + wb * b[2],
        wa * a[3] + wb * b[3],
    ];
    normalized(&q).unwrap_or(*a)
}

/// The rotation vector (axis × angle, angle in `[0, π]`) of the shorter rotation taking
/// `a` to `b`, expressed in the fixed (world) frame: `b = exp(ω) ⊗ a`.
///
/// ```
/// use pathmodes::collision::rotation::{from_axis_angle, rotation_vector};
/// let b = from_axis_angle([0.0, 1.0, 0.0], 0.5);
/// let w = rotation_vector(&[0.0, 0.0, 0.0, 1.0], &b);
/// assert!((w[1] - 0.5).abs() < 1e-15 && w[0].abs() < 1e-15);
/// ```
pub fn rotation_vector(a: &Quat, b: &Quat) -> [f64; 3] {
    let b = same_side(a, b);
    let r = mul(&b, &conjugate(a));
    let s = (r[0] * r[0] + r[1] * r[1] + r[2] * r[2]).sqrt();
    if s < 1e-300 {
        return [0.0; 3];
    }
    let angle = 2.0 * s.atan2(r[3].abs());
    let sign = if r[3] < 0.0 { -1.0 } else { 1.0 };
    [r[0], r[1], r[2]].map(|c| sign * c / s * angle)
}
