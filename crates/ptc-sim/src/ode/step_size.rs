//! Error norm, step-size controller and initial step selection, as in
//! Hairer's `DOPRI5` / `HINIT` (the controller optionally with the
//! predictive bound of Hairer's `RADAU5`, after Gustafsson).

use nalgebra::SVector;

use super::stats::Stats;
use super::OdeSystem;

/// Hairer's error norm:
/// `sqrt( (1/N) · Σᵢ ( eᵢ / (atolᵢ + rtolᵢ·max(|yᵢ|, |y_newᵢ|)) )² )`.
///
/// A zero scale with a nonzero error gives `+∞` (reject); `0/0` counts as 0.
pub(crate) fn error_norm<const N: usize>(
    err: &SVector<f64, N>,
    y: &SVector<f64, N>,
    y_new: &SVector<f64, N>,
    atol: &SVector<f64, N>,
    rtol: &SVector<f64, N>,
) -> f64 {
    if N == 0 {
        return 0.0;
    }
    let mut sum = 0.0;
    for ((((e, a), b), at), rt) in err
        .iter()
        .zip(y.iter())
        .zip(y_new.iter())
        .zip(atol.iter())
        .zip(rtol.iter())
    {
        let sk = at + rt * a.abs().max(b.abs());
        let r = if sk > 0.0 {
            e / sk
        } else if *e == 0.0 {
            0.0
        } else {
            f64::INFINITY
        };
        sum += r * r;
    }
    (sum / N as f64).sqrt()
}

/// `(1e-2)^(1/5)`: the floor of the previous accepted error (1e-2, as in
/// Hairer's `RADAU5`) in the predictive controller, as a fifth root.
const ERR_ACC_FLOOR_ROOT: f64 = 0.398_107_170_553_497_3;

/// `(1e-2)^(1/8) = 10^(−1/4)`: the same floor as an eighth root (DOP853).
const ERR_ACC_FLOOR_ROOT8: f64 = 0.562_341_325_190_349_1;

/// `(1e-2)^(1/4) = 10^(−1/2)`: the same floor as a fourth root (RODAS).
const ERR_ACC_FLOOR_ROOT4: f64 = 0.316_227_766_016_837_9;

/// The exponents of the controller for a pair whose error norm behaves as
/// `O(h^(1/q))`: `q = 1/5` for Dormand–Prince 5(4), `q = 1/8` for DOP853,
/// `q = 1/4` for RODAS (Hairer: `expo1 = 1/5 − 0.75·beta` in `DOPRI5`,
/// `1/8 − 0.2·beta` in `DOP853`; `rodas.f` uses `1/4` without `beta`, and
/// the weight 0.75 of `DOPRI5` is taken for a nonzero `beta`).
#[derive(Clone, Copy, Debug, PartialEq)]
pub(crate) enum ErrorOrder {
    /// Error `O(h⁴)`, `q = 1/4`.
    Four,
    /// Error `O(h⁵)`, `q = 1/5`.
    Five,
    /// Error `O(h⁸)`, `q = 1/8`.
    Eight,
}

impl ErrorOrder {
    /// `q`.
    pub(crate) fn q(self) -> f64 {
        match self {
            Self::Four => 0.25,
            Self::Five => 0.2,
            Self::Eight => 0.125,
        }
    }

    /// The weight of `beta` in `expo1 = q − weight·beta`.
    fn beta_weight(self) -> f64 {
        match self {
            Self::Four | Self::Five => 0.75,
            Self::Eight => 0.2,
        }
    }

    /// `(1e-2)^q`.
    fn floor_root(self) -> f64 {
        match self {
            Self::Four => ERR_ACC_FLOOR_ROOT4,
            Self::Five => ERR_ACC_FLOOR_ROOT,
            Self::Eight => ERR_ACC_FLOOR_ROOT8,
        }
    }
}

/// PI step-size controller of Hairer's `DOPRI5`, optionally with the
/// predictive (Gustafsson) bound of Hairer's `RADAU5`.
#[derive(Clone, Copy, Debug)]
pub(crate) struct StepSizeController {
    safety: f64,
    /// `1/fac_min` (largest shrink divisor).
    facc1: f64,
    /// `1/fac_max` (smallest divisor, i.e. largest growth).
    facc2: f64,
    beta: f64,
    expo1: f64,
    /// `q`: the predictive bound's root.
    q: f64,
    floor_root: f64,
    fac_old: f64,
    last_rejected: bool,
    predictive: bool,
    /// Previous accepted step: `(h_acc, max(err_acc, 1e-2)^(1/5))`.
    accepted: Option<(f64, f64)>,
}

impl StepSizeController {
    pub(crate) fn new(
        safety: f64,
        fac_min: f64,
        fac_max: f64,
        beta: f64,
        predictive: bool,
        order: ErrorOrder,
    ) -> Self {
        Self {
            safety,
            facc1: 1.0 / fac_min,
            facc2: 1.0 / fac_max,
            beta,
            expo1: order.q() - beta * order.beta_weight(),
            q: order.q(),
            floor_root: order.floor_root(),
            fac_old: 1e-4,
            last_rejected: false,
            predictive,
            accepted: None,
        }
    }

    /// Forgets the error history (after a restart).
    pub(crate) fn reset(&mut self) {
        self.fac_old = 1e-4;
        self.last_rejected = false;
        self.accepted = None;
    }

    /// Decides on a step of size `h` with error norm `err` (NaN/∞ reject).
    /// Returns `(accepted, h_new)`.
    pub(crate) fn decide(&mut self, h: f64, err: f64, h_max: f64) -> (bool, f64) {
        let fac11 = err.powf(self.expo1);
        if err <= 1.0 {
            // fac = err^expo1 / facold^beta, clamped to [1/fac_max, 1/fac_min] after safety.
            let fac = if self.beta == 0.0 {
                fac11
            } else {
                fac11 / self.fac_old.powf(self.beta)
            };
            let mut fac = (fac / self.safety).min(self.facc1).max(self.facc2);
            if self.predictive {
                // err^q: the predictive bound extrapolates the error's
                // trend, h_new = safety·h·(h/h_acc)·(err_acc/err²)^q, and
                // the smaller of the two steps is taken.
                let root = if self.expo1 == self.q {
                    fac11
                } else {
                    err.powf(self.q)
                };
                if let Some((h_acc, root_acc)) = self.accepted {
                    let gus = (h_acc / h) * (root * root / root_acc) / self.safety;
                    fac = fac.max(gus.min(self.facc1).max(self.facc2));
                }
                self.accepted = Some((h, root.max(self.floor_root)));
            }
            let mut h_new = h / fac;
            self.fac_old = err.max(1e-4);
            if h_new > h_max {
                h_new = h_max;
            }
            if self.last_rejected {
                h_new = h_new.min(h);
            }
            self.last_rejected = false;
            (true, h_new)
        } else {
            // `min` ignores a NaN operand: a NaN error shrinks by 1/facc1.
            let h_new = h / self.facc1.min(fac11 / self.safety);
            self.last_rejected = true;
            (false, h_new)
        }
    }
}

/// Hairer's `HINIT`: initial step guess from `f0 = f(t, y)` and one more
/// evaluation `f1 = f(t + h, y + h·f0)`, for a method of order `1/q`
/// (`q` = [`ErrorOrder::q`]: 5 or 8).
///
/// With `sk = atol + rtol·|y|`, `dnf = Σ (f0/sk)²`, `dny = Σ (y/sk)²`:
/// `h = 0.01·sqrt(dny/dnf)` (or 1e-6 if either is ≤ 1e-10), capped by
/// `h_cap`; `der2 = ‖(f1 − f0)/sk‖₂ / h`, `der12 = max(der2, sqrt(dnf))`,
/// `h1 = (0.01/der12)^q` (or `max(1e-6, 1e-3·h)` if `der12 ≤ 1e-15`),
/// result `min(100·h, h1, h_cap)`.
///
/// `h_cap` should be `min(h_max, distance to the next stop)` so that the
/// extra evaluation never looks past a stop.
#[allow(clippy::too_many_arguments)]
pub(crate) fn initial_step<const N: usize, S: OdeSystem<N> + ?Sized>(
    sys: &mut S,
    t: f64,
    y: &SVector<f64, N>,
    f0: &SVector<f64, N>,
    atol: &SVector<f64, N>,
    rtol: &SVector<f64, N>,
    h_cap: f64,
    order: ErrorOrder,
    stats: &mut Stats,
) -> f64 {
    let sk = atol + rtol.component_mul(&y.abs());
    let mut dnf = 0.0;
    let mut dny = 0.0;
    for ((f, yi), s) in f0.iter().zip(y.iter()).zip(sk.iter()) {
        dnf += (f / s).powi(2);
        dny += (yi / s).powi(2);
    }
    let mut h = if dnf <= 1e-10 || dny <= 1e-10 {
        1e-6
    } else {
        (dny / dnf).sqrt() * 0.01
    };
    if !h.is_finite() {
        h = 1e-6;
    }
    h = h.min(h_cap);
    let y1 = y + f0 * h;
    let f1 = sys.rhs(t + h, &y1);
    stats.rhs_evals = stats.rhs_evals.saturating_add(1);
    stats.initial_step_evals = stats.initial_step_evals.saturating_add(1);
    let mut der2 = 0.0;
    for ((a, b), s) in f1.iter().zip(f0.iter()).zip(sk.iter()) {
        der2 += ((a - b) / s).powi(2);
    }
    let der2 = der2.sqrt() / h;
    if !der2.is_finite() {
        // The trial point is bad (overflow, singularity): stay cautious.
        return (h * 1e-3).min(h_cap);
    }
    let der12 = der2.abs().max(dnf.sqrt());
    let h1 = if der12 <= 1e-15 {
        (h * 1e-3).max(1e-6)
    } else {
        (0.01 / der12).powf(order.q())
    };
    (100.0 * h).min(h1).min(h_cap)
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::*;

    #[test]
    fn error_norm_is_weighted_rms() {
        let e = SVector::<f64, 2>::new(1e-6, 2e-6);
        let y = SVector::<f64, 2>::new(1.0, -2.0);
        let y1 = SVector::<f64, 2>::new(3.0, 0.0);
        let atol = SVector::<f64, 2>::repeat(1e-6);
        let rtol = SVector::<f64, 2>::repeat(1e-3);
        // sk = (1e-6 + 3e-3, 1e-6 + 2e-3)
        let r0: f64 = 1e-6 / (1e-6 + 3e-3);
        let r1: f64 = 2e-6 / (1e-6 + 2e-3);
        let want: f64 = ((r0 * r0 + r1 * r1) / 2.0_f64).sqrt();
        assert!((error_norm(&e, &y, &y1, &atol, &rtol) - want).abs() < 1e-15);
        // Zero scale: 0/0 counts as 0, x/0 as infinity.
        let z = SVector::<f64, 2>::zeros();
        assert_eq!(error_norm(&z, &z, &z, &z, &rtol), 0.0);
        assert_eq!(error_norm(&e, &z, &z, &z, &rtol), f64::INFINITY);
    }

    /// The floors are `(1e-2)^q`.
    #[test]
    fn floor_roots_are_powers_of_the_floor() {
        for o in [ErrorOrder::Four, ErrorOrder::Five, ErrorOrder::Eight] {
            let want = 1e-2_f64.powf(o.q());
            assert!((o.floor_root() - want).abs() < 1e-15, "{o:?}");
        }
    }

    #[test]
    fn pi_controller_limits_and_no_growth_after_rejection() {
        let mut c = StepSizeController::new(0.9, 0.2, 10.0, 0.04, false, ErrorOrder::Five);
        // err = 0: maximal growth 10x.
        assert_eq!(c.decide(1.0, 0.0, f64::INFINITY), (true, 10.0));
        // h_max caps.
        assert_eq!(c.decide(1.0, 0.0, 2.0), (true, 2.0));
        // Huge / NaN error: reject with the maximal shrink 0.2x.
        let (acc, h) = c.decide(1.0, 1e30, f64::INFINITY);
        assert!(!acc && (h - 0.2).abs() < 1e-15);
        let (acc, h) = c.decide(1.0, f64::NAN, f64::INFINITY);
        assert!(!acc && (h - 0.2).abs() < 1e-15);
        // After a rejection the accepted step may not grow.
        let (acc, h) = c.decide(1.0, 1e-8, f64::INFINITY);
        assert!(acc && h == 1.0);
        // err = 1 with facold = 1e-8 → 1e-4 floor: fac = 1/(1e-4)^0.04/0.9.
        let (acc, h) = c.decide(1.0, 1.0, f64::INFINITY);
        let want = 1.0 / (1.0 / 1e-4_f64.powf(0.04) / 0.9);
        assert!(acc && (h - want).abs() < 1e-12, "{h} vs {want}");
        // I-part: err slightly above 1 rejects with h·0.9·err^(-0.17).
        let (acc, h) = c.decide(1.0, 2.0, f64::INFINITY);
        assert!(!acc && (h - 0.9 * 2.0_f64.powf(-0.17)).abs() < 1e-12);
    }

    #[test]
    fn predictive_bound_shrinks_before_a_rising_error() {
        let mut c = StepSizeController::new(0.92, 0.2, 10.0, 0.0, true, ErrorOrder::Five);
        // First accepted step: the I controller alone.
        let (acc, h) = c.decide(1.0, 0.1, f64::INFINITY);
        assert!(acc && (h - 0.92 * 0.1_f64.powf(-0.2)).abs() < 1e-12);
        // The error rose 0.1 -> 0.5 at the same h: the predictive step
        // 0.92 (0.1/0.5²)^(1/5) = 0.766 is below the I step 0.92·0.5^(-1/5).
        let (acc, h) = c.decide(1.0, 0.5, f64::INFINITY);
        let want = 0.92 * (0.1_f64 / 0.25).powf(0.2);
        assert!(acc && (h - want).abs() < 1e-12, "{h} vs {want}");
        assert!(h < 0.92 * 0.5_f64.powf(-0.2));
        // A falling error: the I step is the smaller one and is taken.
        let (acc, h) = c.decide(1.0, 0.05, f64::INFINITY);
        assert!(acc && (h - 0.92 * 0.05_f64.powf(-0.2)).abs() < 1e-12);
        // After a reset the history is gone.
        c.reset();
        let (_, h) = c.decide(1.0, 0.5, f64::INFINITY);
        assert!((h - 0.92 * 0.5_f64.powf(-0.2)).abs() < 1e-12);
    }
}
