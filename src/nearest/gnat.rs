//! [`Gnat`]: a geometric near-neighbour access tree (Brin 1995), the metric tree OMPL
//! uses by default, for nearest-neighbour queries in any metric space.

/// Items split into `DEGREE` children at a node once a leaf holds more than this many.
const MAX_LEAF: usize = 48;
/// Children of an inner node.
const DEGREE: usize = 8;

/// A growing set of items with nearest-neighbour and radius queries under a metric given
/// at each call (it must satisfy the triangle inequality; every distance of the state
/// spaces here does).
///
/// Items are split among pivots; each inner node keeps, for every pair of its children
/// `(i, j)`, the range of distances from pivot `i` to the items under child `j`, so a
/// query skips every subtree the triangle inequality rules out. Results are exactly those
/// of a linear scan with ties broken by the lower insertion index: the pruning keeps a
/// small slack for rounding, so an item as near as the best one is never skipped.
///
/// ```
/// use pathmodes::nearest::Gnat;
/// let dist = |a: &f64, b: &f64| (a - b).abs();
/// let mut tree = Gnat::new();
/// for i in 0..1000 {
///     tree.add(f64::from(i) * 0.5, dist);
/// }
/// assert_eq!(tree.nearest(&100.2, dist), Some((200, 0.20000000000000284)));
/// assert_eq!(tree.within(&10.0, 0.6, dist), vec![(20, 0.0), (19, 0.5), (21, 0.5)]);
/// ```
#[derive(Clone, Debug)]
pub struct Gnat<T> {
    items: Vec<T>,
    root: Node,
}

#[derive(Clone, Debug, Default)]
struct Node {
    /// The item this node was split around (none at the root).
    pivot: Option<usize>,
    /// Items of a leaf, besides the pivot.
    bucket: Vec<usize>,
    /// Children of an inner node (empty for a leaf).
    children: Vec<Node>,
    /// `ranges[i * children.len() + j]`: least and greatest distance from the pivot of
    /// child `i` to the items under child `j` (its pivot included).
    ranges: Vec<[f64; 2]>,
}

impl<T> Default for Gnat<T> {
    fn default() -> Self {
        Self::new()
    }
}

/// Slack of the triangle-inequality pruning, relative to the distances compared.
const SLACK: f64 = 1e-9;

impl<T> Gnat<T> {
    /// An empty tree.
    pub fn new() -> Self {
        Self {
            items: Vec::new(),
            root: Node::default(),
        }
    }

    /// How many items it holds.
    pub fn len(&self) -> usize {
        self.items.len()
    }

    /// Whether it holds no item.
    pub fn is_empty(&self) -> bool {
        self.items.is_empty()
    }

    /// The items, in insertion order (their indices are the ones queries return).
    pub fn items(&self) -> &[T] {
        &self.items
    }

    /// Add `item`; returns its index.
    pub fn add(&mut self, item: T, dist: impl Fn(&T, &T) -> f64) -> usize {
        let index = self.items.len();
        self.items.push(item);
        let items = &self.items;
        insert(&mut self.root, items, index, &dist);
        index
    }

    /// The index of the item nearest `query` and its distance (ties: the lower index);
    /// `None` when empty. Distances are evaluated as `dist(item, query)`.
    pub fn nearest(&self, query: &T, dist: impl Fn(&T, &T) -> f64) -> Option<(usize, f64)> {
        let mut best = None;
        nearest(&self.root, &self.items, query, &dist, &mut best);
        best.map(|(d, i)| (i, d))
    }

    /// Every item closer than `radius` to `query` (strictly), nearest first (ties: the
    /// lower index).
    pub fn within(
        &self,
        query: &T,
        radius: f64,
        dist: impl Fn(&T, &T) -> f64,
    ) -> Vec<(usize, f64)> {
        let mut found = Vec::new();
        within(&self.root, &self.items, query, radius, &dist, &mut found);
        found.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
        found
    }
}

fn insert<T>(node: &mut Node, items: &[T], index: usize, dist: &impl Fn(&T, &T) -> f64) {
    if node.children.is_empty() {
        node.bucket.push(index);
        if node.bucket.len() > MAX_LEAF {
            split(node, items, dist);
        }
        return;
    }
    let k = node.children.len();
    let d: Vec<f64> = node
        .children
        .iter()
        .map(|c| dist(&items[index], &items[c.pivot.unwrap_or(0)]))
        .collect();
    let j = argmin(&d);
    for (i, &di) in d.iter().enumerate() {
        widen(&mut node.ranges[i * k + j], di);
    }
    insert(&mut node.children[j], items, index, dist);
}

/// Turn a full leaf into an inner node: `DEGREE` pivots chosen farthest-first, every
/// other item under its nearest pivot.
fn split<T>(node: &mut Node, items: &[T], dist: &impl Fn(&T, &T) -> f64) {
    let bucket = std::mem::take(&mut node.bucket);
    let mut pivots = vec![bucket[0]];
    // Distance of each bucket item to its nearest chosen pivot.
    let mut gap: Vec<f64> = bucket
        .iter()
        .map(|&b| dist(&items[b], &items[bucket[0]]))
        .collect();
    while pivots.len() < DEGREE {
        let far = argmax(&gap);
        if gap[far] <= 0.0 {
            break;
        }
        pivots.push(bucket[far]);
        for (g, &b) in gap.iter_mut().zip(&bucket) {
            *g = g.min(dist(&items[b], &items[bucket[far]]));
        }
    }
    let k = pivots.len();
    let mut children: Vec<Node> = pivots
        .iter()
        .map(|&p| Node {
            pivot: Some(p),
            ..Node::default()
        })
        .collect();
    let mut ranges = vec![[f64::INFINITY, f64::NEG_INFINITY]; k * k];
    for &b in &bucket {
        let d: Vec<f64> = pivots.iter().map(|&p| dist(&items[b], &items[p])).collect();
        // A pivot goes under itself; the others under their nearest pivot.
        let j = pivots
            .iter()
            .position(|&p| p == b)
            .unwrap_or_else(|| argmin(&d));
        for (i, &di) in d.iter().enumerate() {
            widen(&mut ranges[i * k + j], di);
        }
        if pivots[j] != b {
            children[j].bucket.push(b);
        }
    }
    for child in &mut children {
        if child.bucket.len() > MAX_LEAF {
            split(child, items, dist);
        }
    }
    node.children = children;
    node.ranges = ranges;
}

fn nearest<T>(
    node: &Node,
    items: &[T],
    query: &T,
    dist: &impl Fn(&T, &T) -> f64,
    best: &mut Option<(f64, usize)>,
) {
    let consider = |i: usize, d: f64, best: &mut Option<(f64, usize)>| {
        if best.is_none_or(|(bd, bi)| d < bd || (d == bd && i < bi)) {
            *best = Some((d, i));
        }
    };
    for &i in &node.bucket {
        consider(i, dist(&items[i], query), best);
    }
    if node.children.is_empty() {
        return;
    }
    let k = node.children.len();
    let d: Vec<f64> = node
        .children
        .iter()
        .map(|c| dist(&items[c.pivot.unwrap_or(0)], query))
        .collect();
    for (c, &dc) in node.children.iter().zip(&d) {
        consider(c.pivot.unwrap_or(0), dc, best);
    }
    let mut order: Vec<usize> = (0..k).collect();
    order.sort_by(|&a, &b| d[a].total_cmp(&d[b]).then(a.cmp(&b)));
    for j in order {
        let r = best.map_or(f64::INFINITY, |(bd, _)| bd);
        if !ruled_out(&node.ranges, k, j, &d, r) {
            nearest(&node.children[j], items, query, dist, best);
        }
    }
}

fn within<T>(
    node: &Node,
    items: &[T],
    query: &T,
    radius: f64,
    dist: &impl Fn(&T, &T) -> f64,
    found: &mut Vec<(usize, f64)>,
) {
    for &i in &node.bucket {
        let d = dist(&items[i], query);
        if d < radius {
            found.push((i, d));
        }
    }
    if node.children.is_empty() {
        return;
    }
    let k = node.children.len();
    let d: Vec<f64> = node
        .children
        .iter()
        .map(|c| dist(&items[c.pivot.unwrap_or(0)], query))
        .collect();
    for (c, &dc) in node.children.iter().zip(&d) {
        if dc < radius {
            found.push((c.pivot.unwrap_or(0), dc));
        }
    }
    for j in 0..k {
        if !ruled_out(&node.ranges, k, j, &d, radius) {
            within(&node.children[j], items, query, radius, dist, found);
        }
    }
}

/// Whether no item under child `j` can be within `r` of the query, given the query's
/// distances `d` to the pivots (triangle inequality, with a little slack for rounding).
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
            for p in &points {
                tree.add(*p, euclid);
            }
            for q in &queries {
                let q = q.map(f64::from);
                prop_assert_eq!(tree.nearest(&q, euclid), linear_nearest(&points, &q));
                let mut want: Vec<(usize, f64)> = points
                    .iter()
                    .enumerate()
                    .map(|(i, s)| (i, euclid(s, &q)))
                    .filter(|&(_, d)| d < radius)
                    .collect();
                want.sort_by(|a, b| a.1.total_cmp(&b.1).then(a.0.cmp(&b.0)));
                prop_assert_eq!(tree.within(&q, radius, euclid), want);
            }
        }
    }

    #[test]
    fn an_empty_tree_has_no_nearest() {
        let tree: Gnat<[f64; 3]> = Gnat::new();
        assert!(tree.is_empty());
        assert_eq!(tree.nearest(&[0.0; 3], euclid), None);
        assert!(tree.within(&[0.0; 3], 1.0, euclid).is_empty());
    }

    #[test]
    fn many_copies_of_one_point_do_not_split_forever() {
        let mut tree = Gnat::new();
        for _ in 0..500 {
            tree.add([1.0, 2.0, 3.0], euclid);
        }
        assert_eq!(tree.len(), 500);
        assert_eq!(tree.nearest(&[0.0; 3], euclid).map(|r| r.0), Some(0));
    }
}
