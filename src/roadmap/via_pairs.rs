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

/// Shortest roadmap paths from every vertex, and the bounds of a via search between
/// `start` and `goal`.
struct Roads {
    trees: Vec<Tree>,
    start: usize,
    goal: usize,
    /// Candidates' roadmap cost at most this.
    bound: f64,
    /// Ties and rounding: a detour shorter than this is no detour.
    tol: f64,
}

impl Roads {
    /// The search of `limits` on `graph`, or `None` when the graph is too large, has
    /// fewer than `least` vertices or does not join `start` to `goal`.
    fn new<N: Sync>(
        graph: &UnGraph<N, f64>,
        start: usize,
        goal: usize,
        limits: PairLimits,
        least: usize,
    ) -> Option<Self> {
        let n = graph.node_count();
        if n > limits.max_vertices || n < least {
            return None;
        }
        let trees: Vec<Tree> = (0..n).into_par_iter().map(|s| dijkstra(graph, s)).collect();
        let best = trees[start].dist[goal];
        best.is_finite().then(|| Self {
            trees,
            start,
            goal,
            bound: limits.cost_ratio * best,
            tol: 1e-9 * best.max(1.0),
        })
    }

    /// Whether `v` is neither the start nor the goal.
    fn inner(&self, v: usize) -> bool {
        v != self.start && v != self.goal
    }

    /// The vertex sequence from the start through `vias` to the goal, each leg a
    /// shortest path.
    fn legs(&self, vias: &[u32]) -> Vec<usize> {
        let trees = &self.trees;
        let mut seq = walk(&trees[self.start], vias[0] as usize);
        for w in vias.windows(2) {
            seq.extend(
                walk(&trees[w[0] as usize], w[1] as usize)
                    .into_iter()
                    .skip(1),
            );
        }
        let mut back = walk(&trees[self.goal], vias[vias.len() - 1] as usize);
        back.reverse();
        seq.extend(back.into_iter().skip(1));
        seq
    }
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
    let Some(roads) = Roads::new(graph, start, goal, limits, 4) else {
        return Vec::new();
    };
    let (n, roads) = (graph.node_count(), &roads);
    let (ds, dg, tol) = (&roads.trees[start].dist, &roads.trees[goal].dist, roads.tol);
    // A leg `u → v → w` is redundant when `v` lies on a shortest `u → w` path (the
    // sequence is then one with fewer vias in disguise).
    let mut candidates: Vec<(f64, [u32; 2])> = (0..n)
        .into_par_iter()
        .filter(|&a| roads.inner(a))
        .flat_map_iter(|a| {
            let da = &roads.trees[a].dist;
            (0..n).filter_map(move |b| {
                let cost = ds[a] + da[b] + dg[b];
                let redundant = ds[a] + da[b] <= ds[b] + tol || da[b] + dg[b] <= dg[a] + tol;
                (a != b && roads.inner(b) && cost <= roads.bound && !redundant)
                    .then_some((cost, [a as u32, b as u32]))
            })
        })
        .collect();
    candidates.par_sort_unstable_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
    let sequences = candidates.iter().map(|(_, vias)| roads.legs(vias));
    decide(sequences, n, limits, &distance, &mut keep)
}

/// The vertex sequences through *triples* of via vertices, `start → a → b → c → goal`,
/// cheapest first, pruned and decided as [`pair_sequences`] does: the slaloms with three
/// bends of alternating side (above the first obstacle, below the second, above the
/// third), which no pair reaches. Their candidates take `vertices³` time: keep
/// `limits.max_vertices` to a few hundred.
pub fn triple_sequences<N: Sync>(
    graph: &UnGraph<N, f64>,
    start: usize,
    goal: usize,
    limits: PairLimits,
    distance: impl Fn(usize, usize) -> f64 + Sync,
    mut keep: impl FnMut(&[usize]) -> bool,
) -> Vec<Vec<usize>> {
    let Some(roads) = Roads::new(graph, start, goal, limits, 5) else {
        return Vec::new();
    };
    let (n, roads) = (graph.node_count(), &roads);
    let (ds, dg, tol, bound) = (
        &roads.trees[start].dist,
        &roads.trees[goal].dist,
        roads.tol,
        roads.bound,
    );
    // Triples in the order of their vias' chain `s → a → b → c → g` in the space's
    // metric, not of their roadmap paths: a sparse roadmap's path of a slalom is far
    // longer than the slalom (1.3 × in `worlds/plane-three-pillars.toml`), and hundreds
    // of cheaper ones are detours of classes already found; a detour's vias are far
    // off, and its chain long. Their number grows as `vertices³` and the budgets are
    // usually spent on the shortest chains, so they are listed in rounds of chain
    // length, each round's only when the decisions reach it.
    let metric: Vec<Vec<f64>> = (0..n)
        .into_par_iter()
        .map(|u| (0..n).map(|v| distance(u, v)).collect())
        .collect();
    let metric = &metric;
    let round = move |(low, high): (f64, f64)| {
        let mut candidates: Vec<(f64, [u32; 3])> = (0..n)
            .into_par_iter()
            .filter(|&a| roads.inner(a) && metric[start][a] + metric[a][goal] <= high)
            .flat_map_iter(|a| {
                let da = &roads.trees[a].dist;
                (0..n).flat_map(move |b| {
                    let head = ds[a] + da[b];
                    let chain = metric[start][a] + metric[a][b];
                    // `d(b, c) + d(c, g) ≥ d(b, g)`: nothing completes a head this long.
                    let hopeless = a == b
                        || !roads.inner(b)
                        || head + dg[b] > bound
                        || chain + metric[b][goal] > high
                        || head <= ds[b] + tol;
                    let db = &roads.trees[b].dist;
                    (0..n).filter_map(move |c| {
                        if hopeless || c == a || c == b || !roads.inner(c) {
                            return None;
                        }
                        let length = chain + metric[b][c] + metric[c][goal];
                        if length <= low || length > high || head + db[c] + dg[c] > bound {
                            return None;
                        }
                        let redundant =
                            da[b] + db[c] <= da[c] + tol || db[c] + dg[c] <= dg[b] + tol;
                        (!redundant).then_some((length, [a as u32, b as u32, c as u32]))
                    })
                })
            })
            .collect();
        candidates.par_sort_unstable_by(|x, y| x.0.total_cmp(&y.0).then(x.1.cmp(&y.1)));
        candidates
            .into_iter()
            .map(move |(_, vias)| roads.legs(&vias))
    };
    // A chain is at least `|s g|` and at most its roadmap path's cost.
    let mut edges = vec![0.0, metric[start][goal]];
    while edges[edges.len() - 1] < bound {
        let last = edges[edges.len() - 1];
        let next = (last * TRIPLE_ROUND_GROWTH).max(last + tol).min(bound);
        edges.push(next);
    }
    let rounds = edges.windows(2).map(|w| (w[0], w[1])).flat_map(round);
    decide(rounds, n, limits, &distance, &mut keep)
}

/// The ratio between the longest chains of two consecutive rounds of triples.
const TRIPLE_ROUND_GROWTH: f64 = 1.1;

/// Decide `candidates` (vertex sequences on `n` vertices, cheapest first) within the
/// budgets of `limits`: the sequences `keep` accepted.
fn decide(
    candidates: impl Iterator<Item = Vec<usize>>,
    n: usize,
    limits: PairLimits,
    distance: &impl Fn(usize, usize) -> f64,
    keep: &mut impl FnMut(&[usize]) -> bool,
) -> Vec<Vec<usize>> {
    let mut accepted = Vec::new();
    let mut decided: Vec<Vec<usize>> = Vec::new();
    let mut seen = std::collections::HashSet::new();
    let mut on_path = vec![false; n];
    let mut examined = 0;
    for seq in candidates {
        if accepted.len() >= limits.max_proposals {
            break;
        }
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
            .all(|other| !within(&seq, other, limits.separation, distance));
        if separated {
            if examined >= limits.max_examined {
                break;
            }
            examined += 1;
            if keep(&seq) {
                accepted.push(seq.clone());
            }
            decided.push(seq);
        }
    }
    accepted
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

    /// The node of each grid point, by column and row (`None` where an obstacle is).
    type GridIds = Vec<Vec<Option<NodeIndex>>>;

    /// A slalom graph: a `columns` × 3 grid with 8-neighbour edges (Euclidean lengths)
    /// and the nodes (x, 1) of odd x removed (obstacles on the line from start (0, 1) to
    /// goal (columns − 1, 1)), and the grid's node ids.
    fn slalom_grid(columns: usize) -> (UnGraph<[f64; 2], f64>, GridIds) {
        let mut g: UnGraph<[f64; 2], f64> = UnGraph::default();
        let mut id = vec![vec![None; 3]; columns];
        for (x, col) in id.iter_mut().enumerate() {
            for (y, slot) in col.iter_mut().enumerate() {
                if y != 1 || x % 2 == 0 {
                    *slot = Some(g.add_node([x as f64, y as f64]));
                }
            }
        }
        let n = columns as i32;
        for x in 0..n {
            for y in 0..3i32 {
                for (dx, dy) in [(1, 0), (0, 1), (1, 1), (1, -1)] {
                    let (u, v) = (x + dx, y + dy);
                    if !(0..n).contains(&u) || !(0..3).contains(&v) {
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
        (g, id)
    }

    /// Generous limits for the grids: cost up to twice the shortest.
    const GRID_LIMITS: PairLimits = PairLimits {
        cost_ratio: 2.0,
        separation: 0.5,
        max_proposals: 1000,
        max_examined: 10_000,
        max_vertices: 1000,
    };

    /// That every sequence runs from `s` to `t`, is simple and costs more than
    /// `shortest` and at most twice as much (`d` the grid's metric).
    fn assert_simple_detours(
        seqs: &[Vec<usize>],
        (s, t): (usize, usize),
        shortest: f64,
        d: impl Fn(usize, usize) -> f64,
    ) {
        for seq in seqs {
            assert_eq!((seq[0], *seq.last().unwrap()), (s, t));
            let mut sorted = seq.clone();
            sorted.sort();
            sorted.dedup();
            assert_eq!(sorted.len(), seq.len(), "simple: {seq:?}");
            let cost: f64 = seq.windows(2).map(|w| d(w[0], w[1])).sum();
            assert!(
                cost <= 2.0 * shortest + 1e-9 && cost > shortest + 1e-9,
                "{seq:?}"
            );
        }
    }

    /// Two obstacles: the zig-zag over the first and under the second is a pair path.
    #[test]
    fn pairs_are_simple_non_redundant_and_separated() {
        let (g, id) = slalom_grid(5);
        let node = |x: usize, y: usize| id[x][y].expect("a grid node").index();
        let (s, t) = (node(0, 1), node(4, 1));
        let pos: Vec<[f64; 2]> = g.node_weights().copied().collect();
        let d = |u: usize, v: usize| (pos[u][0] - pos[v][0]).hypot(pos[u][1] - pos[v][1]);
        let limits = PairLimits {
            max_proposals: 100,
            max_examined: 1000,
            ..GRID_LIMITS
        };
        let seqs = pair_sequences(&g, s, t, limits, d, |_| true);
        assert!(!seqs.is_empty());
        assert_simple_detours(&seqs, (s, t), 2.0 + 2.0 * 2f64.sqrt(), d);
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

    /// Three obstacles: the slalom over the first, under the second and over the third
    /// is a triple path (on this grid, ties between shortest legs make it a pair path
    /// too; on a roadmap, a pair's legs bend thrice only by such chance).
    #[test]
    fn triples_reach_the_three_bend_slalom() {
        let (g, id) = slalom_grid(7);
        let node = |x: usize, y: usize| id[x][y].expect("a grid node").index();
        let (s, t) = (node(0, 1), node(6, 1));
        let pos: Vec<[f64; 2]> = g.node_weights().copied().collect();
        let d = |u: usize, v: usize| (pos[u][0] - pos[v][0]).hypot(pos[u][1] - pos[v][1]);
        let limits = GRID_LIMITS;
        // Passes above the obstacle at column x (row 2 there).
        let above = |seq: &Vec<usize>, x: usize| seq.contains(&node(x, 2));
        let below = |seq: &Vec<usize>, x: usize| seq.contains(&node(x, 0));
        let slalom = |seq: &Vec<usize>| above(seq, 1) && below(seq, 3) && above(seq, 5);
        let triples = triple_sequences(&g, s, t, limits, d, |_| true);
        assert!(triples.iter().any(slalom), "{triples:?}");
        assert_simple_detours(&triples, (s, t), 4.0 + 2.0 * 2f64.sqrt(), d);
        // On a roadmap above the vertex limit there are none.
        let small = PairLimits {
            max_vertices: 10,
            ..limits
        };
        assert!(triple_sequences(&g, s, t, small, d, |_| true).is_empty());
    }
}
