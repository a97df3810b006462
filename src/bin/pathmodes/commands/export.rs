//! `pathmodes export RESULT.json --mcap OUT`.

use crate::cli::ExportArgs;
use pathmodes::io::mcap::write_mcap;

/// `pathmodes export`.
pub fn export(args: ExportArgs) -> anyhow::Result<()> {
    let set = super::result_file::read_result(&args.result)?;
    write_mcap(&set, &args.mcap)?;
    println!(
        "{}: {} modes written to {}",
        set.problem,
        set.modes.len(),
        args.mcap.display()
    );
    Ok(())
}
