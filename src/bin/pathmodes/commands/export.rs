//! `pathmodes export RESULT.json --mcap OUT`.

use crate::cli::ExportArgs;
use pathmodes::io::mcap::write_mcap_profile;

/// `pathmodes export`.
pub fn export(args: ExportArgs) -> anyhow::Result<()> {
    let set = super::result_file::read_result(&args.result)?;
    write_mcap_profile(&set, &args.mcap, args.mcap_profile)?;
    println!(
        "{}: {} modes written to {}",
        set.problem,
        set.modes.len(),
        args.mcap.display()
    );
    Ok(())
}
