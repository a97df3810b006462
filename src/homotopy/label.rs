//! [`label`]: a path's homotopy class label, computed from the [`Scene`] alone (so that a
//! result file can be labelled again without its problem file).

use super::Word;
use super::cover::Cover;
use super::h_signature::{h_signature, plane_word, polygon_interior_point};
use super::holes::surface_holes;
use super::se2::se2_points;
use super::sphere::SphereCuts;
use super::surface_word::{CutSystem, deck_label};
use crate::spec::{Scene, SpaceSpec, Surface};

/// The label of the path `states` (state coordinates, as in a result's `states`) in
/// `scene`, or `None` where the class cannot be computed exactly (SE(3), arms, unknown
/// spaces, degenerate layouts).
///
/// | space | label |
/// |---|---|
/// | plane | `h(…)`: the H-signature, one integer per obstacle (circles, then polygons) |
/// | se2 | `h(…)` of the positions, one integer per obstacle that contains its centre |
/// | sphere | reduced word in `c2, …, ck` (cuts from hole 1 to hole i); `1` with < 2 holes |
/// | torus, Klein bottle | reduced word in `a`, `b`, `c2, …` (cuts through the holes) |
/// | Möbius strip | reduced word in `a`, `b` (cut above / below hole 1), `c2, …` |
/// | no holes (torus, Möbius, Klein) | `a^k b^m`, the deck transformation |
///
/// ```
/// use pathmodes::homotopy::label;
/// let loaded = pathmodes::io::load_problem("worlds/plane-one-disc.toml".as_ref()).unwrap();
/// let above = [vec![0.5, 5.0], vec![5.0, 7.0], vec![9.5, 5.0]];
/// let below = [vec![0.5, 5.0], vec![5.0, 3.0], vec![9.5, 5.0]];
/// assert_eq!(label(&loaded.scene, &above).as_deref(), Some("h(1)"));
/// assert_eq!(label(&loaded.scene, &below).as_deref(), Some("h(0)"));
/// ```
pub fn label(scene: &Scene, states: &[Vec<f64>]) -> Option<String> {
    Labeller::new(scene).label(states)
}

/// [`label`] for many paths of one scene: the holes and cuts are found once.
pub struct Labeller {
    how: How,
}

enum How {
    Plane(Vec<[f64; 2]>),
    Se2(Vec<[f64; 2]>),
    Sphere(SphereCuts),
    Surface(CutSystem),
    Deck(Cover),
    Nothing,
}

impl Labeller {
    /// The labeller of `scene`.
    pub fn new(scene: &Scene) -> Self {
        let kind = scene.space.as_ref().map_or("", |s| s.kind());
        let how = match kind {
            "plane" => plane_points(scene).map(How::Plane),
            "se2" => se2_points(scene).map(How::Se2),
            "sphere" => sphere_points(scene)
                .and_then(|p| SphereCuts::new(&p))
                .map(How::Sphere),
            "torus" | "mobius" | "klein" => {
                surface_points(scene).and_then(|(cover, points, half_width)| {
                    if points.is_empty() {
                        Some(How::Deck(cover))
                    } else {
                        CutSystem::new(cover, &points, half_width).map(How::Surface)
                    }
                })
            }
            _ => None,
        };
        Labeller {
            how: how.unwrap_or(How::Nothing),
        }
    }

    /// The label of the path `states` (state coordinates).
    pub fn label(&self, states: &[Vec<f64>]) -> Option<String> {
        let dimension = if matches!(self.how, How::Se2(_)) {
            3
        } else {
            2
        };
        let two: Vec<[f64; 2]> = states
            .iter()
            .map(|s| {
                (s.len() == dimension && s.iter().all(|c| c.is_finite())).then(|| [s[0], s[1]])
            })
            .collect::<Option<_>>()?;
        if two.len() < 2 {
            return None;
        }
        match &self.how {
            How::Plane(points) | How::Se2(points) => Some(format_h(&h_signature(points, &two))),
            How::Sphere(cuts) => {
                let path: Vec<[f64; 3]> = two.iter().map(|&[t, p]| unit(t, p)).collect();
                Some(cuts.word(&path).format(&cuts.names()))
            }
            How::Surface(cuts) => Some(cuts.word(&two).format(&cuts.names())),
            How::Deck(cover) => deck_label(*cover, &two),
            How::Nothing => None,
        }
    }
}

fn format_h(h: &[i64]) -> String {
    let parts: Vec<String> = h.iter().map(i64::to_string).collect();
    format!("h({})", parts.join(","))
}

/// The exact homotopy class of a plane path as a reduced word (the H-signature is its
/// abelianization); `None` off the plane.
pub fn plane_class(scene: &Scene, path: &[[f64; 2]]) -> Option<Word> {
    let points = plane_points(scene)?;
    Some(plane_word(&points, path))
}

/// One representative point per plane obstacle: circle centres, then a point inside
/// each polygon.
pub fn plane_points(scene: &Scene) -> Option<Vec<[f64; 2]>> {
    let mut points: Vec<[f64; 2]> = scene.circles.iter().map(|c| c.center).collect();
    for polygon in &scene.polygons {
        points.push(polygon_interior_point(polygon)?);
    }
    Some(points)
}

/// The sphere's holes: the direction of every ball whose centre direction is blocked
/// (balls that do not reach the surface there are no holes).
fn sphere_points(scene: &Scene) -> Option<Vec<[f64; 3]>> {
    let SpaceSpec::Sphere(sphere) = scene.space.as_ref()? else {
        return None;
    };
    let radius = sphere.radius;
    let mut points = Vec::new();
    for ball in &scene.balls {
        let c = ball.center;
        let n = (c[0] * c[0] + c[1] * c[1] + c[2] * c[2]).sqrt();
        if n == 0.0 {
            return None;
        }
        let dir = [c[0] / n, c[1] / n, c[2] / n];
        if (n - radius).abs() < ball.radius + scene.robot.radius {
            points.push(dir);
        }
    }
    Some(points)
}

/// The cover of a torus, Möbius strip or Klein bottle, and one point inside each hole
/// ([`surface_holes`]); `None` when a hole is not a disc.
fn surface_points(scene: &Scene) -> Option<(Cover, Vec<[f64; 2]>, f64)> {
    use crate::space::StateSpace;
    let surface = scene.space.as_ref()?.surface().ok()??;
    let reach = scene.robot.radius;
    let balls = &scene.balls;
    let clearance = |p: [f64; 3]| {
        balls
            .iter()
            .map(|b| {
                let d2: f64 = (0..3).map(|i| (p[i] - b.center[i]).powi(2)).sum();
                d2.sqrt() - (b.radius + reach)
            })
            .fold(f64::INFINITY, f64::min)
    };
    match surface {
        Surface::Torus(t) => {
            let projections: Vec<[f64; 2]> = balls.iter().map(|b| t.project(b.center)).collect();
            let points =
                surface_holes(Cover::Torus, 0.0, |p| t.embed(&p), clearance, &projections)?;
            Some((Cover::Torus, points, 0.0))
        }
        Surface::Mobius(m) => {
            let w = m.half_width();
            let projections: Vec<[f64; 2]> = balls.iter().map(|b| m.project(b.center)).collect();
            let points = surface_holes(Cover::Mobius, w, |p| m.embed(&p), clearance, &projections)?;
            Some((Cover::Mobius, points, w))
        }
        Surface::Klein(k) => {
            let projections: Vec<[f64; 2]> = balls.iter().map(|b| k.project(b.center)).collect();
            let points =
                surface_holes(Cover::Klein, 0.0, |p| k.embed(&p), clearance, &projections)?;
            Some((Cover::Klein, points, 0.0))
        }
        // The sphere is labelled by its own cuts (`sphere_points`).
        Surface::Sphere(_) => None,
    }
}

fn unit(theta: f64, phi: f64) -> [f64; 3] {
    let (st, ct) = theta.sin_cos();
    let (sp, cp) = phi.sin_cos();
    [sp * ct, sp * st, cp]
}
