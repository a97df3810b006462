//! [`Gnat`]: a geometric near-neighbour access tree (Brin 1995), the metric tree OMPL
//! uses by default, for nearest-neighbour queries in any metric space.

/// Items split into `DEGREE` children at a node once a leaf holds more than this many.
const MAX_LEAF: usize = 48;
/// Children of an inner node.
const DEGREE: usize = 8;

/// An index over a growing collection the caller owns (item `i` is the `i`-th added),
/// with nearest-neighbour and radius queries under a metric the caller evaluates: it must
/// satisfy the triangle inequality (every distance of the state spaces here does).
///
/// Items are split among pivots; each inner node keeps, for every pair of its children
/// `(i, j)`, the range of distances from pivot `i` to the items under child `j`, so a
/// query skips every subtree the triangle inequality rules out. Results are exactly those
/// of a linear scan with ties broken by the lower index: the pruning keeps a small slack
/// for rounding, so an item as near as the best one is never skipped.
///
/// ```
/// use pathmodes::nearest::Gnat;
/// let items: Vec<f64> = (0..1000).map(|i| f64::from(i) * 0.5).collect();
/// let mut tree = Gnat::new();
/// for _ in &items {
///     tree.add(|a, b| (items[a] - items[b]).abs());
/// }
/// let items = &items;
/// let to = |q: f64| move |i: usize| (items[i] - q).abs();
/// assert_eq!(tree.nearest(to(100.2)), Some((200, 0.20000000000000284)));
/// assert_eq!(tree.within(0.6, to(10.0)), vec![(20, 0.0), (19, 0.5), (21, 0.5)]);
/// ```
#[derive(Clone, Debug, Default)]
pub struct Gnat {
    len: usize,
    root: Node,
}

#[derive(Clone, Debug, Default)]
struct Node {
    /// Items of a leaf (empty once it has children).
    bucket: Vec<usize>,
    /// Children of an inner node, at most [`DEGREE`] (empty for a leaf).
    children: Vec<Child>,
    /// `ranges[i * children.len() + j]`: least and greatest distance from the pivot of
    /// child `i` to the items under child `j` (its pivot included).
    ranges: Vec<[f64; 2]>,
}

/// A subtree and the item it was split around (not in its buckets).
#[derive(Clone, Debug)]
struct Child {
    pivot: usize,
    node: Node,
}

/// Slack of the triangle-inequality pruning, relative to the distances compared.
const SLACK: f64 = 1e-9;

impl Gnat {
    /// An empty index.
    pub fn new() -> Self {
        Self::default()
    }

    /// How many items it holds.
    pub fn len(&self) -> usize {
        self.len
    }

    /// Whether it holds no item.
    pub fn is_empty(&self) -> bool {
        self.len == 0
    }

    /// Index the next item of the collection (index [`Gnat::len`], returned);
    /// `dist(a, b)` is the distance between items `a` and `b`, the new one among them.
    pub fn add(&mut self, dist: impl Fn(usize, usize) -> f64) -> usize {
        let index = self.len;
        self.len += 1;
        insert(&mut self.root, index, &dist);
        index
    }

    /// The item nearest the query and its distance (ties: the lower index); `None` when
    /// empty. `dist_to(i)` is the distance from item `i` to the query.
    pub fn nearest(&self, dist_to: impl Fn(usize) -> f64) -> Option<(usize, f64)> {
        let mut best = None;
        nearest(&self.root, &dist_to, &mut best);
        best.map(|(d, i)| (i, d))
    }

    /// Every item closer than `radius` to the query (strictly), nearest first (ties: the
    /// lower index). `dist_to(i)` is the distance from item `i` to the query.
    pub fn within(&self, radius: f64, dist_to: impl Fn(usize) -> f64) -> Vec<(usize, f64)> {
        let mut found = Vec::new();
        within(&self.root, radius, &dist_to, &mut found);
        found.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
        found
    }
}

/// The distances from the pivots of `children` to something (`dist_to`), on the stack:
/// queries compute them at every inner node they visit.
fn to_pivots(children: &[Child], dist_to: impl Fn(usize) -> f64) -> [f64; DEGREE] {
    let mut d = [0.0; DEGREE];
    for (d, c) in d.iter_mut().zip(children) {
        *d = dist_to(c.pivot);
    }
    d
}

fn insert(node: &mut Node, index: usize, dist: &impl Fn(usize, usize) -> f64) {
    if node.children.is_empty() {
        node.bucket.push(index);
        if node.bucket.len() > MAX_LEAF {
            split(node, dist);
        }
        return;
    }
    let k = node.children.len();
    let d = to_pivots(&node.children, |p| dist(index, p));
    let j = argmin(&d[..k]);
    for (i, &di) in d[..k].iter().enumerate() {
        widen(&mut node.ranges[i * k + j], di);
    }
    insert(&mut node.children[j].node, index, dist);
}

/// Turn a full leaf into an inner node: up to [`DEGREE`] pivots chosen farthest-first,
/// every other item under its nearest pivot.
fn split(node: &mut Node, dist: &impl Fn(usize, usize) -> f64) {
    let bucket = std::mem::take(&mut node.bucket);
    let mut pivots = vec![bucket[0]];
    // Distance of each bucket item to its nearest chosen pivot.
    let mut gap: Vec<f64> = bucket.iter().map(|&b| dist(b, bucket[0])).collect();
    while pivots.len() < DEGREE {
        let far = argmax(&gap);
        if gap[far] <= 0.0 {
            break;
        }
        pivots.push(bucket[far]);
        for (g, &b) in gap.iter_mut().zip(&bucket) {
            *g = g.min(dist(b, bucket[far]));
        }
    }
    let k = pivots.len();
    let mut children: Vec<Child> = pivots
        .iter()
        .map(|&pivot| Child {
            pivot,
            node: Node::default(),
        })
        .collect();
    let mut ranges = vec![[f64::INFINITY, f64::NEG_INFINITY]; k * k];
    for &b in &bucket {
        let d = to_pivots(&children, |p| dist(b, p));
        // A pivot goes under itself; the others under their nearest pivot.
        let own = pivots.iter().position(|&p| p == b);
        let j = own.unwrap_or_else(|| argmin(&d[..k]));
        for (i, &di) in d[..k].iter().enumerate() {
            widen(&mut ranges[i * k + j], di);
        }
        if own.is_none() {
            children[j].node.bucket.push(b);
        }
    }
    for child in &mut children {
        if child.node.bucket.len() > MAX_LEAF {
            split(&mut child.node, dist);
        }
    }
    node.children = children;
    node.ranges = ranges;
}

fn nearest(node: &Node, dist_to: &impl Fn(usize) -> f64, best: &mut Option<(f64, usize)>) {
    let consider = |i: usize, d: f64, best: &mut Option<(f64, usize)>| {
        if best.is_none_or(|(bd, bi)| d < bd || (d == bd && i < bi)) {
            *best = Some((d, i));
        }
    };
    for &i in &node.bucket {
        consider(i, dist_to(i), best);
    }
    let k = node.children.len();
    let d = to_pivots(&node.children, dist_to);
    for (c, &dc) in node.children.iter().zip(&d) {
        consider(c.pivot, dc, best);
    }
    let mut order = [0; DEGREE];
    for (j, o) in order.iter_mut().enumerate() {
        *o = j;
    }
    order[..k].sort_by(|&a, &b| d[a].total_cmp(&d[b]).then(a.cmp(&b)));
    for &j in &order[..k] {
        let r = best.map_or(f64::INFINITY, |(bd, _)| bd);
        if !ruled_out(&node.ranges, k, j, &d, r) {
            nearest(&node.children[j].node, dist_to, best);
        }
    }
}

fn within(
    node: &Node,
    radius: f64,
    dist_to: &impl Fn(usize) -> f64,
    found: &mut Vec<(usize, f64)>,
) {
    let pivots = node.children.iter().map(|c| c.pivot);
    let k = node.children.len();
    let d = to_pivots(&node.children, dist_to);
    let own = node.bucket.iter().map(|&i| (i, dist_to(i)));
    found.extend(own.chain(pivots.zip(d)).filter(|&(_, di)| di < radius));
    for j in 0..k {
        if !ruled_out(&node.ranges, k, j, &d, radius) {
            within(&node.children[j].node, radius, dist_to, found);
        }
    }
}

/// Whether no item under child `j` can be within `r` of the query, given the query's
/// distances `d` to the `k` pivots (triangle inequality, with a little slack for
/// rounding).
fn ruled_out(ranges: &[[f64; 2]], k: usize, j: usize, d: &[f64], r: f64) -> bool {
    (0..k).any(|i| {
        let [lo, hi] = ranges[i * k + j];
        let slack = SLACK * (1.0 + d[i] + hi);
        d[i] - hi > r + slack || lo - d[i] > r + slack
    })
}

fn widen(range: &mut [f64; 2], d: f64) {
    range[0] = range[0].min(d);
    range[1] = range[1].max(d);
}

fn argmin(d: &[f64]) -> usize {
    (0..d.len())
        .min_by(|&a, &b| d[a].total_cmp(&d[b]).then(a.cmp(&b)))
        .unwrap_or(0)
}

fn argmax(d: &[f64]) -> usize {
    (0..d.len())
        .max_by(|&a, &b| d[a].total_cmp(&d[b]).then(b.cmp(&a)))
        .unwrap_or(0)
}

#[cfg(test)]
mod tests {
    use super::*;
    use proptest::prelude::*;

    fn euclid(a: &[f64; 3], b: &[f64; 3]) -> f64 {
        ((a[0] - b[0]).powi(2) + (a[1] - b[1]).powi(2) + (a[2] - b[2]).powi(2)).sqrt()
    }

    fn linear_nearest(items: &[[f64; 3]], q: &[f64; 3]) -> Option<(usize, f64)> {
        items
            .iter()
            .enumerate()
            .map(|(i, s)| (i, euclid(s, q)))
            .min_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)))
    }

    proptest! {
        #![proptest_config(ProptestConfig::with_cases(64))]
        /// Same answers as a linear scan, including ties among duplicated and
        /// grid-aligned points (coordinates are small integers).
        #[test]
        fn answers_like_a_linear_scan(
            points in prop::collection::vec(prop::array::uniform3(-6i8..6), 0..600),
            queries in prop::collection::vec(prop::array::uniform3(-8i8..8), 1..20),
            radius in 0.0f64..5.0,
        ) {
            let points: Vec<[f64; 3]> = points.iter().map(|p| p.map(f64::from)).collect();
            let mut tree = Gnat::new();
            for _ in &points {
                tree.add(|a, b| euclid(&points[a], &points[b]));
            }
            for q in &queries {
                let q = q.map(f64::from);
                let to = |i: usize| euclid(&points[i], &q);
                prop_assert_eq!(tree.nearest(to), linear_nearest(&points, &q));
                let mut want: Vec<(usize, f64)> = points
                    .iter()
                    .enumerate()
                    .map(|(i, s)| (i, euclid(s, &q)))
                    .filter(|&(_, d)| d < radius)
                    .collect();
                want.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
                prop_assert_eq!(tree.within(radius, to), want);
            }
        }
    }

    #[test]
    fn an_empty_tree_has_no_nearest() {
        let tree = Gnat::new();
        assert!(tree.is_empty());
        assert_eq!(tree.nearest(|_| 0.0), None);
        assert!(tree.within(1.0, |_| 0.0).is_empty());
    }

    #[test]
    fn many_copies_of_one_point_do_not_split_forever() {
        let points = vec![[1.0, 2.0, 3.0]; 500];
        let mut tree = Gnat::new();
        for _ in &points {
            tree.add(|a, b| euclid(&points[a], &points[b]));
        }
        assert_eq!(tree.len(), 500);
        let to = |i: usize| euclid(&points[i], &[0.0; 3]);
        assert_eq!(tree.nearest(to).map(|r| r.0), Some(0));
    }
}
