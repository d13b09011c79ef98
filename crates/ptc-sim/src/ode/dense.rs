//! Dense output: the 4th-order continuous extension of Dormand–Prince 5(4).

use nalgebra::SVector;

/// The interpolant of one accepted step `[t_old, t_new]`, `h = t_new − t_old`.
///
/// With `θ = (t − t_old)/h`, `θ₁ = 1 − θ`, `k₁ = f(t_old, y_old)`,
/// `k₇ = f(t_new, y_new)` and the dense weights `dᵢ` (Hairer's `CONTD5`):
///
/// * `r₁ = y_old`, `r₂ = y_new − y_old`, `r₃ = h·k₁ − r₂`,
/// * `r₄ = r₂ − h·k₇ − r₃`, `r₅ = h·Σ dᵢ kᵢ`,
///
/// `u(θ) = r₁ + θ·(r₂ + θ₁·(r₃ + θ·(r₄ + θ₁·r₅)))`.
///
/// It is a quartic in `θ`, matches `y_old`, `y_new`, and both end
/// derivatives, and has local error `O(h⁵)` (order 4). `u(0) = y_old` and
/// `u(1) = y_new` are returned exactly.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct DenseOutput<const N: usize> {
    t_old: f64,
    t_new: f64,
    h: f64,
    y_old: SVector<f64, N>,
    y_new: SVector<f64, N>,
    r2: SVector<f64, N>,
    r3: SVector<f64, N>,
    r4: SVector<f64, N>,
    r5: SVector<f64, N>,
}

impl<const N: usize> DenseOutput<N> {
    /// Builds the interpolant from the step data; `h` is the step size used
    /// in the stages (`t_new − t_old` up to rounding).
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn new(
        t_old: f64,
        t_new: f64,
        h: f64,
        y_old: &SVector<f64, N>,
        y_new: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        k7: &SVector<f64, N>,
        r5: &SVector<f64, N>,
    ) -> Self {
        let r2 = y_new - y_old;
        let r3 = k1 * h - r2;
        let r4 = r2 - k7 * h - r3;
        Self {
            t_old,
            t_new,
            h,
            y_old: *y_old,
            y_new: *y_new,
            r2,
            r3,
            r4,
            r5: *r5,
        }
    }

    /// Start time `t_old` of the step.
    pub fn t_start(&self) -> f64 {
        self.t_old
    }

    /// End time `t_new` of the (full, untruncated) step.
    pub fn t_end(&self) -> f64 {
        self.t_new
    }

    /// Step size `h` used by the stages.
    pub fn step_size(&self) -> f64 {
        self.h
    }

    /// State at the start of the step.
    pub fn y_start(&self) -> &SVector<f64, N> {
        &self.y_old
    }

    /// State at the end of the step.
    pub fn y_end(&self) -> &SVector<f64, N> {
        &self.y_new
    }

    /// Evaluates `u(θ)`. Meant for `θ ∈ [0, 1]`; other values extrapolate
    /// the polynomial (no panic, but no accuracy either).
    pub fn eval_theta(&self, theta: f64) -> SVector<f64, N> {
        if theta == 0.0 {
            return self.y_old;
        }
        if theta == 1.0 {
            return self.y_new;
        }
        let theta1 = 1.0 - theta;
        self.y_old + (self.r2 + (self.r3 + (self.r4 + self.r5 * theta1) * theta) * theta1) * theta
    }

    /// Evaluates the interpolant at time `t` (`θ = (t − t_old)/h`); returns
    /// the stored end states exactly at `t = t_old` and `t = t_new`.
    pub fn eval(&self, t: f64) -> SVector<f64, N> {
        if t == self.t_old {
            return self.y_old;
        }
        if t == self.t_new {
            return self.y_new;
        }
        self.eval_theta((t - self.t_old) / self.h)
    }
}
