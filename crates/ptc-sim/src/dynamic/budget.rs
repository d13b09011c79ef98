//! [`MemoryEstimate`]: the memory a run or a sweep will hold for its
//! results, estimated from its parameters before it starts, and the check
//! that refuses it above a limit ([`DEFAULT_MAX_MEMORY`]) with an
//! [`OverBudget`] naming the parameter to change, instead of running until
//! an allocation fails (which aborts the process).
//!
//! The estimate is an upper bound on the recorded rows times their size:
//!
//! * the uniform grid: `⌊(t_end − t_start) / grid_dt⌋ + 1` points;
//! * sampled-data: `⌈(t_end − t_start) / h⌉ + 1` samples;
//! * continuous with `record_steps`: at most `max_steps + STEP_EXTRAS`
//!   points (every accepted step, the switch times, the mode changes and
//!   the samples while held at the origin);
//! * a row of order `n`: [`sample_bytes`]`(n)`;
//! * a sweep: `states ×` [`sweep_row_bytes`]`(n, thresholds)`.

use super::error::{BudgetDriver, OverBudget};
use super::mode::SimMode;
use crate::closed_loop::SimOptions;

/// The default limit of a run's or a sweep's estimated memory: 2 GiB.
pub const DEFAULT_MAX_MEMORY: u64 = 2 << 30;

/// Rows a continuous run records besides its accepted steps, at most: the
/// initial point, the switch times and mode changes, and the 200 samples of
/// each stretch held at the origin (one per phase).
pub const STEP_EXTRAS: u64 = 1024;

/// How many copies of a recorded row a front end holds at its peak: the
/// generic trajectory, its order-erased copy, and the front end's arrays
/// (numpy, or the figure's series).
const COPIES: u64 = 3;

/// The bytes one recorded row of order `n` takes while a run's result is
/// alive: `COPIES × 8 × (n + 4)` for `t`, `x`, `u`, `κ`, `τ`, plus 34 for
/// the phase and mode labels (one byte each in the generic trajectory, a
/// 16-byte `&str` each in the order-erased one).
pub const fn sample_bytes(n: usize) -> u64 {
    COPIES * 8 * (n as u64 + 4) + 34
}

/// The bytes one run of a sweep of order `n` with `thresholds` settling
/// thresholds keeps in its result, twice over (the sweep's columns and the
/// front end's copy): `2 × (16 n + 16 + 8 thresholds + 24)` for the initial
/// state (given and returned), the settling time, the other thresholds, and
/// `max |u|`, `max κ`, `‖x_end‖`.
pub const fn sweep_row_bytes(n: usize, thresholds: usize) -> u64 {
    2 * (16 * n as u64 + 16 + 8 * thresholds as u64 + 24)
}

/// What a run or a sweep will hold in memory for its results.
#[derive(Debug, Clone, Copy, PartialEq)]
pub struct MemoryEstimate {
    /// The estimated bytes (an upper bound, saturating at `u64::MAX`).
    pub bytes: u64,
    /// Rows of the uniform grid.
    pub grid_rows: u64,
    /// Rows of recorded steps (continuous) or samples (sampled-data).
    pub step_rows: u64,
    /// The parameter the estimate grows with most.
    pub driver: BudgetDriver,
    /// That parameter's value.
    pub value: f64,
    /// The plant order.
    pub n: usize,
    /// The parameter the step rows grow with, and its value.
    steps_driver: (BudgetDriver, f64),
}

/// `count` as a row count: `⌊count⌋` clamped to `0..=u64::MAX` (0 for NaN).
fn rows(count: f64) -> u64 {
    if count.is_nan() || count <= 0.0 {
        0
    } else if count >= u64::MAX as f64 {
        u64::MAX
    } else {
        count as u64
    }
}

impl MemoryEstimate {
    /// The estimate of one run of order `n` with `opts` in `mode` (see the
    /// module's formulas).
    ///
    /// ```
    /// use ptc_sim::closed_loop::SimOptions;
    /// use ptc_sim::dynamic::{MemoryEstimate, SimMode, DEFAULT_MAX_MEMORY};
    /// let mut opts = SimOptions::new(0.0, 12.0);
    /// opts.grid_dt = Some(2e-7);
    /// let e = MemoryEstimate::run(3, &opts, &SimMode::Continuous);
    /// assert_eq!(e.grid_rows, 60_000_001);
    /// let err = e.check(DEFAULT_MAX_MEMORY).unwrap_err();
    /// assert!(err.to_string().starts_with("grid_dt = 2e-7 needs 12.2 GiB"));
    /// ```
    pub fn run(n: usize, opts: &SimOptions, mode: &SimMode) -> Self {
        let span = opts.t_end - opts.t_start;
        let grid = match (mode, opts.grid_dt) {
            (SimMode::Continuous, Some(dt)) if span > 0.0 => {
                rows((span / dt).floor()).saturating_add(1)
            }
            _ => 0,
        };
        let (steps, step_driver, step_value) = match mode {
            SimMode::Sampled(s) => (
                rows((span / s.h).ceil()).saturating_add(1),
                BudgetDriver::SamplePeriod,
                s.h,
            ),
            SimMode::Continuous if opts.record_steps => (
                (opts.max_steps as u64).saturating_add(STEP_EXTRAS),
                BudgetDriver::MaxSteps,
                opts.max_steps as f64,
            ),
            SimMode::Continuous => (0, BudgetDriver::MaxSteps, opts.max_steps as f64),
        };
        let (driver, value) = if grid > steps {
            (BudgetDriver::GridDt, opts.grid_dt.unwrap_or(f64::NAN))
        } else {
            (step_driver, step_value)
        };
        let mut e = Self {
            bytes: 0,
            grid_rows: grid,
            step_rows: steps,
            driver,
            value,
            n,
            steps_driver: (step_driver, step_value),
        };
        e.bytes = e.rows_bytes();
        e
    }

    /// The estimate of a sweep of `states` runs of order `n` with
    /// `thresholds` settling thresholds (the runs record no trajectory).
    pub fn sweep(n: usize, states: usize, thresholds: usize) -> Self {
        Self {
            bytes: (states as u64).saturating_mul(sweep_row_bytes(n, thresholds)),
            grid_rows: 0,
            step_rows: 0,
            driver: BudgetDriver::States,
            value: states as f64,
            n,
            steps_driver: (BudgetDriver::States, states as f64),
        }
    }

    /// The same run with at most `kept` rows of the grid held (the rest
    /// streamed to a file as they are produced).
    pub fn streaming_grid(mut self, kept: u64) -> Self {
        self.grid_rows = self.grid_rows.min(kept);
        self.rebalance();
        self
    }

    /// The same run with at most `kept` rows of the steps (or samples) held.
    pub fn streaming_steps(mut self, kept: u64) -> Self {
        self.step_rows = self.step_rows.min(kept);
        self.rebalance();
        self
    }

    /// Recomputes the bytes and, for a run, which term is the larger.
    fn rebalance(&mut self) {
        if self.driver != BudgetDriver::States {
            if self.driver == BudgetDriver::GridDt && self.step_rows >= self.grid_rows {
                (self.driver, self.value) = self.steps_driver;
            }
            self.bytes = self.rows_bytes();
        }
    }

    /// `(grid_rows + step_rows) × sample_bytes(n)`, saturating.
    fn rows_bytes(&self) -> u64 {
        self.grid_rows
            .saturating_add(self.step_rows)
            .saturating_mul(sample_bytes(self.n))
    }

    /// `Ok(self)` if the estimate fits in `limit` bytes and the system can
    /// reserve that much address space now (a trial `try_reserve_exact` of
    /// `bytes`, released at once: it touches no page); else the
    /// [`OverBudget`] naming the parameter to change.
    pub fn check(self, limit: u64) -> Result<Self, OverBudget> {
        let over = |limit, refused_by_system| OverBudget {
            needs: self.bytes,
            limit,
            driver: self.driver,
            value: self.value,
            refused_by_system,
        };
        if self.bytes > limit {
            return Err(over(limit, false));
        }
        let probe = usize::try_from(self.bytes).map_err(|_| over(limit, true))?;
        let mut v: Vec<u8> = Vec::new();
        v.try_reserve_exact(probe).map_err(|_| over(limit, true))?;
        Ok(self)
    }
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::super::bytes::{fmt_bytes, parse_bytes};
    use super::*;
    use crate::closed_loop::SampledOptions;

    #[test]
    fn sample_bytes_counts_three_copies_of_the_columns_and_the_labels() {
        // n = 3: t, x1..x3, u, κ, τ = 7 columns of 8 bytes, 3 copies, + 34.
        assert_eq!(sample_bytes(3), 3 * 7 * 8 + 34);
        assert_eq!(sweep_row_bytes(3, 1), 2 * (48 + 16 + 8 + 24));
    }

    #[test]
    fn a_fine_grid_is_refused_naming_grid_dt_and_the_bytes() {
        let mut opts = SimOptions::new(0.0, 12.0);
        opts.grid_dt = Some(2e-7);
        let e = MemoryEstimate::run(3, &opts, &SimMode::Continuous);
        // 12 / 2e-7 = 6e7 intervals, 6e7 + 1 points; the steps are capped at
        // the default max_steps.
        assert_eq!(e.grid_rows, 60_000_001);
        assert_eq!(e.step_rows, 5_000_000 + STEP_EXTRAS);
        assert_eq!(e.bytes, (60_000_001 + 5_001_024) * 202);
        assert_eq!(e.driver, BudgetDriver::GridDt);
        let err = e.check(DEFAULT_MAX_MEMORY).unwrap_err();
        assert_eq!(err.needs, e.bytes);
        assert!(!err.refused_by_system);
        assert_eq!(
            err.to_string(),
            "grid_dt = 2e-7 needs 12.2 GiB of memory for its results (limit 2.0 GiB): raise grid_dt"
        );
        // Streamed, the grid holds at most the kept rows and fits.
        let kept = e.streaming_grid(100_000);
        assert_eq!(kept.grid_rows, 100_000);
        assert!(kept.check(DEFAULT_MAX_MEMORY).is_ok());
    }

    #[test]
    fn a_short_sample_period_is_refused_naming_h() {
        // Ex:Basin1 sampled at h = 1e-6 over [0, 70]: 7e7 samples.
        let opts = SimOptions::new(0.0, 70.0);
        let mode = SimMode::Sampled(SampledOptions::new(1e-6));
        let e = MemoryEstimate::run(3, &opts, &mode);
        assert_eq!(e.grid_rows, 0);
        // ⌈70 / 1e-6⌉ = 70_000_001 (1e-6 is not exact in binary), + 1.
        assert!(
            (70_000_001..=70_000_002).contains(&e.step_rows),
            "{}",
            e.step_rows
        );
        let err = e.check(DEFAULT_MAX_MEMORY).unwrap_err();
        assert_eq!(err.driver, BudgetDriver::SamplePeriod);
        assert!(
            err.to_string().starts_with("h = 1e-6 needs 13.2 GiB"),
            "{err}"
        );
        // The default run fits: 5e6 steps + 2001 grid points of n = 3.
        let plain = MemoryEstimate::run(3, &SimOptions::new(0.0, 70.0), &SimMode::Continuous);
        assert!(plain.check(DEFAULT_MAX_MEMORY).is_ok());
    }

    #[test]
    fn a_large_step_cap_is_refused_naming_max_steps() {
        let mut opts = SimOptions::new(0.0, 10.0);
        opts.max_steps = 100_000_000;
        let err = MemoryEstimate::run(8, &opts, &SimMode::Continuous)
            .check(DEFAULT_MAX_MEMORY)
            .unwrap_err();
        assert_eq!(err.driver, BudgetDriver::MaxSteps);
        assert!(
            err.to_string().starts_with("max_steps = 1e8 needs"),
            "{err}"
        );
        // Without recorded steps the cap costs nothing.
        opts.record_steps = false;
        assert_eq!(MemoryEstimate::run(8, &opts, &SimMode::Continuous).bytes, 0);
    }

    #[test]
    fn a_huge_sweep_is_refused_and_the_system_refusal_is_named() {
        let e = MemoryEstimate::sweep(3, 10_000_000, 1);
        assert_eq!(e.bytes, 10_000_000 * 192);
        assert!(e.check(DEFAULT_MAX_MEMORY).is_ok());
        let err = e.check(1 << 30).unwrap_err();
        assert!(
            err.to_string().starts_with("states = 1e7 needs 1.8 GiB"),
            "{err}"
        );
        // More than any address space: the limit allows it, the system does not.
        let all = MemoryEstimate::sweep(8, usize::MAX, 8);
        assert_eq!(all.bytes, u64::MAX);
        let err = all.check(u64::MAX).unwrap_err();
        assert!(err.refused_by_system, "{err}");
    }

    #[test]
    fn sizes_parse_with_binary_and_decimal_units() {
        assert_eq!(parse_bytes("2147483648"), Ok(2 << 30));
        assert_eq!(parse_bytes("2 GiB"), Ok(2 << 30));
        assert_eq!(parse_bytes("512mib"), Ok(512 << 20));
        assert_eq!(parse_bytes("2e9"), Ok(2_000_000_000));
        assert_eq!(parse_bytes("3GB"), Ok(3_000_000_000));
        assert_eq!(parse_bytes("1TiB"), Ok(1 << 40));
        for bad in ["0", "-1GiB", "inf", "nan", "2 parsecs", "", "GiB", "0.5"] {
            assert!(parse_bytes(bad).is_err(), "{bad}");
        }
        assert_eq!(fmt_bytes(100), "100 B");
        assert_eq!(fmt_bytes(12 << 10), "12.0 KiB");
        assert_eq!(fmt_bytes(3 << 29), "1.5 GiB");
    }
}
