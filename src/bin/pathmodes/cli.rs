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
    /// Show a URDF robot: links, joints, limits, collision geometry; with `--q`, the
    /// world pose of every link.
    Inspect(InspectArgs),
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
}

/// `pathmodes inspect`.
#[derive(Debug, clap::Args)]
pub struct InspectArgs {
    /// The robot (URDF file).
    pub urdf: PathBuf,
    /// Joint values, comma-separated, one per movable joint (revolute, continuous,
    /// prismatic; not fixed, not mimic) in URDF file order, the order `inspect` lists.
    #[arg(long, allow_hyphen_values = true)]
    pub q: Option<String>,
    /// Print JSON instead of text.
    #[arg(long)]
    pub json: bool,
}

/// `pathmodes bench ...`.
#[derive(Debug, Subcommand)]
pub enum BenchCommand {
    /// Run the paper's four surfaces and print its table beside ours.
    Paper(BenchPaperArgs),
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
    fn parses_inspect_with_negative_q() {
        let cli =
            Cli::try_parse_from(["pathmodes", "inspect", "r.urdf", "--q", "-0.5,1", "--json"])
                .unwrap();
        let Some(Command::Inspect(args)) = cli.command else {
            panic!("expected inspect")
        };
        assert_eq!(args.q.as_deref(), Some("-0.5,1"));
        assert!(args.json);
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
