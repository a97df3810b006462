//! The oblique view of three-dimensional pictures: an orthographic camera turned by an
//! azimuth about the vertical (z) axis and raised by an elevation, and the fit of the
//! projected scene into a pixel rectangle.

/// A point as the camera sees it: `x` to the right, `y` up (both in world units), and
/// `depth` along the line of sight (larger is farther from the viewer).
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Projected {
    /// Right.
    pub x: f64,
    /// Up.
    pub y: f64,
    /// Distance along the line of sight (relative; larger is farther).
    pub depth: f64,
}

/// An orthographic camera looking at the origin from the direction given by
/// `azimuth` (radians, from +x towards +y) and `elevation` (radians above the xy-plane),
/// with world z pointing up on the screen.
///
/// ```
/// use pathmodes::render::View;
/// // Looking from +x: y points right, z up, and +x is nearest.
/// let view = View::new(0.0, 0.0);
/// let p = view.project([0.0, 1.0, 2.0]);
/// assert!((p.x - 1.0).abs() < 1e-12 && (p.y - 2.0).abs() < 1e-12);
/// assert!(view.project([1.0, 0.0, 0.0]).depth < view.project([-1.0, 0.0, 0.0]).depth);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct View {
    right: [f64; 3],
    up: [f64; 3],
    toward_viewer: [f64; 3],
}

impl View {
    /// The view from `azimuth` and `elevation` (radians).
    pub fn new(azimuth: f64, elevation: f64) -> Self {
        let (sa, ca) = azimuth.sin_cos();
        let (se, ce) = elevation.sin_cos();
        let toward_viewer = [ce * ca, ce * sa, se];
        let right = [-sa, ca, 0.0];
        // up = right × (−toward_viewer): the screen's vertical, tilted with the camera.
        let f = toward_viewer.map(|c| -c);
        let up = cross(right, f);
        Self {
            right,
            up,
            toward_viewer,
        }
    }

    /// The view from `azimuth` and `elevation` in degrees.
    pub fn degrees(azimuth: f64, elevation: f64) -> Self {
        Self::new(azimuth.to_radians(), elevation.to_radians())
    }

    /// The same camera after turning the world by the rotation matrix `r` (rows are the
    /// turned world's axes in world coordinates), e.g. to stand a surface up.
    ///
    /// ```
    /// use pathmodes::render::View;
    /// // Turn y into the vertical: world +y then points up on the screen.
    /// let view = View::new(0.0, 0.0).turned([[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]]);
    /// assert!((view.project([0.0, 1.0, 0.0]).y - 1.0).abs() < 1e-12);
    /// ```
    pub fn turned(&self, r: [[f64; 3]; 3]) -> Self {
        // p' = r p, so x·p' = (rᵀ x)·p for each camera vector x.
        let back =
            |v: [f64; 3]| [0, 1, 2].map(|k| r[0][k] * v[0] + r[1][k] * v[1] + r[2][k] * v[2]);
        Self {
            right: back(self.right),
            up: back(self.up),
            toward_viewer: back(self.toward_viewer),
        }
    }

    /// Where `p` appears.
    pub fn project(&self, p: [f64; 3]) -> Projected {
        Projected {
            x: dot(p, self.right),
            y: dot(p, self.up),
            depth: -dot(p, self.toward_viewer),
        }
    }

    /// The unit vector from the scene towards the viewer.
    pub fn toward_viewer(&self) -> [f64; 3] {
        self.toward_viewer
    }

    /// The unit vector pointing up on the screen.
    pub fn up(&self) -> [f64; 3] {
        self.up
    }

    /// The unit vector pointing right on the screen.
    pub fn right(&self) -> [f64; 3] {
        self.right
    }
}

/// The map from the camera's plane (world units, y up) to a pixel rectangle (y down),
/// scaled uniformly so that a box of the plane fits, centred.
///
/// ```
/// use pathmodes::render::Viewport;
/// // The square [-1, 1]² into a 200 × 100 rectangle: scale 50, centred.
/// let vp = Viewport::fit([-1.0, -1.0], [1.0, 1.0], [0.0, 0.0, 200.0, 100.0]);
/// assert_eq!(vp.to_pixel(0.0, 0.0), [100.0, 50.0]);
/// assert_eq!(vp.to_pixel(1.0, 1.0), [150.0, 0.0]);
/// assert_eq!(vp.scale(), 50.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Viewport {
    scale: f64,
    centre: [f64; 2],
    pixel_centre: [f64; 2],
}

impl Viewport {
    /// Fit the box from `min` to `max` (plane coordinates) into the pixel rectangle
    /// `[left, top, right, bottom]`.
    pub fn fit(min: [f64; 2], max: [f64; 2], rect: [f64; 4]) -> Self {
        let w = (max[0] - min[0]).abs().max(1e-9);
        let h = (max[1] - min[1]).abs().max(1e-9);
        let scale = ((rect[2] - rect[0]) / w).min((rect[3] - rect[1]) / h);
        Self {
            scale,
            centre: [(min[0] + max[0]) / 2.0, (min[1] + max[1]) / 2.0],
            pixel_centre: [(rect[0] + rect[2]) / 2.0, (rect[1] + rect[3]) / 2.0],
        }
    }

    /// The pixel of the plane point `(x, y)`.
    pub fn to_pixel(&self, x: f64, y: f64) -> [f64; 2] {
        [
            self.pixel_centre[0] + (x - self.centre[0]) * self.scale,
            self.pixel_centre[1] - (y - self.centre[1]) * self.scale,
        ]
    }

    /// Pixels per world unit.
    pub fn scale(&self) -> f64 {
        self.scale
    }
}

pub(crate) fn dot(a: [f64; 3], b: [f64; 3]) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}

pub(crate) fn cross(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}

pub(crate) fn sub(a: [f64; 3], b: [f64; 3]) -> [f64; 3] {
    [a[0] - b[0], a[1] - b[1], a[2] - b[2]]
}

pub(crate) fn normalize(a: [f64; 3]) -> [f64; 3] {
    let n = dot(a, a).sqrt();
    if n > 0.0 { a.map(|c| c / n) } else { a }
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn close(a: f64, b: f64) -> bool {
        (a - b).abs() < 1e-9
    }

    proptest! {
        #[test]
        fn camera_basis_is_orthonormal_and_right_handed(az in -7.0f64..7.0, el in -1.5f64..1.5) {
            let v = View::new(az, el);
            let (r, u, t) = (v.right(), v.up(), v.toward_viewer());
            for (a, b) in [(r, u), (u, t), (r, t)] {
                prop_assert!(close(dot(a, b), 0.0));
            }
            for a in [r, u, t] {
                prop_assert!(close(dot(a, a), 1.0));
            }
            // right × up = toward the viewer: the picture is not mirrored.
            let c = cross(r, u);
            prop_assert!(close(c[0], t[0]) && close(c[1], t[1]) && close(c[2], t[2]));
        }

        #[test]
        fn projection_preserves_distances_in_the_picture_plane(
            az in -3.2f64..3.2, el in -1.5f64..1.5,
            p in proptest::array::uniform3(-5.0f64..5.0),
            q in proptest::array::uniform3(-5.0f64..5.0),
        ) {
            // Orthographic: |p − q|² = Δx² + Δy² + Δdepth².
            let v = View::new(az, el);
            let (a, b) = (v.project(p), v.project(q));
            let d = sub(p, q);
            let lhs = dot(d, d);
            let rhs = (a.x - b.x).powi(2) + (a.y - b.y).powi(2) + (a.depth - b.depth).powi(2);
            prop_assert!((lhs - rhs).abs() < 1e-9 * (1.0 + lhs));
        }
    }

    #[test]
    fn turning_the_world_keeps_the_basis_orthonormal() {
        let r = [[1.0, 0.0, 0.0], [0.0, 0.0, -1.0], [0.0, 1.0, 0.0]];
        let v = View::degrees(30.0, 20.0).turned(r);
        let (a, b, c) = (v.right(), v.up(), v.toward_viewer());
        assert!(close(dot(a, b), 0.0) && close(dot(b, c), 0.0) && close(dot(a, c), 0.0));
        let n = cross(a, b);
        assert!(close(n[0], c[0]) && close(n[1], c[1]) && close(n[2], c[2]));
    }

    #[test]
    fn raised_camera_sees_the_top_first() {
        // From 30° above, the top of a unit ball is nearer than its bottom and higher.
        let v = View::degrees(40.0, 30.0);
        let (top, bottom) = (v.project([0.0, 0.0, 1.0]), v.project([0.0, 0.0, -1.0]));
        assert!(top.depth < bottom.depth);
        assert!(top.y > bottom.y);
        assert!(close(top.y, 30f64.to_radians().cos()));
    }

    #[test]
    fn viewport_keeps_aspect_and_centres() {
        let vp = Viewport::fit([0.0, 0.0], [10.0, 5.0], [0.0, 0.0, 100.0, 100.0]);
        assert!(close(vp.scale(), 10.0));
        assert_eq!(vp.to_pixel(5.0, 2.5), [50.0, 50.0]);
        // Up in the world is up on the screen (smaller pixel y).
        assert!(vp.to_pixel(5.0, 5.0)[1] < vp.to_pixel(5.0, 0.0)[1]);
        assert_eq!(vp.to_pixel(0.0, 0.0), [0.0, 75.0]);
    }
}
