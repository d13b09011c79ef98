//! Dense output: the continuous extension of one accepted step (4th order
//! for Dormand–Prince 5(4), 7th order for DOP853).

use nalgebra::SVector;

/// Which polynomial an interpolant is (see [`DenseOutput`]).
#[derive(Clone, Copy, Debug, PartialEq, Eq)]
pub enum DenseOrder {
    /// Cubic Hermite through the step's end values and end derivatives
    /// (order 3): a DOP853 step whose 7th-order extension was not asked for
    /// (`Options::dense_every_step = false` and no event in the step).
    Hermite3,
    /// The 4th-order continuous extension of Dormand–Prince 5(4).
    Dopri4,
    /// The 7th-order continuous extension of DOP853.
    Dop7,
    /// The 3rd-order continuous extension of RODAS.
    Rodas3,
}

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
/// derivatives, and has local error `O(h⁵)` (order 4) ([`DenseOrder::Dopri4`]).
///
/// For DOP853 (Hairer's `CONTD8`), with `k₁₃ = f(t_new, y_new)` and the
/// coefficients `r₅ … r₈ = h·Σᵢ dⱼᵢ kᵢ` over the stages 1, 6–16:
///
/// `u(θ) = r₁ + θ·(r₂ + θ₁·(r₃ + θ·(r₄ + θ₁·P(θ))))`,
/// `P(θ) = r₅ + θ·(r₆ + θ₁·(r₇ + θ·r₈))`,
///
/// a polynomial of degree 7 with local error `O(h⁸)` ([`DenseOrder::Dop7`]);
/// with `P ≡ 0` it is the cubic Hermite interpolant ([`DenseOrder::Hermite3`]).
///
/// For RODAS, with its dense coefficients `K₁`, `K₂` (`rodas.rs`):
/// `u(θ) = θ₁·y_old + θ·(y_new + θ₁·(K₁ + θ·K₂))
///       = r₁ + θ·(r₂ + θ₁·(K₁ + θ·K₂))`, of order 3 ([`DenseOrder::Rodas3`]).
///
/// `u(0) = y_old` and `u(1) = y_new` are returned exactly.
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
    /// `r₆ … r₈` (zero unless [`DenseOrder::Dop7`]).
    r6_8: [SVector<f64, N>; 3],
    order: DenseOrder,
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
            r6_8: [SVector::zeros(); 3],
            order: DenseOrder::Dopri4,
        }
    }

    /// The DOP853 interpolant: the cubic Hermite part from the step ends
    /// (`k1 = f(t_old, y_old)`, `k13 = f(t_new, y_new)`) and, if `high` is
    /// given, the 7th-order coefficients `r₅ … r₈`.
    #[allow(clippy::too_many_arguments)]
    pub(crate) fn dop853(
        t_old: f64,
        t_new: f64,
        h: f64,
        y_old: &SVector<f64, N>,
        y_new: &SVector<f64, N>,
        k1: &SVector<f64, N>,
        k13: &SVector<f64, N>,
        high: Option<&[SVector<f64, N>; 4]>,
    ) -> Self {
        let mut d = Self::new(t_old, t_new, h, y_old, y_new, k1, k13, &SVector::zeros());
        d.order = DenseOrder::Hermite3;
        if let Some(r) = high {
            d.set_high_order(r);
        }
        d
    }

    /// The RODAS interpolant from the step ends and its dense coefficients
    /// `K₁`, `K₂` (kept in `r₃`, `r₄`).
    pub(crate) fn rodas(
        t_old: f64,
        t_new: f64,
        h: f64,
        y_old: &SVector<f64, N>,
        y_new: &SVector<f64, N>,
        k: &[SVector<f64, N>; 2],
    ) -> Self {
        let [k1, k2] = k;
        Self {
            t_old,
            t_new,
            h,
            y_old: *y_old,
            y_new: *y_new,
            r2: y_new - y_old,
            r3: *k1,
            r4: *k2,
            r5: SVector::zeros(),
            r6_8: [SVector::zeros(); 3],
            order: DenseOrder::Rodas3,
        }
    }

    /// Upgrades a [`DenseOrder::Hermite3`] interpolant to the 7th-order one.
    pub(crate) fn set_high_order(&mut self, r: &[SVector<f64, N>; 4]) {
        let [r5, r6, r7, r8] = r;
        self.r5 = *r5;
        self.r6_8 = [*r6, *r7, *r8];
        self.order = DenseOrder::Dop7;
    }

    /// Which polynomial this is.
    pub fn order(&self) -> DenseOrder {
        self.order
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
        match self.order {
            DenseOrder::Dopri4 => {
                self.y_old
                    + (self.r2 + (self.r3 + (self.r4 + self.r5 * theta1) * theta) * theta1) * theta
            }
            DenseOrder::Hermite3 => {
                self.y_old + (self.r2 + (self.r3 + self.r4 * theta) * theta1) * theta
            }
            DenseOrder::Rodas3 => {
                self.y_old + (self.r2 + (self.r3 + self.r4 * theta) * theta1) * theta
            }
            DenseOrder::Dop7 => {
                let [r6, r7, r8] = &self.r6_8;
                let p = self.r5 + (r6 + (r7 + r8 * theta) * theta1) * theta;
                self.y_old + (self.r2 + (self.r3 + (self.r4 + p * theta1) * theta) * theta1) * theta
            }
        }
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
