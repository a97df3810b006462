//! Classes of paths on the punctured torus, Möbius strip and Klein bottle: the reduced
//! word of the ordered crossings of a fixed set of cut curves.
//!
//! The cuts run through the holes' representative points `p_1, …, p_k` (one inside each
//! hole), so that they meet only there, where no path goes:
//!
//! - `a`: the seam moved through `p_1`: the closed curve `u = u_1` (on the Möbius strip
//!   its two halves above and below `p_1`, `a` and `b`, each from `p_1` to the edge);
//! - `b` (torus, Klein bottle): the other seam moved through `p_1`: from `p_1` once round
//!   the `v`-direction... precisely, from `p_1` to the next image of `p_1` along `u` (the
//!   straight line `v = v_1` on the torus; on the Klein bottle, whose `u` seam flips
//!   `v`, the segment to `(u_1 + π, π - v_1)`);
//! - `c2, …, ck`: from `p_1` straight to each other hole's point, inside the domain the
//!   first cuts bound.
//!
//! Cut along them, the surface minus the points is one disc, so the fundamental group of
//! the surface minus the points is free on the cuts, and the crossing word, freely
//! reduced, is a complete invariant: two paths from start to goal are homotopic if and
//! only if their words are equal. Each hole is a disc containing exactly one point, so
//! this is the class among the holes as well. Crossings are found on the path lifted to
//! the universal cover, where the cuts are straight segments and the path is the polyline
//! the space interpolates.
//!
//! Without holes the class is the deck transformation taking the goal to the lifted
//! path's end, written `a^k b^m` (`k` crossings of the `u` seam, `m` of the `v` seam).

use super::Word;
use super::cover::{Cover, Deck};
use std::f64::consts::TAU;

/// One cut in the cover: a segment from `from` to `to`, generator `generator`.
#[derive(Clone, Copy, Debug)]
struct Cut {
    from: [f64; 2],
    to: [f64; 2],
    generator: usize,
}

/// The cut system of a surface with holes at `points` (`points[0]` is `p_1`).
pub struct CutSystem {
    cover: Cover,
    cuts: Vec<Cut>,
    names: Vec<String>,
    base: [f64; 2],
}

impl CutSystem {
    /// The cuts for holes at `points` (coordinates in the fundamental domain) on `cover`
    /// (`half_width` of the Möbius strip; ignored otherwise). `None` without points, or
    /// when a cut would pass within `1e-6` of another point (a degenerate layout).
    pub fn new(cover: Cover, points: &[[f64; 2]], half_width: f64) -> Option<Self> {
        let &p1 = points.first()?;
        let edge = half_width + 1.0;
        let mut cuts = Vec::new();
        let mut names: Vec<String> = Vec::new();
        let along_u = match cover {
            Cover::Torus => [p1[0] + TAU, p1[1]],
            Cover::Klein => {
                let q = cover.apply(Deck { k: 1, m: 0 }, p1);
                let m = ((p1[1] - q[1]) / TAU).round();
                [q[0], q[1] + m * TAU]
            }
            Cover::Mobius => [p1[0], p1[1]],
        };
        match cover {
            Cover::Mobius => {
                cuts.push(Cut {
                    from: p1,
                    to: [p1[0], edge],
                    generator: 0,
                });
                cuts.push(Cut {
                    from: [p1[0], -edge],
                    to: p1,
                    generator: 1,
                });
            }
            Cover::Torus | Cover::Klein => {
                cuts.push(Cut {
                    from: p1,
                    to: [p1[0], p1[1] + TAU],
                    generator: 0,
                });
                // Directed against u, so that moving +v across it counts +1 (at least
                // where it is not too steep).
                cuts.push(Cut {
                    from: along_u,
                    to: p1,
                    generator: 1,
                });
            }
        }
        names.push("a".into());
        names.push("b".into());
        for (i, &p) in points.iter().enumerate().skip(1) {
            let q = in_domain(cover, p1, along_u, p)?;
            cuts.push(Cut {
                from: p1,
                to: q,
                generator: names.len(),
            });
            names.push(format!("c{}", i + 1));
        }
        let system = CutSystem {
            cover,
            cuts,
            names,
            base: p1,
        };
        // Every cut's lifts must keep clear of every point's lifts but its own ends.
        for cut in &system.cuts {
            for &p in points {
                for g in system.window([p[0] - 7.0, p[0] + 7.0], [p[1] - 13.0, p[1] + 13.0]) {
                    let (a, b) = (cover.apply(g, cut.from), cover.apply(g, cut.to));
                    for h in system.window([p[0] - 1.0, p[0] + 1.0], [p[1] - 1.0, p[1] + 1.0]) {
                        let q = cover.apply(h, p);
                        let near_end = dist(q, a) < 1e-9 || dist(q, b) < 1e-9;
                        if !near_end && segment_distance(q, a, b) < 1e-6 {
                            return None;
                        }
                    }
                }
            }
        }
        Some(system)
    }

    /// The generators' names, in order.
    pub fn names(&self) -> Vec<&str> {
        self.names.iter().map(String::as_str).collect()
    }

    /// The reduced crossing word of `states` (coordinates in the fundamental domain).
    pub fn word(&self, states: &[[f64; 2]]) -> Word {
        let lifted = self.cover.lift(states);
        let mut word = Word::default();
        let mut hits: Vec<(f64, usize, i32)> = Vec::new();
        for seg in lifted.windows(2) {
            let (a, b) = (seg[0], seg[1]);
            hits.clear();
            let us = [a[0].min(b[0]), a[0].max(b[0])];
            let vs = [a[1].min(b[1]), a[1].max(b[1])];
            for g in self.window(us, vs) {
                let sign = if self.cover.flips(g) { -1 } else { 1 };
                for cut in &self.cuts {
                    let (c, d) = (self.cover.apply(g, cut.from), self.cover.apply(g, cut.to));
                    if let Some((t, s)) = crossing(a, b, c, d) {
                        hits.push((t, cut.generator, s * sign));
                    }
                }
            }
            hits.sort_by(|x, y| x.0.total_cmp(&y.0));
            for &(_, g, s) in &hits {
                word.push(g, s);
            }
        }
        word
    }

    /// Deck transformations whose images of the cuts may meet the box `us × vs`.
    fn window(&self, us: [f64; 2], vs: [f64; 2]) -> Vec<Deck> {
        let period = self.cover.period_u();
        let k0 = ((us[0] - self.base[0]) / period).floor() as i64 - 1;
        let k1 = ((us[1] - self.base[0]) / period).floor() as i64 + 1;
        let (m0, m1) = if self.cover == Cover::Mobius {
            (0, 0)
        } else {
            (
                ((vs[0] - self.base[1]) / TAU).floor() as i64 - 4,
                ((vs[1] - self.base[1]) / TAU).floor() as i64 + 4,
            )
        };
        let mut out = Vec::new();
        for k in k0..=k1 {
            for m in m0..=m1 {
                out.push(Deck { k, m });
            }
        }
        out
    }
}

/// The class of a path on a surface without holes: the deck transformation taking the
/// goal to the lifted path's end, as `a^k b^m`.
pub fn deck_label(cover: Cover, states: &[[f64; 2]]) -> Option<String> {
    let lifted = cover.lift(states);
    let (&end, &goal) = (lifted.last()?, states.last()?);
    let (g, _) = cover.nearest_image(goal, end);
    let mut w = Word::default();
    for _ in 0..g.k.abs() {
        w.push(0, g.k.signum() as i32);
    }
    for _ in 0..g.m.abs() {
        w.push(1, g.m.signum() as i32);
    }
    Some(w.format(&["a", "b"]))
}

/// The image of `p` inside the domain bounded by the `a` cut at `p1` (and its next image
/// along `u`) and the `b` cut from `p1` to `along_u` (and its translate by 2π in `v`).
fn in_domain(cover: Cover, p1: [f64; 2], along_u: [f64; 2], p: [f64; 2]) -> Option<[f64; 2]> {
    let period = cover.period_u();
    let k = ((p[0] - p1[0]) / period).floor() as i64;
    let q = cover.apply(Deck { k: -k, m: 0 }, p);
    if cover == Cover::Mobius {
        return Some(q);
    }
    let slope = (along_u[1] - p1[1]) / (along_u[0] - p1[0]);
    let floor_v = p1[1] + (q[0] - p1[0]) * slope;
    let m = ((q[1] - floor_v) / TAU).floor();
    Some([q[0], q[1] - m * TAU])
}

/// Where segment `a → b` crosses cut `c → d`: (parameter along `a → b`, +1 when it
/// crosses from the cut's left to its right). Half-open sides (on the line is left).
fn crossing(a: [f64; 2], b: [f64; 2], c: [f64; 2], d: [f64; 2]) -> Option<(f64, i32)> {
    let e = [d[0] - c[0], d[1] - c[1]];
    let side = |x: [f64; 2]| e[0] * (x[1] - c[1]) - e[1] * (x[0] - c[0]);
    let (sa, sb) = (side(a), side(b));
    let (la, lb) = (sa >= 0.0, sb >= 0.0);
    if la == lb {
        return None;
    }
    let t = sa / (sa - sb);
    let x = [a[0] + t * (b[0] - a[0]), a[1] + t * (b[1] - a[1])];
    let len2 = e[0] * e[0] + e[1] * e[1];
    let s = ((x[0] - c[0]) * e[0] + (x[1] - c[1]) * e[1]) / len2;
    (0.0..=1.0)
        .contains(&s)
        .then_some((t, if la { 1 } else { -1 }))
}

fn dist(a: [f64; 2], b: [f64; 2]) -> f64 {
    (a[0] - b[0]).hypot(a[1] - b[1])
}

fn segment_distance(p: [f64; 2], a: [f64; 2], b: [f64; 2]) -> f64 {
    let e = [b[0] - a[0], b[1] - a[1]];
    let len2 = e[0] * e[0] + e[1] * e[1];
    let t = if len2 > 0.0 {
        (((p[0] - a[0]) * e[0] + (p[1] - a[1]) * e[1]) / len2).clamp(0.0, 1.0)
    } else {
        0.0
    };
    dist(p, [a[0] + t * e[0], a[1] + t * e[1]])
}

#[cfg(test)]
mod tests {
    use super::*;
    use std::f64::consts::PI;

    /// A small loop around a point, as a closed polyline.
    fn circle(c: [f64; 2], r: f64) -> Vec<[f64; 2]> {
        (0..=64)
            .map(|i| {
                let a = i as f64 * TAU / 64.0;
                [c[0] + r * a.cos(), c[1] + r * a.sin()]
            })
            .collect()
    }

    #[test]
    fn loops_round_a_point_are_nontrivial_and_small_loops_elsewhere_trivial() {
        for cover in [Cover::Torus, Cover::Mobius, Cover::Klein] {
            let points = [[1.0, 0.2], [2.0, -0.1]];
            let cuts = CutSystem::new(cover, &points, 0.5).unwrap();
            for &p in &points {
                assert!(!cuts.word(&circle(p, 0.05)).is_empty(), "{cover:?} {p:?}");
            }
            assert!(cuts.word(&circle([1.5, 0.3], 0.05)).is_empty(), "{cover:?}");
        }
    }

    #[test]
    fn going_round_the_torus_and_back() {
        let cuts = CutSystem::new(Cover::Torus, &[[3.0, 3.0]], 0.0).unwrap();
        let around: Vec<[f64; 2]> = (0..=40).map(|i| [(i as f64 * 0.2) % TAU, 1.0]).collect();
        assert_eq!(cuts.word(&around).format(&cuts.names()), "a");
        let mut back = around.clone();
        back.extend(around.iter().rev());
        assert!(cuts.word(&back).is_empty());
        let klein = CutSystem::new(Cover::Klein, &[[1.0, 3.0]], 0.0).unwrap();
        let across: Vec<[f64; 2]> = (0..=20)
            .map(|i| [(0.5 + i as f64 * 0.2) % PI, 1.0])
            .collect();
        assert!(!klein.word(&across).is_empty());
    }
}
