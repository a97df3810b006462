//! The picture of a result as `foxglove.SceneUpdate` entities: the space's bounds, the
//! obstacles (discs, polygons, balls, rigid shapes), start and goal, and every mode as a
//! coloured line strip of its 3-D points (and, for arms, one thinner strip per keypoint).

use super::foxglove::{
    Color, LINE_LIST, LINE_LOOP, LINE_STRIP, Line, Pose, SceneEntity, SceneUpdate, Solid, Text,
    Vector3,
};
use super::scene_style::{BOUNDS, entity, meta};
use crate::modes::{ModeRecord, ModeSet};
use crate::spec::Scene;

const START: Color = Color::rgba(0.1, 0.8, 0.2, 1.0);
const GOAL: Color = Color::rgba(0.9, 0.2, 0.1, 1.0);
const SURFACE: Color = Color::rgba(0.5, 0.5, 0.5, 0.5);
/// Mode colours, cheapest first (cycled).
const PALETTE: [Color; 8] = [
    Color::rgba(0.12, 0.47, 0.71, 1.0),
    Color::rgba(1.0, 0.5, 0.05, 1.0),
    Color::rgba(0.17, 0.63, 0.17, 1.0),
    Color::rgba(0.84, 0.15, 0.16, 1.0),
    Color::rgba(0.58, 0.4, 0.74, 1.0),
    Color::rgba(0.55, 0.34, 0.29, 1.0),
    Color::rgba(0.89, 0.47, 0.76, 1.0),
    Color::rgba(0.09, 0.75, 0.81, 1.0),
];

/// The colour of mode `k` in the scene.
pub fn mode_color(k: usize) -> Color {
    PALETTE[k % PALETTE.len()]
}

/// A size that keeps markers visible whatever the scale of the problem.
pub(super) fn marker_size(set: &ModeSet) -> f64 {
    let (mut lo, mut hi) = ([f64::INFINITY; 3], [f64::NEG_INFINITY; 3]);
    for p in set.modes.iter().flat_map(|m| &m.points) {
        for k in 0..3 {
            lo[k] = lo[k].min(p[k]);
            hi[k] = hi[k].max(p[k]);
        }
    }
    let extent = (0..3).map(|k| hi[k] - lo[k]).fold(0.0, f64::max);
    if extent.is_finite() && extent > 0.0 {
        0.01 * extent
    } else {
        0.05
    }
}

/// The scene update drawing `set` (one message holds every entity).
pub fn scene_update(set: &ModeSet) -> SceneUpdate {
    let size = marker_size(set);
    let mut entities = Vec::new();
    if let Some(scene) = &set.scene {
        entities.extend(bounds(scene));
        entities.extend(surface(scene));
        entities.extend(super::scene_obstacles::obstacles(scene));
        for (id, p, c) in [
            ("start", scene.start_point, START),
            ("goal", scene.goal_point, GOAL),
        ] {
            let mut e = entity(id);
            let d = 4.0 * size;
            e.spheres.push(Solid {
                pose: Pose::at(p),
                size: [d, d, d].into(),
                color: c,
            });
            e.texts.push(Text {
                pose: Pose::at([p[0], p[1], p[2] + 2.0 * d]),
                billboard: true,
                font_size: 14.0,
                scale_invariant: true,
                color: c,
                text: id.into(),
            });
            entities.push(e);
        }
    }
    for (k, mode) in set.modes.iter().enumerate() {
        let mut e = entity(format!("mode_{k}"));
        e.metadata = vec![
            meta("cost", mode.cost),
            meta("converged", mode.converged),
            meta("class", mode.class.as_deref().unwrap_or("")),
        ];
        e.lines.push(Line {
            kind: LINE_STRIP,
            pose: Pose::default(),
            thickness: size,
            scale_invariant: false,
            points: mode.points.iter().map(|&p| p.into()).collect(),
            color: mode_color(k),
            colors: Vec::new(),
            indices: Vec::new(),
        });
        entities.push(e);
        entities.extend(keypoint_lines(k, mode, size));
    }
    SceneUpdate {
        deletions: Vec::new(),
        entities,
    }
}

/// One entity per keypoint of mode `k` (arms), `mode_<k>_keypoint_<name>`: a line strip
/// of the keypoint's path, thinner and lighter than the mode's own line, so that a viewer
/// shows where the whole arm goes and can hide each keypoint on its own.
fn keypoint_lines(k: usize, mode: &ModeRecord, size: f64) -> Vec<SceneEntity> {
    let Some(keypoints) = &mode.keypoints else {
        return Vec::new();
    };
    let Color { r, g, b, .. } = mode_color(k);
    keypoints
        .names
        .iter()
        .zip(&keypoints.points)
        .map(|(name, track)| {
            let mut e = entity(format!("mode_{k}_keypoint_{name}"));
            e.metadata = vec![meta("mode", k), meta("keypoint", name)];
            e.lines.push(Line {
                kind: LINE_STRIP,
                pose: Pose::default(),
                thickness: 0.5 * size,
                scale_invariant: false,
                points: track.iter().map(|&p| p.into()).collect(),
                color: Color::rgba(r, g, b, 0.5),
                colors: Vec::new(),
                indices: Vec::new(),
            });
            e
        })
        .collect()
}

/// The outline of a plane's or a rigid body's bounds.
fn bounds(scene: &Scene) -> Option<SceneEntity> {
    let space = scene.space.as_ref()?;
    let b = space.bounds()?;
    let (x, y) = (b.first()?, b.get(1)?);
    let z = space.height().or(b.get(2).map(|z| z[0])).unwrap_or(0.0);
    let mut e = entity("bounds");
    e.lines.push(Line {
        kind: LINE_LOOP,
        pose: Pose::default(),
        thickness: 1.0,
        scale_invariant: true,
        points: [[x[0], y[0]], [x[1], y[0]], [x[1], y[1]], [x[0], y[1]]]
            .iter()
            .map(|p| [p[0], p[1], z].into())
            .collect(),
        color: BOUNDS,
        colors: Vec::new(),
        indices: Vec::new(),
    });
    Some(e)
}

/// A surface as a wireframe: 24 lines of constant u and 12 of constant v.
fn surface(scene: &Scene) -> Option<SceneEntity> {
    let spec = scene.space.as_ref()?;
    let surface = spec.surface().ok()??;
    let parametrization = surface.parametrization();
    let [[u0, u1], [v0, v1]] = parametrization.domain();
    let at = |i: usize, n: usize, lo: f64, hi: f64| lo + (hi - lo) * i as f64 / n as f64;
    let mut points: Vec<Vector3> = Vec::new();
    let mut segment =
        |a: [f64; 3], b: [f64; 3]| points.extend([Vector3::from(a), Vector3::from(b)]);
    let (lines_u, lines_v, steps) = (24, 12, 48);
    for i in 0..lines_u {
        let u = at(i, lines_u, u0, u1);
        for k in 0..steps {
            let (va, vb) = (at(k, steps, v0, v1), at(k + 1, steps, v0, v1));
            segment(parametrization.point(u, va), parametrization.point(u, vb));
        }
    }
    for j in 0..=lines_v {
        let v = at(j, lines_v, v0, v1);
        for k in 0..steps {
            let (ua, ub) = (at(k, steps, u0, u1), at(k + 1, steps, u0, u1));
            segment(parametrization.point(ua, v), parametrization.point(ub, v));
        }
    }
    let mut e = entity("surface");
    e.metadata.push(meta("kind", spec.kind()));
    e.lines.push(Line {
        kind: LINE_LIST,
        pose: Pose::default(),
        thickness: 1.0,
        scale_invariant: true,
        points,
        color: SURFACE,
        colors: Vec::new(),
        indices: Vec::new(),
    });
    Some(e)
}
