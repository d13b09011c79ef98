//! References `r(t)` with their derivatives, for tracking.

use super::error::PlantFault;
use serde::{Deserialize, Serialize};

/// The largest plant order a reference serves (`r, r', …, r^(n)`, so
/// `n + 1 <= REFERENCE_LEN`).
pub const REFERENCE_LEN: usize = 17;

/// A reference `r(t)` and its derivatives.
pub trait Reference: Sync {
    /// `out[k] = r^(k)(t)` for `k = 0 .. out.len()`; a user reference's
    /// error stops the run and comes out of it unchanged.
    fn derivatives(&self, t: f64, out: &mut [f64]) -> Result<(), PlantFault>;

    /// `true` if [`Reference::derivatives`] gives the derivatives of one
    /// function, `r^(k+1) = d r^(k)/dt` (the built-ins, to rounding). For a
    /// plant whose closed loop is the chain
    /// ([`super::Plant::closed_loop_is_chain`]) the error `e` then obeys the
    /// chain itself, and a continuous run evaluates the reference only where
    /// it forms the plant's state (the recorded samples, where a non-finite
    /// value still stops the run). The default, `false`, suits a user's
    /// reference: it is evaluated at every right-hand side, so the run
    /// integrates exactly the derivatives given and a fault stops it where
    /// it happens.
    fn exact_derivatives(&self) -> bool {
        false
    }
}

/// No reference: `r ≡ 0` (regulation to the origin).
#[derive(Debug, Clone, Copy, Default, PartialEq, Eq)]
pub struct Regulation;

impl Reference for Regulation {
    fn exact_derivatives(&self) -> bool {
        true
    }

    fn derivatives(&self, _t: f64, out: &mut [f64]) -> Result<(), PlantFault> {
        out.iter_mut().for_each(|o| *o = 0.0);
        Ok(())
    }
}

/// `r(t) = amplitude · sin(ω t + phase)`, so
/// `r^(k)(t) = amplitude · ω^k · sin(ω t + phase + k π/2)`.
#[derive(Debug, Clone, Copy, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Sine {
    /// The amplitude.
    pub amplitude: f64,
    /// The angular frequency `ω` (rad per time unit).
    pub omega: f64,
    /// The phase (rad).
    #[serde(default)]
    pub phase: f64,
}

impl Reference for Sine {
    fn exact_derivatives(&self) -> bool {
        true
    }

    fn derivatives(&self, t: f64, out: &mut [f64]) -> Result<(), PlantFault> {
        let (s, c) = (self.omega * t + self.phase).sin_cos();
        // sin(θ + kπ/2) cycles through s, c, −s, −c.
        let cycle = [s, c, -s, -c];
        let mut scale = self.amplitude;
        for (k, o) in out.iter_mut().enumerate() {
            *o = scale * cycle.get(k % 4).copied().unwrap_or(0.0);
            scale *= self.omega;
        }
        Ok(())
    }
}

/// `r(t) = Σ_j c_j (t − t0)^j`: a set-point (one coefficient) or a smooth
/// polynomial trajectory, `r^(k)(t) = Σ_{j>=k} c_j j!/(j−k)! (t − t0)^(j−k)`.
#[derive(Debug, Clone, PartialEq, Serialize, Deserialize)]
#[serde(deny_unknown_fields)]
pub struct Polynomial {
    /// `c_0, c_1, …` (lowest degree first).
    pub coeffs: Vec<f64>,
    /// The origin of the polynomial's time.
    #[serde(default)]
    pub t0: f64,
}

impl Reference for Polynomial {
    fn exact_derivatives(&self) -> bool {
        true
    }

    fn derivatives(&self, t: f64, out: &mut [f64]) -> Result<(), PlantFault> {
        let s = t - self.t0;
        for (k, o) in out.iter_mut().enumerate() {
            // Horner over j >= k of c_j j!/(j−k)! s^(j−k).
            let mut acc = 0.0;
            for (j, c) in self.coeffs.iter().enumerate().skip(k).rev() {
                let falling: f64 = ((j - k + 1)..=j).map(|m| m as f64).product();
                acc = acc * s + c * falling;
            }
            *o = acc;
        }
        Ok(())
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn sine_derivatives_by_central_differences() {
        let r = Sine {
            amplitude: 2.0,
            omega: 3.0,
            phase: 0.4,
        };
        let (t, h) = (0.7, 1e-5);
        let mut a = [0.0; 4];
        let mut p = [0.0; 4];
        let mut m = [0.0; 4];
        r.derivatives(t, &mut a).unwrap();
        r.derivatives(t + h, &mut p).unwrap();
        r.derivatives(t - h, &mut m).unwrap();
        // Central difference of r^(k) against r^(k+1): error ~ h² ω³ A/6 ≈ 1e-9.
        for k in 0..3 {
            let fd = (p[k] - m[k]) / (2.0 * h);
            assert!(
                (fd - a[k + 1]).abs() < 1e-7,
                "k = {k}: {fd} vs {}",
                a[k + 1]
            );
        }
        assert!((a[0] - 2.0 * (3.0 * 0.7f64 + 0.4).sin()).abs() < 1e-15);
    }

    #[test]
    fn polynomial_derivatives_by_hand() {
        // r = 1 + 2 s + 3 s² + 4 s³ at s = t − t0 = 0.5.
        let r = Polynomial {
            coeffs: vec![1.0, 2.0, 3.0, 4.0],
            t0: 1.5,
        };
        let mut out = [0.0; 5];
        r.derivatives(2.0, &mut out).unwrap();
        let s: f64 = 0.5;
        let expect = [
            1.0 + 2.0 * s + 3.0 * s * s + 4.0 * s * s * s,
            2.0 + 6.0 * s + 12.0 * s * s,
            6.0 + 24.0 * s,
            24.0,
            0.0,
        ];
        for (o, e) in out.iter().zip(expect) {
            assert!((o - e).abs() < 1e-14, "{o} vs {e}");
        }
    }
}
