//! The benchmark commands, `pathmodes bench ...`: one file per benchmark, apart from the
//! user commands in `commands/` (they share its run helpers).

mod args;
mod mbm;
mod paper;
mod recall;
mod recall_world;
mod roadmap;
mod stability;

pub use args::BenchCommand;

use crate::commands::use_threads;

/// Run the benchmark the user asked for.
pub fn dispatch(which: BenchCommand, quiet: bool) -> anyhow::Result<()> {
    match which {
        BenchCommand::Paper(args) => {
            use_threads(args.threads)?;
            paper::bench_paper(args, quiet)
        }
        BenchCommand::Roadmap(args) => {
            use_threads(args.threads)?;
            roadmap::bench_roadmap(args)
        }
        BenchCommand::Mbm(args) => {
            use_threads(args.threads)?;
            mbm::bench_mbm(args)
        }
        BenchCommand::Recall(args) => {
            use_threads(args.threads)?;
            recall::bench_recall(args, quiet)
        }
        BenchCommand::Stability(args) => {
            use_threads(args.threads)?;
            stability::bench_stability(args)
        }
    }
}
