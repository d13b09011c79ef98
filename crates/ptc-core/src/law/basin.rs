//! The Basin et al. homogeneous fixed-time law, time-scaled (Corollary 4).

mod implicit;

use super::{ImplicitLine, Law};
use crate::error::{check_positive, Error};
use crate::hurwitz::check_hurwitz_gains;
use crate::real::Real;
use implicit::ImplicitTerm;

use nalgebra::SVector;

/// ```text
/// g_i(s) = sig(s, (n − n ε1)/(n − (i−1) ε1)) + sig(s, (n + n ε2)/(n + (i−1) ε2))
/// w(z)   = ρⁿ ( −k_n g_1(z_1) − k_{n−1} g_2(ρ⁻¹ z_2) − … − k_1 g_n(ρ^−(n−1) z_n) )
/// ```
///
/// with `sⁿ + k_1 sⁿ⁻¹ + … + k_n` Hurwitz, `0 < ε1 < 1`, `ε2 > 0`, `ρ > 0`.
/// Typo T2 corrected: the i-th argument is `ρ^−(i−1) z_i` (the paper prints
/// `ρ^(n−1) z_n` for the last one); it follows from the time scaling
/// `z_i(τ) = ρ^(i−1) ẑ_i(ρ τ)`. If the unscaled law's UBST `T_BBF` is given,
/// the scaled law's settling bound is `T_f = T_BBF / ρ`.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct BasinLaw<T: Real, const N: usize> {
    k: SVector<T, N>,
    eps1: T,
    eps2: T,
    rho: T,
    t_bbf: Option<T>,
    // Derived at construction.
    /// `−k_{n+1−i} ρⁿ`.
    coef: SVector<T, N>,
    /// `ρ^−(i−1)`.
    scale: SVector<T, N>,
    /// `(n − n ε1)/(n − (i−1) ε1)`.
    p_low: SVector<T, N>,
    /// `(n + n ε2)/(n + (i−1) ε2)`.
    p_high: SVector<T, N>,
    /// The implicit solve's constants per term (its monotonicity bound and
    /// the exponents' combinations in `g_i'`, `g_i''`).
    implicit: [ImplicitTerm<T>; N],
}

impl<T: Real, const N: usize> BasinLaw<T, N> {
    /// The unscaled law (`ρ = 1`) for gains `k`, `0 < eps1 < 1`, `eps2 > 0`.
    ///
    /// ```
    /// use ptc_core::BasinLaw;
    /// let w = BasinLaw::<f64, 3>::new([3.0, 3.0, 1.0], 3.0 / 22.0, 3.0 / 18.0)?
    ///     .with_ubst(578.38)?            // T_BBF (Basin et al. 2016, eq. 10)
    ///     .with_rho(578.38 / 15.0)?;     // T_f = T_BBF/ρ = 15
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn new(k: impl Into<SVector<T, N>>, eps1: T, eps2: T) -> Result<Self, Error> {
        let k: SVector<T, N> = k.into();
        check_hurwitz_gains(&k)?;
        let eps1 = check_positive("eps1", eps1)?;
        if eps1 >= T::one() {
            return Err(Error::OutOfRange {
                name: "eps1",
                range: "(0, 1)",
            });
        }
        let eps2 = check_positive("eps2", eps2)?;
        let mut law = Self {
            k,
            eps1,
            eps2,
            rho: T::one(),
            t_bbf: None,
            coef: SVector::zeros(),
            scale: SVector::zeros(),
            p_low: SVector::zeros(),
            p_high: SVector::zeros(),
            implicit: [ImplicitTerm::default(); N],
        };
        law.derive()?;
        Ok(law)
    }

    /// The time-scaled law with `ρ > 0` (UBST divided by `ρ`).
    pub fn with_rho(mut self, rho: T) -> Result<Self, Error> {
        self.rho = check_positive("rho", rho)?;
        self.derive()?;
        Ok(self)
    }

    /// Declares `T_BBF > 0`, the UBST of the unscaled law (`ρ = 1`).
    pub fn with_ubst(mut self, t_bbf: T) -> Result<Self, Error> {
        self.t_bbf = Some(check_positive("t_bbf", t_bbf)?);
        Ok(self)
    }

    /// The gains `(k_1, …, k_n)`.
    pub fn gains(&self) -> &SVector<T, N> {
        &self.k
    }
    /// `(ε1, ε2)`.
    pub fn eps(&self) -> (T, T) {
        (self.eps1, self.eps2)
    }
    /// `ρ`.
    pub fn rho(&self) -> T {
        self.rho
    }
    /// `T_BBF`, if declared.
    pub fn ubst_unscaled(&self) -> Option<T> {
        self.t_bbf
    }
    /// The exponents `(p_low_i, p_high_i)` of `g_i`.
    pub fn exponents(&self) -> (&SVector<T, N>, &SVector<T, N>) {
        (&self.p_low, &self.p_high)
    }

    fn derive(&mut self) -> Result<(), Error> {
        let n = T::of_f64(N as f64);
        // ρⁿ by repeated multiplication, not `powi`: `powi`'s result is
        // unspecified to the ulp (constant folding and the run-time routine
        // may differ), and the constructor must give the same law in every
        // build (host, firmware, inlined or not).
        let mut rho_n = T::one();
        for _ in 0..N {
            rho_n *= self.rho;
        }
        let rho_inv = T::one() / self.rho;
        if !(rho_n.finite() && rho_inv.finite() && rho_n > T::zero() && rho_inv > T::zero()) {
            return Err(Error::OutOfRange {
                name: "rho",
                range: "values with rho^n and 1/rho finite and nonzero",
            });
        }
        let mut s = T::one();
        for i in 0..N {
            let im1 = T::of_f64(i as f64);
            let k_rev = self.k.get(N - 1 - i).copied().unwrap_or_else(T::zero);
            if let Some(c) = self.coef.get_mut(i) {
                *c = -k_rev * rho_n;
            }
            if let Some(c) = self.scale.get_mut(i) {
                *c = s;
            }
            if let Some(c) = self.p_low.get_mut(i) {
                *c = (n - n * self.eps1) / (n - im1 * self.eps1);
            }
            if let Some(c) = self.p_high.get_mut(i) {
                *c = (n + n * self.eps2) / (n + im1 * self.eps2);
            }
            let (a, b) = (
                self.p_low.get(i).copied().unwrap_or_else(T::one),
                self.p_high.get(i).copied().unwrap_or_else(T::one),
            );
            if let Some(c) = self.implicit.get_mut(i) {
                *c = ImplicitTerm::new(-k_rev * rho_n, s, a, b);
            }
            s *= rho_inv;
        }
        if !crate::real::all_finite(&self.p_high) {
            return Err(Error::OutOfRange {
                name: "eps2",
                range: "values with n*(1 + eps2) finite",
            });
        }
        if !crate::real::all_finite(&self.coef) {
            return Err(Error::OutOfRange {
                name: "k",
                range: "values with k*rho^n finite",
            });
        }
        Ok(())
    }
}

/// `g(s) = sig(s, a) + sig(s, b)`, one term of the law, with one logarithm
/// shared by both powers ([`Real::sig_sum`]).
///
/// In `f64` by [`sig_pair`](crate::real::sig_pair) (3 `ln` + 6 `exp` per
/// call for `n = 3` instead of 6 `powf`; relative error at most
/// `(2 max(a, b) |ln|s|| + 2) ε`, about 1e-13 at worst). In `f32` by
/// [`sig_pair_f32`](crate::fixed_log::sig_pair_f32): the logarithm carried in
/// fixed point (Q48) rather than rounded to `f32`, whose error (up to about
/// 2.5e-5, `|ln|s|| ≤ 88`) the law's cancelling terms would amplify past
/// 1e-3; the sum is within `0.5 + 2^−4` ulp (docs/method.md §5.2.1).
#[inline]
fn g_term<T: Real>(s: T, a: T, b: T) -> T {
    T::sig_sum(s, a, b)
}

impl<T: Real, const N: usize> Law<T, N> for BasinLaw<T, N> {
    #[inline]
    fn eval(&self, z: &SVector<T, N>, _kappa: T) -> T {
        // `get(i)` with a zero default: the bound checks fold away, where
        // `let … else continue` on five Options does not (x86-64) and zipped
        // iterators spill registers (Cortex-M4F); the firmware README has
        // the instruction counts.
        let mut w = T::zero();
        for i in 0..N {
            let at = |v: &SVector<T, N>| v.get(i).copied().unwrap_or_else(T::zero);
            w +=
                at(&self.coef) * g_term(at(z) * at(&self.scale), at(&self.p_low), at(&self.p_high));
        }
        w
    }
    fn settling_bound(&self) -> Option<T> {
        self.t_bbf.map(|t| t / self.rho)
    }
    /// The law's own solve: safeguarded Newton on the increasing
    /// `φ(v) = c v − m − w(z0 + e v)` (docs/method.md §7.8.2); `None` where
    /// `φ` is not shown increasing or the solve does not end within its cap.
    fn implicit_along(&self, line: &ImplicitLine<T, N>) -> Option<T> {
        self.solve_line(line)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    // The crate is no_std unless its `std` feature is on (as it is when the
    // whole workspace is built: feature unification).
    #[cfg(not(feature = "std"))]
    extern crate std;
    use crate::real::Real;
    use crate::real::{sig, sig_pair};
    use std::eprintln;

    /// `eps2 = 1e308` makes `p_high` non-finite: the error names `eps2`,
    /// not the gains.
    #[test]
    fn an_overflowing_eps2_is_named() {
        let r = super::BasinLaw::<f64, 3>::new([3.0, 3.0, 1.0], 3.0 / 22.0, 1e308);
        assert!(
            matches!(r, Err(crate::Error::OutOfRange { name: "eps2", .. })),
            "{r:?}"
        );
    }

    /// Exponent pairs spanning the Basin exponents' range: `p_low` in
    /// `(0, 1]`, `p_high` in `[1, n]` (here up to 2.3), Ex:Basin1's included.
    const PAIRS: [(f64, f64); 6] = [
        (0.8636363636363636, 1.1666666666666667),
        (0.9090909090909091, 1.105263157894737),
        (0.95, 1.05),
        (0.05, 2.3),
        (0.5, 1.0),
        (1.0, 1.0),
    ];

    /// `sig_pair(s, a, b)` against `sig(s, a) + sig(s, b)` (two `powf`):
    /// equal if that is not finite, else within the documented bound
    /// `(2 max(a, b) |ln|s|| + 2) ε` plus 2 ε for `powf`'s own rounding.
    /// Returns the relative error in units of ε.
    fn check_against_powf<T: Real>(s: T, a: T, b: T) -> f64 {
        let want = sig(s, a) + sig(s, b);
        let got = sig_pair(s, a, b);
        if !want.finite() {
            assert!(
                got == want,
                "s = {}: {} vs {}",
                s.as_f64(),
                got.as_f64(),
                want.as_f64()
            );
            return 0.0;
        }
        let rel = ((got - want).abs() / want.abs()).as_f64() / T::EPSILON.as_f64();
        let bound = 2.0 * a.max(b).as_f64() * s.abs().ln().abs().as_f64() + 4.0;
        assert!(
            rel <= bound,
            "s = {:e}, ({}, {}): {rel} eps > {bound} eps",
            s.as_f64(),
            a.as_f64(),
            b.as_f64()
        );
        rel
    }

    /// Over `|s|` from 1e-300 to 1e300 (f64) and 1e-37 to 1e37 (f32), both
    /// signs.
    #[test]
    fn sig_pair_matches_powf_within_its_bound() {
        let mut worst = 0.0f64;
        for &(a, b) in &PAIRS {
            for k in -30_000..=30_000 {
                let m = 10f64.powf(f64::from(k) * 0.01);
                for s in [m, -m] {
                    worst = worst.max(check_against_powf(s, a, b));
                }
            }
            for k in -3_700..=3_700 {
                let m = 10f32.powf(k as f32 * 0.01);
                for s in [m, -m] {
                    check_against_powf(s, a as f32, b as f32);
                }
            }
        }
        eprintln!("worst relative error (f64): {worst:.0} eps");
    }

    /// `sig_pair_parts` (f64): the value has `sig_pair`'s bits, the power
    /// is within `sig_pair`'s bound `(2 |a L| + 1) ε` of `powf` (plus 2 ε for
    /// `powf`'s own rounding).
    #[test]
    fn sig_pair_parts_matches_sig_pair_and_powf() {
        use crate::real::sig_pair_parts;
        for &(a, b) in &PAIRS {
            for k in -3_000..=3_000 {
                let m = 10f64.powf(f64::from(k) * 0.1);
                for s in [m, -m] {
                    let (g, pa) = sig_pair_parts(s, a, b);
                    assert_eq!(g.to_bits(), sig_pair(s, a, b).to_bits());
                    let want = m.powf(a);
                    let bound = (2.0 * a * m.ln().abs() + 3.0) * f64::EPSILON;
                    assert!((pa - want).abs() <= bound * want, "s = {s:e}, a = {a}");
                }
            }
        }
        assert_eq!(sig_pair_parts(0.0f64, 0.9, 1.1), (0.0, 0.0));
    }

    /// `min_slope(a, b)` against the least of `a s^(a−1) + b s^(b−1)` over a
    /// dense logarithmic grid of `s` (step `10^0.001`: the minimum is flat,
    /// so the grid's least value is within about `1e-6` relative of it, and
    /// never below it).
    #[test]
    fn min_slope_is_the_least_slope() {
        for &(a, b) in &PAIRS[..5] {
            let got = super::implicit::min_slope(a, b);
            let grid = (-10_000..=10_000)
                .map(|k| {
                    let s = 10f64.powf(f64::from(k) * 1e-3);
                    a * s.powf(a - 1.0) + b * s.powf(b - 1.0)
                })
                .fold(f64::INFINITY, f64::min);
            if a < 1.0 && b > 1.0 {
                assert!(got <= grid * (1.0 + 1e-12), "({a}, {b}): {got} > {grid}");
                assert!(got >= grid * (1.0 - 1e-5), "({a}, {b}): {got} < {grid}");
            } else {
                assert_eq!(got, 0.0, "({a}, {b})");
            }
        }
        assert_eq!(super::implicit::min_slope(1.0f64, 1.0), 0.0);
        assert_eq!(super::implicit::min_slope(0.5f64, f64::NAN), 0.0);
    }

    /// No NaN or ∞ where `sig + sig` has none: zero, subnormal, huge and
    /// extreme arguments; NaN and ∞ propagate as with `sig`.
    #[test]
    fn sig_pair_is_total_like_sig() {
        let specials = [
            0.0,
            -0.0,
            f64::MIN_POSITIVE,
            5e-324,
            -1e-310,
            1e300,
            -1e308,
            f64::MAX,
            -f64::MAX,
            f64::INFINITY,
            f64::NEG_INFINITY,
        ];
        for &(a, b) in &PAIRS {
            for s in specials {
                let want = sig(s, a) + sig(s, b);
                let got = sig_pair(s, a, b);
                assert_eq!(got.is_finite(), want.is_finite(), "s = {s:e}, ({a}, {b})");
                if want.is_finite() && want != 0.0 {
                    assert!((got - want).abs() <= 1e-12 * want.abs(), "s = {s:e}");
                } else {
                    assert_eq!(got, want, "s = {s:e}, ({a}, {b})");
                }
            }
            assert!(sig_pair(f64::NAN, a, b).is_nan());
        }
        assert_eq!(sig_pair(0.0f32, 0.9, 1.1), 0.0);
        assert!(sig_pair(f32::MAX, 1.0, 0.5).is_finite());
    }
}
