//! The look shared by the scene's drawings ([`scene_drawing`](super::scene_drawing) and
//! [`scene_obstacles`](super::scene_obstacles)): obstacle colours and the entity and
//! metadata constructors.

use super::foxglove::{Color, KeyValue, SceneEntity};

/// Obstacles.
pub(super) const OBSTACLE: Color = Color::rgba(0.55, 0.55, 0.6, 0.8);
/// The holes of the surfaces.
pub(super) const HOLE: Color = Color::rgba(0.8, 0.3, 0.3, 0.6);
/// Outlines: the space's bounds, polygon edges.
pub(super) const BOUNDS: Color = Color::rgba(0.2, 0.2, 0.2, 1.0);

/// An empty entity `id` in the world frame.
pub(super) fn entity(id: impl Into<String>) -> SceneEntity {
    SceneEntity {
        frame_id: "world".into(),
        id: id.into(),
        ..Default::default()
    }
}

/// A metadata pair.
pub(super) fn meta(key: &str, value: impl ToString) -> KeyValue {
    KeyValue {
        key: key.into(),
        value: value.to_string(),
    }
}
