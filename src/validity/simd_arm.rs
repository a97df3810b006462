//! [`SimdArm`]: the SIMD sphere path of an arm (state checks on one `f32` configuration,
//! motion checks with the segment's states spread over eight lanes), and [`RakeMotion`],
//! the motion validator that uses it.

use super::{MotionValidity, StateValidity};
use crate::collision::{PlainF32x8, SphereScene, World};
use crate::robot::{MAX_JOINTS, OneScratch, RobotCollider, SphereArm, SphereScratch};
use crate::space::{Arm, ArmState, StateSpace, wrap_pi};
use std::cell::RefCell;
use std::sync::Arc;
use wide::f32x8;

/// Lanes of a motion-check batch.
const LANES: usize = 8;

thread_local! {
    static ONE: RefCell<(Vec<f32>, OneScratch)> = const { RefCell::new((Vec::new(), OneScratch::new())) };
    static EIGHT: RefCell<(Vec<f32x8>, SphereScratch<f32x8>)> = const { RefCell::new((Vec::new(), SphereScratch::new())) };
    static EIGHT_PLAIN: RefCell<(Vec<PlainF32x8>, SphereScratch<PlainF32x8>)> = const { RefCell::new((Vec::new(), SphereScratch::new())) };
}

/// The sphere model of an arm among a world of primitives, checked in `f32` SIMD.
///
/// Built only when it applies ([`SimdArm::new`] is `None` otherwise): the collider's
/// shapes are all spheres (the `spheres` model) and every obstacle is a sphere, box,
/// cylinder or capsule. It answers what [`RobotCollider::first_contact`] answers for the
/// same spheres, up to `f32` rounding at contact (kinematics in `f32` instead of `f64`).
///
/// Batches of eight run on 256-bit AVX2 instructions where the processor has them
/// (detected at run time; the build's baseline is 128-bit SSE2), with the same answers
/// bit for bit ([`PlainF32x8`]).
#[derive(Clone, Debug)]
pub struct SimdArm {
    arm: Arc<Arm>,
    model: SphereArm,
    scene: SphereScene,
    #[cfg(target_arch = "x86_64")]
    avx2: Option<pulp::x86::V3>,
}

impl SimdArm {
    /// The SIMD path of `arm` with `collider`'s spheres among `world`.
    pub fn new(arm: Arc<Arm>, collider: &RobotCollider, world: &World) -> Option<Self> {
        let scene = SphereScene::from_world(world)?;
        let variables = arm.group().variables(arm.robot());
        let model = SphereArm::new(arm.robot(), collider, &variables, arm.template())?;
        Some(Self {
            arm,
            model,
            scene,
            #[cfg(target_arch = "x86_64")]
            avx2: avx2_unless_disabled(),
        })
    }

    /// The same path on the build's baseline instructions only (no AVX2 batches), to
    /// compare the two.
    pub fn without_avx2(&self) -> Self {
        Self {
            #[cfg(target_arch = "x86_64")]
            avx2: None,
            ..self.clone()
        }
    }

    /// Whether batches of eight run on AVX2.
    pub fn uses_avx2(&self) -> bool {
        #[cfg(target_arch = "x86_64")]
        return self.avx2.is_some();
        #[cfg(not(target_arch = "x86_64"))]
        return false;
    }

    /// Whether the robot collides in at least one of eight configurations, given as
    /// `lane(d, l)`: coordinate `d` (of `dimension`) of lane `l`.
    #[inline]
    fn batch_collides(&self, dimension: usize, lane: impl Fn(usize, usize) -> f32) -> bool {
        #[cfg(target_arch = "x86_64")]
        if let Some(avx2) = self.avx2 {
            return EIGHT_PLAIN.with(|cell| {
                let mut guard = cell.borrow_mut();
                let (q, scratch) = &mut *guard;
                q.clear();
                q.extend((0..dimension).map(|d| PlainF32x8(std::array::from_fn(|l| lane(d, l)))));
                avx2.vectorize(Batch {
                    model: &self.model,
                    scene: &self.scene,
                    q,
                    scratch,
                })
            });
        }
        EIGHT.with(|cell| {
            let mut guard = cell.borrow_mut();
            let (q, scratch) = &mut *guard;
            q.clear();
            q.extend(
                (0..dimension)
                    .map(|d| f32x8::from(std::array::from_fn::<f32, LANES, _>(|l| lane(d, l)))),
            );
            self.model.collides(&self.scene, q, scratch)
        })
    }

    /// The same path with every robot sphere's radius grown by `margin` (see
    /// [`SphereArm::inflated`]).
    pub fn inflated(&self, margin: f32) -> Self {
        Self {
            model: self.model.inflated(margin),
            ..self.clone()
        }
    }

    /// The sphere model.
    pub fn model(&self) -> &SphereArm {
        &self.model
    }

    /// The obstacles as primitives.
    pub fn scene(&self) -> &SphereScene {
        &self.scene
    }

    /// Whether the robot at `state` touches nothing (joint limits are not checked).
    pub fn state_free(&self, state: &[f64]) -> bool {
        ONE.with(|cell| {
            let mut guard = cell.borrow_mut();
            let (q, scratch) = &mut *guard;
            q.clear();
            q.extend(state.iter().map(|&x| x as f32));
            #[cfg(target_arch = "x86_64")]
            if let Some(avx2) = self.avx2 {
                return !avx2.vectorize(One {
                    model: &self.model,
                    scene: &self.scene,
                    q,
                    scratch,
                });
            }
            !self.model.state_collides(&self.scene, q, scratch)
        })
    }

    /// Whether the robot touches nothing at any of `states` (up to eight at once; a
    /// short batch repeats its last state).
    ///
    /// # Panics
    /// When `states` is empty or holds more than eight states.
    pub fn states_free(&self, states: &[&[f64]]) -> bool {
        assert!((1..=LANES).contains(&states.len()), "1 to 8 states");
        let dimension = self.model.kinematics().dimension();
        !self.batch_collides(dimension, |d, l| states[l.min(states.len() - 1)][d] as f32)
    }

    /// Whether the states `a + (i / segments)(b − a)` for `i = 1 … segments − 1` (the
    /// arm's interpolation: the short way round for continuous joints, clamped into the
    /// limits otherwise) touch nothing — VAMP's *rake*: eight states evenly spread over
    /// the segment are checked together, then the rake steps back by one state, so a
    /// collision anywhere is found after few batches.
    pub fn interior_free(&self, a: &[f64], b: &[f64], segments: usize) -> bool {
        self.rake_free(a, b, segments, segments.saturating_sub(1))
    }

    /// Whether the states `a + (i / segments)(b − a)` for `i = 1 … segments` touch
    /// nothing: [`SimdArm::interior_free`] and the end state `b` itself (exactly `b`, in
    /// the first batch's last lane), so that the end costs no check of its own
    /// (`segments` of 0 counts as 1: `b` alone).
    pub fn segment_free(&self, a: &[f64], b: &[f64], segments: usize) -> bool {
        let segments = segments.max(1);
        self.rake_free(a, b, segments, segments)
    }

    /// The rake over the states `1 ..= last` of the segment cut into `segments`
    /// (`last ≤ segments`; state `segments` is `b`).
    fn rake_free(&self, a: &[f64], b: &[f64], segments: usize, last: usize) -> bool {
        if last == 0 {
            return true;
        }
        let arm = &self.arm;
        let dims = a.len().min(b.len());
        let deltas: Vec<f64> = (0..dims)
            .map(|i| {
                let d = b[i] - a[i];
                if arm.wraps()[i] { wrap_pi(d) } else { d }
            })
            .collect();
        let (wraps, bounds) = (arm.wraps(), arm.bounds());
        // A state coordinate per joint of the kinematics (at most `MAX_JOINTS`).
        assert!(
            dims <= MAX_JOINTS,
            "a SimdArm has at most {MAX_JOINTS} coordinates"
        );
        let mut lanes = [[0.0f32; LANES]; MAX_JOINTS];
        let batches = last.div_ceil(LANES);
        (0..batches).all(|k| {
            // Lane `l` of batch `k` checks state `(l + 1)·batches − k` (the first batch
            // holds the last state), as the arm interpolates; state `segments` is `b`.
            #[allow(clippy::needless_range_loop)] // `lanes[d][l]`: coordinate-major
            for l in 0..LANES {
                let i = ((l + 1) * batches - k).min(last);
                if i == segments {
                    for d in 0..dims {
                        lanes[d][l] = b[d] as f32;
                    }
                    continue;
                }
                let t = i as f64 / segments as f64;
                for d in 0..dims {
                    let x = a[d] + t * deltas[d];
                    let [lo, hi] = bounds[d];
                    lanes[d][l] = if wraps[d] {
                        wrap_pi(x)
                    } else {
                        x.clamp(lo, hi)
                    } as f32;
                }
            }
            !self.batch_collides(dims, |d, l| lanes[d][l])
        })
    }
}

/// AVX2 (x86-64-v3) where the processor has it, unless the environment variable
/// `PATHMODES_NO_AVX2` is set (to measure the baseline against it: the answers are the
/// same).
#[cfg(target_arch = "x86_64")]
fn avx2_unless_disabled() -> Option<pulp::x86::V3> {
    if std::env::var_os("PATHMODES_NO_AVX2").is_some() {
        return None;
    }
    pulp::x86::V3::try_new()
}

/// One batch check as a call that [`pulp`] compiles with AVX2: its body must be inlined
/// into that call (a closure's is not always), hence a type with an always-inlined `call`.
#[cfg(target_arch = "x86_64")]
struct Batch<'a> {
    model: &'a SphereArm,
    scene: &'a SphereScene,
    q: &'a [PlainF32x8],
    scratch: &'a mut SphereScratch<PlainF32x8>,
}

#[cfg(target_arch = "x86_64")]
impl pulp::NullaryFnOnce for Batch<'_> {
    type Output = bool;

    #[inline(always)]
    fn call(self) -> bool {
        self.model.collides(self.scene, self.q, self.scratch)
    }
}

/// One single-state check as a call compiled with AVX2 (see [`Batch`]).
#[cfg(target_arch = "x86_64")]
struct One<'a> {
    model: &'a SphereArm,
    scene: &'a SphereScene,
    q: &'a [f32],
    scratch: &'a mut OneScratch,
}

#[cfg(target_arch = "x86_64")]
impl pulp::NullaryFnOnce for One<'_> {
    type Output = bool;

    #[inline(always)]
    fn call(self) -> bool {
        self.model.state_collides(self.scene, self.q, self.scratch)
    }
}

/// Discrete motion checks of an arm on its [`SimdArm`]: the segment's end state's joint
/// limits, then the states between at the resolution and the end state in SIMD batches
/// ([`SimdArm::segment_free`]) — the same states
/// [`MotionValidator`](super::MotionValidator) checks one by one. The end state gets the
/// arm's own state check (what [`ArmValidity`](super::ArmValidity) with this `SimdArm`
/// checks), not a separate call to the given state validity: pair it with that one.
#[derive(Clone, Debug)]
pub struct RakeMotion {
    simd: Arc<SimdArm>,
    resolution: f64,
}

impl RakeMotion {
    /// Checks at least every `resolution` (space distance units) on `simd`.
    pub fn new(simd: Arc<SimdArm>, resolution: f64) -> Self {
        Self { simd, resolution }
    }
}

impl MotionValidity<Arm> for RakeMotion {
    fn check(
        &self,
        space: &Arm,
        _validity: &dyn StateValidity<ArmState>,
        a: &ArmState,
        b: &ArmState,
    ) -> bool {
        // The end state's check is the arm's (limits, then its spheres), the spheres in
        // the rake's first batch (`validity` is the same `SimdArm`'s state check).
        if !space.within_limits(b) {
            return false;
        }
        let segments = (space.distance(a, b) / self.resolution).ceil() as usize;
        self.simd.segment_free(a, b, segments)
    }

    fn resolution(&self) -> f64 {
        self.resolution
    }

    fn name(&self) -> &'static str {
        "discrete"
    }
}
