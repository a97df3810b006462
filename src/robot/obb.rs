//! Oriented bounding boxes and their separating-axis test: a cheap exact "these two boxes
//! are apart" before the GJK test of the convex shapes inside them.

use parry3d::bounding_volume::Aabb;
use parry3d::math::{Pose, Vector};

/// A box at a pose: centre, unit axes and half extents along them.
#[derive(Clone, Copy, Debug)]
pub(crate) struct Obb {
    center: Vector,
    axes: [Vector; 3],
    half: Vector,
}

impl Obb {
    /// The box `local` (in a shape's frame) placed at `pose`.
    #[inline]
    pub(crate) fn new(local: &Aabb, pose: &Pose) -> Obb {
        let r = pose.rotation;
        Obb {
            center: pose.transform_point(local.center()),
            axes: [r * Vector::X, r * Vector::Y, r * Vector::Z],
            half: local.half_extents(),
        }
    }

    /// Whether the two boxes are certainly apart (a separating axis exists among the 15
    /// candidates of Gottschalk's test). A small tolerance keeps touching boxes "not
    /// apart", so the exact test decides those.
    #[inline]
    pub(crate) fn apart(&self, other: &Obb) -> bool {
        const EPS: f32 = 1e-5;
        let (a, b) = (&self.axes, &other.axes);
        let (ea, eb) = (self.half.to_array(), other.half.to_array());
        let d = other.center - self.center;
        let mut r = [[0.0f32; 3]; 3];
        let mut abs = [[0.0f32; 3]; 3];
        for i in 0..3 {
            for j in 0..3 {
                r[i][j] = a[i].dot(b[j]);
                abs[i][j] = r[i][j].abs() + EPS;
            }
        }
        let t = [d.dot(a[0]), d.dot(a[1]), d.dot(a[2])];
        for i in 0..3 {
            let rb = eb[0] * abs[i][0] + eb[1] * abs[i][1] + eb[2] * abs[i][2];
            if t[i].abs() > ea[i] + rb {
                return true;
            }
        }
        for j in 0..3 {
            let ra = ea[0] * abs[0][j] + ea[1] * abs[1][j] + ea[2] * abs[2][j];
            let tj = t[0] * r[0][j] + t[1] * r[1][j] + t[2] * r[2][j];
            if tj.abs() > ra + eb[j] {
                return true;
            }
        }
        // Cross products a_i × b_j.
        for i in 0..3 {
            let (i1, i2) = ((i + 1) % 3, (i + 2) % 3);
            for j in 0..3 {
                let (j1, j2) = ((j + 1) % 3, (j + 2) % 3);
                let ra = ea[i1] * abs[i2][j] + ea[i2] * abs[i1][j];
                let rb = eb[j1] * abs[i][j2] + eb[j2] * abs[i][j1];
                let tij = t[i2] * r[i1][j] - t[i1] * r[i2][j];
                if tij.abs() > ra + rb {
                    return true;
                }
            }
        }
        false
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use parry3d::math::Rotation;

    fn unit_box() -> Aabb {
        Aabb::new(Vector::splat(-0.5), Vector::splat(0.5))
    }

    #[test]
    fn boxes_apart_overlapping_and_turned() {
        let a = Obb::new(&unit_box(), &Pose::IDENTITY);
        let far = Obb::new(&unit_box(), &Pose::translation(1.1, 0.0, 0.0));
        let near = Obb::new(&unit_box(), &Pose::translation(0.9, 0.0, 0.0));
        assert!(a.apart(&far));
        assert!(!a.apart(&near));
        // Turned 45° about z, the corner reaches 0.5 + 0.707 along x.
        let turn = Rotation::from_rotation_z(std::f32::consts::FRAC_PI_4);
        let at = |x: f32| {
            Obb::new(
                &unit_box(),
                &Pose::from_parts(Vector::new(x, 0.0, 0.0), turn),
            )
        };
        assert!(!a.apart(&at(1.15)));
        assert!(a.apart(&at(1.25)));
        // Separated only along an edge–edge cross axis.
        let tilt = Rotation::from_rotation_x(std::f32::consts::FRAC_PI_4)
            * Rotation::from_rotation_y(std::f32::consts::FRAC_PI_4);
        let edge = Obb::new(
            &unit_box(),
            &Pose::from_parts(Vector::new(1.2, 1.2, 0.0), tilt),
        );
        let touching = Obb::new(
            &unit_box(),
            &Pose::from_parts(Vector::new(0.6, 0.6, 0.0), tilt),
        );
        assert!(a.apart(&edge));
        assert!(!a.apart(&touching));
    }
}
