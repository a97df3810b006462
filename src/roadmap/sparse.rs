//! [`SparseRoadmap`]: a visibility roadmap grown one sample at a time.

use super::via_pairs::{PairLimits, pair_sequences, triple_sequences};
use super::{Rule, UnionFind};
use crate::nearest::Gnat;
use crate::problem::{InterfaceRule, Path, Problem};
use crate::space::{PlannerRng, StateSpace};
use petgraph::graph::{NodeIndex, UnGraph};
use serde::{Deserialize, Serialize};
use std::collections::HashSet;

/// How many via vertices a sweep's proposals go through.
#[derive(Clone, Copy)]
enum Vias {
    Two,
    Three,
}

/// The key of a vertex sequence in the set of proposed ones.
fn key(seq: &[usize]) -> Vec<u32> {
    seq.iter().map(|&v| v as u32).collect()
}

/// Size of a roadmap, as reported in results.
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct RoadmapStats {
    /// Number of vertices (guards and connectors, start and goal included).
    pub vertices: usize,
    /// Number of edges.
    pub edges: usize,
}

/// What one sample did to the roadmap.
#[derive(Clone, Debug)]
pub struct StepOutcome<State> {
    /// The rule that added it, or why nothing was added.
    pub rule: Rule,
    /// Start→goal paths to hand to the mode database (one per new edge whose source is
    /// connected to both start and goal, never the same vertex sequence twice).
    pub proposals: Vec<Vec<State>>,
}

/// A sparse visibility roadmap with coverage, connectivity, interface and (optional)
/// quality rules. Visibility radius Δ, the failure count M and which vertices the
/// interface rule joins ([`InterfaceRule`]) come from the problem's parameters.
///
/// ```
/// use pathmodes::problem::{PlannerParams, Problem};
/// use pathmodes::roadmap::SparseRoadmap;
/// use pathmodes::space::{Plane, PlannerRng};
/// use pathmodes::validity::AlwaysValid;
/// use rand::SeedableRng;
/// let plane = Plane::new([[0.0, 1.0], [0.0, 1.0]]).unwrap();
/// let params = PlannerParams { max_failures: Some(100), ..Default::default() };
/// let p = Problem::new("free", plane, AlwaysValid, [0.1, 0.1], [0.9, 0.9], params).unwrap();
/// let mut roadmap = SparseRoadmap::new(&p);
/// let mut rng = PlannerRng::seed_from_u64(1);
/// let mut proposals = 0;
/// while !roadmap.converged() {
///     proposals += roadmap.step(&p, &mut rng).proposals.len();
/// }
/// assert!(proposals > 0);
/// assert!(roadmap.stats().vertices > 2);
/// ```
pub struct SparseRoadmap<S: StateSpace> {
    graph: UnGraph<S::State, f64>,
    /// An index over the vertices (item `i` is node `i`), for the radius queries of a
    /// sample.
    near: Gnat,
    components: UnionFind,
    start: NodeIndex,
    goal: NodeIndex,
    failures: u64,
    max_failures: u64,
    delta: f64,
    stretch: f64,
    proposed: HashSet<Vec<u32>>,
    pending: Vec<Vec<S::State>>,
    /// Per vertex: whether it is a guard (start, goal, or added by the coverage rule).
    guard: Vec<bool>,
    /// The interface rule joins guards only ([`InterfaceRule::Guards`]), each pair once.
    guard_interfaces: bool,
    /// The guard pairs the interface rule has joined (lower index first).
    joined: HashSet<(u32, u32)>,
}

impl<S: StateSpace> SparseRoadmap<S> {
    /// A roadmap holding only the problem's start and goal.
    pub fn new(problem: &Problem<S>) -> Self {
        let mut roadmap = Self {
            graph: UnGraph::default(),
            near: Gnat::new(),
            components: UnionFind::default(),
            start: NodeIndex::new(0),
            goal: NodeIndex::new(1),
            failures: 0,
            max_failures: problem.max_failures(),
            delta: problem.delta(),
            stretch: problem.params.stretch,
            proposed: HashSet::new(),
            pending: Vec::new(),
            guard: Vec::new(),
            guard_interfaces: problem.interface() == InterfaceRule::Guards,
            joined: HashSet::new(),
        };
        let (start, goal) = (
            roadmap.add_vertex(problem, problem.start.clone(), true),
            roadmap.add_vertex(problem, problem.goal.clone(), true),
        );
        if problem.space.distance(&problem.start, &problem.goal) < roadmap.delta
            && problem.check_motion(&problem.start, &problem.goal)
        {
            roadmap.add_edge(problem, start, goal);
            let mut pending = Vec::new();
            roadmap.propose(problem, start, &mut pending);
            roadmap.pending = pending;
        }
        roadmap
    }

    /// Consecutive samples that added nothing.
    pub fn failures(&self) -> u64 {
        self.failures
    }

    /// M: the number of consecutive failures after which the roadmap has converged.
    pub fn max_failures(&self) -> u64 {
        self.max_failures
    }

    /// Whether M consecutive samples have failed.
    pub fn converged(&self) -> bool {
        self.failures >= self.max_failures
    }

    /// Vertex and edge counts.
    pub fn stats(&self) -> RoadmapStats {
        RoadmapStats {
            vertices: self.graph.node_count(),
            edges: self.graph.edge_count(),
        }
    }

    /// The underlying graph (states on vertices, lengths on edges).
    pub fn graph(&self) -> &UnGraph<S::State, f64> {
        &self.graph
    }

    /// Whether start and goal are connected.
    pub fn solved(&mut self) -> bool {
        self.components.same(self.start.index(), self.goal.index())
    }

    /// Draw one sample and apply the rules; returns what happened and the new proposals.
    pub fn step(&mut self, problem: &Problem<S>, rng: &mut PlannerRng) -> StepOutcome<S::State> {
        let q = problem.space.sample_uniform(rng);
        self.insert(problem, q)
    }

    /// Apply the rules to a given sample `q` (for tests and for seeding from known states).
    pub fn insert(&mut self, problem: &Problem<S>, q: S::State) -> StepOutcome<S::State> {
        let mut proposals = std::mem::take(&mut self.pending);
        if !problem.is_valid(&q) {
            return StepOutcome {
                rule: Rule::Invalid,
                proposals,
            };
        }
        let visible = self.visible_guards(problem, &q);
        let rule = self.apply_rules(problem, q, &visible, &mut proposals);
        if rule == Rule::Failure {
            self.failures += 1;
        } else {
            self.failures = 0;
        }
        StepOutcome { rule, proposals }
    }

    fn apply_rules(
        &mut self,
        problem: &Problem<S>,
        q: S::State,
        visible: &[(NodeIndex, f64)],
        proposals: &mut Vec<Vec<S::State>>,
    ) -> Rule {
        if visible.is_empty() {
            self.add_vertex(problem, q, true);
            return Rule::Coverage;
        }
        // Connectivity: one edge to the nearest visible guard of each component.
        let mut roots: Vec<usize> = Vec::new();
        let mut per_component: Vec<NodeIndex> = Vec::new();
        for &(v, _) in visible {
            let root = self.components.find(v.index());
            if !roots.contains(&root) {
                roots.push(root);
                per_component.push(v);
            }
        }
        if per_component.len() > 1 {
            let n = self.add_vertex(problem, q, false);
            for v in per_component {
                self.add_edge(problem, n, v);
                self.propose(problem, n, proposals);
            }
            return Rule::Connectivity;
        }
        // Interface: the two nearest visible guards must share an edge.
        // With guards only, a connector never makes an interface, so the rule stops once
        // every pair of neighbouring guards is joined (directly or through a connector).
        if self.guard_interfaces {
            let mut guards = visible.iter().filter(|(v, _)| self.guard[v.index()]);
            if let (Some(&(v1, _)), Some(&(v2, _))) = (guards.next(), guards.next()) {
                let (a, b) = (v1.index() as u32, v2.index() as u32);
                if self.graph.find_edge(v1, v2).is_none()
                    && self.joined.insert((a.min(b), a.max(b)))
                {
                    self.join(problem, q, v1, v2, proposals);
                    return Rule::Interface;
                }
            }
        } else if visible.len() >= 2 {
            let (v1, v2) = (visible[0].0, visible[1].0);
            if self.graph.find_edge(v1, v2).is_none() {
                self.join(problem, q, v1, v2, proposals);
                return Rule::Interface;
            }
        }
        if self.stretch > 0.0 && self.apply_quality(problem, q, visible, proposals) {
            return Rule::Quality;
        }
        Rule::Failure
    }

    /// Quality (stretch) rule: if the roadmap detour between the nearest visible guard
    /// `v` and another visible guard `w` is longer than `t · (d(v, q) + d(q, w))`, add a
    /// shortcut: the edge `v–w` when it is free, else `q` with edges to both.
    fn apply_quality(
        &mut self,
        problem: &Problem<S>,
        q: S::State,
        visible: &[(NodeIndex, f64)],
        proposals: &mut Vec<Vec<S::State>>,
    ) -> bool {
        let (v, dv) = visible[0];
        for &(w, dw) in &visible[1..] {
            let through_q = dv + dw;
            let roadmap = self
                .shortest(problem, v, w)
                .map_or(f64::INFINITY, |(length, _)| length);
            if roadmap > self.stretch * through_q {
                self.join(problem, q, v, w, proposals);
                return true;
            }
        }
        false
    }

    /// Join guards `a` and `b`, both visible from the sample `q`: by the edge `a–b` when
    /// it is free, else through `q` as a new vertex; then propose the new path.
    fn join(
        &mut self,
        problem: &Problem<S>,
        q: S::State,
        a: NodeIndex,
        b: NodeIndex,
        proposals: &mut Vec<Vec<S::State>>,
    ) {
        if problem.check_motion(&self.graph[a], &self.graph[b]) {
            self.add_edge(problem, a, b);
            self.propose(problem, a, proposals);
        } else {
            let n = self.add_vertex(problem, q, false);
            self.add_edge(problem, n, a);
            self.add_edge(problem, n, b);
            self.propose(problem, n, proposals);
        }
    }

    /// Guards within Δ of `q` with a free segment to it, nearest first.
    fn visible_guards(&self, problem: &Problem<S>, q: &S::State) -> Vec<(NodeIndex, f64)> {
        // A metric-tree query instead of a distance to every vertex (that scan was most
        // of a sample's cost on large roadmaps); same vertices, same order.
        let near: Vec<(NodeIndex, f64)> = self
            .near
            .within(self.delta, |v| {
                problem.space.distance(q, &self.graph[NodeIndex::new(v)])
            })
            .into_iter()
            .map(|(i, d)| (NodeIndex::new(i), d))
            .collect();
        // The rules only need the two nearest visible guards and one visible guard per
        // component: once two are known, skip the motion check for guards whose
        // component is already represented (it dominates the cost of a sample).
        let mut visible: Vec<(NodeIndex, f64)> = Vec::with_capacity(near.len());
        let mut visible_guards = 0;
        let mut roots: Vec<usize> = Vec::new();
        for (v, d) in near {
            let root = self.components.find_immutable(v.index());
            // The interface rule needs the two nearest visible vertices, or with guard
            // interfaces the two nearest visible guards: a connector then matters only
            // as its component's nearest visible vertex.
            let enough = if self.guard_interfaces {
                !self.guard[v.index()] || visible_guards >= 2
            } else {
                visible.len() >= 2
            };
            if self.stretch <= 0.0 && enough && roots.contains(&root) {
                continue;
            }
            if problem.check_motion(q, &self.graph[v]) {
                visible.push((v, d));
                visible_guards += usize::from(self.guard[v.index()]);
                if !roots.contains(&root) {
                    roots.push(root);
                }
            }
        }
        visible
    }

    /// Add `q` as a guard (start, goal, the coverage rule's vertices) or a connector.
    fn add_vertex(&mut self, problem: &Problem<S>, q: S::State, guard: bool) -> NodeIndex {
        self.components.push();
        self.guard.push(guard);
        let n = self.graph.add_node(q);
        let graph = &self.graph;
        self.near.add(|a, b| {
            problem
                .space
                .distance(&graph[NodeIndex::new(b)], &graph[NodeIndex::new(a)])
        });
        n
    }

    fn add_edge(&mut self, problem: &Problem<S>, a: NodeIndex, b: NodeIndex) {
        let d = problem.space.distance(&self.graph[a], &self.graph[b]);
        self.graph.add_edge(a, b, d);
        self.components.union(a.index(), b.index());
    }

    /// A* from `a` to `b` over edge lengths, with the space distance to `b` as heuristic:
    /// the length and the vertices of the shortest roadmap path.
    fn shortest(
        &self,
        problem: &Problem<S>,
        a: NodeIndex,
        b: NodeIndex,
    ) -> Option<(f64, Vec<NodeIndex>)> {
        let target = &self.graph[b];
        petgraph::algo::astar(
            &self.graph,
            a,
            |n| n == b,
            |e| *e.weight(),
            |n| problem.space.distance(&self.graph[n], target),
        )
    }

    /// The paper's proposal for every vertex of the current roadmap: `A*(start → v) +
    /// A*(v → goal)` for each `v` connected to both, skipping vertex sequences proposed
    /// before. Run once when the roadmap has converged, it makes the set of proposals a
    /// function of the final roadmap rather than of the order in which edges arrived, so
    /// that every class realized through some vertex is proposed in every run.
    pub fn sweep(&mut self, problem: &Problem<S>) -> Vec<Path<S>> {
        (0..self.graph.node_count())
            .filter_map(|v| self.sweep_through(problem, v))
            .collect()
    }

    /// One step of [`SparseRoadmap::sweep`]: the proposal through vertex number `vertex`
    /// (in `0..stats().vertices`), if it is connected and new. The estimator sweeps one
    /// vertex at a time so that it can stop in between.
    pub fn sweep_through(&mut self, problem: &Problem<S>, vertex: usize) -> Option<Path<S>> {
        if vertex >= self.graph.node_count() {
            return None;
        }
        let mut proposals = Vec::new();
        self.propose(problem, NodeIndex::new(vertex), &mut proposals);
        proposals.pop()
    }

    /// Proposals through pairs of via vertices (see [`pair_sequences`]): the classes that
    /// bend one way round one obstacle and the other way round the next, which no path
    /// through a single vertex is. `keep` is asked about each candidate (the estimator
    /// refuses paths that deform into a mode it has); vertex sequences proposed before
    /// are not proposed again.
    pub fn sweep_pairs(
        &mut self,
        problem: &Problem<S>,
        limits: PairLimits,
        keep: impl FnMut(&[S::State]) -> bool,
    ) -> Vec<Path<S>> {
        self.sweep_vias(problem, limits, keep, Vias::Two)
    }

    /// Proposals through triples of via vertices (see [`triple_sequences`]): the
    /// slaloms with three bends of alternating side. As [`SparseRoadmap::sweep_pairs`].
    pub fn sweep_triples(
        &mut self,
        problem: &Problem<S>,
        limits: PairLimits,
        keep: impl FnMut(&[S::State]) -> bool,
    ) -> Vec<Path<S>> {
        self.sweep_vias(problem, limits, keep, Vias::Three)
    }

    fn sweep_vias(
        &mut self,
        problem: &Problem<S>,
        limits: PairLimits,
        mut keep: impl FnMut(&[S::State]) -> bool,
        vias: Vias,
    ) -> Vec<Path<S>> {
        let (s, g) = (self.start.index(), self.goal.index());
        if !self.components.same(s, g) {
            return Vec::new();
        }
        let graph = &self.graph;
        let states = |seq: &[usize]| -> Path<S> {
            seq.iter()
                .map(|&v| graph[NodeIndex::new(v)].clone())
                .collect()
        };
        let distance = |a: usize, b: usize| {
            problem
                .space
                .distance(&graph[NodeIndex::new(a)], &graph[NodeIndex::new(b)])
        };
        let proposed = &self.proposed;
        let keep = |seq: &[usize]| !proposed.contains(&key(seq)) && keep(&states(seq));
        let sequences = match vias {
            Vias::Two => pair_sequences(graph, s, g, limits, distance, keep),
            Vias::Three => triple_sequences(graph, s, g, limits, distance, keep),
        };
        let out = sequences.iter().map(|seq| states(seq)).collect();
        for seq in &sequences {
            self.proposed.insert(key(seq));
        }
        out
    }

    /// Propose start → `via` → goal when `via` is connected to both.
    fn propose(&mut self, problem: &Problem<S>, via: NodeIndex, proposals: &mut Vec<Path<S>>) {
        let (s, g, v) = (self.start.index(), self.goal.index(), via.index());
        if !(self.components.same(s, g) && self.components.same(s, v)) {
            return;
        }
        let (Some((_, first)), Some((_, second))) = (
            self.shortest(problem, self.start, via),
            self.shortest(problem, via, self.goal),
        ) else {
            return;
        };
        let nodes: Vec<NodeIndex> = first
            .into_iter()
            .chain(second.into_iter().skip(1))
            .collect();
        let key: Vec<u32> = nodes.iter().map(|n| n.index() as u32).collect();
        if self.proposed.insert(key) {
            proposals.push(nodes.iter().map(|&n| self.graph[n].clone()).collect());
        }
    }
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::modes::{Estimator, Termination};
    use crate::problem::PlannerParams;
    use rand::SeedableRng;

    fn disc(interface: InterfaceRule) -> Problem<crate::space::Plane> {
        let params = PlannerParams {
            max_failures: Some(500),
            interface: Some(interface),
            ..Default::default()
        };
        crate::problem::fixtures::disc(1.5, params)
    }

    /// Interfaces between guards still close the cycle round an obstacle (both classes
    /// are found), with no more vertices than interfaces between all vertices make.
    #[test]
    fn guard_interfaces_close_cycles_with_fewer_vertices() {
        let mut vertices = Vec::new();
        for rule in [InterfaceRule::Vertices, InterfaceRule::Guards] {
            let p = disc(rule);
            let mut roadmap = SparseRoadmap::new(&p);
            let mut rng = PlannerRng::seed_from_u64(3);
            while !roadmap.converged() {
                roadmap.step(&p, &mut rng);
            }
            assert!(roadmap.solved());
            vertices.push(roadmap.stats().vertices);
            let estimate = Estimator::new(&p).run();
            assert_eq!(estimate.termination, Termination::Converged);
            assert_eq!(
                estimate.modes.len(),
                2,
                "{rule:?}: above and below the disc"
            );
        }
        assert!(vertices[1] <= vertices[0], "{vertices:?}");
    }
}
