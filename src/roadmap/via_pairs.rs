//! Proposals through *pairs* of via vertices: `start → a → b → goal`, each leg a
//! shortest roadmap path, for the classes no single via vertex reaches.
//!
//! A path through one vertex `a` is the concatenation of two shortest paths, so it bends
//! round each obstacle the way the straight line to `a` (or from it) does. A slalom —
//! above the first obstacle, below the next — is never that: for `a` between the two
//! obstacles above the line, `a → goal` goes above the second too. Through a pair it is:
//! `a` above the first obstacle, `b` below the second.
//!
//! The candidates are pruned before any path is built, from all-pairs distances on the
//! sparse graph (a few hundred to a few thousand vertices):
//! - cost: `d(s, a) + d(a, b) + d(b, g)` within the bound;
//! - no redundancy: `a` must not lie on a shortest `s → b` path, nor `b` on a shortest
//!   `a → g` path (else the pair is the single-via path through `b`, or through `a`);
//! - the concatenation is a simple path (an out-and-back leg is a detour of a class that
//!   a shorter proposal already has);
//! - it is farther than the separation from every pair path decided before it
//!   (cheapest first, accepted or refused), measured on the vertices, and the caller's
//!   `keep` accepts it (the estimator leaves out paths that deform into a mode it has),
//!   so that one class is neither proposed nor examined through every pair of vertices
//!   along it. The estimator separates by the roadmap's visibility radius Δ: on a sparse
//!   roadmap, vertex sequences whose every vertex lies within Δ of the other's run down
//!   one corridor of guards, and a refused candidate's neighbours are refused too; with
//!   the separation at ε (finer than the guards' spacing) the refusals of the cheap classes
//!   used the whole examination budget before the costly ones were reached (see
//!   `docs/recall.md`).

use petgraph::graph::{NodeIndex, UnGraph};
use rayon::prelude::*;
use std::cmp::Reverse;
use std::collections::BinaryHeap;

/// Shortest-path distances and predecessors from one source.
struct Tree {
    dist: Vec<f64>,
    pred: Vec<u32>,
}

const NONE: u32 = u32::MAX;

/// A `f64` ordered for the heap (distances are finite and non-negative).
#[derive(PartialEq)]
struct Key(f64);
impl Eq for Key {}
impl PartialOrd for Key {
    fn partial_cmp(&self, other: &Self) -> Option<std::cmp::Ordering> {
        Some(self.cmp(other))
    }
}
impl Ord for Key {
    fn cmp(&self, other: &Self) -> std::cmp::Ordering {
        self.0.total_cmp(&other.0)
    }
}

fn dijkstra<N>(graph: &UnGraph<N, f64>, source: usize) -> Tree {
    let n = graph.node_count();
    let mut dist = vec![f64::INFINITY; n];
    let mut pred = vec![NONE; n];
    let mut heap = BinaryHeap::new();
    dist[source] = 0.0;
    heap.push(Reverse((Key(0.0), source)));
    while let Some(Reverse((Key(d), v))) = heap.pop() {
        if d > dist[v] {
            continue;
        }
        for e in graph.edges(NodeIndex::new(v)) {
            let w = if e.source().index() == v {
                e.target().index()
            } else {
                e.source().index()
            };
            let nd = d + *e.weight();
            // Ties to the lower predecessor index, so that paths do not depend on the
            // order edges were stored in beyond the graph itself.
            if nd < dist[w] || (nd == dist[w] && (v as u32) < pred[w]) {
                if nd < dist[w] {
                    heap.push(Reverse((Key(nd), w)));
                }
                dist[w] = nd;
                pred[w] = v as u32;
            }
        }
    }
    Tree { dist, pred }
}

use petgraph::visit::EdgeRef;

/// The vertices from `tree`'s source to `to`, source first.
fn walk(tree: &Tree, to: usize) -> Vec<usize> {
    let mut out = vec![to];
    let mut v = to;
    while tree.pred[v] != NONE {
        v = tree.pred[v] as usize;
        out.push(v);
    }
    out.reverse();
    out
}

/// Limits of a pair search.
#[derive(Clone, Copy, Debug)]
pub struct PairLimits {
    /// Candidates cost at most this many times the shortest roadmap path.
    pub cost_ratio: f64,
    /// A candidate whose vertices are all within this distance of an earlier decided
    /// candidate's vertices (accepted or refused by `keep`), and the other way round, is
    /// left out.
    pub separation: f64,
    /// At most this many proposals.
    pub max_proposals: usize,
    /// At most this many candidates are put to the caller's `keep`.
    pub max_examined: usize,
    /// No pair search on roadmaps larger than this (all-pairs distances take
    /// `vertices²` memory).
    pub max_vertices: usize,
}

/// The vertex sequences of the pair proposals on `graph`, cheapest first. `distance` is
/// the space's metric between two vertices; `keep` is asked about each candidate that
/// passed the other tests (at most `limits.max_examined` of them), in order, and the
/// candidates it refuses are left out like those it accepts: a later candidate within
/// the separation of either is not asked about.
pub fn pair_sequences<N: Sync>(
    graph: &UnGraph<N, f64>,
    start: usize,
    goal: usize,
    limits: PairLimits,
    distance: impl Fn(usize, usize) -> f64 + Sync,
    mut keep: impl FnMut(&[usize]) -> bool,
) -> Vec<Vec<usize>> {
    let n = graph.node_count();
    if n > limits.max_vertices || n < 4 {
        return Vec::new();
    }
    let trees: Vec<Tree> = (0..n).into_par_iter().map(|s| dijkstra(graph, s)).collect();
    let (ds, dg) = (&trees[start].dist, &trees[goal].dist);
    let best = ds[goal];
    if !best.is_finite() {
        return Vec::new();
    }
    let bound = limits.cost_ratio * best;
    // Ties and rounding: a detour shorter than this is no detour.
    let tol = 1e-9 * best.max(1.0);
    let trees = &trees;
    let mut candidates: Vec<(f64, u32, u32)> = (0..n)
        .into_par_iter()
        .flat_map_iter(|a| {
            let da = &trees[a].dist;
            (0..n).filter_map(move |b| {
                if a == b || a == start || a == goal || b == start || b == goal {
                    return None;
                }
                let c = ds[a] + da[b] + dg[b];
                if c > bound {
                    return None;
                }
                let redundant = ds[a] + da[b] <= ds[b] + tol || da[b] + dg[b] <= dg[a] + tol;
                if redundant {
                    return None;
                }
                Some((c, a as u32, b as u32))
            })
        })
        .collect();
    candidates.par_sort_unstable_by(|x, y| x.0.total_cmp(&y.0).then((x.1, x.2).cmp(&(y.1, y.2))));
    // Indices into `decided` of the candidates `keep` accepted.
    let mut accepted: Vec<usize> = Vec::new();
    let mut decided: Vec<Vec<usize>> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    let mut on_path = vec![false; n];
    let mut examined = 0;
    for (_, a, b) in candidates {
        if accepted.len() >= limits.max_proposals {
            break;
        }
        let (a, b) = (a as usize, b as usize);
        let mut seq = walk(&trees[start], a);
        seq.extend(walk(&trees[a], b).into_iter().skip(1));
        let mut back = walk(&trees[goal], b);
        back.reverse();
        seq.extend(back.into_iter().skip(1));
        let simple = seq
            .iter()
            .all(|&v| !std::mem::replace(&mut on_path[v], true));
        for &v in &seq {
            on_path[v] = false;
        }
        if !simple || !seen.insert(seq.clone()) {
            continue;
        }
        // Accepted and refused candidates alike mark their corridor as decided: asking
        // `keep` about its neighbours again would spend the budget on one class.
        let separated = decided
            .iter()
            .all(|other| !within(&seq, other, limits.separation, &distance));
        if separated {
            if examined >= limits.max_examined {
                break;
            }
            examined += 1;
            if keep(&seq) {
                accepted.push(decided.len());
            }
            decided.push(seq);
        }
    }
    accepted
        .into_iter()
        .map(|i| std::mem::take(&mut decided[i]))
        .collect()
}

/// Whether every vertex of `a` is within `r` of a vertex of `b` and the other way round.
fn within(a: &[usize], b: &[usize], r: f64, distance: &impl Fn(usize, usize) -> f64) -> bool {
    let covered = |x: &[usize], y: &[usize]| {
        x.iter()
            .all(|&u| y.iter().any(|&v| u == v || distance(u, v) < r))
    };
    covered(a, b) && covered(b, a)
}

#[cfg(test)]
mod tests {
    use super::*;

    /// A slalom graph: a 5 × 3 grid with 8-neighbour edges (Euclidean lengths) and the
    /// nodes (1, 1) and (3, 1) removed (two obstacles on the line from start (0, 1) to goal
    /// (4, 1)). The zig-zag over the first and under the second is a pair path.
    #[test]
    fn pairs_are_simple_non_redundant_and_separated() {
        let mut g: UnGraph<[f64; 2], f64> = UnGraph::default();
        let mut id = vec![vec![None; 3]; 5];
        for (x, col) in id.iter_mut().enumerate() {
            for (y, slot) in col.iter_mut().enumerate() {
                if y != 1 || (x != 1 && x != 3) {
                    *slot = Some(g.add_node([x as f64, y as f64]));
                }
            }
        }
        for x in 0..5i32 {
            for y in 0..3i32 {
                for (dx, dy) in [(1, 0), (0, 1), (1, 1), (1, -1)] {
                    let (u, v) = (x + dx, y + dy);
                    if !(0..5).contains(&u) || !(0..3).contains(&v) {
                        continue;
                    }
                    if let (Some(a), Some(b)) =
                        (id[x as usize][y as usize], id[u as usize][v as usize])
                    {
                        g.add_edge(a, b, f64::from(dx * dx + dy * dy).sqrt());
                    }
                }
            }
        }
        let node = |x: usize, y: usize| id[x][y].expect("a grid node").index();
        let (s, t) = (node(0, 1), node(4, 1));
        let pos: Vec<[f64; 2]> = g.node_weights().copied().collect();
        let d = |u: usize, v: usize| (pos[u][0] - pos[v][0]).hypot(pos[u][1] - pos[v][1]);
        let limits = PairLimits {
            cost_ratio: 2.0,
            separation: 0.5,
            max_proposals: 100,
            max_examined: 1000,
            max_vertices: 1000,
        };
        let seqs = pair_sequences(&g, s, t, limits, d, |_| true);
        assert!(!seqs.is_empty());
        for seq in &seqs {
            assert_eq!(seq[0], s);
            assert_eq!(*seq.last().unwrap(), t);
            let mut sorted = seq.clone();
            sorted.sort();
            sorted.dedup();
            assert_eq!(sorted.len(), seq.len(), "simple: {seq:?}");
            let cost: f64 = seq.windows(2).map(|w| d(w[0], w[1])).sum();
            let shortest = 2.0 + 2.0 * 2f64.sqrt();
            assert!(
                cost <= 2.0 * shortest + 1e-9 && cost > shortest + 1e-9,
                "{seq:?}"
            );
        }
        let zigzag = |seq: &Vec<usize>| seq.contains(&node(1, 2)) && seq.contains(&node(3, 0));
        assert!(seqs.iter().any(zigzag), "{seqs:?}");
        // A separation as large as the graph leaves one proposal.
        let wide = PairLimits {
            separation: 10.0,
            ..limits
        };
        assert_eq!(pair_sequences(&g, s, t, wide, d, |_| true).len(), 1);
        // What the caller refuses is not proposed.
        assert!(pair_sequences(&g, s, t, limits, d, |_| false).is_empty());
        // A refusal decides its neighbourhood: with a separation as large as the graph,
        // the caller is asked once, however many candidates there are.
        let mut asked = 0;
        let refuse = |_: &[usize]| {
            asked += 1;
            false
        };
        assert!(pair_sequences(&g, s, t, wide, d, refuse).is_empty());
        assert_eq!(asked, 1);
        // With a fine separation it is asked about many.
        let mut asked = 0;
        let refuse = |_: &[usize]| {
            asked += 1;
            false
        };
        pair_sequences(&g, s, t, limits, d, refuse);
        assert!(asked > 1, "{asked}");
    }
}
