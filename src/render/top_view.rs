//! Top views, for the plane and SE(2): the room's bounds, the obstacles (discs and
//! polygons; rigid shapes by their footprints), each mode's path, and for SE(2) a few
//! footprints of the body along each mode.

use super::footprint;
use super::legend;
use super::palette::{GOAL, INK, OBSTACLE, START, mode_colour, shade};
use super::picture::{Item, Paint, Picture};
use super::projection::Viewport;
use crate::collision::{RigidPose, rotation};
use crate::modes::ModeSet;
use crate::spec::Scene;

/// Body footprints drawn along each SE(2) mode (start and end included).
const FOOTPRINTS: usize = 5;

/// The picture of a result on the plane or in SE(2).
pub(crate) fn picture(set: &ModeSet, scene: &Scene) -> Picture {
    let bounds = room(set, scene);
    let [x0, x1] = bounds[0];
    let [y0, y1] = bounds[1];
    let vp = Viewport::fit([x0, y0], [x1, y1], legend::drawing_area());
    let px = |p: [f64; 2]| vp.to_pixel(p[0], p[1]);
    let mut picture = legend::frame(set);
    picture.push(Item::Polygon {
        points: [[x0, y0], [x1, y0], [x1, y1], [x0, y1]].map(px).to_vec(),
        fill: Paint::solid([0xfa, 0xfa, 0xf7]),
        stroke: Some((Paint::solid(INK), 1.5)),
    });
    let obstacle_fill = Paint::solid(OBSTACLE);
    let obstacle_edge = Some((Paint::solid(shade(OBSTACLE, 0.6)), 1.0));
    for c in &scene.circles {
        picture.push(Item::Disc {
            centre: px(c.center),
            radius: c.radius * vp.scale(),
            fill: obstacle_fill,
            stroke: obstacle_edge,
        });
    }
    for polygon in &scene.polygons {
        picture.push(Item::Polygon {
            points: polygon.iter().map(|&p| px(p)).collect(),
            fill: obstacle_fill,
            stroke: obstacle_edge,
        });
    }
    for shape in &scene.shapes {
        let Ok((pose, _)) = shape.pose.resolve("obstacle") else {
            continue;
        };
        if let Some(hull) = footprint::of_shape(shape, &pose) {
            picture.push(Item::Polygon {
                points: hull.into_iter().map(px).collect(),
                fill: obstacle_fill,
                stroke: obstacle_edge,
            });
        }
    }
    let rigid = set.space == "se2";
    for (i, m) in set.modes.iter().enumerate() {
        let colour = mode_colour(i);
        if rigid {
            for k in 0..FOOTPRINTS {
                let Some(state) = m
                    .states
                    .get(k * (m.states.len().max(1) - 1) / (FOOTPRINTS - 1))
                else {
                    continue;
                };
                for hull in body_footprints(scene, state) {
                    picture.push(Item::Polygon {
                        points: hull.into_iter().map(px).collect(),
                        fill: Paint::translucent(colour, 0.18),
                        stroke: Some((Paint::translucent(colour, 0.9), 1.0)),
                    });
                }
            }
        }
        picture.push(Item::Line {
            points: m.points.iter().map(|p| px([p[0], p[1]])).collect(),
            paint: Paint::solid(colour),
            width: super::palette::mode_width(i, set.modes.len()),
        });
    }
    for (state, colour) in [(&scene.start, START), (&scene.goal, GOAL)] {
        if state.len() >= 2 {
            picture.push(Item::Disc {
                centre: px([state[0], state[1]]),
                radius: 7.0,
                fill: Paint::solid(colour),
                stroke: Some((Paint::solid(INK), 1.2)),
            });
        }
    }
    legend::legend(&mut picture, set, "obstacle");
    picture
}

/// The room: the space's bounds, or (when a result has none) the box around the
/// obstacles and paths.
fn room(set: &ModeSet, scene: &Scene) -> [[f64; 2]; 2] {
    if let Some(b) = scene.space.as_ref().and_then(|s| s.bounds())
        && b.len() >= 2
    {
        return [b[0], b[1]];
    }
    let mut lo = [f64::INFINITY; 2];
    let mut hi = [f64::NEG_INFINITY; 2];
    let points = set
        .modes
        .iter()
        .flat_map(|m| m.points.iter().map(|p| [p[0], p[1]]))
        .chain(scene.circles.iter().flat_map(|c| {
            [
                [c.center[0] - c.radius, c.center[1] - c.radius],
                [c.center[0] + c.radius, c.center[1] + c.radius],
            ]
        }))
        .chain(scene.polygons.iter().flatten().copied());
    for p in points {
        for k in 0..2 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    if lo[0] > hi[0] {
        return [[0.0, 1.0], [0.0, 1.0]];
    }
    [[lo[0], hi[0]], [lo[1], hi[1]]]
}

/// The footprints of the robot's shapes at the SE(2) state `(x, y, θ)`.
fn body_footprints(scene: &Scene, state: &[f64]) -> Vec<Vec<[f64; 2]>> {
    let [x, y, theta] = match state {
        [x, y, t, ..] => [*x, *y, *t],
        _ => return Vec::new(),
    };
    let height = scene.space.as_ref().and_then(|s| s.height()).unwrap_or(0.0);
    let body = RigidPose {
        translation: [x, y, height],
        rotation: rotation::from_axis_angle([0.0, 0.0, 1.0], theta),
    };
    scene
        .robot
        .shapes
        .iter()
        .filter_map(|s| {
            let (local, _) = s.pose.resolve("robot").ok()?;
            footprint::of_shape(s, &body.compose(&local))
        })
        .collect()
}
