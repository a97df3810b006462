//! Pictures of results: [`render`] draws a [`ModeSet`] (with its scene) as a
//! [`Picture`], which writes itself as SVG or PNG.
//!
//! - Surfaces (sphere, torus, Möbius strip, Klein bottle): the embedded surface in an
//!   oblique 3-D view, holes in grey, start green, goal red, each mode in its own colour.
//! - The plane and SE(2): a top view with the obstacles (and body footprints in SE(2)).
//! - SE(3) and arms: the modes' 3-D points over the obstacles, in the same oblique view.

mod footprint;
mod legend;
mod output;
mod painter;
pub mod palette;
mod picture;
mod points3d;
mod projection;
mod surface;
mod tessellate;
mod top_view;

pub use picture::{Anchor, Item, Paint, Picture};
pub use projection::{Projected, View, Viewport};

use crate::error::{Error, Result};
use crate::modes::ModeSet;

/// The picture of a result. The result must carry its `scene` (results written by
/// `pathmodes run` do).
pub fn render(set: &ModeSet) -> Result<Picture> {
    let scene = set.scene.as_ref().ok_or_else(|| Error::Render {
        message: "the result has no \"scene\" (obstacles, start, goal): write it again with `pathmodes run --json`".into(),
    })?;
    let kind = scene
        .space
        .as_ref()
        .map(|s| s.kind())
        .unwrap_or(set.space.as_str());
    if let Some(spec) = &scene.space
        && let Some(surface) = surface::Surface::from_spec(spec)?
    {
        return Ok(surface::picture(set, scene, &surface));
    }
    Ok(match kind {
        "plane" | "se2" => top_view::picture(set, scene),
        "sphere" | "torus" | "mobius" | "klein" => {
            return Err(Error::Render {
                message: format!("the result's scene has no [space] table for its {kind}"),
            });
        }
        _ => points3d::picture(set, scene),
    })
}
