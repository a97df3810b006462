//! `pathmodes render RESULT.json --svg OUT --png OUT`, and the pictures of `run`.

use crate::cli::RenderArgs;
use pathmodes::ModeSet;
use pathmodes::io::write_atomic;
use std::path::Path;

/// `pathmodes render`.
pub fn render(args: RenderArgs) -> anyhow::Result<()> {
    let text = std::fs::read_to_string(&args.result).map_err(|source| pathmodes::Error::Io {
        path: args.result.clone(),
        source,
    })?;
    let set: ModeSet = serde_json::from_str(&text).map_err(|e| pathmodes::Error::Parse {
        path: args.result.clone(),
        message: format!("not a pathmodes result: {e}"),
    })?;
    write_pictures(&set, args.svg.as_deref(), args.png.as_deref())
}

/// Draw `set` and write it to each picture file asked for (atomically: a reader sees the
/// old file or the whole new one).
pub fn write_pictures(set: &ModeSet, svg: Option<&Path>, png: Option<&Path>) -> anyhow::Result<()> {
    if svg.is_none() && png.is_none() {
        return Ok(());
    }
    let picture = pathmodes::render::render(set)?;
    if let Some(out) = svg {
        write_atomic(out, picture.to_svg()?.as_bytes())?;
    }
    if let Some(out) = png {
        write_atomic(out, &picture.to_png()?)?;
    }
    Ok(())
}
