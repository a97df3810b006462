//! The painter's algorithm: three-dimensional faces, curves and markers, projected by a
//! [`View`], shaded, sorted far to near and painted into a [`Picture`].

use super::palette::{INK, Rgb, shade};
use super::picture::{Item, Paint, Picture};
use super::projection::{View, Viewport, cross, dot, normalize, sub};

/// A flat polygon (a quad or triangle of a tessellated surface or solid).
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Face {
    /// Corners in order.
    pub corners: Vec<[f64; 3]>,
    /// Base colour, before lighting.
    pub colour: Rgb,
    /// Opacity.
    pub alpha: f64,
    /// For faces of closed surfaces: a vector pointing out of the surface here. A face
    /// whose outside points away from the viewer is hidden behind the surface and is
    /// skipped.
    pub outward: Option<[f64; 3]>,
    /// An outline colour (solids' edges); `None` outlines in the face's own colour, to
    /// close the seams between neighbours.
    pub edge: Option<Rgb>,
}

/// A curve (a mode), painted in pieces so that the parts behind a surface are covered.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Curve {
    /// Points in order.
    pub points: Vec<[f64; 3]>,
    /// Colour.
    pub colour: Rgb,
    /// Width in pixels.
    pub width: f64,
}

/// A round marker (start, goal) of a fixed size in pixels.
#[derive(Clone, Debug, PartialEq)]
pub(crate) struct Marker {
    /// Where.
    pub at: [f64; 3],
    /// Fill colour.
    pub colour: Rgb,
    /// Radius in pixels.
    pub radius: f64,
}

/// Everything a three-dimensional picture holds.
#[derive(Clone, Debug, Default, PartialEq)]
pub(crate) struct Scene3 {
    pub faces: Vec<Face>,
    pub curves: Vec<Curve>,
    pub markers: Vec<Marker>,
    /// How far (world units) curves and markers count as nearer than they are, so that
    /// a curve lying on a face is painted over it rather than under it.
    pub bias: f64,
}

/// Points of a curve painted as one piece: short enough that the order stays right near
/// silhouettes, long enough to keep the SVG small.
const CURVE_PIECE: usize = 4;

impl Scene3 {
    /// Smallest and largest projected `(x, y)` of everything in the scene.
    pub fn extent(&self, view: &View) -> ([f64; 2], [f64; 2]) {
        let mut min = [f64::INFINITY; 2];
        let mut max = [f64::NEG_INFINITY; 2];
        let points = self
            .faces
            .iter()
            .flat_map(|f| f.corners.iter())
            .chain(self.curves.iter().flat_map(|c| c.points.iter()))
            .chain(self.markers.iter().map(|m| &m.at));
        for p in points {
            let q = view.project(*p);
            min = [min[0].min(q.x), min[1].min(q.y)];
            max = [max[0].max(q.x), max[1].max(q.y)];
        }
        if min[0] > max[0] {
            return ([-1.0, -1.0], [1.0, 1.0]);
        }
        (min, max)
    }

    /// Project, shade, sort (far first) and paint into `picture`.
    pub fn paint(&self, view: &View, viewport: &Viewport, picture: &mut Picture) {
        let toward = view.toward_viewer();
        // Light from the upper left, in front of the scene.
        let light =
            normalize([0, 1, 2].map(|k| toward[k] + 0.7 * view.up()[k] - 0.5 * view.right()[k]));
        let to_pixel = |p: [f64; 3]| {
            let q = view.project(p);
            viewport.to_pixel(q.x, q.y)
        };
        let mut sorted: Vec<(f64, Item)> = Vec::new();
        for face in &self.faces {
            if face.corners.len() < 3 {
                continue;
            }
            if let Some(out) = face.outward
                && dot(out, toward) < 0.0
            {
                continue;
            }
            let n = face_normal(&face.corners);
            // Two-sided lighting: either side of a surface is lit alike.
            let diffuse = dot(n, light).abs();
            let facing = dot(n, toward).abs();
            let intensity = 0.5 + 0.45 * diffuse + 0.12 * facing.powi(8);
            let rgb = shade(face.colour, intensity);
            let depth = mean_depth(view, &face.corners);
            let stroke = match face.edge {
                Some(e) => Some((Paint::translucent(e, face.alpha.max(0.6)), 1.0)),
                // Translucent faces overlap nothing: an outline would darken the seams.
                None if face.alpha < 1.0 => None,
                None => Some((Paint::translucent(rgb, face.alpha), 0.6)),
            };
            sorted.push((
                depth,
                Item::Polygon {
                    points: face.corners.iter().map(|&p| to_pixel(p)).collect(),
                    fill: Paint::translucent(rgb, face.alpha),
                    stroke,
                },
            ));
        }
        for curve in &self.curves {
            let n = curve.points.len();
            let mut start = 0;
            while start + 1 < n {
                let end = (start + CURVE_PIECE).min(n);
                let piece = &curve.points[start..end];
                sorted.push((
                    mean_depth(view, piece) - self.bias,
                    Item::Line {
                        points: piece.iter().map(|&p| to_pixel(p)).collect(),
                        paint: Paint::solid(curve.colour),
                        width: curve.width,
                    },
                ));
                start = end - 1;
            }
        }
        for m in &self.markers {
            sorted.push((
                view.project(m.at).depth - 2.0 * self.bias,
                Item::Disc {
                    centre: to_pixel(m.at),
                    radius: m.radius,
                    fill: Paint::solid(m.colour),
                    stroke: Some((Paint::solid(INK), 1.2)),
                },
            ));
        }
        // Far to near; ties keep insertion order (stable sort), so runs are deterministic.
        sorted.sort_by(|a, b| b.0.total_cmp(&a.0));
        picture
            .items
            .extend(sorted.into_iter().map(|(_, item)| item));
    }
}

fn mean_depth(view: &View, points: &[[f64; 3]]) -> f64 {
    points.iter().map(|&p| view.project(p).depth).sum::<f64>() / points.len() as f64
}

/// The unit normal of a (nearly) planar polygon, by Newell's method.
pub(crate) fn face_normal(corners: &[[f64; 3]]) -> [f64; 3] {
    let mut n = [0.0; 3];
    for (i, &a) in corners.iter().enumerate() {
        let b = corners[(i + 1) % corners.len()];
        n = [0, 1, 2].map(|k| n[k] + cross(a, b)[k]);
    }
    if dot(n, n) == 0.0 && corners.len() >= 3 {
        n = cross(sub(corners[1], corners[0]), sub(corners[2], corners[0]));
    }
    normalize(n)
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square(z: f64, colour: Rgb) -> Face {
        Face {
            corners: vec![
                [-1.0, -1.0, z],
                [1.0, -1.0, z],
                [1.0, 1.0, z],
                [-1.0, 1.0, z],
            ],
            colour,
            alpha: 1.0,
            outward: None,
            edge: None,
        }
    }

    #[test]
    fn newell_normal_of_a_square() {
        let n = face_normal(&square(3.0, [0; 3]).corners);
        assert!((n[2] - 1.0).abs() < 1e-12 && n[0].abs() < 1e-12);
    }

    #[test]
    fn nearer_faces_are_painted_later() {
        // Seen from above, the square at z = 1 is nearer than the one at z = −1.
        let scene = Scene3 {
            faces: vec![square(1.0, [255, 0, 0]), square(-1.0, [0, 0, 255])],
            ..Default::default()
        };
        let view = View::degrees(0.0, 90.0);
        let (min, max) = scene.extent(&view);
        let vp = Viewport::fit(min, max, [0.0, 0.0, 100.0, 100.0]);
        let mut picture = Picture::new(100, 100);
        scene.paint(&view, &vp, &mut picture);
        let fills: Vec<Rgb> = picture
            .items
            .iter()
            .map(|i| match i {
                Item::Polygon { fill, .. } => fill.rgb,
                _ => unreachable!(),
            })
            .collect();
        assert_eq!(fills.len(), 2);
        assert!(
            fills[0][2] > 0 && fills[1][0] > 0,
            "blue (far) first: {fills:?}"
        );
    }

    #[test]
    fn faces_turned_away_are_skipped_and_curves_split() {
        let mut back = square(0.0, [0; 3]);
        back.outward = Some([0.0, 0.0, -1.0]);
        let scene = Scene3 {
            faces: vec![back],
            curves: vec![Curve {
                points: (0..10).map(|i| [i as f64, 0.0, 0.0]).collect(),
                colour: [1, 2, 3],
                width: 2.0,
            }],
            ..Default::default()
        };
        let view = View::degrees(0.0, 90.0);
        let vp = Viewport::fit([-1.0, -1.0], [10.0, 1.0], [0.0, 0.0, 100.0, 100.0]);
        let mut picture = Picture::new(100, 100);
        scene.paint(&view, &vp, &mut picture);
        // No face; 10 points in pieces of 4 sharing their ends: 0-3, 3-6, 6-9.
        assert_eq!(picture.items.len(), 3);
        assert!(picture.items.iter().all(|i| matches!(i, Item::Line { .. })));
    }
}
