//! Progress bars: drawn on stderr when it is a terminal, hidden otherwise and with
//! `--quiet`. The terminal is a pseudo-terminal made by util-linux `script`.
#![cfg(unix)]

use crate::common;

use std::process::Command;

/// The bar's message (see `progress::estimator_message` in the binary).
const BAR: &str = "failures toward M";

/// `pathmodes ARGS` with stdout and stderr on a pseudo-terminal; what it printed there.
/// Without `script` the test fails, naming it.
fn on_a_terminal(args: &str) -> String {
    let has_script = Command::new("script")
        .arg("--version")
        .output()
        .is_ok_and(|o| o.status.success());
    assert!(
        has_script,
        "`script` (util-linux) is missing: this test needs it for a pseudo-terminal"
    );
    let command = format!("{} {args}", env!("CARGO_BIN_EXE_pathmodes"));
    let o = Command::new("script")
        .args(["-qec", &command, "/dev/null"])
        .current_dir(common::root())
        .output()
        .expect("script runs");
    assert!(o.status.success(), "{}", String::from_utf8_lossy(&o.stderr));
    String::from_utf8_lossy(&o.stdout).into_owned()
}

#[test]
fn a_terminal_shows_the_bar_and_quiet_hides_it() {
    let shown = on_a_terminal("run worlds/plane-maze.toml");
    assert!(shown.contains(BAR), "{shown}");
    assert!(shown.contains("vertices"), "{shown}");
    assert!(shown.contains("modes ("), "{shown}");
    assert!(
        shown.contains("plane-maze: 2 modes"),
        "the results follow: {shown}"
    );
    let quiet = on_a_terminal("run worlds/plane-maze.toml --quiet");
    assert!(!quiet.contains(BAR), "{quiet}");
    assert!(quiet.contains("plane-maze: 2 modes"), "{quiet}");
}

#[test]
fn no_bar_when_stderr_is_not_a_terminal() {
    let o = Command::new(env!("CARGO_BIN_EXE_pathmodes"))
        .args(["run", "worlds/plane-maze.toml"])
        .current_dir(common::root())
        .output()
        .expect("pathmodes runs");
    assert!(o.status.success());
    let stderr = String::from_utf8_lossy(&o.stderr);
    assert!(!stderr.contains(BAR), "{stderr}");
    assert!(
        !stderr.contains('\u{1b}'),
        "no terminal escapes: {stderr:?}"
    );
}
