//! `pathmodes export RESULT.json --mcap OUT`.

use crate::cli::ExportArgs;
use pathmodes::ModeSet;
use pathmodes::io::mcap::write_mcap;

/// `pathmodes export`.
pub fn export(args: ExportArgs) -> anyhow::Result<()> {
    let text = std::fs::read_to_string(&args.result).map_err(|source| pathmodes::Error::Io {
        path: args.result.clone(),
        source,
    })?;
    let set: ModeSet = serde_json::from_str(&text).map_err(|e| pathmodes::Error::Parse {
        path: args.result.clone(),
        message: format!("not a pathmodes result: {e}"),
    })?;
    write_mcap(&set, &args.mcap)?;
    println!(
        "{}: {} modes written to {}",
        set.problem,
        set.modes.len(),
        args.mcap.display()
    );
    Ok(())
}
