//! One file per subcommand (the benchmarks are in `bench/`).

mod compress;
mod export;
mod inspect;
mod render;
mod report;
mod result_file;
mod run;
pub(crate) use run::set_planner_keys;
mod threads;
mod verify;

pub use run::estimate;
pub use threads::use_threads;

use crate::cli::{Cli, Command};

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
        Some(Command::Bench { which }) => crate::bench::dispatch(which, quiet),
    }
}
