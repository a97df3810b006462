//! [`World`]: static obstacles with a broad phase, and the two queries the planner asks of
//! them (does a shape at a pose hit anything; does a shape moving along a segment).

use super::PlacedShape;
use super::broad_phase::{BroadPhase, BroadPhaseKind};
use super::shape::{Placed, is_solid_mesh, open_mesh_edges, place};
use super::sweep::PartSweep;
use crate::error::Result;
use parry3d::bounding_volume::Aabb;
use parry3d::math::Pose;
use parry3d::query::details::intersection_test_support_map_support_map;
use parry3d::query::{self, DefaultQueryDispatcher, NonlinearRigidMotion, QueryDispatcher};
use parry3d::shape::Shape;
use std::path::Path;

/// The obstacles of a rigid-body problem, each a parry shape at a pose, behind a
/// bounding-volume hierarchy.
///
/// ```
/// use pathmodes::collision::{PlacedShape, PoseSpec, ShapeSpec, World};
/// use parry3d::math::Pose;
/// use parry3d::shape::Ball;
/// let wall = PlacedShape::new(
///     ShapeSpec::Box { half_extents: [0.1, 2.0, 2.0] },
///     PoseSpec { xyz: [5.0, 0.0, 0.0], ..Default::default() },
/// )
/// .named("wall");
/// let world = World::from_specs(&[wall], std::path::Path::new(".")).unwrap();
/// let ball = Ball::new(0.5);
/// assert_eq!(world.first_hit(&ball, &Pose::translation(4.6, 0.0, 0.0)), Some(0));
/// assert_eq!(world.first_hit(&ball, &Pose::translation(4.0, 0.0, 0.0)), None);
/// assert_eq!(world.describe(0), "obstacle 0 \"wall\" (box)");
/// ```
pub struct World {
    obstacles: Vec<Placed>,
    /// Per obstacle: a closed mesh, whose inside collides (see [`World::first_hit`]).
    solid: Vec<bool>,
    broad_phase: BroadPhase,
    notes: Vec<String>,
}

impl std::fmt::Debug for World {
    fn fmt(&self, f: &mut std::fmt::Formatter<'_>) -> std::fmt::Result {
        f.debug_struct("World")
            .field("obstacles", &self.obstacles)
            .finish_non_exhaustive()
    }
}

impl World {
    /// A world with no obstacles.
    pub fn empty() -> Self {
        Self::from_placed(Vec::new(), Vec::new(), BroadPhaseKind::default())
    }

    /// The world of `specs`; mesh files are resolved against `base_dir`. Obstacles
    /// without a name are called `"obstacle <index>"`.
    pub fn from_specs(specs: &[PlacedShape], base_dir: &Path) -> Result<Self> {
        Self::from_specs_with(specs, base_dir, BroadPhaseKind::default())
    }

    /// [`World::from_specs`] with a chosen broad phase.
    pub fn from_specs_with(
        specs: &[PlacedShape],
        base_dir: &Path,
        kind: BroadPhaseKind,
    ) -> Result<Self> {
        let mut obstacles = Vec::with_capacity(specs.len());
        let mut notes = Vec::new();
        for (i, spec) in specs.iter().enumerate() {
            let (placed, note) = place(spec, &format!("obstacle {i}"), base_dir)?;
            notes.extend(note);
            if let Some(edges) = open_mesh_edges(&placed) {
                notes.push(format!(
                    "obstacle {i} {:?} (mesh) is not a closed surface ({edges} edges without one oppositely wound neighbour): it is treated as a surface, and a body wholly inside it does not collide",
                    placed.name
                ));
            }
            obstacles.push(placed);
        }
        Ok(Self::from_placed(obstacles, notes, kind))
    }

    fn from_placed(obstacles: Vec<Placed>, notes: Vec<String>, kind: BroadPhaseKind) -> Self {
        let solid = obstacles.iter().map(is_solid_mesh).collect();
        let shapes: Vec<_> = obstacles
            .iter()
            .map(|o| (o.shape.clone(), o.pose))
            .collect();
        let aabbs: Vec<Aabb> = obstacles
            .iter()
            .map(|o| o.shape.compute_aabb(&o.pose))
            .collect();
        let broad_phase = BroadPhase::build(kind, &shapes, &aabbs);
        Self {
            obstacles,
            solid,
            broad_phase,
            notes,
        }
    }

    /// The obstacles, in the order given.
    pub fn obstacles(&self) -> &[Placed] {
        &self.obstacles
    }

    /// Number of obstacles.
    pub fn len(&self) -> usize {
        self.obstacles.len()
    }

    /// Whether there are no obstacles.
    pub fn is_empty(&self) -> bool {
        self.obstacles.is_empty()
    }

    /// Warnings from building (e.g. quaternions that were normalized).
    pub fn notes(&self) -> &[String] {
        &self.notes
    }

    /// `obstacle <index> "<name>" (<kind>)`, or `obstacle <index> (<kind>)` when the
    /// name is the default one.
    pub fn describe(&self, index: usize) -> String {
        match self.obstacles.get(index) {
            None => format!("obstacle {index}"),
            Some(o) if o.name == format!("obstacle {index}") => {
                format!("obstacle {index} ({})", o.kind)
            }
            Some(o) => format!("obstacle {index} {:?} ({})", o.name, o.kind),
        }
    }

    /// The index of an obstacle that `shape` at `pose` touches or overlaps (the first
    /// the broad phase finds), if any. A closed mesh obstacle is a solid: a shape wholly
    /// inside it (touching no triangle) overlaps it too.
    pub fn first_hit(&self, shape: &dyn Shape, pose: &Pose) -> Option<usize> {
        let aabb = shape.compute_aabb(pose);
        self.first_hit_in(shape, pose, &aabb)
    }

    /// [`World::first_hit`] with the shape's box at `pose` already known.
    #[inline]
    pub(crate) fn first_hit_in(
        &self,
        shape: &dyn Shape,
        pose: &Pose,
        aabb: &Aabb,
    ) -> Option<usize> {
        let mut found = None;
        self.broad_phase.any(aabb, |i| {
            let o = &self.obstacles[i];
            let pos12 = pose.inv_mul(&o.pose);
            // An unsupported pair counts as a hit: never call a state free unchecked.
            let hit = DefaultQueryDispatcher
                .intersection_test(&pos12, shape, &*o.shape)
                .map_or(true, |r| r.intersecting)
                || (self.solid[i] && inside(shape, pose, o));
            if hit {
                found = Some(i);
            }
            hit
        });
        found
    }

    /// Whether some obstacle's bounding box overlaps `aabb` (a cheap conservative
    /// pre-check before exact tests).
    #[inline]
    pub(crate) fn touches_box(&self, aabb: &Aabb) -> bool {
        self.broad_phase.any(aabb, |_| true)
    }

    /// Call `visit` with every obstacle whose box may overlap `aabb` until it returns
    /// `true`; whether one did.
    #[inline]
    pub(crate) fn any_in_box(&self, aabb: &Aabb, visit: impl FnMut(usize) -> bool) -> bool {
        self.broad_phase.any(aabb, visit)
    }

    /// The index of an obstacle that the moving shape of `sweep` touches at some time in
    /// `[0, 1]`, if any.
    ///
    /// The time interval is bisected (at most 5 times) while the sweep's
    /// hull over a piece touches a convex obstacle; a piece whose hull touches nothing is
    /// free, and a piece still touching at the deepest level — or any piece near a
    /// non-convex obstacle — is settled by parry's exact `cast_shapes_nonlinear`. A pure
    /// translation is settled by the hull alone (it is the swept volume).
    pub fn first_sweep_hit(&self, sweep: &PartSweep<'_>) -> Option<usize> {
        self.piece_hit(sweep, 0.0, 1.0, SWEEP_DEPTH)
    }

    fn piece_hit(&self, sweep: &PartSweep<'_>, t0: f32, t1: f32, depth: u32) -> Option<usize> {
        let aabb = sweep.aabb(t0, t1);
        let hull = sweep.hull(t0, t1);
        let mut found = None;
        let mut split = false;
        self.broad_phase.any(&aabb, |i| {
            let o = &self.obstacles[i];
            if let (Some(hull), Some(convex)) = (&hull, o.shape.as_support_map()) {
                if !intersection_test_support_map_support_map(&o.pose, hull, convex) {
                    return false;
                }
                if sweep.is_translation() {
                    found = Some(i);
                    return true;
                }
                if depth > 0 {
                    split = true;
                    return true;
                }
            }
            let still = NonlinearRigidMotion::constant_position(o.pose);
            // An unsupported pair counts as a hit.
            let hit = query::cast_shapes_nonlinear(
                &sweep.motion,
                sweep.shape,
                &still,
                &*o.shape,
                t0,
                t1,
                true,
            )
            .map_or(true, |h| h.is_some());
            if hit {
                found = Some(i);
            }
            hit
        });
        if !split {
            return found;
        }
        let tm = 0.5 * (t0 + t1);
        self.first_hit(sweep.shape, &sweep.pose_at(tm))
            .or_else(|| self.piece_hit(sweep, t0, tm, depth - 1))
            .or_else(|| self.piece_hit(sweep, tm, t1, depth - 1))
    }
}

/// How many times [`World::first_sweep_hit`] bisects a motion before it casts (5 was
/// fastest on the window-wall benchmark, see `docs/collision.md`).
const SWEEP_DEPTH: u32 = 5;

/// Whether `shape` at `pose`, which touches no triangle of the closed mesh `mesh`, is
/// inside it: then all of it is (it is connected), so one of its points decides.
fn inside(shape: &dyn Shape, pose: &Pose, mesh: &Placed) -> bool {
    let center = shape.compute_local_aabb().center();
    let on_shape = shape.project_local_point(center, true).point;
    mesh.shape.contains_point(&mesh.pose, pose * on_shape)
}

#[cfg(test)]
mod tests {
    use super::*;
    use crate::collision::{PoseSpec, ShapeSpec};
    use parry3d::shape::Ball;

    /// A cube of side 2 around the origin; `faces` of its 12 triangles (outward), each
    /// reversed when `inward`.
    fn cube_world(name: &str, faces: usize, inward: bool) -> World {
        let dir =
            std::env::temp_dir().join(format!("pathmodes-world-{name}-{}", std::process::id()));
        std::fs::create_dir_all(&dir).unwrap();
        let mut obj = String::from(
            "v -1 -1 -1\nv 1 -1 -1\nv 1 1 -1\nv -1 1 -1\nv -1 -1 1\nv 1 -1 1\nv 1 1 1\nv -1 1 1\n",
        );
        let triangles = [
            [1, 3, 2],
            [1, 4, 3],
            [5, 6, 7],
            [5, 7, 8],
            [1, 2, 6],
            [1, 6, 5],
            [4, 7, 3],
            [4, 8, 7],
            [1, 5, 8],
            [1, 8, 4],
            [2, 3, 7],
            [2, 7, 6],
        ];
        for [a, b, c] in triangles.iter().take(faces) {
            let (b, c) = if inward { (c, b) } else { (b, c) };
            obj.push_str(&format!("f {a} {b} {c}\n"));
        }
        std::fs::write(dir.join("cube.obj"), obj).unwrap();
        let spec = PlacedShape::new(
            ShapeSpec::Mesh {
                file: "cube.obj".into(),
                scale: [1.0; 3],
            },
            PoseSpec {
                xyz: [5.0, 0.0, 0.0],
                ..Default::default()
            },
        )
        .named("crate");
        let world = World::from_specs(&[spec], &dir).unwrap();
        std::fs::remove_dir_all(&dir).unwrap();
        world
    }

    #[test]
    fn a_closed_mesh_is_a_solid_whichever_way_it_is_wound() {
        let ball = Ball::new(0.2);
        for inward in [false, true] {
            let world = cube_world(if inward { "in" } else { "out" }, 12, inward);
            assert!(world.notes().is_empty(), "{:?}", world.notes());
            assert_eq!(
                world.first_hit(&ball, &Pose::translation(5.0, 0.0, 0.0)),
                Some(0)
            );
            assert_eq!(
                world.first_hit(&ball, &Pose::translation(5.9, 0.0, 0.0)),
                Some(0)
            );
            assert_eq!(
                world.first_hit(&ball, &Pose::translation(6.5, 0.0, 0.0)),
                None
            );
            assert_eq!(
                world.first_hit(&ball, &Pose::translation(5.0, 1.5, 0.5)),
                None
            );
        }
    }

    #[test]
    fn an_open_mesh_is_a_surface_with_a_warning() {
        let world = cube_world("open", 10, false);
        let ball = Ball::new(0.2);
        assert_eq!(
            world.first_hit(&ball, &Pose::translation(5.0, 0.0, 0.0)),
            None
        );
        assert_eq!(
            world.first_hit(&ball, &Pose::translation(5.0, 0.0, 0.9)),
            Some(0)
        );
        assert_eq!(world.notes().len(), 1);
        assert!(
            world.notes()[0].contains("\"crate\" (mesh) is not a closed surface"),
            "{:?}",
            world.notes()
        );
    }
}
