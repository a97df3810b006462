//! The broad phase of a static [`World`](super::World): which obstacles have a bounding
//! box that overlaps a query box. parry3d's own BVH by default; rapier3d's broad phase
//! with the cargo feature `rapier`, so that the two can be measured against each other
//! (see `docs/collision.md`).

use parry3d::bounding_volume::{Aabb, BoundingVolume};
use parry3d::partitioning::{Bvh, BvhBuildStrategy};
use parry3d::shape::SharedShape;
#[cfg(feature = "rapier")]
use rapier3d::prelude::{
    BroadPhaseBvh, ColliderBuilder, ColliderSet, IntegrationParameters, QueryFilter, RigidBodySet,
};

/// Which bounding-volume hierarchy answers the broad phase.
///
/// ```
/// use pathmodes::collision::BroadPhaseKind;
/// assert_eq!(BroadPhaseKind::default(), BroadPhaseKind::Parry);
/// ```
#[derive(Clone, Copy, Debug, Default, PartialEq, Eq)]
pub enum BroadPhaseKind {
    /// parry3d's `Bvh` built once over the obstacles' boxes, leaves indexing the obstacle
    /// list (the default: see `docs/collision.md` for the measurement).
    #[default]
    Parry,
    /// A rapier3d `ColliderSet` with its `BroadPhaseBvh`, queried through rapier's
    /// `QueryPipeline` (cargo feature `rapier`).
    #[cfg(feature = "rapier")]
    Rapier,
}

/// A built broad phase.
pub(crate) enum BroadPhase {
    Parry(Bvh),
    #[cfg(feature = "rapier")]
    Rapier(Box<RapierScene>),
}

#[cfg(feature = "rapier")]
pub(crate) struct RapierScene {
    colliders: ColliderSet,
    bodies: RigidBodySet,
    broad_phase: BroadPhaseBvh,
}

impl BroadPhase {
    /// A broad phase over obstacles with these shapes, poses and boxes.
    #[cfg_attr(not(feature = "rapier"), allow(unused_variables))]
    pub(crate) fn build(
        kind: BroadPhaseKind,
        obstacles: &[(SharedShape, parry3d::math::Pose)],
        aabbs: &[Aabb],
    ) -> Self {
        match kind {
            BroadPhaseKind::Parry => {
                BroadPhase::Parry(Bvh::from_leaves(BvhBuildStrategy::default(), aabbs))
            }
            #[cfg(feature = "rapier")]
            BroadPhaseKind::Rapier => {
                let mut colliders = ColliderSet::new();
                let mut broad_phase = BroadPhaseBvh::new();
                let params = IntegrationParameters::default();
                for (i, ((shape, pose), aabb)) in obstacles.iter().zip(aabbs).enumerate() {
                    let collider = ColliderBuilder::new(shape.clone())
                        .position(*pose)
                        .user_data(i as u128)
                        .build();
                    let handle = colliders.insert(collider);
                    broad_phase.set_aabb(&params, handle, *aabb);
                }
                BroadPhase::Rapier(Box::new(RapierScene {
                    colliders,
                    bodies: RigidBodySet::new(),
                    broad_phase,
                }))
            }
        }
    }

    /// Call `visit` with the index of every obstacle whose box overlaps `aabb` (and
    /// possibly a few more), until it returns `true`; whether one did.
    #[inline]
    pub(crate) fn any(&self, aabb: &Aabb, mut visit: impl FnMut(usize) -> bool) -> bool {
        match self {
            BroadPhase::Parry(bvh) => {
                for leaf in bvh.leaves(|node| node.aabb().intersects(aabb)) {
                    if visit(leaf as usize) {
                        return true;
                    }
                }
                false
            }
            #[cfg(feature = "rapier")]
            BroadPhase::Rapier(scene) => {
                let dispatcher = parry3d::query::DefaultQueryDispatcher;
                let pipeline = scene.broad_phase.as_query_pipeline(
                    &dispatcher,
                    &scene.bodies,
                    &scene.colliders,
                    QueryFilter::default(),
                );
                for (_, collider) in pipeline.intersect_aabb_conservative(*aabb) {
                    if visit(collider.user_data as usize) {
                        return true;
                    }
                }
                false
            }
        }
    }
}
