//! `pathmodes render RESULT.json --svg OUT --png OUT`, and the pictures of `run`.

use crate::cli::RenderArgs;
use pathmodes::ModeSet;
use pathmodes::io::write_atomic;
use std::path::Path;

/// `pathmodes render`.
pub fn render(args: RenderArgs) -> anyhow::Result<()> {
    let set = super::result_file::read_result(&args.result)?;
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
