//! [`Picture`]: a flat list of two-dimensional drawing items in pixel coordinates,
//! painted in order (the three-dimensional views sort their items by depth first).

use super::palette::Rgb;

/// A colour with an opacity in `[0, 1]`.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct Paint {
    /// The colour.
    pub rgb: Rgb,
    /// Opacity, 1 for opaque.
    pub alpha: f64,
}

impl Paint {
    /// An opaque colour.
    pub fn solid(rgb: Rgb) -> Self {
        Self { rgb, alpha: 1.0 }
    }

    /// A colour with opacity `alpha`.
    pub fn translucent(rgb: Rgb, alpha: f64) -> Self {
        Self { rgb, alpha }
    }
}

/// How a text is placed relative to its anchor point (vertically centred).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum Anchor {
    /// The text starts at the point.
    Left,
    /// The text is centred on the point.
    Centre,
}

/// One thing to paint. Coordinates are pixels, x to the right and y down.
#[derive(Clone, Debug, PartialEq)]
pub enum Item {
    /// A filled polygon with an optional outline (colour, width).
    Polygon {
        /// Corners in order.
        points: Vec<[f64; 2]>,
        /// Fill.
        fill: Paint,
        /// Outline colour and width.
        stroke: Option<(Paint, f64)>,
    },
    /// An open polyline.
    Line {
        /// Points in order.
        points: Vec<[f64; 2]>,
        /// Colour.
        paint: Paint,
        /// Width in pixels.
        width: f64,
    },
    /// A filled disc with an optional outline.
    Disc {
        /// Centre.
        centre: [f64; 2],
        /// Radius in pixels.
        radius: f64,
        /// Fill.
        fill: Paint,
        /// Outline colour and width.
        stroke: Option<(Paint, f64)>,
    },
    /// A line of text.
    Text {
        /// Anchor point.
        at: [f64; 2],
        /// The text.
        text: String,
        /// Font size in pixels.
        size: f64,
        /// Colour.
        paint: Paint,
        /// Placement relative to `at`.
        anchor: Anchor,
    },
}

/// A picture: its size in pixels and the items painted in order over a white
/// background.
#[derive(Clone, Debug, Default, PartialEq)]
pub struct Picture {
    /// Width in pixels.
    pub width: u32,
    /// Height in pixels.
    pub height: u32,
    /// Items, back to front.
    pub items: Vec<Item>,
}

impl Picture {
    /// An empty picture of the given size.
    pub fn new(width: u32, height: u32) -> Self {
        Self {
            width,
            height,
            items: Vec::new(),
        }
    }

    /// Paint `item` over everything so far.
    pub fn push(&mut self, item: Item) {
        self.items.push(item);
    }
}
