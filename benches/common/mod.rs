//! What the benches share: the shipped worlds, loaded as problems.

#![allow(dead_code)]

use pathmodes::io::{AnyProblem, load_problem};
use std::path::Path;

/// One world per kind of space (surfaces and rigid bodies).
pub const WORLDS: &[&str] = &[
    "plane-maze",
    "sphere",
    "torus",
    "mobius",
    "klein",
    "se2-three-windows",
    "se3-bug-trap",
];

/// The problem of `worlds/<name>.toml`.
pub fn world(name: &str) -> AnyProblem {
    // The benchmarks are a package in `benches/`: the worlds are one folder up.
    let file = Path::new(env!("CARGO_MANIFEST_DIR"))
        .join("../worlds")
        .join(format!("{name}.toml"));
    load_problem(&file)
        .unwrap_or_else(|e| panic!("{}: {e}", file.display()))
        .problem
}
