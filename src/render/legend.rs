//! The frame of every picture: its size, the drawing area, the title and the legend
//! (mode index, colour and cost; start, goal and obstacles).

use super::palette::{self, GOAL, INK, OBSTACLE, START, mode_colour};
use super::picture::{Anchor, Item, Paint, Picture};
use crate::modes::ModeSet;

/// Picture width in pixels.
pub(crate) const WIDTH: u32 = 960;
/// Picture height in pixels.
pub(crate) const HEIGHT: u32 = 680;
/// Where the legend starts (x); the drawing is to its left.
const LEGEND_X: f64 = 728.0;
/// Legend rows shown before "… and N more".
const MAX_ROWS: usize = 16;

/// The drawing rectangle `[left, top, right, bottom]` in pixels.
pub(crate) fn drawing_area() -> [f64; 4] {
    [24.0, 56.0, LEGEND_X - 24.0, HEIGHT as f64 - 24.0]
}

/// A picture with the title painted.
pub(crate) fn frame(set: &ModeSet) -> Picture {
    let mut p = Picture::new(WIDTH, HEIGHT);
    let n = set.modes.len();
    let title = format!(
        "{}: {} mode{} {} ({})",
        set.problem,
        n,
        if n == 1 { "" } else { "s" },
        where_(&set.space),
        set.termination
    );
    p.push(text([24.0, 26.0], title, 20.0));
    p
}

/// Where the modes are, in words: "on the Klein bottle", "in SE(2)".
fn where_(kind: &str) -> String {
    match kind {
        "mobius" => "on the Möbius strip".into(),
        "klein" => "on the Klein bottle".into(),
        "se2" => "in SE(2)".into(),
        "se3" => "in SE(3)".into(),
        "r3" => "in R³".into(),
        "arm" => "of the arm".into(),
        other => format!("on the {other}"),
    }
}

fn text(at: [f64; 2], s: String, size: f64) -> Item {
    Item::Text {
        at,
        text: s,
        size,
        paint: Paint::solid(INK),
        anchor: Anchor::Left,
    }
}

/// Paint the legend: one row per mode, then start, goal and what the obstacles are
/// called (`obstacle_word`, e.g. "hole").
pub(crate) fn legend(p: &mut Picture, set: &ModeSet, obstacle_word: &str) {
    let x = LEGEND_X;
    let mut y = 72.0;
    p.push(text([x, y], "modes (cost)".into(), 16.0));
    y += 28.0;
    for (i, m) in set.modes.iter().enumerate().take(MAX_ROWS) {
        p.push(Item::Line {
            points: vec![[x, y], [x + 30.0, y]],
            paint: Paint::solid(mode_colour(i)),
            width: 4.0,
        });
        let mut label = format!("{}: {:.3}", i, m.cost);
        if let Some(class) = &m.class {
            label.push_str(&format!("  [{class}]"));
        }
        if !m.converged {
            label.push_str("  (not converged)");
        }
        p.push(text([x + 40.0, y], label, 14.0));
        y += 24.0;
    }
    if set.modes.len() > MAX_ROWS {
        let more = format!("… and {} more", set.modes.len() - MAX_ROWS);
        p.push(text([x + 40.0, y], more, 14.0));
        y += 24.0;
    }
    if set.modes.is_empty() {
        p.push(text([x, y], "no path found".into(), 14.0));
        y += 24.0;
    }
    y += 12.0;
    for (colour, label) in [(START, "start"), (GOAL, "goal")] {
        p.push(Item::Disc {
            centre: [x + 15.0, y],
            radius: 7.0,
            fill: Paint::solid(colour),
            stroke: Some((Paint::solid(INK), 1.2)),
        });
        p.push(text([x + 40.0, y], label.into(), 14.0));
        y += 24.0;
    }
    let s = 8.0;
    p.push(Item::Polygon {
        points: vec![
            [x + 15.0 - s, y - s],
            [x + 15.0 + s, y - s],
            [x + 15.0 + s, y + s],
            [x + 15.0 - s, y + s],
        ],
        fill: Paint::solid(OBSTACLE),
        stroke: Some((Paint::solid(palette::shade(OBSTACLE, 0.6)), 1.0)),
    });
    p.push(text([x + 40.0, y], obstacle_word.into(), 14.0));
}
