//! Command-line arguments (clap derive).

use clap::{Parser, Subcommand};
use std::path::PathBuf;

/// Find all the locally optimal, topologically distinct paths (modes) from a start to a
/// goal. With no command, runs the default demo (the paper's punctured sphere).
#[derive(Debug, Parser)]
#[command(name = "pathmodes", version, about)]
pub struct Cli {
    /// What to do (default: a demo run on the punctured sphere).
    #[command(subcommand)]
    pub command: Option<Command>,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Estimate the modes of a problem file and print them.
    Run(RunArgs),
    /// Benchmarks.
    Bench {
        /// Which benchmark.
        #[command(subcommand)]
        which: BenchCommand,
    },
}

/// `pathmodes run`.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// Problem file (TOML).
    pub file: PathBuf,
    /// Seed of the random number generator (overrides the file's).
    #[arg(long)]
    pub seed: Option<u64>,
    /// Wall-clock limit in seconds (overrides the file's).
    #[arg(long)]
    pub time_limit: Option<f64>,
    /// Report only modes at most this many times as long as the shortest (overrides the
    /// file's `planner.max_cost_ratio`).
    #[arg(long)]
    pub max_cost_ratio: Option<f64>,
    /// Write the result as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Worker threads (default: all cores, or `RAYON_NUM_THREADS`); the modes found do
    /// not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
}

/// `pathmodes bench ...`.
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Run the paper's four surfaces and print its table beside ours.
    Paper(BenchPaperArgs),
    /// Time the sparse roadmap alone to M consecutive failures, the first path
    /// (RRT-Connect) and its simplified length, for comparisons with other planners.
    Roadmap(BenchRoadmapArgs),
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
    /// Write the table as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Worker threads (default: all cores, or `RAYON_NUM_THREADS`); the modes found do
    /// not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn parses_run_with_flags() {
        let cli = Cli::try_parse_from([
            "pathmodes",
            "run",
            "w.toml",
            "--seed",
            "7",
            "--time-limit",
            "2.5",
            "--json",
            "o.json",
        ])
        .unwrap();
        let Some(Command::Run(args)) = cli.command else {
            panic!("expected run")
        };
        assert_eq!(args.seed, Some(7));
        assert_eq!(args.time_limit, Some(2.5));
        assert_eq!(args.json.unwrap(), PathBuf::from("o.json"));
    }

    #[test]
    fn parses_bench_paper_default_runs() {
        let cli = Cli::try_parse_from(["pathmodes", "bench", "paper"]).unwrap();
        let Some(Command::Bench {
            which: BenchCommand::Paper(args),
        }) = cli.command
        else {
            panic!("expected bench paper")
        };
        assert_eq!(args.runs, 10);
    }

    #[test]
    fn parses_bench_roadmap_and_threads() {
        let cli = Cli::try_parse_from([
            "pathmodes",
            "bench",
            "roadmap",
            "w.toml",
            "--max-failures",
            "1000",
            "--runs",
            "3",
            "--threads",
            "2",
        ])
        .unwrap();
        let Some(Command::Bench {
            which: BenchCommand::Roadmap(args),
        }) = cli.command
        else {
            panic!("expected bench roadmap")
        };
        assert_eq!(args.max_failures, Some(1000));
        assert_eq!((args.runs, args.seed, args.threads), (3, 1, Some(2)));
        let cli = Cli::try_parse_from(["pathmodes", "run", "w.toml", "--threads", "1"]).unwrap();
        let Some(Command::Run(args)) = cli.command else {
            panic!("expected run")
        };
        assert_eq!(args.threads, Some(1));
    }

    #[test]
    fn no_arguments_is_the_demo() {
        assert!(
            Cli::try_parse_from(["pathmodes"])
                .unwrap()
                .command
                .is_none()
        );
    }

    #[test]
    fn rejects_unknown_flags() {
        assert!(Cli::try_parse_from(["pathmodes", "run", "w.toml", "--fast"]).is_err());
    }
}
