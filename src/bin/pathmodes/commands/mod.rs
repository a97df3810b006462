//! One file per subcommand.

mod bench_paper;
mod compress;
mod export;
mod report;
mod run;
mod verify;

use crate::cli::{BenchCommand, Cli, Command};

/// Run the command the user asked for.
pub fn dispatch(cli: Cli) -> anyhow::Result<()> {
    let quiet = cli.quiet;
    match cli.command {
        None => run::demo(quiet),
        Some(Command::Run(args)) => run::run(args, quiet),
        Some(Command::Verify(args)) => verify::verify(args),
        Some(Command::Export(args)) => export::export(args),
        Some(Command::Compress(args)) => compress::compress(args),
        Some(Command::Bench {
            which: BenchCommand::Paper(args),
        }) => bench_paper::bench_paper(args, quiet),
    }
}
