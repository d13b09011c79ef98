//! The scalar type: `f32` or `f64`, through one bound.
//!
//! [`Real`] is nalgebra's [`RealField`] (so `SVector<T, N>` and `SMatrix<T, N, N>`
//! work with every operation) plus the few constants and conversions the
//! controller needs. It is sealed: the numerics (saturation limits, tolerances)
//! are justified for IEEE-754 binary32 and binary64 only.

use nalgebra::RealField;

mod sealed {
    pub trait Sealed {}
    impl Sealed for f32 {}
    impl Sealed for f64 {}
}

/// A real scalar for ptc: `f32` or `f64`.
pub trait Real: RealField + Copy + Default + sealed::Sealed {
    /// Largest finite value of the type.
    const MAX: Self;
    /// Machine epsilon (distance from 1 to the next larger value).
    const EPSILON: Self;
    /// Smallest positive normal value.
    const MIN_POSITIVE: Self;
    /// Converts from `f64` (rounding to nearest for `f32`).
    fn of_f64(v: f64) -> Self;
    /// Converts to `f64` (exact).
    fn as_f64(self) -> f64;
    /// Converts from `u32` (rounding to nearest for `f32` above `2^24`;
    /// one instruction on an FPU, no `f64` involved).
    fn of_u32(v: u32) -> Self;
    /// `true` unless the value is infinite or NaN.
    fn finite(self) -> bool;
    /// `true` if the value is NaN.
    fn nan(self) -> bool;
    /// `sig(s, a) + sig(s, b)` with one logarithm shared by both powers:
    /// [`sig_pair`] in `f64` (natural logarithm and `exp` in `f64`),
    /// [`sig_pair_f32`](crate::fixed_log::sig_pair_f32) in `f32` (the
    /// logarithm and both powers in fixed point, rounded once).
    fn sig_sum(s: Self, a: Self, b: Self) -> Self;
    /// `(sig(s, a) + sig(s, b), |s|^a)`: [`Real::sig_sum`]'s value (the
    /// same bits) and the first power it adds, from the same shared
    /// logarithm (for the derivative `(a |s|^a + b |s|^b)/|s|` with
    /// `|s|^b = |value| − |s|^a`):
    /// [`sig_pair_parts`] in `f64`,
    /// [`sig_pair_parts_f32`](crate::fixed_log::sig_pair_parts_f32) in `f32`.
    fn sig_sum_parts(s: Self, a: Self, b: Self) -> (Self, Self);
    /// A rough `log2 x` for a finite `x > 0`: the binary exponent plus a
    /// quartic in the significand's fraction `f ∈ [0, 1)` (least squares
    /// on `[0, 1]`, within `1.9e-4` absolute of `log2(1 + f)`), for the
    /// start of a solve, not its result. Subnormal, zero, `∞` or NaN
    /// arguments give a finite value of no meaning.
    fn log2_rough(self) -> Self;
    /// A rough `2^y`: `2^⌊y⌋` times a cubic in the fraction (least squares
    /// in relative terms on `[0, 1)`, within `1.7e-4` relative of `2^f`),
    /// `⌊y⌋` clamped to `[−126, 126]` (`f32`) or `[−1022, 1022]` (`f64`),
    /// NaN as `0`: always finite and positive.
    fn exp2_rough(self) -> Self;
}

/// `log2(1 + f) ≈ f (L1 + f (L2 + f (L3 + f L4)))` on `[0, 1)`.
const LOG2_ROUGH: [f64; 4] = [
    1.438_546_791_502_282_3,
    -0.678_081_485_770_622_2,
    0.323_630_368_199_446_9,
    -0.084_285_092_621_682,
];
/// `2^f ≈ 1 + f (E1 + f (E2 + f E3))` on `[0, 1)`.
const EXP2_ROUGH: [f64; 3] = [
    0.695_036_749_287_567_5,
    0.228_305_696_293_685_5,
    0.076_327_844_026_344_89,
];

/// The polynomial of [`LOG2_ROUGH`] at `f` in `T`.
#[inline]
fn log2_poly<T: Real>(f: T) -> T {
    let [c1, c2, c3, c4] = LOG2_ROUGH.map(T::of_f64);
    f * (c1 + f * (c2 + f * (c3 + f * c4)))
}

/// The polynomial of [`EXP2_ROUGH`] at `f` in `T`.
#[inline]
fn exp2_poly<T: Real>(f: T) -> T {
    let [c1, c2, c3] = EXP2_ROUGH.map(T::of_f64);
    T::one() + f * (c1 + f * (c2 + f * c3))
}

impl Real for f32 {
    const MAX: Self = f32::MAX;
    const EPSILON: Self = f32::EPSILON;
    const MIN_POSITIVE: Self = f32::MIN_POSITIVE;
    #[inline]
    fn of_f64(v: f64) -> Self {
        v as f32
    }
    #[inline]
    fn as_f64(self) -> f64 {
        f64::from(self)
    }
    #[inline]
    fn of_u32(v: u32) -> Self {
        v as f32
    }
    #[inline]
    fn finite(self) -> bool {
        self.is_finite()
    }
    #[inline]
    fn nan(self) -> bool {
        self.is_nan()
    }
    #[inline]
    fn sig_sum(s: Self, a: Self, b: Self) -> Self {
        crate::fixed_log::sig_pair_f32(s, a, b)
    }
    #[inline]
    fn sig_sum_parts(s: Self, a: Self, b: Self) -> (Self, Self) {
        crate::fixed_log::sig_pair_parts_f32(s, a, b)
    }
    #[inline]
    fn log2_rough(self) -> Self {
        let b = self.to_bits() & 0x7FFF_FFFF;
        let e = (b >> 23) as i32 - 127;
        let f = f32::from_bits((b & 0x007F_FFFF) | 0x3F80_0000) - 1.0;
        e as f32 + log2_poly(f)
    }
    #[inline]
    fn exp2_rough(self) -> Self {
        // y 2^23 in fixed point (the conversion saturates, NaN gives 0):
        // ⌊y⌋ by the arithmetic shift, the fraction from the low bits.
        let q = (self * 8_388_608.0) as i32;
        let n = (q >> 23).clamp(-126, 126);
        let f = f32::from_bits(0x3F80_0000 | (q as u32 & 0x007F_FFFF)) - 1.0;
        f32::from_bits(((n + 127) as u32) << 23) * exp2_poly(f)
    }
}

impl Real for f64 {
    const MAX: Self = f64::MAX;
    const EPSILON: Self = f64::EPSILON;
    const MIN_POSITIVE: Self = f64::MIN_POSITIVE;
    #[inline]
    fn of_f64(v: f64) -> Self {
        v
    }
    #[inline]
    fn as_f64(self) -> f64 {
        self
    }
    #[inline]
    fn of_u32(v: u32) -> Self {
        f64::from(v)
    }
    #[inline]
    fn finite(self) -> bool {
        self.is_finite()
    }
    #[inline]
    fn nan(self) -> bool {
        self.is_nan()
    }
    #[inline]
    fn sig_sum(s: Self, a: Self, b: Self) -> Self {
        sig_pair(s, a, b)
    }
    #[inline]
    fn sig_sum_parts(s: Self, a: Self, b: Self) -> (Self, Self) {
        sig_pair_parts(s, a, b)
    }
    #[inline]
    fn log2_rough(self) -> Self {
        let b = self.to_bits() & 0x7FFF_FFFF_FFFF_FFFF;
        let e = (b >> 52) as i32 - 1023;
        let f = f64::from_bits((b & 0x000F_FFFF_FFFF_FFFF) | 0x3FF0_0000_0000_0000) - 1.0;
        f64::from(e) + log2_poly(f)
    }
    #[inline]
    fn exp2_rough(self) -> Self {
        // As for f32, with y 2^52 in an i64.
        let q = (self * 4_503_599_627_370_496.0) as i64;
        let n = (q >> 52).clamp(-1022, 1022);
        let f = f64::from_bits(0x3FF0_0000_0000_0000 | (q as u64 & 0x000F_FFFF_FFFF_FFFF)) - 1.0;
        f64::from_bits(((n + 1023) as u64) << 52) * exp2_poly(f)
    }
}

/// The signed power `sig(s, p) = |s|^p · sign(s)` (the paper's `⌊s⌉^p`).
///
/// `sig(0, p) = 0` for every `p` (never NaN), and `sig(s, 1) = s`.
#[inline]
pub fn sig<T: Real>(s: T, p: T) -> T {
    if s == T::zero() {
        T::zero()
    } else {
        let m = s.abs().powf(p);
        if s < T::zero() {
            -m
        } else {
            m
        }
    }
}

/// `sig(s, a) + sig(s, b)` with one logarithm: `sign(s) (e^(a L) + e^(b L))`,
/// `L = ln|s|` (1 `ln` + 2 `exp` instead of 2 `powf`).
///
/// Accuracy, for finite `a`, `b` and `s ≠ 0`: `L` is rounded once (relative
/// error ≤ ε) and `a·L` once more, so each exponent is off by at most
/// `2 ε |a L|` absolutely, which `exp` turns into a relative error of each
/// term of at most `(2 |a L| + 1) ε` (first order; ε the machine epsilon).
/// The sum of the two same-signed terms has relative error at most
/// `(2 max(|a|, |b|) |L| + 2) ε`: `≤ 100 ε` for `|s| ∈ [1e-20, 1e20]` and
/// exponents `≤ 1`, `≤ 3200 ε` (7e-13 in f64) for `|s| ∈ [1e-300, 1e300]`
/// and exponents `≤ 2.3` (the Basin law's tests check this bound against
/// `powf` over that range in f64 and f32; worst seen in f64: 553 ε). `powf`
/// itself is accurate to about 1 ulp: this is the price of sharing the
/// logarithm.
///
/// Never NaN or ∞ where `sig(s, a) + sig(s, b)` is finite: `s = 0` gives 0,
/// and a non-finite result (an exponent at the overflow threshold, where the
/// rounded exponent may cross it) is recomputed with `powf`. A NaN `s` gives
/// NaN, as `sig` does.
#[inline]
pub fn sig_pair<T: Real>(s: T, a: T, b: T) -> T {
    if s == T::zero() {
        return T::zero();
    }
    let l = s.abs().ln();
    let m = (a * l).exp() + (b * l).exp();
    let m = if m.finite() || s.nan() {
        m
    } else {
        s.abs().powf(a) + s.abs().powf(b)
    };
    if s < T::zero() {
        -m
    } else {
        m
    }
}

/// `(sig(s, a) + sig(s, b), |s|^a)`: [`sig_pair`]'s value (the same bits)
/// and its first power `e^(a L)` (`L = ln|s|`), within `(2 |a L| + 1) ε`
/// relative (as in [`sig_pair`]); where [`sig_pair`] falls back to `powf`
/// (a non-finite sum), so does the power. `s = 0` gives `(0, 0)`.
#[inline]
pub fn sig_pair_parts<T: Real>(s: T, a: T, b: T) -> (T, T) {
    if s == T::zero() {
        return (T::zero(), T::zero());
    }
    let l = s.abs().ln();
    let pa = (a * l).exp();
    let m = pa + (b * l).exp();
    let (m, pa) = if m.finite() || s.nan() {
        (m, pa)
    } else {
        (s.abs().powf(a) + s.abs().powf(b), s.abs().powf(a))
    };
    (if s < T::zero() { -m } else { m }, pa)
}

/// `m^e` (`m >= 0`) for an exponent `e` fixed at construction: by
/// multiplications and at most one square root when `e` is a small integer
/// (`1 ..= 4`) or half-integer (`1/2 ..= 7/2`), else by `powf`.
///
/// Accuracy: each multiplication rounds once and `sqrt` is correctly rounded,
/// so `m^n` (`n − 1` products) has relative error at most `(n − 1) ε` and
/// `m^n · √m` at most `(n + 1/2) ε` (first order, ε the machine epsilon;
/// `≤ 3.5 ε` over the covered exponents), against about 1 ulp for `powf`;
/// the tests check `(n + 2) ε` against `powf` (its own ulp included) for
/// results in the normal range. A non-finite product of a finite `m` (at the
/// overflow threshold, where a rounded intermediate may cross it) is
/// recomputed with `powf`, so the result is never ∞ where `powf` is finite.
/// `0^e = 0`; NaN gives NaN.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct FixedPow<T> {
    e: T,
    kind: PowKind,
}

/// How [`FixedPow`] evaluates.
#[derive(Debug, Clone, Copy, PartialEq, Eq)]
enum PowKind {
    /// `m^n`, `n` in `1 ..= 4`.
    Int(u8),
    /// `m^n · √m`, `n` in `0 ..= 3`.
    HalfInt(u8),
    /// `powf`.
    General,
}

impl<T: Real> FixedPow<T> {
    /// Classifies `e` once (exactly: `e` or `e − 1/2` must be an integer).
    pub fn new(e: T) -> Self {
        let ef = e.as_f64();
        let kind = if (1.0..=4.0).contains(&ef) && libm::trunc(ef) == ef {
            PowKind::Int(ef as u8)
        } else if (0.5..=3.5).contains(&ef) && libm::trunc(ef - 0.5) == ef - 0.5 {
            PowKind::HalfInt((ef - 0.5) as u8)
        } else {
            PowKind::General
        };
        Self { e, kind }
    }

    /// The exponent.
    pub fn exponent(&self) -> T {
        self.e
    }

    /// `m^e` for `m >= 0`.
    #[inline]
    pub fn of(&self, m: T) -> T {
        let r = match self.kind {
            PowKind::Int(n) => int_pow(m, n),
            PowKind::HalfInt(n) => int_pow(m, n) * m.sqrt(),
            PowKind::General => return m.powf(self.e),
        };
        if r.finite() || !m.finite() {
            r
        } else {
            m.powf(self.e)
        }
    }
}

/// `m^n` by `n − 1` multiplications (`m^0 = 1`).
#[inline]
fn int_pow<T: Real>(m: T, n: u8) -> T {
    match n {
        0 => T::one(),
        1 => m,
        2 => m * m,
        3 => m * m * m,
        _ => {
            let m2 = m * m;
            m2 * m2
        }
    }
}

/// `sign(s)` with `sign(0) = 0` (and `sign(NaN) = 0`).
#[inline]
pub fn sign<T: Real>(s: T) -> T {
    if s > T::zero() {
        T::one()
    } else if s < T::zero() {
        -T::one()
    } else {
        T::zero()
    }
}

/// `true` if every component of `v` is finite.
#[inline]
pub fn all_finite<T: Real, const N: usize>(v: &nalgebra::SVector<T, N>) -> bool {
    v.iter().all(|c| c.finite())
}

/// `true` if `v` is finite and strictly positive.
#[inline]
pub(crate) fn positive<T: Real>(v: T) -> bool {
    v.finite() && v > T::zero()
}
