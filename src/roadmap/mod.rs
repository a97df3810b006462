//! The sparse visibility roadmap (SPARS family) that proposes start→goal paths.

mod rules;
mod sparse;
mod union_find;
mod via_pairs;

pub use rules::Rule;
pub use sparse::{RoadmapStats, SparseRoadmap, StepOutcome};
pub use union_find::UnionFind;
pub use via_pairs::{PairLimits, pair_sequences, triple_sequences};
