//! Arguments of the benchmark commands, `pathmodes bench ...` (clap derive).

use clap::Subcommand;
use std::path::PathBuf;

/// `pathmodes bench ...`.
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Run the paper's four surfaces and print its table beside ours.
    Paper(BenchPaperArgs),
    /// Time the sparse roadmap alone to M consecutive failures, the first path
    /// (RRT-Connect) and its simplified length, for comparisons with other planners.
    Roadmap(BenchRoadmapArgs),
    /// Run MotionBenchMaker problems (MoveIt scene + request YAML) for one robot.
    Mbm(BenchMbmArgs),
    /// Mode recall and false modes on seeded random plane worlds, against the taut-path
    /// ground truth of `verify`.
    Recall(BenchRecallArgs),
    /// The same problems for seeds 1..K: the modes of different seeds matched by the mode
    /// distance, how many seeds found each, and the share of the cheap modes that
    /// (almost) every seed finds.
    Stability(BenchStabilityArgs),
}

/// `pathmodes bench recall`.
#[derive(Debug, clap::Args)]
pub struct BenchRecallArgs {
    /// Number of random worlds.
    #[arg(long, default_value_t = 50)]
    pub worlds: usize,
    /// Runs per world (seeds 1..=K).
    #[arg(long, default_value_t = 3)]
    pub seeds: u64,
    /// Seed of the world generator.
    #[arg(long, default_value_t = 1)]
    pub world_seed: u64,
    /// Wall-clock limit of each run in seconds.
    #[arg(long, default_value_t = 30.0)]
    pub time_limit: f64,
    /// Write the report as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write each generated world as a problem file into this folder.
    #[arg(long)]
    pub save_worlds: Option<PathBuf>,
    /// Also run this many worlds whose gaps may be narrower than 1 % of the extent
    /// (reported apart: no sampling planner finds those reliably).
    #[arg(long, default_value_t = 0)]
    pub narrow_worlds: usize,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
}

/// `pathmodes bench roadmap`.
#[derive(Debug, clap::Args)]
pub struct BenchRoadmapArgs {
    /// Problem file (TOML).
    pub file: PathBuf,
    /// M: consecutive failures that end the roadmap (overrides the file's).
    #[arg(long)]
    pub max_failures: Option<u64>,
    /// Wall-clock limit per roadmap and per first-path search, in seconds (overrides the
    /// file's).
    #[arg(long)]
    pub time_limit: Option<f64>,
    /// Runs (seeds `seed`, `seed + 1`, ...); medians are reported.
    #[arg(long, default_value_t = 5)]
    pub runs: u32,
    /// First seed.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write the figures as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
}

/// `pathmodes bench mbm`.
#[derive(Debug, clap::Args)]
pub struct BenchMbmArgs {
    /// The robot's folder: its URDF (`*.urdf`, not `*_spherized.urdf`) and SRDF (`*.srdf`).
    #[arg(long)]
    pub robot: PathBuf,
    /// The problems: `<scenario>/sceneNNNN.yaml` + `<scenario>/requestNNNN.yaml`.
    #[arg(long)]
    pub problems: PathBuf,
    /// Problems per scenario (the first N by number; default: all).
    #[arg(long)]
    pub per_scenario: Option<usize>,
    /// Wall-clock limit per problem in seconds (a first path within it counts as solved).
    #[arg(long, default_value_t = 1.0)]
    pub time_limit: f64,
    /// Collision model of the robot: `convex-parts`, `convex`, `exact`, `spheres` (search and return on it alone). Default: spheres certified on convex-parts when the robot has a spherized URDF, else convex-parts.
    #[arg(long)]
    pub model: Option<String>,
    /// Seed of every run.
    #[arg(long, default_value_t = 1)]
    pub seed: u64,
    /// Write the per-problem results and the summaries as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
}

/// `pathmodes bench paper`.
#[derive(Debug, clap::Args)]
pub struct BenchPaperArgs {
    /// Runs per surface (seeds 1..=N).
    #[arg(long, default_value_t = 10)]
    pub runs: u32,
    /// Report only modes at most this many times as long as the shortest (default: all,
    /// as in the paper).
    #[arg(long)]
    pub max_cost_ratio: Option<f64>,
    /// Wall-clock limit of each run in seconds (overrides the files').
    #[arg(long)]
    pub time_limit: Option<f64>,
    /// Write the table as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Worker threads (default: all cores, or `RAYON_NUM_THREADS`); the modes found do
    /// not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
}

/// `pathmodes bench stability`.
#[derive(Debug, clap::Args)]
pub struct BenchStabilityArgs {
    /// Problem files (TOML); with or instead of `--problems`.
    pub files: Vec<PathBuf>,
    /// MotionBenchMaker problems: `<scenario>/sceneNNNN.yaml` + `requestNNNN.yaml` (with
    /// `--robot`).
    #[arg(long)]
    pub problems: Option<PathBuf>,
    /// The robot's folder for `--problems`: its URDF and SRDF.
    #[arg(long)]
    pub robot: Option<PathBuf>,
    /// Seeds 1..=K per problem.
    #[arg(long, default_value_t = 5)]
    pub seeds: u64,
    /// Problems per scenario of `--problems` (the first N by number; default: all).
    #[arg(long)]
    pub per_scenario: Option<usize>,
    /// Wall-clock limit of each run in seconds.
    #[arg(long, default_value_t = 30.0)]
    pub time_limit: f64,
    /// Collision model of the robot (see `bench mbm --model`).
    #[arg(long)]
    pub model: Option<String>,
    /// Set any `[planner]` key of every problem, as `run --planner` does (repeatable).
    #[arg(long, value_name = "KEY=VALUE")]
    pub planner: Vec<String>,
    /// Write the report as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Worker threads (default: all cores).
    #[arg(long)]
    pub threads: Option<usize>,
}
