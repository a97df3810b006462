//! One file per subcommand.

mod bench_mbm;
mod bench_paper;
mod bench_recall;
mod bench_roadmap;
mod compress;
mod export;
mod inspect;
mod recall_world;
mod render;
mod report;
mod result_file;
mod run;
mod threads;
mod verify;

use crate::cli::{BenchCommand, Cli, Command};

/// Run the command the user asked for.
pub fn dispatch(cli: Cli) -> anyhow::Result<()> {
    let quiet = cli.quiet;
    match cli.command {
        None => run::demo(quiet),
        Some(Command::Run(args)) => {
            threads::use_threads(args.threads)?;
            run::run(args, quiet)
        }
        Some(Command::Verify(args)) => verify::verify(args),
        Some(Command::Export(args)) => export::export(args),
        Some(Command::Compress(args)) => compress::compress(args),
        Some(Command::Render(args)) => render::render(args),
        Some(Command::Inspect(args)) => inspect::inspect(args),
        Some(Command::Bench {
            which: BenchCommand::Paper(args),
        }) => {
            threads::use_threads(args.threads)?;
            bench_paper::bench_paper(args, quiet)
        }
        Some(Command::Bench {
            which: BenchCommand::Roadmap(args),
        }) => {
            threads::use_threads(args.threads)?;
            bench_roadmap::bench_roadmap(args)
        }
        Some(Command::Bench {
            which: BenchCommand::Mbm(args),
        }) => {
            threads::use_threads(args.threads)?;
            bench_mbm::bench_mbm(args)
        }
        Some(Command::Bench {
            which: BenchCommand::Recall(args),
        }) => {
            threads::use_threads(args.threads)?;
            bench_recall::bench_recall(args, quiet)
        }
    }
}
