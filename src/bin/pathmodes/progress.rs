//! Progress bars on stderr for long work, hidden when stderr is not a terminal or with
//! `--quiet`.

use indicatif::{ProgressBar, ProgressDrawTarget, ProgressStyle};
use std::io::IsTerminal;
use std::sync::Mutex;
use std::time::{Duration, Instant};

/// How often a bar is redrawn at most; the estimator reports every iteration.
const REFRESH: Duration = Duration::from_millis(50);

/// One progress bar on stderr. Commands make one per unit of long work (a run, a benchmark
/// run, a database to compress) and print their log lines through [`Bars::println`], so
/// that lines and bar do not garble each other.
pub struct Bars {
    bar: ProgressBar,
    last: Mutex<Option<Instant>>,
}

impl Bars {
    /// A bar, drawn only when stderr is a terminal and `quiet` is false.
    pub fn new(quiet: bool) -> Self {
        let visible = !quiet && std::io::stderr().is_terminal();
        let bar = if visible {
            ProgressBar::with_draw_target(Some(0), ProgressDrawTarget::stderr_with_hz(20))
        } else {
            ProgressBar::hidden()
        };
        let style = ProgressStyle::with_template(
            "{spinner} {prefix} {elapsed} [{bar:20}] {pos}/{len} {wide_msg}",
        )
        .unwrap_or_else(|_| ProgressStyle::default_bar());
        bar.set_style(style.progress_chars("=> "));
        Self {
            bar,
            last: Mutex::new(None),
        }
    }

    /// Name what the bar is counting for (e.g. the problem, or "sphere seed 3").
    pub fn start(&self, prefix: impl Into<String>) {
        self.bar.set_prefix(prefix.into());
        self.bar.set_position(0);
        *self.last.lock().unwrap_or_else(|e| e.into_inner()) = None;
    }

    /// Show `position` of `length` and a message, at most every [`REFRESH`]; `message` is
    /// only built when the bar is redrawn.
    pub fn update(&self, position: u64, length: u64, message: impl FnOnce() -> String) {
        if self.bar.is_hidden() {
            return;
        }
        let now = Instant::now();
        let mut last = self.last.lock().unwrap_or_else(|e| e.into_inner());
        if last.is_some_and(|t| now - t < REFRESH) {
            return;
        }
        *last = Some(now);
        self.bar.set_length(length);
        self.bar.set_position(position);
        self.bar.set_message(message());
    }

    /// The observer for [`pathmodes::Estimator::with_progress`]: the bar counts the
    /// roadmap's consecutive failures toward M, the message tells roadmap size and modes.
    pub fn estimator(&self) -> impl Fn(&pathmodes::modes::Progress) + '_ {
        move |p| {
            self.update(p.failures.min(p.max_failures), p.max_failures, || {
                estimator_message(p)
            })
        }
    }

    /// Print a line on stderr above the bar.
    pub fn println(&self, line: impl AsRef<str>) {
        if self.bar.is_hidden() {
            eprintln!("{}", line.as_ref());
        } else {
            self.bar.println(line);
        }
    }

    /// Remove the bar (before printing results).
    pub fn finish(&self) {
        self.bar.finish_and_clear();
    }
}

/// The bar's message for an estimation.
///
/// Kept apart from drawing so that it can be tested.
pub fn estimator_message(p: &pathmodes::modes::Progress) -> String {
    let phase = if p.roadmap_converged() {
        "roadmap converged; optimizing"
    } else {
        "failures toward M"
    };
    format!(
        "{phase} · {} vertices · {} modes ({} converged)",
        p.vertices, p.modes, p.converged_modes
    )
}

#[cfg(test)]
mod tests {
    use super::*;

    fn snapshot(failures: u64) -> pathmodes::modes::Progress {
        pathmodes::modes::Progress {
            iterations: 10,
            elapsed_s: 0.1,
            vertices: 42,
            edges: 50,
            failures,
            max_failures: 100,
            modes: 3,
            converged_modes: 1,
        }
    }

    #[test]
    fn the_message_tells_roadmap_modes_and_phase() {
        let m = estimator_message(&snapshot(7));
        assert!(m.contains("failures toward M"), "{m}");
        assert!(m.contains("· 42 vertices ·"), "{m}");
        assert!(m.contains("3 modes (1 converged)"), "{m}");
        assert!(estimator_message(&snapshot(100)).contains("roadmap converged"));
    }

    #[test]
    fn quiet_bars_are_hidden() {
        let bars = Bars::new(true);
        bars.update(1, 2, || unreachable!("a hidden bar builds no message"));
        assert!(bars.bar.is_hidden());
    }
}
