//! Painting a [`Picture`] with plotters: an SVG document, or an RGB bitmap encoded as PNG.
//!
//! Both paint at a multiple of the picture's size: the SVG so that plotters' whole-pixel
//! coordinates still draw smooth curves (the document keeps the picture's size and
//! scales through its `viewBox`), the bitmap so that averaging blocks of pixels
//! anti-aliases edges (plotters' bitmap backend does not).

use super::picture::{Anchor, Item, Paint, Picture};
use crate::error::{Error, Result};
use plotters::backend::{BitMapBackend, DrawingBackend, SVGBackend};
use plotters::prelude::*;
use plotters::style::text_anchor::{HPos, Pos, VPos};
use std::sync::Once;

/// The font of text in bitmaps (BSD-licensed Go font, bundled: no system fonts needed).
const FONT: &[u8] = include_bytes!("../../assets/fonts/Go-Regular.ttf");
/// Family name the font is registered under (also what SVG viewers are asked for).
const FAMILY: &str = "sans-serif";
/// SVG coordinates per picture pixel.
const SVG_SCALE: u32 = 4;
/// Bitmap pixels per picture pixel (each side), averaged down.
const PNG_SCALE: u32 = 3;

fn register_font() -> Result<()> {
    static ONCE: Once = Once::new();
    let mut ok = true;
    ONCE.call_once(|| {
        ok = plotters::style::register_font(FAMILY, FontStyle::Normal, FONT).is_ok();
    });
    if ok {
        Ok(())
    } else {
        Err(draw_error("the bundled font does not load"))
    }
}

fn draw_error(message: impl std::fmt::Display) -> Error {
    Error::Draw {
        message: message.to_string(),
    }
}

impl Picture {
    /// The picture as an SVG document.
    pub fn to_svg(&self) -> Result<String> {
        register_font()?;
        let size = (self.width * SVG_SCALE, self.height * SVG_SCALE);
        let mut text = String::new();
        {
            let backend = SVGBackend::with_string(&mut text, size);
            paint(self, backend, SVG_SCALE as f64)?;
        }
        // Show the document at the picture's size; the viewBox keeps the fine coordinates.
        let header = format!("width=\"{}\" height=\"{}\"", size.0, size.1);
        let shown = format!("width=\"{}\" height=\"{}\"", self.width, self.height);
        Ok(text.replacen(&header, &shown, 1))
    }

    /// The picture as a PNG file (8-bit RGB).
    pub fn to_png(&self) -> Result<Vec<u8>> {
        register_font()?;
        let k = PNG_SCALE;
        let (w, h) = (self.width * k, self.height * k);
        let mut big = vec![0u8; (w * h * 3) as usize];
        {
            let backend = BitMapBackend::with_buffer(&mut big, (w, h));
            paint(self, backend, k as f64)?;
        }
        let small = downsample(&big, self.width, self.height, k);
        let mut bytes = Vec::new();
        {
            let mut encoder = png::Encoder::new(&mut bytes, self.width, self.height);
            encoder.set_color(png::ColorType::Rgb);
            encoder.set_depth(png::BitDepth::Eight);
            encoder.set_compression(png::Compression::High);
            let mut writer = encoder.write_header().map_err(draw_error)?;
            writer.write_image_data(&small).map_err(draw_error)?;
            writer.finish().map_err(draw_error)?;
        }
        Ok(bytes)
    }
}

/// Average each `k × k` block of an RGB image of `(w k) × (h k)` pixels.
fn downsample(big: &[u8], w: u32, h: u32, k: u32) -> Vec<u8> {
    let (w, h, k) = (w as usize, h as usize, k as usize);
    let stride = w * k * 3;
    let mut out = vec![0u8; w * h * 3];
    for y in 0..h {
        for x in 0..w {
            for c in 0..3 {
                let mut sum = 0u32;
                for dy in 0..k {
                    let row = (y * k + dy) * stride;
                    for dx in 0..k {
                        sum += big[row + (x * k + dx) * 3 + c] as u32;
                    }
                }
                out[(y * w + x) * 3 + c] = (sum as f64 / (k * k) as f64).round() as u8;
            }
        }
    }
    out
}

fn colour(p: Paint) -> RGBAColor {
    RGBAColor(p.rgb[0], p.rgb[1], p.rgb[2], p.alpha)
}

/// The backend pixel of a picture point; far-off points (a result with absurd
/// coordinates) are pulled in so that rasterizing stays bounded.
fn pixel(p: [f64; 2], k: f64) -> (i32, i32) {
    const FAR: f64 = 1e5;
    let c = |x: f64| (x * k).round().clamp(-FAR, FAR) as i32;
    (c(p[0]), c(p[1]))
}

/// The pixels of `points`, without repeats: plotters' bitmap backend draws a wide line
/// through two equal points as a stray line across the picture.
fn pixels(points: &[[f64; 2]], k: f64) -> Vec<(i32, i32)> {
    let mut out: Vec<(i32, i32)> = Vec::with_capacity(points.len());
    for &p in points {
        let q = pixel(p, k);
        if out.last() != Some(&q) {
            out.push(q);
        }
    }
    out
}

/// A path cut into runs at its sharp corners: plotters joins the segments of a wide
/// line with mitres, which grow into long spikes where the path turns back.
fn unsharpened(path: &[(i32, i32)]) -> Vec<Vec<(i32, i32)>> {
    let mut runs = Vec::new();
    let mut run = Vec::new();
    for (i, &p) in path.iter().enumerate() {
        run.push(p);
        if i > 0 && i + 1 < path.len() {
            let (a, b, c) = (path[i - 1], p, path[i + 1]);
            let (u, v) = ((b.0 - a.0, b.1 - a.1), (c.0 - b.0, c.1 - b.1));
            let dot = (u.0 * v.0 + u.1 * v.1) as f64;
            let lengths = (((u.0 * u.0 + u.1 * u.1) * (v.0 * v.0 + v.1 * v.1)) as f64).sqrt();
            // Turning by more than 60°: end the run here and start the next one.
            if dot < 0.5 * lengths {
                runs.push(std::mem::replace(&mut run, vec![p]));
            }
        }
    }
    if run.len() >= 2 {
        runs.push(run);
    }
    runs
}

fn paint<DB: DrawingBackend>(picture: &Picture, backend: DB, k: f64) -> Result<()> {
    let root = backend.into_drawing_area();
    root.fill(&WHITE).map_err(draw_error)?;
    for item in &picture.items {
        match item {
            Item::Polygon {
                points,
                fill,
                stroke,
            } => {
                let mut corners = pixels(points, k);
                if corners.len() > 1 && corners.first() == corners.last() {
                    corners.pop();
                }
                if corners.len() < 3 {
                    continue;
                }
                root.draw(&Polygon::new(corners.clone(), colour(*fill).filled()))
                    .map_err(draw_error)?;
                if let Some((paint, width)) = stroke {
                    let mut closed = corners;
                    closed.push(closed[0]);
                    let style = colour(*paint).stroke_width(stroke_width(*width, k));
                    for run in unsharpened(&closed) {
                        root.draw(&PathElement::new(run, style))
                            .map_err(draw_error)?;
                    }
                }
            }
            Item::Line {
                points,
                paint,
                width,
            } => {
                let path = pixels(points, k);
                if path.len() < 2 {
                    continue;
                }
                let style = colour(*paint).stroke_width(stroke_width(*width, k));
                for run in unsharpened(&path) {
                    root.draw(&PathElement::new(run, style))
                        .map_err(draw_error)?;
                }
            }
            Item::Disc {
                centre,
                radius,
                fill,
                stroke,
            } => {
                let c = pixel(*centre, k);
                let r = (radius * k).round().max(1.0) as i32;
                root.draw(&Circle::new(c, r, colour(*fill).filled()))
                    .map_err(draw_error)?;
                if let Some((paint, width)) = stroke {
                    let style = colour(*paint).stroke_width(stroke_width(*width, k));
                    root.draw(&Circle::new(c, r, style)).map_err(draw_error)?;
                }
            }
            Item::Text {
                at,
                text,
                size,
                paint,
                anchor,
            } => {
                let h = match anchor {
                    Anchor::Left => HPos::Left,
                    Anchor::Centre => HPos::Center,
                };
                let ink = colour(*paint);
                let style = TextStyle::from((FAMILY, size * k).into_font())
                    .color(&ink)
                    .pos(Pos::new(h, VPos::Center));
                root.draw(&Text::new(text.clone(), pixel(*at, k), style))
                    .map_err(draw_error)?;
            }
        }
    }
    root.present().map_err(draw_error)?;
    Ok(())
}

fn stroke_width(width: f64, k: f64) -> u32 {
    (width * k).round().max(1.0) as u32
}

#[cfg(test)]
mod tests {
    use super::*;

    #[test]
    fn paths_are_cut_at_sharp_corners_only() {
        // A gentle bend stays one run; a hairpin splits into two.
        let gentle = [(0, 0), (10, 0), (20, 2)];
        assert_eq!(unsharpened(&gentle), vec![gentle.to_vec()]);
        let hairpin = [(0, 0), (10, 0), (0, 1)];
        assert_eq!(
            unsharpened(&hairpin),
            vec![vec![(0, 0), (10, 0)], vec![(10, 0), (0, 1)]]
        );
    }

    #[test]
    fn downsample_averages_blocks() {
        // A 2 × 2 image of 2 × 2 blocks: one block white, the others black.
        let mut big = vec![0u8; 4 * 4 * 3];
        for y in 0..2 {
            for x in 0..2 {
                for c in 0..3 {
                    big[(y * 4 + x) * 3 + c] = 255;
                }
            }
        }
        big[(3 * 4 + 3) * 3] = 200; // one red sample in the last block
        let small = downsample(&big, 2, 2, 2);
        assert_eq!(&small[0..3], &[255, 255, 255]);
        assert_eq!(&small[3..6], &[0, 0, 0]);
        assert_eq!(&small[9..12], &[50, 0, 0]);
    }
}
