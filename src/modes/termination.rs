//! Why an estimation stopped.

use serde::{Deserialize, Serialize};

/// The condition that ended a run: the reason the [`StopCondition`](super::StopCondition)
/// that fired gives. Every run returns what it found so far, whatever stopped it (the
/// estimator is anytime).
#[derive(Clone, Copy, Debug, PartialEq, Eq, Hash, Serialize, Deserialize)]
#[serde(rename_all = "snake_case")]
pub enum Termination {
    /// The roadmap failed M times in a row and every mode converged.
    Converged,
    /// The wall-clock limit was reached.
    TimeLimit,
    /// The iteration cap was reached.
    Iterations,
    /// The interrupt flag was raised (e.g. Ctrl-C).
    Interrupted,
}

impl Termination {
    /// The name used in JSON results.
    pub fn as_str(&self) -> &'static str {
        match self {
            Self::Converged => "converged",
            Self::TimeLimit => "time_limit",
            Self::Iterations => "iterations",
            Self::Interrupted => "interrupted",
        }
    }
}

impl std::fmt::Display for Termination {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.write_str(self.as_str())
    }
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn json_names_are_the_display_names() {
        use Termination::*;
        for (t, name) in [
            (Converged, "converged"),
            (TimeLimit, "time_limit"),
            (Iterations, "iterations"),
            (Interrupted, "interrupted"),
        ] {
            assert_eq!(t.as_str(), name);
            assert_eq!(serde_json::to_string(&t).unwrap(), format!("\"{name}\""));
        }
    }
}
