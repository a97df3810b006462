//! [`Lanes`]: the arithmetic the SIMD sphere path needs, for one `f32` or eight lanes.
//!
//! The sphere kinematics ([`SphereArm`](crate::robot::SphereArm)) and the sphere-scene
//! tests ([`SphereScene`](super::SphereScene)) are written once over this trait: with
//! `f32` they check one configuration, with [`f32x8`] eight at once (a batch of
//! configurations, e.g. the states of a motion spread over the lanes); [`f32x4`] holds
//! four spheres of one configuration (the single-state check).

use std::ops::{Add, Mul, Neg, Sub};
use wide::{f32x4, f32x8};

/// One `f32` or a vector of `f32` lanes, with lane-wise arithmetic.
///
/// ```
/// use pathmodes::collision::Lanes;
/// use wide::f32x8;
/// let x = f32x8::from([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
/// assert!(x.any_le(f32x8::splat(0.5)));
/// assert!(!x.any_le(f32x8::splat(-1.0)));
/// assert_eq!(x.lane_max(), 7.0);
/// assert!(<f32 as Lanes>::splat(2.0).any_le(2.0));
/// ```
pub trait Lanes:
    Copy + Add<Output = Self> + Sub<Output = Self> + Mul<Output = Self> + Neg<Output = Self>
{
    /// Number of lanes.
    const WIDTH: usize;
    /// Every lane `x`.
    fn splat(x: f32) -> Self;
    /// Lane-wise sine and cosine.
    fn sin_cos(self) -> (Self, Self);
    /// Lane-wise maximum.
    fn max(self, other: Self) -> Self;
    /// Lane-wise minimum.
    fn min(self, other: Self) -> Self;
    /// Lane-wise absolute value.
    fn abs(self) -> Self;
    /// Lane-wise square root.
    fn sqrt(self) -> Self;
    /// Whether `self ≤ other` in at least one lane.
    fn any_le(self, other: Self) -> bool;
    /// The largest lane.
    fn lane_max(self) -> f32;
    /// Sine and cosine of every value of `x`, into `sin` and `cos` (as long as `x`).
    #[inline(always)]
    fn sin_cos_all(x: &[Self], sin: &mut [Self], cos: &mut [Self]) {
        for ((x, s), c) in x.iter().zip(sin).zip(cos) {
            (*s, *c) = x.sin_cos();
        }
    }
    /// `self · a + b`, lane-wise (fused where the target has FMA).
    #[inline(always)]
    fn mul_add(self, a: Self, b: Self) -> Self {
        self * a + b
    }
}

impl Lanes for f32 {
    const WIDTH: usize = 1;

    #[inline(always)]
    fn splat(x: f32) -> Self {
        x
    }

    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        f32::sin_cos(self)
    }

    /// Eight angles per SIMD sine–cosine: cheaper than one library call per angle.
    #[inline(always)]
    fn sin_cos_all(x: &[Self], sin: &mut [Self], cos: &mut [Self]) {
        for ((x, s), c) in x.chunks(8).zip(sin.chunks_mut(8)).zip(cos.chunks_mut(8)) {
            let mut lanes = [0.0f32; 8];
            lanes[..x.len()].copy_from_slice(x);
            let (vs, vc) = f32x8::from(lanes).sin_cos();
            s.copy_from_slice(&vs.to_array()[..x.len()]);
            c.copy_from_slice(&vc.to_array()[..x.len()]);
        }
    }

    #[inline(always)]
    fn max(self, other: Self) -> Self {
        f32::max(self, other)
    }

    #[inline(always)]
    fn min(self, other: Self) -> Self {
        f32::min(self, other)
    }

    #[inline(always)]
    fn abs(self) -> Self {
        f32::abs(self)
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        f32::sqrt(self)
    }

    #[inline(always)]
    fn any_le(self, other: Self) -> bool {
        self <= other
    }

    #[inline(always)]
    fn lane_max(self) -> f32 {
        self
    }
}

/// [`Lanes`] for a vector type of `wide`, each operation its own.
macro_rules! wide_lanes {
    ($t:ident, $width:expr) => {
        impl Lanes for $t {
            const WIDTH: usize = $width;

            #[inline(always)]
            fn splat(x: f32) -> Self {
                $t::splat(x)
            }

            #[inline(always)]
            fn sin_cos(self) -> (Self, Self) {
                $t::sin_cos(self)
            }

            #[inline(always)]
            fn max(self, other: Self) -> Self {
                $t::max(self, other)
            }

            #[inline(always)]
            fn min(self, other: Self) -> Self {
                $t::min(self, other)
            }

            #[inline(always)]
            fn abs(self) -> Self {
                $t::abs(self)
            }

            #[inline(always)]
            fn sqrt(self) -> Self {
                $t::sqrt(self)
            }

            #[inline(always)]
            fn any_le(self, other: Self) -> bool {
                self.simd_le(other).any()
            }

            #[inline(always)]
            fn lane_max(self) -> f32 {
                self.to_array()
                    .into_iter()
                    .fold(f32::NEG_INFINITY, f32::max)
            }

            #[inline(always)]
            fn mul_add(self, a: Self, b: Self) -> Self {
                $t::mul_add(self, a, b)
            }
        }
    };
}

wide_lanes!(f32x8, 8);
wide_lanes!(f32x4, 4);

/// Eight `f32` lanes as a plain array, for code compiled with wider vector instructions
/// than the build's baseline: the compiler vectorizes its lane-wise loops for the target
/// features of the function they are inlined into (AVX2: one 256-bit instruction per
/// operation, where [`f32x8`] built for the x86-64 baseline takes two 128-bit ones).
/// Every operation rounds as [`f32x8`]'s does (`mul_add` is a multiply then an add, not
/// fused; `sin_cos` is `f32x8`'s), so both give the same answers bit for bit.
///
/// ```
/// use pathmodes::collision::{Lanes, PlainF32x8};
/// let x = PlainF32x8([0.0, 1.0, 2.0, 3.0, 4.0, 5.0, 6.0, 7.0]);
/// let y = x.mul_add(PlainF32x8::splat(2.0), PlainF32x8::splat(1.0));
/// assert_eq!(y.0, [1.0, 3.0, 5.0, 7.0, 9.0, 11.0, 13.0, 15.0]);
/// assert!(x.any_le(PlainF32x8::splat(0.0)));
/// assert_eq!(x.lane_max(), 7.0);
/// ```
#[derive(Clone, Copy, Debug, PartialEq)]
#[repr(C, align(32))]
pub struct PlainF32x8(pub [f32; 8]);

impl PlainF32x8 {
    #[inline(always)]
    fn map2(self, other: Self, f: impl Fn(f32, f32) -> f32) -> Self {
        let mut out = [0.0; 8];
        for ((o, a), b) in out.iter_mut().zip(self.0).zip(other.0) {
            *o = f(a, b);
        }
        Self(out)
    }

    #[inline(always)]
    fn map(self, f: impl Fn(f32) -> f32) -> Self {
        Self(self.0.map(f))
    }
}

impl Add for PlainF32x8 {
    type Output = Self;
    #[inline(always)]
    fn add(self, other: Self) -> Self {
        self.map2(other, |a, b| a + b)
    }
}

impl Sub for PlainF32x8 {
    type Output = Self;
    #[inline(always)]
    fn sub(self, other: Self) -> Self {
        self.map2(other, |a, b| a - b)
    }
}

impl Mul for PlainF32x8 {
    type Output = Self;
    #[inline(always)]
    fn mul(self, other: Self) -> Self {
        self.map2(other, |a, b| a * b)
    }
}

impl Neg for PlainF32x8 {
    type Output = Self;
    #[inline(always)]
    fn neg(self) -> Self {
        self.map(|a| -a)
    }
}

impl Lanes for PlainF32x8 {
    const WIDTH: usize = 8;

    #[inline(always)]
    fn splat(x: f32) -> Self {
        Self([x; 8])
    }

    #[inline(always)]
    fn sin_cos(self) -> (Self, Self) {
        let (s, c) = f32x8::from(self.0).sin_cos();
        (Self(s.to_array()), Self(c.to_array()))
    }

    #[inline(always)]
    fn max(self, other: Self) -> Self {
        self.map2(other, f32::max)
    }

    #[inline(always)]
    fn min(self, other: Self) -> Self {
        self.map2(other, f32::min)
    }

    #[inline(always)]
    fn abs(self) -> Self {
        self.map(f32::abs)
    }

    #[inline(always)]
    fn sqrt(self) -> Self {
        self.map(f32::sqrt)
    }

    #[inline(always)]
    fn any_le(self, other: Self) -> bool {
        // No early exit: a lane-wise compare and one test of the mask.
        let mut any = false;
        for (a, b) in self.0.into_iter().zip(other.0) {
            any |= a <= b;
        }
        any
    }

    #[inline(always)]
    fn lane_max(self) -> f32 {
        self.0.into_iter().fold(f32::NEG_INFINITY, f32::max)
    }
}
