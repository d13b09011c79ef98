//! Benchmark support for ptc: the controllers that `benches/control.rs`
//! times, and hand-specialised straight-line implementations of Ex:Linear
//! (linear `n = 3`) and Ex:Basin1 (Basin `n = 3`) — "the limit": the
//! fastest scalar code for that one case — checked against ptc in the unit
//! tests.
//!
//! Not published; the benchmarks themselves are not part of CI (their unit
//! tests are).

use nalgebra::SVector;
use ptc_core::{Error, LinearLaw, PredefinedTimeController, TimeBaseGenerator};

/// A linear predefined-time controller of order `N` (`Tc = 10, α = η = 1`).
pub type LinearN<T, const N: usize> =
    PredefinedTimeController<T, N, LinearLaw<T, N>, LinearLaw<T, N>>;

/// `(k_1, …, k_n)` of `∏_{j=1..n} (s + n + j)`: roots at `−(n+1), …, −2n`,
/// left of `−α n` for `α = 1` (Lemma 2).
pub fn shifted_gains<const N: usize>() -> [f64; N] {
    // Coefficients of the monic polynomial, highest power first.
    let mut c = vec![1.0_f64];
    for j in 1..=N {
        let r = (N + j) as f64;
        let mut next = vec![0.0; c.len() + 1];
        for (i, ci) in c.iter().enumerate() {
            if let Some(v) = next.get_mut(i) {
                *v += ci;
            }
            if let Some(v) = next.get_mut(i + 1) {
                *v += ci * r;
            }
        }
        c = next;
    }
    let mut k = [0.0; N];
    for (ki, ci) in k.iter_mut().zip(c.iter().skip(1)) {
        *ki = *ci;
    }
    k
}

/// A linear controller of order `N` with [`shifted_gains`] in the window,
/// the same gains after it; `Tc = 10, α = η = 1`.
pub fn linear_n<T: ptc_core::Real, const N: usize>() -> Result<LinearN<T, N>, Error> {
    let k = shifted_gains::<N>();
    let mut kt = [T::zero(); N];
    for (o, v) in kt.iter_mut().zip(k.iter()) {
        *o = T::of_f64(*v);
    }
    let gain = TimeBaseGenerator::new(T::of_f64(10.0), T::one(), T::one())?;
    PredefinedTimeController::new(gain, LinearLaw::new(kt)?, LinearLaw::new(kt)?)
}

macro_rules! hand {
    ($modname:ident, $t:ty) => {
        /// Hand-specialised straight-line controllers for this float type.
        pub mod $modname {
            use super::*;
            use ptc_core::examples::{BasinExample, LinearExample};

            /// Ex:Linear written out: the window test, `κ = 1/(α Tc/η − α t)`,
            /// `u = κ (g3 x3 + κ (g2 x2 + κ g1 x1))` with `g` precomputed, the
            /// output clamp (NaN → 0); `w_L = k·x` after the window.
            #[derive(Debug, Clone, Copy)]
            pub struct HandLinear3 {
                /// `α Tc / η`.
                pub kinv0: $t,
                /// `α`.
                pub alpha: $t,
                /// `Tc`.
                pub tc: $t,
                /// `1/kappa_max`.
                pub kinv_min: $t,
                /// `kappa_max`.
                pub kappa_max: $t,
                /// `g = (f + ā)ᵀ Q⁻¹`.
                pub g: [$t; 3],
                /// The row of `w_L`: `w_L = f·x`.
                pub f_l: [$t; 3],
                /// Output limit.
                pub u_max: $t,
            }

            impl HandLinear3 {
                /// Precomputes the constants from ptc's Ex:Linear.
                pub fn from_ptc(c: &LinearExample<$t>) -> Self {
                    let gain = c.gain();
                    let aux = c.auxiliary();
                    let f =
                        ptc_core::Law::<$t, 3>::linear_row(c.w_l0()).unwrap_or_else(SVector::zeros);
                    let g = aux.q_inv().transpose() * (f + aux.coefficients_rev());
                    let fl =
                        ptc_core::Law::<$t, 3>::linear_row(c.w_l()).unwrap_or_else(SVector::zeros);
                    Self {
                        kinv0: gain.alpha() * gain.tc() / gain.eta(),
                        alpha: gain.alpha(),
                        tc: gain.tc(),
                        kinv_min: 1.0 / gain.kappa_max(),
                        kappa_max: gain.kappa_max(),
                        g: [g.x, g.y, g.z],
                        f_l: [fl.x, fl.y, fl.z],
                        u_max: c.u_max(),
                    }
                }

                /// `u(t, x)` (armed at `t0 = 0`).
                #[inline]
                pub fn control(&self, t: $t, x: &[$t; 3]) -> $t {
                    let [x1, x2, x3] = *x;
                    let u = if t >= 0.0 && t < self.tc {
                        let kinv = self.kinv0 - self.alpha * t;
                        let kappa = if kinv > self.kinv_min {
                            1.0 / kinv
                        } else {
                            self.kappa_max
                        };
                        let [g1, g2, g3] = self.g;
                        kappa * (g3 * x3 + kappa * (g2 * x2 + kappa * (g1 * x1)))
                    } else {
                        let [f1, f2, f3] = self.f_l;
                        f1 * x1 + f2 * x2 + f3 * x3
                    };
                    clamp(u, self.u_max)
                }
            }

            /// Ex:Basin1 written out: `y = Ω⁻¹ x`, `z = Q⁻¹ y`, the six signed
            /// powers (three `ln`, six `exp`), `υ = w + ā·z`, `u = κ³ υ`, the output clamp; `w_L`
            /// after the window.
            #[derive(Debug, Clone, Copy)]
            pub struct HandBasin3 {
                /// `α Tc / η`.
                pub kinv0: $t,
                /// `α`.
                pub alpha: $t,
                /// `Tc`.
                pub tc: $t,
                /// `1/kappa_max`.
                pub kinv_min: $t,
                /// `kappa_max`.
                pub kappa_max: $t,
                /// `Q⁻¹[2][1]` (the only off-diagonal entry used after
                /// `Q⁻¹[1][0] = Q⁻¹[2][0] = 0` for this `Q⁻¹`, kept general).
                pub q: [$t; 3],
                /// `ā = (a_3, a_2, a_1)`.
                pub a_rev: [$t; 3],
                /// `−k_{n+1−i} ρⁿ`.
                pub coef: [$t; 3],
                /// `ρ^−(i−1)`.
                pub scale: [$t; 3],
                /// Low exponents.
                pub pl: [$t; 3],
                /// High exponents.
                pub ph: [$t; 3],
                /// The row of `w_L`.
                pub f_l: [$t; 3],
                /// Output limit.
                pub u_max: $t,
            }

            impl HandBasin3 {
                /// Precomputes the constants from ptc's Ex:Basin1.
                pub fn from_ptc(c: &BasinExample<$t>) -> Self {
                    let gain = c.gain();
                    let aux = c.auxiliary();
                    let law = c.w_l0();
                    let k = law.gains();
                    let rho = law.rho();
                    let rho_n = rho * rho * rho; // as ptc (not powi)
                    let rho_inv = 1.0 / rho;
                    let (pl, ph) = law.exponents();
                    let qi = aux.q_inv();
                    let ar = aux.coefficients_rev();
                    let fl =
                        ptc_core::Law::<$t, 3>::linear_row(c.w_l()).unwrap_or_else(SVector::zeros);
                    Self {
                        kinv0: gain.alpha() * gain.tc() / gain.eta(),
                        alpha: gain.alpha(),
                        tc: gain.tc(),
                        kinv_min: 1.0 / gain.kappa_max(),
                        kappa_max: gain.kappa_max(),
                        q: [qi[(1, 0)], qi[(2, 0)], qi[(2, 1)]],
                        a_rev: [ar.x, ar.y, ar.z],
                        coef: [-k.z * rho_n, -k.y * rho_n, -k.x * rho_n],
                        scale: [1.0, rho_inv, rho_inv * rho_inv],
                        pl: [pl.x, pl.y, pl.z],
                        ph: [ph.x, ph.y, ph.z],
                        f_l: [fl.x, fl.y, fl.z],
                        u_max: c.u_max(),
                    }
                }

                /// `u(t, x)` (armed at `t0 = 0`).
                #[inline]
                pub fn control(&self, t: $t, x: &[$t; 3]) -> $t {
                    let [x1, x2, x3] = *x;
                    let u = if t >= 0.0 && t < self.tc {
                        let kinv = self.kinv0 - self.alpha * t;
                        let (kappa, kinv) = if kinv > self.kinv_min {
                            (1.0 / kinv, kinv)
                        } else {
                            (self.kappa_max, self.kinv_min)
                        };
                        let y1 = x1;
                        let y2 = x2 * kinv;
                        let y3 = x3 * (kinv * kinv);
                        let [q10, q20, q21] = self.q;
                        let z1 = y1;
                        let z2 = y2 + q10 * y1;
                        let z3 = y3 + (q20 * y1 + q21 * y2);
                        let s1 = z1 * self.scale[0];
                        let s2 = z2 * self.scale[1];
                        let s3 = z3 * self.scale[2];
                        let w = self.coef[0] * sig_pair(s1, self.pl[0], self.ph[0])
                            + self.coef[1] * sig_pair(s2, self.pl[1], self.ph[1])
                            + self.coef[2] * sig_pair(s3, self.pl[2], self.ph[2]);
                        let ups = w + self.a_rev[0] * z1 + self.a_rev[1] * z2 + self.a_rev[2] * z3;
                        ups * kappa * kappa * kappa
                    } else {
                        let [f1, f2, f3] = self.f_l;
                        f1 * x1 + f2 * x2 + f3 * x3
                    };
                    clamp(u, self.u_max)
                }
            }

            /// `(|s|^a + |s|^b) sign(s)` as ptc's Basin law computes it: in
            /// f64 sharing `L = ln|s|`, `e^(aL) + e^(bL)` (as
            /// `ptc_core::real::sig_pair`), `powf` if that overflows; in f32
            /// by `ptc_core::fixed_log::sig_pair_f32` (the logarithm in fixed
            /// point, as ptc); `0` at `0`.
            #[inline(always)]
            fn sig_pair(s: $t, a: $t, b: $t) -> $t {
                if s == 0.0 {
                    return 0.0;
                }
                if <$t>::EPSILON > 1e-10 {
                    // f32 here: the casts are the identity.
                    return ptc_core::fixed_log::sig_pair_f32(s as f32, a as f32, b as f32) as $t;
                }
                let m = s.abs();
                let l = m.ln();
                let r = (a * l).exp() + (b * l).exp();
                let r = if r.is_finite() || s.is_nan() {
                    r
                } else {
                    m.powf(a) + m.powf(b)
                };
                r.copysign(s)
            }

            /// Clamp to `±u_max`, NaN → 0.
            #[inline(always)]
            fn clamp(u: $t, u_max: $t) -> $t {
                if u.is_nan() {
                    0.0
                } else {
                    u.clamp(-u_max, u_max)
                }
            }
        }
    };
}

hand!(hand_f64, f64);
hand!(hand_f32, f32);

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::expect_used, clippy::indexing_slicing)]
mod tests {
    use super::*;
    use ptc_core::{examples, Controller};

    fn close64(a: f64, b: f64, rtol: f64) -> bool {
        a == b || (a - b).abs() <= rtol * a.abs().max(b.abs())
    }

    const XS: [[f64; 3]; 6] = [
        [50.0, 50.0, 50.0],
        [500.0, -500.0, 500.0],
        [5e4, 5e4, 5e4],
        [core::f64::consts::FRAC_PI_2, 5.0, 0.0],
        [3.0 * core::f64::consts::FRAC_PI_2, 500.0, -144e3],
        [-1e-3, 2e-4, 0.0],
    ];

    #[test]
    fn shifted_gains_n3() {
        // (s+4)(s+5)(s+6) = s^3 + 15 s^2 + 74 s + 120
        assert_eq!(shifted_gains::<3>(), [15.0, 74.0, 120.0]);
        assert!(linear_n::<f64, 2>().is_ok());
        assert!(linear_n::<f64, 6>().is_ok());
        assert!(linear_n::<f32, 6>().is_ok());
    }

    #[test]
    fn hand_linear_equals_ptc() {
        let c = examples::linear::<f64>().unwrap();
        let h = hand_f64::HandLinear3::from_ptc(&c);
        let c32 = examples::linear::<f32>().unwrap();
        let h32 = hand_f32::HandLinear3::from_ptc(&c32);
        for t in [0.0, 1.0, 5.0, 9.99, 9.999_999, 10.0, 15.0] {
            for x in XS {
                let p = c.control(t, &SVector::from(x));
                let q = h.control(t, &x);
                assert!(close64(p, q, 1e-14), "t={t} x={x:?}: ptc {p} hand {q}");
                let x32 = x.map(|v| v as f32);
                let p = c32.control(t as f32, &SVector::from(x32));
                let q = h32.control(t as f32, &x32);
                assert!(
                    close64(p as f64, q as f64, 1e-6),
                    "f32 t={t} x={x:?}: ptc {p} hand {q}"
                );
            }
        }
    }

    #[test]
    fn hand_basin_equals_ptc() {
        let c = examples::basin::<f64>().unwrap();
        let h = hand_f64::HandBasin3::from_ptc(&c);
        let c32 = examples::basin::<f32>().unwrap();
        let h32 = hand_f32::HandBasin3::from_ptc(&c32);
        for t in [0.0, 6.5, 30.0, 64.9, 64.999, 65.0, 70.0] {
            for x in XS {
                let p = c.control(t, &SVector::from(x));
                let q = h.control(t, &x);
                assert!(close64(p, q, 1e-13), "t={t} x={x:?}: ptc {p} hand {q}");
                let x32 = x.map(|v| v as f32);
                let p = c32.control(t as f32, &SVector::from(x32));
                let q = h32.control(t as f32, &x32);
                assert!(
                    close64(p as f64, q as f64, 1e-5),
                    "f32 t={t} x={x:?}: ptc {p} hand {q}"
                );
            }
        }
    }
}
