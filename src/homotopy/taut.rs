//! [`taut_paths`]: every locally shortest (taut) path of a point robot among polygons on
//! the plane, up to a length bound: the ground truth `verify` compares a run with.
//!
//! A taut path is a polyline from start to goal through polygon vertices, each segment
//! free (it may touch vertices and run along edges, never enter a polygon), bending only
//! at convex vertices and wrapping each on the obstacle's side: at a bend the polygon's
//! corner lies inside the turn, so that no shortcut near the vertex is free. These are
//! exactly the paths that are shortest in their homotopy class locally; on the plane
//! minus polygons each class has exactly one (its shortest path), so the enumeration,
//! deduplicated by the exact class word, lists one path per class up to the bound.

use super::{Word, plane_class};
use crate::error::{Error, Result};
use crate::spec::Scene;
use crate::validity::Polygon;

/// A taut path of the ground truth.
#[derive(Clone, Debug, PartialEq)]
pub struct TautPath {
    /// Start, the vertices it wraps, goal.
    pub points: Vec<[f64; 2]>,
    /// Its length.
    pub length: f64,
    /// Its exact homotopy class ([`plane_class`]).
    pub class: Word,
}

/// The taut paths from the scene's start to its goal no longer than `max_length`,
/// shortest first, one per homotopy class.
///
/// Fails (`InvalidProblem`) unless the scene is a plane with polygon obstacles only and a
/// point robot: discs and a robot radius make taut paths follow arcs, which this
/// enumerator does not build.
///
/// ```
/// use pathmodes::homotopy::taut_paths;
/// let loaded = pathmodes::io::load_problem("worlds/plane-cup.toml".as_ref()).unwrap();
/// let paths = taut_paths(&loaded.scene, 20.0).unwrap();
/// // Out of the cup's mouth, then over it or under it: two classes of equal length.
/// assert_eq!(paths.len(), 2);
/// assert!((paths[0].length - paths[1].length).abs() < 1e-9);
/// ```
pub fn taut_paths(scene: &Scene, max_length: f64) -> Result<Vec<TautPath>> {
    enumerate(World::of(scene, None)?, scene, max_length)
}

/// The taut paths no longer than `max_length` that may lie within `within` of the
/// polyline `near` (Hausdorff): those that wrap only vertices within `within` of it, a
/// necessary condition, since every point of such a path is that close. A search among
/// a few vertices, so it reaches lengths the full enumeration cannot: `verify` asks it
/// whether a path has a sibling within ε that winds once more round the same obstacle.
///
/// ```
/// use pathmodes::homotopy::{taut_paths, taut_paths_near};
/// let loaded = pathmodes::io::load_problem("worlds/plane-cup.toml".as_ref()).unwrap();
/// let over = taut_paths(&loaded.scene, 20.0).unwrap().remove(0);
/// // Every path found wraps only corners near the first one, itself among them.
/// let near = taut_paths_near(&loaded.scene, 20.0, &over.points, 0.3).unwrap();
/// assert!(near.iter().any(|p| p.class == over.class));
/// ```
pub fn taut_paths_near(
    scene: &Scene,
    max_length: f64,
    near: &[[f64; 2]],
    within: f64,
) -> Result<Vec<TautPath>> {
    enumerate(World::of(scene, Some((near, within)))?, scene, max_length)
}

fn enumerate(world: World, scene: &Scene, max_length: f64) -> Result<Vec<TautPath>> {
    let n = world.nodes.len();
    let visible: Vec<Vec<bool>> = (0..n)
        .map(|i| {
            (0..n)
                .map(|j| i != j && world.free(world.nodes[i].at, world.nodes[j].at))
                .collect()
        })
        .collect();
    // The shortest visibility-graph distance from every node to the goal: a lower bound
    // on the rest of any taut path (each is a visibility-graph path), which prunes the
    // search far more than the straight-line distance does among many polygons.
    let to_goal = world.distances_to_goal(&visible);
    let mut found: Vec<TautPath> = Vec::new();
    let mut stack = vec![START];
    let bounds = Bounds {
        visible: &visible,
        to_goal: &to_goal,
        max_length,
        steps: std::cell::Cell::new(0),
    };
    world.search(&bounds, &mut stack, 0.0, &mut found, scene)?;
    found.sort_by(|a, b| a.length.total_cmp(&b.length));
    let mut unique: Vec<TautPath> = Vec::new();
    for p in found {
        if !unique.iter().any(|u| u.class == p.class) {
            unique.push(p);
        }
    }
    Ok(unique)
}

const START: usize = 0;
const GOAL: usize = 1;
/// Bounds on the search, so that a huge length bound fails instead of running forever.
const MAX_PATHS: usize = 100_000;
/// Partial paths the search may extend before it gives up (dense worlds of many polygons
/// have an exponential number of them below a loose bound).
const MAX_STEPS: u64 = 20_000_000;

/// A node of the visibility graph: start, goal, or a convex polygon vertex strictly
/// inside the bounds.
struct Node {
    at: [f64; 2],
    /// `(polygon, vertex index)` for vertices.
    vertex: Option<(usize, usize)>,
}

/// What prunes the search: which nodes see each other, the remaining distance to the
/// goal, the length bound.
struct Bounds<'a> {
    visible: &'a [Vec<bool>],
    to_goal: &'a [f64],
    max_length: f64,
    steps: std::cell::Cell<u64>,
}

struct World {
    polygons: Vec<Polygon>,
    nodes: Vec<Node>,
    goal: [f64; 2],
}

impl World {
    /// The scene's visibility graph; with `keep`, only the vertices within the distance
    /// of the polyline.
    fn of(scene: &Scene, keep: Option<(&[[f64; 2]], f64)>) -> Result<Self> {
        let unsupported = |what: &str| Error::InvalidProblem {
            message: format!(
                "the taut-path ground truth needs a plane with polygon obstacles and a point robot; this problem has {what}"
            ),
        };
        let kind = scene.space.as_ref().map_or("no space", |s| s.kind());
        if kind != "plane" {
            return Err(unsupported(&format!("a {kind} space")));
        }
        if !scene.circles.is_empty() {
            return Err(unsupported("circle obstacles"));
        }
        if scene.robot.radius != 0.0 {
            return Err(unsupported(&format!("robot radius {}", scene.robot.radius)));
        }
        let point = |c: &[f64], what: &str| -> Result<[f64; 2]> {
            match c {
                [x, y] => Ok([*x, *y]),
                _ => Err(unsupported(&format!("a {what} of {} coordinates", c.len()))),
            }
        };
        let (start, goal) = (point(&scene.start, "start")?, point(&scene.goal, "goal")?);
        let bounds = scene
            .space
            .as_ref()
            .and_then(|s| s.bounds())
            .filter(|b| b.len() == 2)
            .map(|b| [b[0], b[1]]);
        let polygons = scene
            .polygons
            .iter()
            .map(|v| Polygon::new(v.clone()))
            .collect::<Result<Vec<_>>>()?;
        let mut nodes = vec![
            Node {
                at: start,
                vertex: None,
            },
            Node {
                at: goal,
                vertex: None,
            },
        ];
        for (pi, poly) in polygons.iter().enumerate() {
            let v = poly.vertices();
            let m = v.len();
            for j in 0..m {
                let (a, b, c) = (v[(j + m - 1) % m], v[j], v[(j + 1) % m]);
                let convex = cross(sub(b, a), sub(c, b)) > 0.0;
                // Strictly inside: wrapping a vertex on the boundary means passing through
                // a gap of width zero between the obstacle and the boundary.
                let inside = bounds.is_none_or(|[[x0, x1], [y0, y1]]| {
                    x0 < b[0] && b[0] < x1 && y0 < b[1] && b[1] < y1
                });
                let kept = keep.is_none_or(|(line, within)| polyline_distance(line, b) <= within);
                if convex && inside && kept {
                    nodes.push(Node {
                        at: b,
                        vertex: Some((pi, j)),
                    });
                }
            }
        }
        Ok(World {
            polygons,
            nodes,
            goal,
        })
    }

    /// Depth-first search over taut continuations of `stack`, pruned by length.
    /// Dijkstra from the goal over the visibility graph (dense: O(n²)).
    fn distances_to_goal(&self, visible: &[Vec<bool>]) -> Vec<f64> {
        let n = self.nodes.len();
        let mut d = vec![f64::INFINITY; n];
        let mut done = vec![false; n];
        d[GOAL] = 0.0;
        for _ in 0..n {
            let Some(u) = (0..n)
                .filter(|&v| !done[v] && d[v].is_finite())
                .min_by(|&a, &b| d[a].total_cmp(&d[b]))
            else {
                break;
            };
            done[u] = true;
            for v in 0..n {
                if visible[u][v] {
                    let nd = d[u] + dist(self.nodes[u].at, self.nodes[v].at);
                    if nd < d[v] {
                        d[v] = nd;
                    }
                }
            }
        }
        d
    }

    fn search(
        &self,
        bounds: &Bounds,
        stack: &mut Vec<usize>,
        length: f64,
        found: &mut Vec<TautPath>,
        scene: &Scene,
    ) -> Result<()> {
        let (visible, max_length) = (bounds.visible, bounds.max_length);
        let &here = stack.last().unwrap_or(&START);
        let prev = stack.len().checked_sub(2).map(|i| stack[i]);
        #[allow(clippy::needless_range_loop)] // `next` indexes nodes, bounds and `visible`
        for next in 0..self.nodes.len() {
            if !visible[here][next] || next == START {
                continue;
            }
            let step = dist(self.nodes[here].at, self.nodes[next].at);
            let reach = length + step;
            let rest = bounds.to_goal[next].max(dist(self.nodes[next].at, self.goal));
            if reach + rest > max_length * (1.0 + 1e-9) {
                continue;
            }
            if let Some(p) = prev
                && !self.taut(p, here, next)
            {
                continue;
            }
            bounds.steps.set(bounds.steps.get() + 1);
            if bounds.steps.get() > MAX_STEPS {
                return Err(Error::InvalidProblem {
                    message: format!(
                        "the taut-path ground truth up to length {max_length} needs more than {MAX_STEPS} search steps; use a smaller bound or fewer obstacles"
                    ),
                });
            }
            stack.push(next);
            if next == GOAL {
                let points: Vec<[f64; 2]> = stack.iter().map(|&i| self.nodes[i].at).collect();
                let class = plane_class(scene, &points).unwrap_or_default();
                found.push(TautPath {
                    points,
                    length: reach,
                    class,
                });
                if found.len() > MAX_PATHS {
                    return Err(Error::InvalidProblem {
                        message: format!(
                            "more than {MAX_PATHS} taut paths shorter than {max_length}; use a smaller bound"
                        ),
                    });
                }
            } else {
                self.search(bounds, stack, reach, found, scene)?;
            }
            stack.pop();
        }
        Ok(())
    }

    /// Whether the path `a → v → b` is taut at the vertex node `v`: a real turn, with
    /// both polygon edges at `v` inside the turn's inner cone.
    fn taut(&self, a: usize, v: usize, b: usize) -> bool {
        let Some((pi, j)) = self.nodes[v].vertex else {
            return false;
        };
        let (pa, pv, pb) = (self.nodes[a].at, self.nodes[v].at, self.nodes[b].at);
        let (d1, d2) = (sub(pv, pa), sub(pb, pv));
        let turn = cross(d1, d2);
        let scale = norm(d1) * norm(d2);
        if turn.abs() <= 1e-12 * scale {
            return false;
        }
        let poly = self.polygons[pi].vertices();
        let m = poly.len();
        let edges = [sub(poly[(j + m - 1) % m], pv), sub(poly[(j + 1) % m], pv)];
        let back = [-d1[0], -d1[1]];
        let tol = -1e-12;
        edges.iter().all(|&e| {
            let e = [e[0] / norm(e), e[1] / norm(e)];
            let (u, w) = if turn > 0.0 { (d2, back) } else { (back, d2) };
            cross(u, e) / norm(u) >= tol && cross(e, w) / norm(w) >= tol
        })
    }

    /// Whether the segment `p → q` enters no polygon (touching and running along the
    /// boundary are allowed).
    fn free(&self, p: [f64; 2], q: [f64; 2]) -> bool {
        let d = sub(q, p);
        self.polygons.iter().all(|poly| {
            let v = poly.vertices();
            let m = v.len();
            let mut ts = vec![0.0, 1.0];
            for i in 0..m {
                let (a, b) = (v[i], v[(i + 1) % m]);
                // Vertices on the segment, and proper crossings with edges.
                if let Some(t) = on_segment(p, d, a) {
                    ts.push(t);
                }
                let e = sub(b, a);
                let denom = cross(d, e);
                if denom.abs() > 1e-15 {
                    let t = cross(sub(a, p), e) / denom;
                    let s = cross(sub(a, p), d) / denom;
                    if (0.0..=1.0).contains(&t) && (0.0..=1.0).contains(&s) {
                        ts.push(t);
                    }
                }
            }
            ts.sort_by(f64::total_cmp);
            ts.windows(2).all(|w| {
                let t = 0.5 * (w[0] + w[1]);
                let x = [p[0] + t * d[0], p[1] + t * d[1]];
                w[1] - w[0] < 1e-12 || !poly.contains(x) || poly.distance_to_boundary(x) < 1e-9
            })
        })
    }
}

/// The distance from `x` to the nearest point of the polyline `line`.
pub(super) fn polyline_distance(line: &[[f64; 2]], x: [f64; 2]) -> f64 {
    let segment = |a: [f64; 2], b: [f64; 2]| {
        let (d, r) = (sub(b, a), sub(x, a));
        let len2 = d[0] * d[0] + d[1] * d[1];
        let t = if len2 > 0.0 {
            ((r[0] * d[0] + r[1] * d[1]) / len2).clamp(0.0, 1.0)
        } else {
            0.0
        };
        dist(x, [a[0] + t * d[0], a[1] + t * d[1]])
    };
    match line {
        [] => f64::INFINITY,
        [p] => dist(*p, x),
        _ => line
            .windows(2)
            .map(|w| segment(w[0], w[1]))
            .fold(f64::INFINITY, f64::min),
    }
}

/// The parameter of `x` on the segment from `p` along `d`, if it lies on it.
fn on_segment(p: [f64; 2], d: [f64; 2], x: [f64; 2]) -> Option<f64> {
    let len2 = d[0] * d[0] + d[1] * d[1];
    if len2 == 0.0 {
        return None;
    }
    let r = sub(x, p);
    let t = (r[0] * d[0] + r[1] * d[1]) / len2;
    let off = cross(d, r).abs() / len2.sqrt();
    ((0.0..=1.0).contains(&t) && off < 1e-9).then_some(t)
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}
fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}
fn norm(a: [f64; 2]) -> f64 {
    a[0].hypot(a[1])
}
fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    norm(sub(a, b))
}

#[cfg(test)]
mod tests {
    use super::*;

    fn square_scene() -> Scene {
        let text = r#"
            name = "square"
            [space]
            kind = "plane"
            bounds = [[0.0, 10.0], [0.0, 10.0]]
            [[obstacles]]
            polygon = [[4.0, 4.0], [6.0, 4.0], [6.0, 6.0], [4.0, 6.0]]
            [query]
            start = [1.0, 5.0]
            goal = [9.0, 5.0]
        "#;
        crate::io::parse_problem(text, "square.toml".as_ref())
            .unwrap()
            .scene
    }

    #[test]
    fn square_has_two_short_classes_and_winding_ones_beyond() {
        let scene = square_scene();
        let paths = taut_paths(&scene, 12.0).unwrap();
        assert_eq!(paths.len(), 2);
        let expected = 2.0 * (9.0f64 + 1.0).sqrt() + 2.0;
        for p in &paths {
            assert!((p.length - expected).abs() < 1e-9, "{p:?}");
            assert_eq!(p.points.len(), 4);
        }
        // Winding once round the square costs at least its perimeter more.
        let long = taut_paths(&scene, 30.0).unwrap();
        assert!(long.len() > 2 && long[2].length > expected + 8.0 - 1e-9);
    }

    #[test]
    fn the_near_search_finds_a_loops_sibling_beyond_the_full_ones_reach() {
        let scene = square_scene();
        // The once-wound loop: the shortest path longer than the two direct ones.
        let all = taut_paths(&scene, 30.0).unwrap();
        let looped = &all[2];
        // The path winding once more lies within ε of it (it retraces the square's
        // corners), and it is found among the loop's own corners alone.
        let near = taut_paths_near(&scene, 2.0 * looped.length + 1.0, &looped.points, 0.3).unwrap();
        let twice = near
            .iter()
            .find(|p| p.class != looped.class && p.length > looped.length + 8.0 - 1e-9);
        assert!(twice.is_some(), "{near:?}");
        // Far from the square no corner is kept: only a straight path could be found,
        // and it is blocked.
        assert!(
            taut_paths_near(&scene, 30.0, &[[1.0, 9.0], [9.0, 9.0]], 0.3)
                .unwrap()
                .is_empty()
        );
    }

    #[test]
    fn refuses_discs_and_radius() {
        let mut scene = square_scene();
        scene.robot.radius = 0.1;
        assert!(taut_paths(&scene, 12.0).is_err());
    }
}
