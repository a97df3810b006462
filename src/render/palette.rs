//! Colours of pictures: one colour per mode from a colour-blind-friendly palette, and
//! the fixed colours of start, goal, obstacles and surfaces.

/// A colour as red, green, blue bytes.
pub type Rgb = [u8; 3];

/// Mode colours: the Okabe–Ito palette (distinguishable with the common colour-vision
/// deficiencies), ordered so that the first modes avoid the start's green and the goal's
/// red.
pub const MODE_COLOURS: [Rgb; 8] = [
    [0x00, 0x72, 0xb2], // blue
    [0xe6, 0x9f, 0x00], // orange
    [0xcc, 0x79, 0xa7], // reddish purple
    [0x56, 0xb4, 0xe9], // sky blue
    [0xd5, 0x5e, 0x00], // vermillion
    [0x00, 0x9e, 0x73], // bluish green
    [0x00, 0x00, 0x00], // black
    [0xf0, 0xe4, 0x42], // yellow
];

/// The start marker.
pub const START: Rgb = [0x2c, 0xa0, 0x2c];
/// The goal marker.
pub const GOAL: Rgb = [0xd6, 0x27, 0x28];
/// Holes and obstacles.
pub const OBSTACLE: Rgb = [0x8c, 0x8c, 0x8c];
/// The surface the modes lie on.
pub const SURFACE: Rgb = [0xe8, 0xe2, 0xd4];
/// Outlines and text.
pub const INK: Rgb = [0x30, 0x30, 0x30];
/// The picture's background.
pub const BACKGROUND: Rgb = [0xff, 0xff, 0xff];

/// The colour of mode `index` (0-based); the palette repeats after eight modes.
///
/// ```
/// use pathmodes::render::palette::{MODE_COLOURS, mode_colour};
/// assert_eq!(mode_colour(0), MODE_COLOURS[0]);
/// assert_eq!(mode_colour(9), MODE_COLOURS[1]);
/// ```
pub fn mode_colour(index: usize) -> Rgb {
    MODE_COLOURS[index % MODE_COLOURS.len()]
}

/// The line width (pixels) of mode `index` of `count`: the first (cheapest) mode widest,
/// so that where modes share a stretch of path the earlier ones show on both sides of
/// the later ones drawn over them.
///
/// ```
/// use pathmodes::render::palette::mode_width;
/// assert_eq!(mode_width(0, 1), 3.0);
/// assert!(mode_width(0, 3) > mode_width(1, 3) && mode_width(1, 3) > mode_width(2, 3));
/// assert_eq!(mode_width(2, 3), 2.5);
/// ```
pub fn mode_width(index: usize, count: usize) -> f64 {
    if count <= 1 {
        return 3.0;
    }
    let rest = (count - 1 - index.min(count - 1)) as f64 / (count - 1) as f64;
    2.5 + 2.5 * rest
}

/// `colour` lit with `intensity` (0 black, 1 itself; above 1 towards white).
///
/// ```
/// use pathmodes::render::palette::shade;
/// assert_eq!(shade([200, 100, 0], 0.5), [100, 50, 0]);
/// assert_eq!(shade([200, 100, 0], 2.0), [255, 255, 255]);
/// ```
pub fn shade(colour: Rgb, intensity: f64) -> Rgb {
    let i = intensity.max(0.0);
    colour.map(|c| {
        let c = c as f64;
        let v = if i <= 1.0 {
            c * i
        } else {
            c + (255.0 - c) * (i - 1.0)
        };
        v.round().clamp(0.0, 255.0) as u8
    })
}

/// `a` mixed with `b`: `t = 0` gives `a`, `t = 1` gives `b`.
pub fn mix(a: Rgb, b: Rgb, t: f64) -> Rgb {
    let t = t.clamp(0.0, 1.0);
    [0, 1, 2].map(|k| (a[k] as f64 * (1.0 - t) + b[k] as f64 * t).round() as u8)
}

/// `#rrggbb`, as SVG writes colours.
///
/// ```
/// assert_eq!(pathmodes::render::palette::hex([0, 0x72, 0xb2]), "#0072B2");
/// ```
pub fn hex(c: Rgb) -> String {
    format!("#{:02X}{:02X}{:02X}", c[0], c[1], c[2])
}
