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
    /// No progress bars on stderr (they are also hidden when stderr is not a terminal).
    #[arg(long, global = true)]
    pub quiet: bool,
}

/// The subcommands.
#[derive(Debug, Subcommand)]
pub enum Command {
    /// Estimate the modes of a problem file and print them.
    Run(RunArgs),
    /// Check a run's modes against the taut-path ground truth of its plane problem.
    Verify(VerifyArgs),
    /// Write a result (`run --json` output) as an MCAP file.
    Export(ExportArgs),
    /// Compress a database of recorded paths into its modes.
    Compress(CompressArgs),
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
    /// Write the result as MCAP to this file (channels: see the README's "MCAP export").
    #[arg(long)]
    pub mcap: Option<PathBuf>,
}

/// `pathmodes export`.
#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// A result file written by `pathmodes run --json`.
    pub result: PathBuf,
    /// The MCAP file to write.
    #[arg(long)]
    pub mcap: PathBuf,
}

/// `pathmodes compress`.
#[derive(Debug, clap::Args)]
pub struct CompressArgs {
    /// The path database: JSON lines (`{"states": [[...], ...]}` per line) or an MCAP file
    /// written by `pathmodes`.
    pub input: PathBuf,
    /// The problem file the paths belong to (TOML).
    #[arg(long)]
    pub problem: PathBuf,
    /// Write the modes, the membership of every path and the compression ratio as JSON.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write the modes as MCAP.
    #[arg(long)]
    pub mcap: Option<PathBuf>,
}

/// `pathmodes verify`.
#[derive(Debug, clap::Args)]
pub struct VerifyArgs {
    /// Result file of `pathmodes run --json`.
    pub result: PathBuf,
    /// The problem file the result was computed from.
    #[arg(long)]
    pub problem: PathBuf,
    /// Write the comparison as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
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
    /// Wall-clock limit of each run in seconds (overrides the files').
    #[arg(long)]
    pub time_limit: Option<f64>,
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
    fn parses_export_and_compress() {
        let cli =
            Cli::try_parse_from(["pathmodes", "export", "r.json", "--mcap", "r.mcap"]).unwrap();
        let Some(Command::Export(args)) = cli.command else {
            panic!("expected export")
        };
        assert_eq!(args.mcap, PathBuf::from("r.mcap"));
        let cli = Cli::try_parse_from([
            "pathmodes",
            "compress",
            "db.jsonl",
            "--problem",
            "w.toml",
            "--json",
            "c.json",
        ])
        .unwrap();
        let Some(Command::Compress(args)) = cli.command else {
            panic!("expected compress")
        };
        assert_eq!(args.problem, PathBuf::from("w.toml"));
        assert!(args.mcap.is_none());
        assert!(Cli::try_parse_from(["pathmodes", "compress", "db.jsonl"]).is_err());
        assert!(Cli::try_parse_from(["pathmodes", "export", "r.json"]).is_err());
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
    fn parses_verify() {
        let cli =
            Cli::try_parse_from(["pathmodes", "verify", "r.json", "--problem", "p.toml"]).unwrap();
        let Some(Command::Verify(args)) = cli.command else {
            panic!("expected verify")
        };
        assert_eq!(args.problem, PathBuf::from("p.toml"));
        assert!(Cli::try_parse_from(["pathmodes", "verify", "r.json"]).is_err());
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
    fn quiet_is_accepted_before_and_after_the_command() {
        for args in [
            &["pathmodes", "--quiet", "run", "w.toml"][..],
            &["pathmodes", "run", "w.toml", "--quiet"][..],
            &["pathmodes", "bench", "paper", "--quiet"][..],
        ] {
            assert!(Cli::try_parse_from(args).unwrap().quiet, "{args:?}");
        }
        assert!(
            !Cli::try_parse_from(["pathmodes", "run", "w.toml"])
                .unwrap()
                .quiet
        );
    }

    #[test]
    fn rejects_unknown_flags() {
        assert!(Cli::try_parse_from(["pathmodes", "run", "w.toml", "--fast"]).is_err());
    }
}
