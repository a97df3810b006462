//! Classes of paths on the sphere with holes: winding numbers around the holes, read as
//! the reduced word of crossings of great-circle cuts from the first hole to each other.
//!
//! Each hole gets a representative point (the direction of its ball's centre). The cuts
//! `c2, …, ck` run from `p_1` along great circles to `p_2, …, p_k` (via their midpoint,
//! so that every piece is a minor arc; antipodal points take a fixed great circle).
//! They meet only at `p_1`, and the sphere cut along them is a disc, so the fundamental
//! group of the sphere minus the points is free on `c2, …, ck` and the reduced crossing
//! word is a complete invariant of a path's class. The exponent sum of `ci` is the
//! winding number around hole `i` (with hole 1 sent to infinity by a stereographic
//! projection) of the loop made by the path and a reference path that crosses no cut;
//! with two holes, the word is `c2^n` and `n` is that winding number.

use super::Word;

type V3 = [f64; 3];

/// The cut system on the unit sphere for holes in the directions `points`.
pub struct SphereCuts {
    /// Minor great-circle arcs `(from, to, generator)`.
    arcs: Vec<(V3, V3, usize)>,
    names: Vec<String>,
}

impl SphereCuts {
    /// Cuts from `points[0]` to every other point (unit vectors). `None` when two points
    /// are (nearly) the same or a cut passes within `1e-6` of another point.
    pub fn new(points: &[V3]) -> Option<Self> {
        let mut arcs = Vec::new();
        let mut names = Vec::new();
        let Some(&p1) = points.first() else {
            return Some(SphereCuts { arcs, names });
        };
        for (i, &p) in points.iter().enumerate().skip(1) {
            let n = cross(p1, p);
            let normal = if norm(n) > 1e-3 {
                scale(n, 1.0 / norm(n))
            } else if dot(p1, p) < 0.0 {
                // Antipodal: any great circle; a fixed one.
                let helper = if p1[2].abs() < 0.9 {
                    [0.0, 0.0, 1.0]
                } else {
                    [1.0, 0.0, 0.0]
                };
                let c = cross(p1, helper);
                scale(c, 1.0 / norm(c))
            } else {
                return None;
            };
            let toward = cross(normal, p1);
            let angle = norm(cross(p1, p)).atan2(dot(p1, p));
            let angle = if norm(n) > 1e-3 {
                angle
            } else {
                std::f64::consts::PI
            };
            let (s, c) = (0.5 * angle).sin_cos();
            let mid = add(scale(p1, c), scale(toward, s));
            let g = names.len();
            arcs.push((p1, mid, g));
            arcs.push((mid, p, g));
            names.push(format!("c{}", i + 1));
        }
        for &(a, b, g) in &arcs {
            for (j, &q) in points.iter().enumerate() {
                if j == 0 || j == g + 1 {
                    continue;
                }
                if arc_distance(q, a, b) < 1e-6 {
                    return None;
                }
            }
        }
        Some(SphereCuts { arcs, names })
    }

    /// The generators' names.
    pub fn names(&self) -> Vec<&str> {
        self.names.iter().map(String::as_str).collect()
    }

    /// The reduced crossing word of a path of unit vectors (consecutive ones joined by
    /// minor great-circle arcs).
    pub fn word(&self, path: &[V3]) -> Word {
        let mut word = Word::default();
        let mut hits: Vec<(f64, usize, i32)> = Vec::new();
        for seg in path.windows(2) {
            let (a, b) = (seg[0], seg[1]);
            hits.clear();
            for &(c, d, g) in &self.arcs {
                if let Some((t, s)) = crossing(a, b, c, d) {
                    hits.push((t, g, s));
                }
            }
            hits.sort_by(|x, y| x.0.total_cmp(&y.0));
            for &(_, g, s) in &hits {
                word.push(g, s);
            }
        }
        word
    }
}

/// Where the minor arc `a → b` crosses the minor arc `c → d`: (closeness to `a`, sign).
fn crossing(a: V3, b: V3, c: V3, d: V3) -> Option<(f64, i32)> {
    let n = cross(c, d);
    let (sa, sb) = (dot(n, a), dot(n, b));
    let (la, lb) = (sa >= 0.0, sb >= 0.0);
    if la == lb {
        return None;
    }
    let m = cross(a, b);
    let mut x = cross(n, m);
    let len = norm(x);
    if len == 0.0 {
        return None;
    }
    x = scale(x, 1.0 / len);
    if dot(x, add(a, b)) < 0.0 {
        x = scale(x, -1.0);
    }
    let within = dot(cross(c, x), n) >= 0.0 && dot(cross(x, d), n) >= 0.0;
    within.then_some((-dot(a, x), if la { 1 } else { -1 }))
}

/// Angle from `q` to the minor arc `a → b`, roughly (enough to detect near-hits).
fn arc_distance(q: V3, a: V3, b: V3) -> f64 {
    let n = cross(a, b);
    let len = norm(n);
    let ends = |p: V3| norm(cross(p, q)).atan2(dot(p, q));
    let end = ends(a).min(ends(b));
    if len == 0.0 {
        return end;
    }
    let n = scale(n, 1.0 / len);
    let off = dot(n, q).asin().abs();
    let foot = add(q, scale(n, -dot(n, q)));
    let inside = dot(cross(a, foot), n) >= 0.0 && dot(cross(foot, b), n) >= 0.0;
    if inside { off } else { end }
}

fn dot(a: V3, b: V3) -> f64 {
    a[0] * b[0] + a[1] * b[1] + a[2] * b[2]
}
fn cross(a: V3, b: V3) -> V3 {
    [
        a[1] * b[2] - a[2] * b[1],
        a[2] * b[0] - a[0] * b[2],
        a[0] * b[1] - a[1] * b[0],
    ]
}
fn norm(a: V3) -> f64 {
    dot(a, a).sqrt()
}
fn scale(a: V3, s: f64) -> V3 {
    [a[0] * s, a[1] * s, a[2] * s]
}
fn add(a: V3, b: V3) -> V3 {
    [a[0] + b[0], a[1] + b[1], a[2] + b[2]]
}

#[cfg(test)]
mod tests {
    use super::*;

    fn ring(axis_angle: f64) -> Vec<V3> {
        // A circle of latitude around the x-axis at "longitude" offset, closed.
        (0..=72)
            .map(|i| {
                let t = i as f64 * std::f64::consts::TAU / 72.0;
                let (s, c) = t.sin_cos();
                let r = axis_angle.sin();
                [axis_angle.cos(), r * c, r * s]
            })
            .collect()
    }

    #[test]
    fn antipodal_holes_one_winding_number() {
        let cuts = SphereCuts::new(&[[1.0, 0.0, 0.0], [-1.0, 0.0, 0.0]]).unwrap();
        // A loop round the x-axis separates the holes: winds once.
        let once = cuts.word(&ring(1.2)).format(&cuts.names());
        assert!(once == "c2" || once == "c2^-1", "{once}");
        let mut twice = ring(1.2);
        twice.extend(ring(1.2));
        assert_eq!(cuts.word(&twice).exponent_sums(1)[0].abs(), 2);
        // Its reverse winds the other way; a loop near one pole around nothing... both
        // holes on one side: a loop round the z-axis near the north pole.
        let small: Vec<V3> = (0..=72)
            .map(|i| {
                let t = i as f64 * std::f64::consts::TAU / 72.0;
                [0.2 * t.cos(), 0.2 * t.sin(), (1.0f64 - 0.04).sqrt()]
            })
            .collect();
        assert!(cuts.word(&small).is_empty());
    }
}
