//! The rules by which a sample enters the sparse roadmap.

use serde::{Deserialize, Serialize};

/// Why a sample was (or was not) added to the sparse roadmap, in the order the rules are
/// tried (Dobson & Bekris, SPARS).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Rule {
    /// No guard sees the sample: it becomes a new guard (covers unseen space).
    Coverage,
    /// Guards of several components see it: it joins them.
    Connectivity,
    /// Its two nearest visible guards share no edge: an edge (through the sample if
    /// needed) joins their visibility regions, which closes cycles around obstacles.
    Interface,
    /// A detour through the roadmap is longer than the stretch factor allows: a shortcut
    /// edge is added.
    Quality,
    /// The sample added nothing (a failure toward M).
    Failure,
    /// The sample was in collision (not counted toward M).
    Invalid,
}
