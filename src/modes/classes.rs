//! [`Classes`]: how many distinct classes a run's modes fall into, and which share one.
//!
//! A field of the result ([`ModeSet::classes`](super::ModeSet::classes)), so it lives
//! beside it; [`label_modes`](crate::homotopy::label_modes) fills it in.

use serde::{Deserialize, Serialize};

/// The summary of the modes' class labels (`"classes"` in the result JSON).
///
/// Two local minima in one homotopy class can exist (a class's shortest path is unique
/// on the plane, but an optimizer can stop at a longer local minimum, and on curved
/// surfaces one class can hold several geodesics); `shared` lists them rather than hide
/// them.
#[derive(Clone, Debug, Default, PartialEq, Eq, Serialize, Deserialize)]
pub struct Classes {
    /// The number of distinct labels among the labelled modes.
    pub distinct: usize,
    /// Every pair of modes `[i, j]` (`i < j`, indices into `modes`) with the same label.
    pub shared: Vec<[usize; 2]>,
    /// Modes without a label.
    #[serde(default)]
    pub unlabelled: usize,
}

impl Classes {
    /// The summary of `labels` (one per mode).
    ///
    /// ```
    /// use pathmodes::homotopy::Classes;
    /// let labels = [Some("a".to_string()), Some("b".into()), Some("a".into()), None];
    /// let c = Classes::of(&labels);
    /// assert_eq!((c.distinct, c.shared, c.unlabelled), (2, vec![[0, 2]], 1));
    /// ```
    pub fn of(labels: &[Option<String>]) -> Self {
        let mut distinct: Vec<&str> = labels.iter().flatten().map(String::as_str).collect();
        distinct.sort_unstable();
        distinct.dedup();
        let mut shared = Vec::new();
        for (i, a) in labels.iter().enumerate() {
            for (j, b) in labels.iter().enumerate().skip(i + 1) {
                if a.is_some() && a == b {
                    shared.push([i, j]);
                }
            }
        }
        Classes {
            distinct: distinct.len(),
            shared,
            unlabelled: labels.iter().filter(|l| l.is_none()).count(),
        }
    }
}
