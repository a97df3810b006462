//! One file per subcommand.

mod bench_paper;
mod bench_roadmap;
mod report;
mod run;
mod threads;

use crate::cli::{BenchCommand, Cli, Command};

/// Run the command the user asked for.
pub fn dispatch(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        None => run::demo(),
        Some(Command::Run(args)) => {
            threads::use_threads(args.threads)?;
            run::run(args)
        }
        Some(Command::Bench {
            which: BenchCommand::Paper(args),
        }) => {
            threads::use_threads(args.threads)?;
            bench_paper::bench_paper(args)
        }
        Some(Command::Bench {
            which: BenchCommand::Roadmap(args),
        }) => {
            threads::use_threads(args.threads)?;
            bench_roadmap::bench_roadmap(args)
        }
    }
}
