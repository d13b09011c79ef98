//! The Aldana-López et al. second-order fixed-time law with disturbance
//! rejection (Corollary 5, `n = 2`).
//!
//! The law is generic over the order `N` like every other law, so that code
//! generic in `N` (run-time dispatch over the plant order) can name it; its
//! constructor accepts `N = 2` only.

mod implicit;

use super::{ImplicitLine, Law};
use crate::error::{check_positive, Error};
use crate::real::Real;
use crate::real::{sign, FixedPow};
use nalgebra::SVector;

/// The parameters of [`AldanaLopezLaw`], named as in docs/method.md §5.
///
/// With the `serde` feature it reads from a table with exactly these ten
/// fields (unknown fields are rejected), as the `ptc` command's
/// `[law]` table with `kind = "aldana_lopez"`.
#[derive(Debug, Clone, Copy, PartialEq)]
#[cfg_attr(
    feature = "serde",
    derive(serde::Serialize, serde::Deserialize),
    serde(deny_unknown_fields)
)]
pub struct AldanaLopezParams<T> {
    /// `α1 > 0`.
    pub alpha1: T,
    /// `β1 > 0`.
    pub beta1: T,
    /// `α2 > 0`.
    pub alpha2: T,
    /// `β2 > 0`.
    pub beta2: T,
    /// `p > 0` with `k p < 1`.
    pub p: T,
    /// `q > 0` with `k q > 1`.
    pub q: T,
    /// `k > 0`.
    pub k: T,
    /// `Tc1 > 0`: the reaching-phase share of the UBST.
    pub tc1: T,
    /// `Tc2 > 0`: the sliding-phase share of the UBST.
    pub tc2: T,
    /// `L >= 0`: the disturbance bound `|δ| <= L`.
    pub l: T,
}

/// ```text
/// σ    = z_2 + sig( sig(z_2, 2) + (2 γ1²/Tc1²)(α1 z_1 + β1 sig(z_1, 3)), 1/2 )
/// w(z) = −[ (γ2/Tc2)(α2 |σ|^p + β2 |σ|^q)^k + (γ1²/(2 Tc1²))(α1 + 3 β1 z_1²) + ζ ] sign(σ)
/// γ1   = Γ(1/4)² / (2 α1^(1/2) Γ(1/2)) · (α1/β1)^(1/4)
/// γ2   = Γ(m_p) Γ(m_q) / (α2^k Γ(k) (q − p)) · (α2/β2)^(m_p)
/// m_p  = (1 − k p)/(q − p),   m_q = (k q − 1)/(q − p)
/// ζ    = L κ⁻²
/// ```
///
/// `ζ = L κ⁻²` covers both uses (typo T4 corrected): redesigned, the law sees
/// `π = κ⁻² δ`, so `ζ(τ) = (α Tc/η · e^(−α τ))² L = κ⁻² L`; autonomous
/// (`κ = 1`, e.g. as `w_L` after `Tc`), `ζ = L`. UBST of the z-system:
/// `T_f = Tc1 + Tc2`. `sign(0) = 0`.
///
/// `N` is the plant order, 2 by default; [`AldanaLopezLaw::new`] rejects any
/// other with [`Error::UnsupportedDimension`].
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct AldanaLopezLaw<T, const N: usize = 2> {
    params: AldanaLopezParams<T>,
    gamma1: T,
    gamma2: T,
    /// `2 γ1² / Tc1²`.
    c_sigma: T,
    /// `γ2 / Tc2`.
    c_reach: T,
    /// `γ1² / (2 Tc1²)`.
    c_z1: T,
    /// `3 β1`.
    three_beta1: T,
    /// `|σ|^p`, `|σ|^q` and `(·)^k`, each classified once (multiplications
    /// and a square root for Ex:Polyakov's `p = 1/2, q = 3, k = 3/2`).
    pow_p: FixedPow<T>,
    pow_q: FixedPow<T>,
    pow_k: FixedPow<T>,
}

/// The error for an Aldana-López law asked to work at order `n != 2`.
const fn order_error(n: usize) -> Error {
    Error::UnsupportedDimension {
        n,
        supported: "n = 2 (Aldana-López law)",
    }
}

impl<T: Real, const N: usize> AldanaLopezLaw<T, N> {
    /// Validates the parameters and computes `γ1`, `γ2` (with `libm::tgamma`,
    /// in `f64`). Fails with [`Error::UnsupportedDimension`] unless `N = 2`:
    ///
    /// ```
    /// use ptc_core::{AldanaLopezLaw, AldanaLopezParams};
    /// let p = AldanaLopezParams {
    ///     alpha1: 4.0, beta1: 0.25, alpha2: 4.0, beta2: 0.25,
    ///     p: 0.5, q: 3.0, k: 1.5, tc1: 5.0, tc2: 5.0, l: 1.0,
    /// };
    /// let e = AldanaLopezLaw::<f64, 3>::new(p).unwrap_err();
    /// assert_eq!(e.to_string(), "plant order n = 3 is not supported (supported: n = 2 (Aldana-López law))");
    /// ```
    ///
    /// ```
    /// use ptc_core::{AldanaLopezLaw, AldanaLopezParams};
    /// let w = AldanaLopezLaw::<f64>::new(AldanaLopezParams {
    ///     alpha1: 4.0, beta1: 0.25, alpha2: 4.0, beta2: 0.25,
    ///     p: 0.5, q: 3.0, k: 1.5, tc1: 5.0, tc2: 5.0, l: 1.0,
    /// })?;
    /// assert!((w.gamma1() - 3.708149).abs() < 1e-6);
    /// assert!(AldanaLopezLaw::<f64, 3>::new(*w.params()).is_err());
    /// # Ok::<(), ptc_core::Error>(())
    /// ```
    pub fn new(params: AldanaLopezParams<T>) -> Result<Self, Error> {
        if N != 2 {
            return Err(order_error(N));
        }
        let AldanaLopezParams {
            alpha1,
            beta1,
            alpha2,
            beta2,
            p,
            q,
            k,
            tc1,
            tc2,
            l,
        } = params;
        check_positive("alpha1", alpha1)?;
        check_positive("beta1", beta1)?;
        check_positive("alpha2", alpha2)?;
        check_positive("beta2", beta2)?;
        check_positive("p", p)?;
        check_positive("q", q)?;
        check_positive("k", k)?;
        check_positive("tc1", tc1)?;
        check_positive("tc2", tc2)?;
        crate::error::check_finite("l", l)?;
        if l < T::zero() {
            return Err(Error::OutOfRange {
                name: "l",
                range: "[0, inf)",
            });
        }
        if k * p >= T::one() {
            return Err(Error::KpNotBelowOne);
        }
        if k * q <= T::one() {
            return Err(Error::KqNotAboveOne);
        }
        let (a1, b1, a2, b2) = (
            alpha1.as_f64(),
            beta1.as_f64(),
            alpha2.as_f64(),
            beta2.as_f64(),
        );
        let (pf, qf, kf) = (p.as_f64(), q.as_f64(), k.as_f64());
        let g1 = gamma1_f64(a1, b1);
        let g2 = gamma2_f64(a2, b2, pf, qf, kf);
        let (t1, t2) = (tc1.as_f64(), tc2.as_f64());
        let gamma1 = T::of_f64(g1);
        let gamma2 = T::of_f64(g2);
        let c_sigma = T::of_f64(2.0 * g1 * g1 / (t1 * t1));
        let c_reach = T::of_f64(g2 / t2);
        let c_z1 = T::of_f64(g1 * g1 / (2.0 * t1 * t1));
        // γ1 and γ2 are products of powers of the parameters: with each
        // parameter finite and > 0 they overflow or vanish only for an
        // extreme parameter, the one of the pair farthest from 1 (the user's
        // name, not the derived constant's).
        for (name, v) in [
            (extreme("alpha1", a1, "beta1", b1), gamma1),
            (extreme("alpha2", a2, "beta2", b2), gamma2),
            ("tc1", c_sigma),
            ("tc2", c_reach),
            ("tc1", c_z1),
            ("beta1", T::of_f64(3.0) * beta1),
        ] {
            if !(v.finite() && v > T::zero()) {
                return Err(Error::OutOfRange {
                    name,
                    range: "values for which gamma1, gamma2 and the gains are finite and nonzero",
                });
            }
        }
        Ok(Self {
            params,
            gamma1,
            gamma2,
            c_sigma,
            c_reach,
            c_z1,
            three_beta1: T::of_f64(3.0) * beta1,
            pow_p: FixedPow::new(p),
            pow_q: FixedPow::new(q),
            pow_k: FixedPow::new(k),
        })
    }

    /// The parameters.
    pub fn params(&self) -> &AldanaLopezParams<T> {
        &self.params
    }
    /// `γ1 = Γ(1/4)² / (2 √α1 Γ(1/2)) (α1/β1)^(1/4)`
    /// (`= ∫_0^∞ dx / √(α1 x + β1 x³)`).
    pub fn gamma1(&self) -> T {
        self.gamma1
    }
    /// `γ2 = Γ(m_p) Γ(m_q) / (α2^k Γ(k) (q − p)) (α2/β2)^(m_p)`
    /// (`= ∫_0^∞ ds / (α2 s^p + β2 s^q)^k`).
    pub fn gamma2(&self) -> T {
        self.gamma2
    }

    /// The sliding variable
    /// `σ(z) = z_2 + sig(sig(z_2, 2) + (2 γ1²/Tc1²)(α1 z_1 + β1 sig(z_1, 3)), 1/2)`
    /// (`sig(s, 1/2) = √|s| sign(s)`, by `sqrt`).
    #[inline]
    pub fn sigma(&self, z: &SVector<T, N>) -> T {
        let (z1, z2) = (at(z, 0), at(z, 1));
        z2 + signed_sqrt(z2 * z2.abs() + self.g(z1))
    }

    /// `g(z_1) = (2 γ1²/Tc1²)(α1 z_1 + β1 z_1³)`, the `z_1` part of `σ`.
    #[inline]
    fn g(&self, z1: T) -> T {
        let a = &self.params;
        self.c_sigma * (a.alpha1 * z1 + a.beta1 * z1 * z1 * z1)
    }

    /// The switching surface `σ = 0` in closed form:
    /// `z_2 = −sig((γ1²/Tc1²)(α1 z_1 + β1 z_1³), 1/2)`.
    ///
    /// With `g = (2 γ1²/Tc1²)(α1 z_1 + β1 z_1³)`, `σ = 0` says
    /// `sig(sig(z_2, 2) + g, 1/2) = −z_2`, i.e. `sig(z_2, 2) + g = −sig(z_2, 2)`
    /// (`sig(·, 1/2)` is invertible with inverse `sig(·, 2)`), so
    /// `sig(z_2, 2) = −g/2`. `g` is formed as in [`Self::sigma`] and halved
    /// (exactly), so `σ` there is a few ε of `|z_2|`.
    #[inline]
    pub fn surface_z2(&self, z1: T) -> T {
        -signed_sqrt(self.g(z1) * T::of_f64(0.5))
    }
}

/// `z_i` (0-based), `0` past the end (never reached: the law exists for
/// `N = 2` only).
#[inline]
fn at<T: Real, const N: usize>(z: &SVector<T, N>, i: usize) -> T {
    z.get(i).copied().unwrap_or_else(T::zero)
}

/// `sig(s, 1/2) = √|s| sign(s)` by `sqrt` (correctly rounded, no `powf`).
#[inline]
fn signed_sqrt<T: Real>(s: T) -> T {
    let root = s.abs().sqrt();
    if s < T::zero() {
        -root
    } else {
        root
    }
}

impl<T: Real, const N: usize> AldanaLopezLaw<T, N> {
    /// The bracket `M = (γ2/Tc2)(α2 |σ|^p + β2 |σ|^q)^k + (γ1²/(2 Tc1²))(α1 + 3 β1 z_1²) + ζ`,
    /// so that `w = −M sign(σ)`. The powers are [`FixedPow`]s (within a few
    /// ε of `powf`; exact-integer and half-integer exponents need no `powf`).
    #[inline]
    fn magnitude(&self, z: &SVector<T, N>, s: T, kappa: T) -> T {
        self.magnitude_of(at(z, 0), s, self.params.l / (kappa * kappa))
    }

    /// [`Self::magnitude`] with `ζ` given: the bracket at `z_1`, `σ = s`.
    #[inline]
    fn magnitude_of(&self, z1: T, s: T, zeta: T) -> T {
        let a = &self.params;
        let m = s.abs();
        let reach = self.c_reach
            * self
                .pow_k
                .of(a.alpha2 * self.pow_p.of(m) + a.beta2 * self.pow_q.of(m));
        reach + self.c_z1 * (a.alpha1 + self.three_beta1 * z1 * z1) + zeta
    }
}

/// The name of whichever of `a` and `b` is farther from 1 in magnitude
/// (`|ln a|` against `|ln b|`; `a`'s on a tie).
fn extreme(name_a: &'static str, a: f64, name_b: &'static str, b: f64) -> &'static str {
    if libm::fabs(libm::log(b)) > libm::fabs(libm::log(a)) {
        name_b
    } else {
        name_a
    }
}

/// `γ1` in `f64`.
fn gamma1_f64(alpha1: f64, beta1: f64) -> f64 {
    let g14 = libm::tgamma(0.25);
    g14 * g14 / (2.0 * libm::sqrt(alpha1) * libm::tgamma(0.5)) * libm::pow(alpha1 / beta1, 0.25)
}

/// `γ2` in `f64`.
fn gamma2_f64(alpha2: f64, beta2: f64, p: f64, q: f64, k: f64) -> f64 {
    let mp = (1.0 - k * p) / (q - p);
    let mq = (k * q - 1.0) / (q - p);
    libm::tgamma(mp) * libm::tgamma(mq) / (libm::pow(alpha2, k) * libm::tgamma(k) * (q - p))
        * libm::pow(alpha2 / beta2, mp)
}

impl<T: Real, const N: usize> Law<T, N> for AldanaLopezLaw<T, N> {
    #[inline]
    fn eval(&self, z: &SVector<T, N>, kappa: T) -> T {
        let s = self.sigma(z);
        -self.magnitude(z, s, kappa) * sign(s)
    }
    fn eval_on_side(&self, z: &SVector<T, N>, kappa: T, side: T) -> T {
        let s = self.sigma(z);
        -self.magnitude(z, s, kappa) * sign(side)
    }
    fn settling_bound(&self) -> Option<T> {
        Some(self.params.tc1 + self.params.tc2)
    }
    fn switching(&self, z: &SVector<T, N>) -> Option<T> {
        Some(self.sigma(z))
    }
    fn surface_last(&self, z: &SVector<T, N>) -> Option<T> {
        Some(self.surface_z2(at(z, 0)))
    }
    /// The sign law's own solve (docs/method.md §7.8.1): the line's
    /// crossing of the surface `σ = 0` where the bracket `M` there admits
    /// it (sliding), else the root of `c v − m = −M(z0 + e v) sign σ` on
    /// the side the crossing leaves (reaching); `None` where the root is
    /// not shown unique (`c <= 0`, `e` not in the direction that increases
    /// `σ`, or `z_1` large enough for `c_z1 (α1 + 3 β1 z_1²)` to outgrow
    /// `c v`), for non-finite input, or when an iteration hits its cap.
    fn implicit_along(&self, line: &ImplicitLine<T, N>) -> Option<T> {
        self.solve_line(line)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used)]
mod tests {
    use super::*;

    /// An extreme `alpha1`, `beta1`, `alpha2` or `beta2` (which makes `γ1`
    /// or `γ2` overflow or vanish) is blamed on itself, not on `γ`.
    #[test]
    fn an_extreme_parameter_is_named() {
        let base = AldanaLopezParams {
            alpha1: 4.0,
            beta1: 0.25,
            alpha2: 4.0,
            beta2: 0.25,
            p: 0.5,
            q: 3.0,
            k: 1.5,
            tc1: 5.0,
            tc2: 5.0,
            l: 1.0,
        };
        type Set = fn(&mut AldanaLopezParams<f64>, f64);
        let cases: [(&str, Set); 4] = [
            ("alpha1", |p, v| p.alpha1 = v),
            ("beta1", |p, v| p.beta1 = v),
            ("alpha2", |p, v| p.alpha2 = v),
            ("beta2", |p, v| p.beta2 = v),
        ];
        let mut rejected = 0;
        for (name, set) in cases {
            for v in [1e308, 1e-308] {
                let mut p = base;
                set(&mut p, v);
                // Some extreme values still give finite constants (then
                // the law is accepted); those that do not name themselves.
                match AldanaLopezLaw::<f64>::new(p) {
                    Err(Error::OutOfRange { name: got, .. }) => {
                        assert_eq!(got, name, "{name} = {v:e}");
                        rejected += 1;
                    }
                    Ok(_) => {}
                    Err(e) => unreachable!("{name} = {v:e}: {e:?}"),
                }
            }
        }
        // alpha1 = 1e308 (γ1 = ∞), beta1 = 1e308 (3 β1 = ∞), alpha2 = 1e308.
        assert!(rejected >= 3, "{rejected}");
    }

    /// `z_1` over `±{0, subnormal, 1e-300 … 1e100}` (`z_1³` finite).
    fn z1_range() -> impl Iterator<Item = f64> {
        let special = [0.0, 5e-324, f64::MIN_POSITIVE];
        let decades = (0..=800).flat_map(|i| {
            let e = -300.0 + 0.5 * f64::from(i);
            [1.0, 1.7, 3.3, 7.9].map(move |m| m * libm::pow(10.0, e))
        });
        special.into_iter().chain(decades).flat_map(|v| [v, -v])
    }

    #[test]
    fn surface_is_the_root_of_sigma() {
        let w = crate::examples::polyakov_law::<f64>().unwrap();
        for z1 in z1_range() {
            let z2 = w.surface_last(&SVector::from([z1, 123.0])).unwrap();
            assert!(z2.is_finite(), "z1 = {z1:e}");
            assert!(z2 == 0.0 || z2.signum() == -z1.signum(), "z1 = {z1:e}");
            let s = w.switching(&SVector::from([z1, z2])).unwrap();
            // σ is the difference of two terms of size |z_2|.
            let scale = z2.abs().max(f64::MIN_POSITIVE);
            assert!(
                s.abs() <= 4.0 * f64::EPSILON * scale,
                "z1 = {z1:e}: sigma = {s:e}, z2 = {z2:e}"
            );
            // σ increasing in z_2 across the root (as the simulator assumes).
            let d = 1e-6 * scale;
            let below = w.switching(&SVector::from([z1, z2 - d])).unwrap();
            let above = w.switching(&SVector::from([z1, z2 + d])).unwrap();
            assert!(
                below < 0.0 && above > 0.0,
                "z1 = {z1:e}: {below:e} {above:e}"
            );
            // and monotone over a wide range of z_2.
            let mut prev = f64::NEG_INFINITY;
            for k in -20..=20 {
                let zk = z2 + f64::from(k) * (1.0 + z2.abs());
                let sk = w.switching(&SVector::from([z1, zk])).unwrap();
                assert!(sk >= prev, "z1 = {z1:e}, z2 = {zk:e}");
                prev = sk;
            }
        }
    }

    #[test]
    fn surface_in_f32() {
        let w = crate::examples::polyakov_law::<f32>().unwrap();
        for z1 in [0.0f32, 1e-30, -1e-10, 0.3, -2.0, 1e5, -1e10] {
            let z2 = w.surface_last(&SVector::from([z1, 0.0])).unwrap();
            let s = w.switching(&SVector::from([z1, z2])).unwrap();
            assert!(
                s.abs() <= 4.0 * f32::EPSILON * z2.abs(),
                "z1 = {z1:e}: sigma = {s:e}"
            );
        }
    }
}
