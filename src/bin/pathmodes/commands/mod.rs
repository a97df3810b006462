//! One file per subcommand.

mod bench_mbm;
mod bench_paper;
mod inspect;
mod report;
mod run;

use crate::cli::{BenchCommand, Cli, Command};

/// Run the command the user asked for.
pub fn dispatch(cli: Cli) -> anyhow::Result<()> {
    match cli.command {
        None => run::demo(),
        Some(Command::Run(args)) => run::run(args),
        Some(Command::Inspect(args)) => inspect::inspect(args),
        Some(Command::Bench {
            which: BenchCommand::Paper(args),
        }) => bench_paper::bench_paper(args),
        Some(Command::Bench {
            which: BenchCommand::Mbm(args),
        }) => bench_mbm::bench_mbm(args),
    }
}
