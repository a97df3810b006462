//! Command-line arguments (clap derive).

use crate::bench::BenchCommand;
use clap::{Parser, Subcommand};
use pathmodes::io::mcap::McapProfile;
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
    /// Draw a result (the JSON of `run --json`) as SVG and/or PNG.
    Render(RenderArgs),
    /// Show a URDF robot: links, joints, limits, collision geometry; with `--q`, the
    /// world pose of every link.
    Inspect(InspectArgs),
    /// Benchmarks.
    // Their arguments and code live apart from the user commands, in `bench/`.
    Bench {
        /// Which benchmark.
        #[command(subcommand)]
        which: BenchCommand,
    },
}

/// `pathmodes run`.
#[derive(Debug, clap::Args)]
pub struct RunArgs {
    /// Problem file (TOML); optional when the problem is given by `--urdf`, `--scene` and
    /// `--request`.
    #[arg(required_unless_present = "urdf", conflicts_with = "urdf")]
    pub file: Option<PathBuf>,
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
    /// Set any `[planner]` key, as in a problem file: `--planner delta_fraction=0.2`
    /// (repeatable; the value is TOML; applied after the file's and before the flags above).
    #[arg(long, value_name = "KEY=VALUE")]
    pub planner: Vec<String>,
    /// Write the result as JSON to this file.
    #[arg(long)]
    pub json: Option<PathBuf>,
    /// Write the result as MCAP to this file (channels: see docs/mcap.md).
    #[arg(long)]
    pub mcap: Option<PathBuf>,
    /// MCAP profile: `default` (JSON channels with JSON schemas, for Foxglove and
    /// `compress`) or `ros2` (CDR messages with `ros2msg` schemas: JointTrajectory, Path,
    /// MarkerArray, DisplayTrajectory; see docs/mcap.md, "ROS 2 MCAP").
    #[arg(long, value_enum, default_value_t = McapProfile::Default, requires = "mcap")]
    pub mcap_profile: McapProfile,
    /// Draw the result as SVG to this file.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Draw the result as PNG to this file.
    #[arg(long)]
    pub png: Option<PathBuf>,
    /// Worker threads (default: all cores, or `RAYON_NUM_THREADS`); the modes found do
    /// not depend on it.
    #[arg(long)]
    pub threads: Option<usize>,
    /// An arm problem from MoveIt files instead of a problem file: the robot's URDF.
    #[arg(long, requires_all = ["scene", "request"])]
    pub urdf: Option<PathBuf>,
    /// The robot's SRDF (planning groups, allowed collisions); with `--urdf`.
    #[arg(long, requires = "urdf")]
    pub srdf: Option<PathBuf>,
    /// MoveIt planning scene (YAML): the obstacles; with `--urdf`.
    #[arg(long, requires = "urdf")]
    pub scene: Option<PathBuf>,
    /// MoveIt motion-plan request (YAML): start joint state and goal joint constraints;
    /// with `--urdf`.
    #[arg(long, requires = "urdf")]
    pub request: Option<PathBuf>,
    /// Planning group (default: the request's `group_name`); with `--urdf`.
    #[arg(long, requires = "urdf")]
    pub group: Option<String>,
    /// Collision model of the robot: `convex-parts`, `convex`, `exact`, `spheres` (search and return on it alone); with `--urdf`. Default: spheres certified on convex-parts when a spherized URDF is beside the URDF, else convex-parts.
    #[arg(long, requires = "urdf")]
    pub model: Option<String>,
}

/// `pathmodes export`.
#[derive(Debug, clap::Args)]
pub struct ExportArgs {
    /// A result file written by `pathmodes run --json`.
    pub result: PathBuf,
    /// The MCAP file to write.
    #[arg(long)]
    pub mcap: PathBuf,
    /// MCAP profile: `default` (JSON channels with JSON schemas, for Foxglove and
    /// `compress`) or `ros2` (CDR messages with `ros2msg` schemas: JointTrajectory, Path,
    /// MarkerArray, DisplayTrajectory; see docs/mcap.md, "ROS 2 MCAP").
    #[arg(long, value_enum, default_value_t = McapProfile::Default)]
    pub mcap_profile: McapProfile,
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
    /// MCAP profile: `default` (JSON channels with JSON schemas, for Foxglove and
    /// `compress`) or `ros2` (CDR messages with `ros2msg` schemas: JointTrajectory, Path,
    /// MarkerArray, DisplayTrajectory; see docs/mcap.md, "ROS 2 MCAP").
    #[arg(long, value_enum, default_value_t = McapProfile::Default, requires = "mcap")]
    pub mcap_profile: McapProfile,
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

/// `pathmodes render`.
#[derive(Debug, clap::Args)]
#[command(group(clap::ArgGroup::new("pictures").required(true).multiple(true).args(["svg", "png"])))]
pub struct RenderArgs {
    /// A result file (JSON written by `pathmodes run --json`).
    pub result: PathBuf,
    /// Write the picture as SVG to this file.
    #[arg(long)]
    pub svg: Option<PathBuf>,
    /// Write the picture as PNG to this file.
    #[arg(long)]
    pub png: Option<PathBuf>,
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
    fn run_takes_moveit_files_instead_of_a_problem_file() {
        let cli = Cli::try_parse_from([
            "pathmodes",
            "run",
            "--urdf",
            "r.urdf",
            "--scene",
            "s.yaml",
            "--request",
            "q.yaml",
            "--group",
            "arm",
            "--seed",
            "3",
        ])
        .unwrap();
        let Some(Command::Run(args)) = cli.command else {
            panic!("expected run")
        };
        assert_eq!(args.file, None);
        assert_eq!(args.urdf.unwrap(), PathBuf::from("r.urdf"));
        assert_eq!(args.group.as_deref(), Some("arm"));
        assert_eq!(args.seed, Some(3));
        // A problem file or a URDF, not neither, not both; a URDF needs scene and request.
        assert!(Cli::try_parse_from(["pathmodes", "run"]).is_err());
        assert!(Cli::try_parse_from(["pathmodes", "run", "--urdf", "r.urdf"]).is_err());
        assert!(
            Cli::try_parse_from([
                "pathmodes",
                "run",
                "w.toml",
                "--urdf",
                "r.urdf",
                "--scene",
                "s",
                "--request",
                "q"
            ])
            .is_err()
        );
    }

    #[test]
    fn parses_bench_mbm() {
        let cli = Cli::try_parse_from([
            "pathmodes",
            "bench",
            "mbm",
            "--robot",
            "panda",
            "--problems",
            "mbm/panda",
            "--per-scenario",
            "2",
            "--json",
            "o.json",
        ])
        .unwrap();
        let Some(Command::Bench {
            which: BenchCommand::Mbm(args),
        }) = cli.command
        else {
            panic!("expected bench mbm")
        };
        assert_eq!(args.per_scenario, Some(2));
        assert_eq!(args.time_limit, 1.0);
        assert!(Cli::try_parse_from(["pathmodes", "bench", "mbm", "--robot", "r"]).is_err());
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
    fn parses_render_and_needs_a_picture() {
        let cli = Cli::try_parse_from(["pathmodes", "render", "r.json", "--png", "r.png"]).unwrap();
        let Some(Command::Render(args)) = cli.command else {
            panic!("expected render")
        };
        assert_eq!(args.png.unwrap(), PathBuf::from("r.png"));
        assert!(args.svg.is_none());
        assert!(Cli::try_parse_from(["pathmodes", "render", "r.json"]).is_err());
        let run = Cli::try_parse_from(["pathmodes", "run", "w.toml", "--svg", "w.svg"]).unwrap();
        let Some(Command::Run(args)) = run.command else {
            panic!("expected run")
        };
        assert_eq!(args.svg.unwrap(), PathBuf::from("w.svg"));
    }

    #[test]
    fn rejects_unknown_flags() {
        assert!(Cli::try_parse_from(["pathmodes", "run", "w.toml", "--fast"]).is_err());
    }
}
