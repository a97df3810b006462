//! The `pathmodes` command-line tool: a thin shell over the library.

mod bench;
mod cli;
mod commands;
mod interrupt;
mod progress;

use clap::Parser;

fn main() {
    let cli = match cli::Cli::try_parse() {
        Ok(cli) => cli,
        Err(e) => {
            let code = if e.use_stderr() { 2 } else { 0 };
            let _ = e.print();
            std::process::exit(code);
        }
    };
    if let Err(e) = commands::dispatch(cli) {
        eprintln!("Error: {e:#}");
        let code = e
            .downcast_ref::<pathmodes::Error>()
            .map_or(1, pathmodes::Error::exit_code);
        std::process::exit(code);
    }
}
