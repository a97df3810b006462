//! Classes of paths in the plane minus obstacles: the H-signature (Bhattacharya et al.)
//! and, for exact comparisons, the reduced word of ray crossings.
//!
//! Each obstacle gets one *representative point* inside it. A path that avoids the
//! obstacles avoids these points, so anything that depends only on the path's class in
//! the plane minus the points is a homotopy invariant of the path among the obstacles.
//!
//! - **H-signature**: `h_i` is the signed number of times the path passes over point `i`
//!   (crossing the vertical ray upward from it, left to right +1, right to left -1): the
//!   winding number around point `i` of the loop made of a reference path that passes
//!   below every obstacle followed by the path backwards. It is the path's homology
//!   class; two paths with different H-signatures are never homotopic.
//! - **Word**: the crossings of rays from every point (all in one generic direction, so
//!   that they are disjoint), in order along the path, freely reduced. The plane cut
//!   along the rays is simply connected, so equal words means homotopic: this is the
//!   complete invariant, used where classes must be compared exactly (`verify`).

use super::Word;

/// A representative point strictly inside the polygon `vertices` (either orientation):
/// on a horizontal line between two vertex heights, the middle of the widest interval
/// of the line inside the polygon.
///
/// ```
/// use pathmodes::homotopy::polygon_interior_point;
/// // A U-shaped cup: its bounding box centre (5, 5) is outside it.
/// let cup = [[3.0, 2.0], [7.0, 2.0], [7.0, 8.0], [3.0, 8.0], [3.0, 7.0], [6.0, 7.0], [6.0, 3.0], [3.0, 3.0]];
/// let p = polygon_interior_point(&cup).unwrap();
/// assert!(pathmodes::validity::Polygon::new(cup.to_vec()).unwrap().contains(p));
/// ```
pub fn polygon_interior_point(vertices: &[[f64; 2]]) -> Option<[f64; 2]> {
    let n = vertices.len();
    if n < 3 {
        return None;
    }
    let mut ys: Vec<f64> = vertices.iter().map(|v| v[1]).collect();
    ys.sort_by(f64::total_cmp);
    ys.dedup();
    let mut best: Option<([f64; 2], f64)> = None;
    for pair in ys.windows(2) {
        let y = 0.5 * (pair[0] + pair[1]);
        let mut xs: Vec<f64> = (0..n)
            .filter_map(|i| {
                let (a, b) = (vertices[i], vertices[(i + 1) % n]);
                ((a[1] > y) != (b[1] > y))
                    .then(|| a[0] + (y - a[1]) * (b[0] - a[0]) / (b[1] - a[1]))
            })
            .collect();
        xs.sort_by(f64::total_cmp);
        for inside in xs.chunks_exact(2) {
            // Depth: half the interval's width, limited by the distance to the nearer
            // vertex height (the interval may narrow quickly above or below).
            let width = inside[1] - inside[0];
            let depth = (0.5 * width).min(0.5 * (pair[1] - pair[0]));
            if best.is_none_or(|(_, d)| depth > d) {
                best = Some(([0.5 * (inside[0] + inside[1]), y], depth));
            }
        }
    }
    best.map(|(p, _)| p)
}

/// The H-signature of `path` (a polyline) relative to the representative `points`: one
/// integer per point, the signed number of times the path crosses the upward vertical
/// ray from it (left to right +1).
///
/// ```
/// use pathmodes::homotopy::h_signature;
/// let disc = [[5.0, 5.0]];
/// assert_eq!(h_signature(&disc, &[[0.0, 5.0], [5.0, 7.0], [10.0, 5.0]]), vec![1]);
/// assert_eq!(h_signature(&disc, &[[0.0, 5.0], [5.0, 3.0], [10.0, 5.0]]), vec![0]);
/// ```
pub fn h_signature(points: &[[f64; 2]], path: &[[f64; 2]]) -> Vec<i64> {
    points
        .iter()
        .map(|&p| {
            path.windows(2)
                .filter_map(|s| upward_crossing(p, s[0], s[1]).map(|(_, sign)| i64::from(sign)))
                .sum()
        })
        .collect()
}

/// The reduced word of `path`'s crossings of the rays from `points` in direction
/// `ray_direction(points)`; generator `i` is point `i`.
pub fn plane_word(points: &[[f64; 2]], path: &[[f64; 2]]) -> Word {
    let (c, s) = ray_direction(points);
    // Rotate so that the rays point up: x' = c·x + s·y... chosen so (cos α, sin α) ↦ (0, 1).
    let rotate = |p: [f64; 2]| [s * p[0] - c * p[1], c * p[0] + s * p[1]];
    let rotated: Vec<[f64; 2]> = points.iter().map(|&p| rotate(p)).collect();
    let mut word = Word::default();
    let mut hits: Vec<(f64, usize, i32)> = Vec::new();
    for seg in path.windows(2) {
        let (a, b) = (rotate(seg[0]), rotate(seg[1]));
        hits.clear();
        for (i, &p) in rotated.iter().enumerate() {
            if let Some((t, sign)) = upward_crossing(p, a, b) {
                hits.push((t, i, sign));
            }
        }
        hits.sort_by(|x, y| x.0.total_cmp(&y.0));
        for &(_, i, sign) in &hits {
            word.push(i, sign);
        }
    }
    word
}

/// Where the segment `a → b` crosses the upward vertical ray from `p`, as (parameter
/// along the segment, +1 left to right / -1 right to left). Half-open sides (`x ≥ p.x`
/// is right), so a vertex exactly on the ray is counted once.
fn upward_crossing(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> Option<(f64, i32)> {
    let (ra, rb) = (a[0] >= p[0], b[0] >= p[0]);
    if ra == rb {
        return None;
    }
    let t = (p[0] - a[0]) / (b[0] - a[0]);
    let y = a[1] + t * (b[1] - a[1]);
    (y > p[1]).then_some((t, if rb { 1 } else { -1 }))
}

/// A ray direction `(cos α, sin α)` for [`plane_word`]: of a fixed list of irrational-
/// looking angles, the one whose rays pass farthest from the other points (rays from
/// two points must not overlap).
fn ray_direction(points: &[[f64; 2]]) -> (f64, f64) {
    let mut best = (f64::NEG_INFINITY, (0.0, 1.0));
    for k in 0..16 {
        let alpha = 1.1 + 0.3771 * k as f64;
        let (s, c) = alpha.sin_cos();
        let mut clearance = f64::INFINITY;
        for (i, p) in points.iter().enumerate() {
            for q in &points[i + 1..] {
                // Distance of q from the line through p in direction (c, s).
                let (dx, dy) = (q[0] - p[0], q[1] - p[1]);
                clearance = clearance.min((c * dy - s * dx).abs());
            }
        }
        if clearance > best.0 {
            best = (clearance, (c, s));
        }
    }
    best.1
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn two_discs_three_classes() {
        let points = [[5.0, 6.5], [5.0, 3.5]];
        let above = [[0.5, 5.0], [5.0, 8.0], [9.5, 5.0]];
        let gap = [[0.5, 5.0], [9.5, 5.0]];
        let below = [[0.5, 5.0], [5.0, 2.0], [9.5, 5.0]];
        assert_eq!(h_signature(&points, &above), vec![1, 1]);
        assert_eq!(h_signature(&points, &gap), vec![0, 1]);
        assert_eq!(h_signature(&points, &below), vec![0, 0]);
        let words: Vec<Word> = [&above[..], &gap, &below]
            .iter()
            .map(|p| plane_word(&points, p))
            .collect();
        assert!(words[0] != words[1] && words[1] != words[2] && words[0] != words[2]);
    }

    #[test]
    fn commutator_has_zero_h_signature_but_a_word() {
        // Around A, around B, around A backwards, around B backwards.
        let points = [[0.0, 0.0], [3.0, 0.0]];
        let loop_around = |c: [f64; 2], ccw: bool| -> Vec<[f64; 2]> {
            (0..=8)
                .map(|k| {
                    let a = -std::f64::consts::FRAC_PI_2
                        + if ccw { 1.0 } else { -1.0 } * k as f64 * std::f64::consts::FRAC_PI_4;
                    [c[0] + a.cos(), c[1] + a.sin()]
                })
                .collect()
        };
        let mut path = vec![[1.5, -3.0], [0.0, -1.0]];
        path.extend(loop_around([0.0, 0.0], true));
        path.push([3.0, -1.0]);
        path.extend(loop_around([3.0, 0.0], true));
        path.push([0.0, -1.0]);
        path.extend(loop_around([0.0, 0.0], false));
        path.push([3.0, -1.0]);
        path.extend(loop_around([3.0, 0.0], false));
        path.push([1.5, -3.0]);
        assert_eq!(h_signature(&points, &path), vec![0, 0]);
        assert_eq!(plane_word(&points, &path).letters().len(), 4);
    }

    #[test]
    fn interior_point_of_a_thin_wall() {
        let wall = [[0.0, 3.0], [7.0, 3.0], [7.0, 3.6], [0.0, 3.6]];
        let p = polygon_interior_point(&wall).unwrap();
        assert!((p[1] - 3.3).abs() < 1e-12 && (p[0] - 3.5).abs() < 1e-12);
    }
}
