//! The integration tests, one test binary: a module per subject (each was a binary of its
//! own, linking the whole crate; one binary is linked once). `common` holds the shared
//! helpers; the Python scripts some tests run are in `tests/python`; proptest keeps its
//! regression seeds in `tests/proptest-regressions/<module>.txt` (its default place for
//! the modules of a test crate rooted in a `main.rs`).
//!
//! Run one subject with `cargo test --release --test suite MODULE::`.

mod common;

// The library alone.
mod certified_modes;
mod convergence;
mod homotopy;
mod keypoints;
mod module_cycles;
mod moveit_requests;
mod optimizer;
mod paper_differences;
mod problem_moveit;
mod rigid_broad_phase;
mod rigid_collision;
mod rigid_moveit;
mod rigid_shapes;
mod rigid_spaces;
mod rigid_worlds;
mod robot_collision;
mod robot_fk;
mod robot_mbm;
mod robot_model;
mod rrt_connect;
mod spaces;
mod termination;
mod worlds;

// The `pathmodes` binary (it exists with the `cli` feature, the default).
#[cfg(feature = "cli")]
mod arm_problems;
#[cfg(feature = "cli")]
mod bad_input;
#[cfg(feature = "cli")]
mod cli;
#[cfg(feature = "cli")]
mod compress;
#[cfg(feature = "cli")]
mod determinism;
#[cfg(feature = "cli")]
mod interrupt;
#[cfg(feature = "cli")]
mod mcap_python;
#[cfg(feature = "cli")]
mod mcap_roundtrip;
#[cfg(feature = "cli")]
mod mode_digests;
#[cfg(feature = "cli")]
mod progress;
#[cfg(feature = "cli")]
mod render;
#[cfg(feature = "cli")]
mod robot_inspect;
#[cfg(feature = "cli")]
mod run_params;
#[cfg(feature = "cli")]
mod verify;
