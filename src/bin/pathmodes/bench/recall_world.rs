//! Seeded random plane worlds for `pathmodes bench recall`: convex polygons, some
//! touching, every other gap at least a given width; a point robot; start and goal in
//! free space.

use pathmodes::space::PlannerRng;
use rand::{RngExt, SeedableRng};

/// The side of the square world.
pub const EXTENT: f64 = 10.0;

/// A generated world.
pub struct RecallWorld {
    /// Its name (`recall-<world seed>-<index>`).
    pub name: String,
    /// The polygons (counter-clockwise vertices).
    pub polygons: Vec<Vec<[f64; 2]>>,
    /// Start and goal.
    pub start: [f64; 2],
    /// Goal.
    pub goal: [f64; 2],
    /// The narrowest gap between two obstacles that do not touch, or between an obstacle
    /// and the boundary.
    pub narrowest_gap: f64,
}

impl RecallWorld {
    /// World number `index` of the family `world_seed`: 3–8 convex polygons in a
    /// 10 × 10 square, about a third of them touching another; the gaps between the
    /// others, and between every polygon and the boundary, at least `min_gap`.
    pub fn generate(world_seed: u64, index: usize, min_gap: f64) -> Self {
        let mut rng = PlannerRng::seed_from_u64(
            world_seed
                .wrapping_mul(0x9E37_79B9_7F4A_7C15)
                .wrapping_add(index as u64),
        );
        let count = rng.random_range(3..=8usize);
        let mut polygons: Vec<Vec<[f64; 2]>> = Vec::new();
        let mut attempts = 0;
        while polygons.len() < count && attempts < 10_000 {
            attempts += 1;
            let touch = !polygons.is_empty() && rng.random_bool(0.35);
            let center = if touch {
                // Near a vertex of an existing polygon, so that the two overlap.
                let other = &polygons[rng.random_range(0..polygons.len())];
                let v = other[rng.random_range(0..other.len())];
                [
                    v[0] + rng.random_range(-0.6..0.6),
                    v[1] + rng.random_range(-0.6..0.6),
                ]
            } else {
                [rng.random_range(1.0..9.0), rng.random_range(1.0..9.0)]
            };
            let candidate = convex_polygon(&mut rng, center);
            if !inside(&candidate, min_gap) {
                continue;
            }
            let mut touches_any = false;
            let fits = polygons.iter().all(|p| {
                let d = polygon_distance(p, &candidate);
                if d == 0.0 {
                    touches_any = true;
                    true
                } else {
                    d >= min_gap
                }
            });
            if fits && (touch == touches_any || !touch) {
                polygons.push(candidate);
            }
        }
        let free = |q: [f64; 2], polygons: &[Vec<[f64; 2]>]| {
            polygons
                .iter()
                .all(|p| !contains(p, q) && boundary_distance(p, q) >= min_gap)
        };
        let point = |rng: &mut PlannerRng| loop {
            let q = [
                rng.random_range(min_gap..EXTENT - min_gap),
                rng.random_range(min_gap..EXTENT - min_gap),
            ];
            if free(q, &polygons) {
                return q;
            }
        };
        let (start, goal) = loop {
            let (s, g) = (point(&mut rng), point(&mut rng));
            if dist(s, g) >= 0.5 * EXTENT {
                break (s, g);
            }
        };
        let mut narrowest_gap = f64::INFINITY;
        for (i, p) in polygons.iter().enumerate() {
            narrowest_gap = narrowest_gap.min(wall_distance(p));
            for q in &polygons[i + 1..] {
                let d = polygon_distance(p, q);
                if d > 0.0 {
                    narrowest_gap = narrowest_gap.min(d);
                }
            }
        }
        RecallWorld {
            name: format!("recall-{world_seed}-{index}"),
            polygons,
            start,
            goal,
            narrowest_gap,
        }
    }

    /// The world as a problem file.
    pub fn to_toml(&self) -> String {
        let mut out = format!(
            "# A random plane world of `pathmodes bench recall`: {} convex polygons, point robot.\n\
             # Narrowest gap between obstacles that do not touch: {:.4}.\n\
             name = \"{}\"\n\n[space]\nkind = \"plane\"\nbounds = [[0.0, {EXTENT:.1}], [0.0, {EXTENT:.1}]]\n",
            self.polygons.len(),
            self.narrowest_gap,
            self.name
        );
        for p in &self.polygons {
            let vertices: Vec<String> = p.iter().map(|v| format!("[{}, {}]", v[0], v[1])).collect();
            out.push_str(&format!(
                "\n[[obstacles]]\npolygon = [{}]\n",
                vertices.join(", ")
            ));
        }
        out.push_str(&format!(
            "\n[query]\nstart = [{}, {}]\ngoal = [{}, {}]\n",
            self.start[0], self.start[1], self.goal[0], self.goal[1]
        ));
        out
    }
}

/// A convex polygon round `center`: 3–7 points on an ellipse at random angles, stretched
/// and turned (an affine map keeps it convex), rounded to 1e-4 so that the file is exact.
fn convex_polygon(rng: &mut PlannerRng, center: [f64; 2]) -> Vec<[f64; 2]> {
    let n = rng.random_range(3..=7usize);
    let radius = rng.random_range(0.5..1.6);
    let stretch = rng.random_range(0.6..1.0);
    let turn: f64 = rng.random_range(0.0..std::f64::consts::TAU);
    let mut angles: Vec<f64> = loop {
        let mut a: Vec<f64> = (0..n)
            .map(|_| rng.random_range(0.0..std::f64::consts::TAU))
            .collect();
        a.sort_by(f64::total_cmp);
        // No slivers: consecutive points 0.35–2.2 rad apart, so that the centre is well
        // inside and no corner is thinner than the motion checks' resolution.
        let gaps = a
            .windows(2)
            .map(|w| w[1] - w[0])
            .chain([a[0] + std::f64::consts::TAU - a[n - 1]]);
        let ok = gaps.clone().all(|g| g > 0.35) && gaps.clone().all(|g| g < 2.2);
        if ok {
            break a;
        }
    };
    angles.dedup();
    let (c, s) = (turn.cos(), turn.sin());
    angles
        .iter()
        .map(|t| {
            let (x, y) = (radius * t.cos(), radius * stretch * t.sin());
            let p = [center[0] + c * x - s * y, center[1] + s * x + c * y];
            [round4(p[0]), round4(p[1])]
        })
        .collect()
}

fn round4(x: f64) -> f64 {
    (x * 1e4).round() / 1e4
}

fn inside(p: &[[f64; 2]], margin: f64) -> bool {
    wall_distance(p) >= margin
}

fn wall_distance(p: &[[f64; 2]]) -> f64 {
    p.iter()
        .map(|v| v[0].min(v[1]).min(EXTENT - v[0]).min(EXTENT - v[1]))
        .fold(f64::INFINITY, f64::min)
}

fn sub(a: [f64; 2], b: [f64; 2]) -> [f64; 2] {
    [a[0] - b[0], a[1] - b[1]]
}

fn cross(a: [f64; 2], b: [f64; 2]) -> f64 {
    a[0] * b[1] - a[1] * b[0]
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

/// Whether `q` is inside the convex polygon `p` (counter-clockwise), boundary included.
fn contains(p: &[[f64; 2]], q: [f64; 2]) -> bool {
    (0..p.len()).all(|i| cross(sub(p[(i + 1) % p.len()], p[i]), sub(q, p[i])) >= 0.0)
}

fn segment_distance(q: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let ab = sub(b, a);
    let len2 = ab[0] * ab[0] + ab[1] * ab[1];
    let t = if len2 == 0.0 {
        0.0
    } else {
        (((q[0] - a[0]) * ab[0] + (q[1] - a[1]) * ab[1]) / len2).clamp(0.0, 1.0)
    };
    dist(q, [a[0] + t * ab[0], a[1] + t * ab[1]])
}

fn boundary_distance(p: &[[f64; 2]], q: [f64; 2]) -> f64 {
    (0..p.len())
        .map(|i| segment_distance(q, p[i], p[(i + 1) % p.len()]))
        .fold(f64::INFINITY, f64::min)
}

fn segments_cross(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> bool {
    let (d1, d2) = (cross(sub(b, a), sub(c, a)), cross(sub(b, a), sub(d, a)));
    let (d3, d4) = (cross(sub(d, c), sub(a, c)), cross(sub(d, c), sub(b, c)));
    if d1 == 0.0 && d2 == 0.0 {
        // Collinear: they meet only if their extents along the line overlap.
        let axis = sub(b, a);
        let at = |p: [f64; 2]| (p[0] - a[0]) * axis[0] + (p[1] - a[1]) * axis[1];
        let (lo, hi) = (at(c).min(at(d)), at(c).max(at(d)));
        return hi >= 0.0 && lo <= at(b);
    }
    d1 * d2 <= 0.0 && d3 * d4 <= 0.0
}

/// Distance between two convex polygons: 0 when they overlap or touch.
fn polygon_distance(p: &[[f64; 2]], q: &[[f64; 2]]) -> f64 {
    if p.iter().any(|&v| contains(q, v)) || q.iter().any(|&v| contains(p, v)) {
        return 0.0;
    }
    let mut best = f64::INFINITY;
    for i in 0..p.len() {
        let (a, b) = (p[i], p[(i + 1) % p.len()]);
        for j in 0..q.len() {
            let (c, d) = (q[j], q[(j + 1) % q.len()]);
            if segments_cross(a, b, c, d) {
                return 0.0;
            }
            best = best
                .min(segment_distance(a, c, d))
                .min(segment_distance(b, c, d))
                .min(segment_distance(c, a, b))
                .min(segment_distance(d, a, b));
        }
    }
    best
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn worlds_keep_their_gaps_and_parse() {
        let mut touching = 0;
        for i in 0..40 {
            let w = RecallWorld::generate(1, i, 0.1);
            assert!((3..=8).contains(&w.polygons.len()), "{}", w.name);
            assert!(w.narrowest_gap >= 0.1, "{}: {}", w.name, w.narrowest_gap);
            for (a, p) in w.polygons.iter().enumerate() {
                assert!(!contains(p, w.start) && !contains(p, w.goal));
                touching += w.polygons[a + 1..]
                    .iter()
                    .filter(|q| polygon_distance(p, q) == 0.0)
                    .count();
            }
            let loaded = pathmodes::io::parse_problem(&w.to_toml(), "w.toml".as_ref())
                .unwrap_or_else(|e| panic!("{}: {e}", w.name));
            assert_eq!(loaded.scene.polygons.len(), w.polygons.len());
        }
        assert!(touching > 5, "some polygons touch: {touching}");
        // The same seed, the same world.
        assert_eq!(
            RecallWorld::generate(3, 7, 0.1).to_toml(),
            RecallWorld::generate(3, 7, 0.1).to_toml()
        );
    }

    #[test]
    fn polygon_distance_is_zero_for_overlap_and_exact_apart() {
        let a = vec![[0.0, 0.0], [1.0, 0.0], [1.0, 1.0], [0.0, 1.0]];
        let b = vec![[1.5, 0.0], [2.5, 0.0], [2.5, 1.0], [1.5, 1.0]];
        let c = vec![[0.5, 0.5], [2.0, 0.5], [2.0, 2.0]];
        assert!((polygon_distance(&a, &b) - 0.5).abs() < 1e-12);
        assert_eq!(polygon_distance(&a, &c), 0.0);
    }
}
