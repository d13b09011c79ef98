//! Boxes of initial states of run-time order: [`grid_box`] and
//! [`random_box`], row-major, for [`sweep`](super::sweep), and
//! [`BoxStates`], the same states computed a block at a time (a sweep of
//! 10^7 states need not hold them all).

/// [`crate::sweep::grid_box`] over the box `[lo, hi]` of order
/// `n = lo.len()`: `per_axis^n` states, row-major with `n` columns, the
/// same values in the same order.
///
/// Fails when `hi` has another length than `lo` or `n` is outside
/// `1..=N_MAX`.
///
/// ```
/// let x0s = ptc_sim::dynamic::grid_box(&[0.0, -1.0], &[1.0, 1.0], 2)?;
/// assert_eq!(x0s, [0.0, -1.0, 1.0, -1.0, 0.0, 1.0, 1.0, 1.0]);
/// # Ok::<(), String>(())
/// ```
pub fn grid_box(lo: &[f64], hi: &[f64], per_axis: usize) -> Result<Vec<f64>, String> {
    let n = order(lo, hi)?;
    crate::with_n!(n, N => Ok(flatten(crate::sweep::grid_box::<N>(array(lo), array(hi), per_axis))),
        n => Err(unsupported(n)))
}

/// [`crate::sweep::random_box`] over the box `[lo, hi]` of order
/// `n = lo.len()`: `count` states uniform in the box, reproducible from
/// `seed`, row-major with `n` columns (the same values as the generic
/// function's).
///
/// Fails as [`grid_box`].
pub fn random_box(lo: &[f64], hi: &[f64], count: usize, seed: u64) -> Result<Vec<f64>, String> {
    let n = order(lo, hi)?;
    crate::with_n!(n, N => Ok(flatten(crate::sweep::random_box::<N>(array(lo), array(hi), count, seed))),
        n => Err(unsupported(n)))
}

/// The states of [`grid_box`] or [`random_box`], computed on demand: state
/// `j` of either depends on `j` alone, so [`BoxStates::rows`] gives any
/// block of them, the same values as the whole box's rows.
#[derive(Debug, Clone, PartialEq)]
pub enum BoxStates {
    /// [`grid_box`]`(lo, hi, per_axis)`: `per_axis^n` states.
    Grid {
        /// Lower corner.
        lo: Vec<f64>,
        /// Upper corner.
        hi: Vec<f64>,
        /// Points per axis (at least 1).
        per_axis: usize,
    },
    /// [`random_box`]`(lo, hi, count, seed)`.
    Random {
        /// Lower corner.
        lo: Vec<f64>,
        /// Upper corner.
        hi: Vec<f64>,
        /// How many states.
        count: usize,
        /// The seed.
        seed: u64,
    },
}

impl BoxStates {
    /// The order `n` of the box.
    pub fn n(&self) -> usize {
        match self {
            BoxStates::Grid { lo, .. } | BoxStates::Random { lo, .. } => lo.len(),
        }
    }

    /// How many states: `per_axis^n` (saturating) or `count`.
    pub fn len(&self) -> usize {
        match self {
            BoxStates::Grid { lo, per_axis, .. } => (*per_axis)
                .max(1)
                .saturating_pow(u32::try_from(lo.len()).unwrap_or(u32::MAX)),
            BoxStates::Random { count, .. } => *count,
        }
    }

    /// `true` if there are no states.
    pub fn is_empty(&self) -> bool {
        self.len() == 0
    }

    /// States `first .. first + count` (clipped to [`len`](Self::len)),
    /// row-major with `n` columns. Fails as [`grid_box`] (sides of unequal
    /// lengths).
    pub fn rows(&self, first: usize, count: usize) -> Result<Vec<f64>, String> {
        let (lo, hi) = match self {
            BoxStates::Grid { lo, hi, .. } | BoxStates::Random { lo, hi, .. } => (lo, hi),
        };
        let n = order(lo, hi)?;
        let end = first.saturating_add(count).min(self.len());
        let mut out = Vec::new();
        out.try_reserve_exact(end.saturating_sub(first).saturating_mul(n))
            .map_err(|_| format!("cannot allocate {count} states of order {n}"))?;
        for j in first..end {
            match self {
                BoxStates::Grid { per_axis, .. } => {
                    let per = (*per_axis).max(1);
                    let mut idx = j;
                    for (a, b) in lo.iter().zip(hi) {
                        let k = idx % per;
                        idx /= per;
                        out.push(if per == 1 {
                            0.5 * (a + b)
                        } else {
                            a + (b - a) * k as f64 / (per - 1) as f64
                        });
                    }
                }
                BoxStates::Random { seed, .. } => {
                    for (i, (a, b)) in lo.iter().zip(hi).enumerate() {
                        let idx = (j as i64).wrapping_mul(n as i64).wrapping_add(i as i64);
                        let r = 0.5 * (crate::disturbance::uniform_pm1(*seed, idx) + 1.0);
                        out.push(a + (b - a) * r);
                    }
                }
            }
        }
        Ok(out)
    }
}

/// The order of the box.
fn order(lo: &[f64], hi: &[f64]) -> Result<usize, String> {
    if lo.len() == hi.len() {
        Ok(lo.len())
    } else {
        Err(format!(
            "the box has {} lower and {} upper bounds",
            lo.len(),
            hi.len()
        ))
    }
}

fn unsupported(n: usize) -> String {
    super::BuildError::UnsupportedOrder(n).to_string()
}

/// `s` as an array (zeros past its end).
fn array<const N: usize>(s: &[f64]) -> [f64; N] {
    core::array::from_fn(|i| s.get(i).copied().unwrap_or(0.0))
}

fn flatten<const N: usize>(states: Vec<nalgebra::SVector<f64, N>>) -> Vec<f64> {
    states.iter().flat_map(|x| x.iter().copied()).collect()
}

#[cfg(test)]
#[allow(clippy::unwrap_used, clippy::indexing_slicing)]
mod tests {
    use super::{grid_box, random_box};

    #[test]
    fn the_boxes_are_the_generic_functions_states_row_major() {
        let (lo, hi) = ([0.0, -1.0, 2.0], [1.0, 1.0, 5.0]);
        let flat = |v: Vec<nalgebra::SVector<f64, 3>>| -> Vec<f64> {
            v.iter().flat_map(|x| x.iter().copied()).collect()
        };
        assert_eq!(
            grid_box(&lo, &hi, 4),
            Ok(flat(crate::sweep::grid_box(lo, hi, 4)))
        );
        assert_eq!(
            random_box(&lo, &hi, 50, 7),
            Ok(flat(crate::sweep::random_box(lo, hi, 50, 7)))
        );
    }

    #[test]
    fn box_states_in_blocks_are_the_whole_boxs_rows() {
        use super::BoxStates;
        let (lo, hi) = (vec![0.0, -1.0, 2.0], vec![1.0, 1.0, 5.0]);
        for per_axis in [1, 4] {
            let b = BoxStates::Grid {
                lo: lo.clone(),
                hi: hi.clone(),
                per_axis,
            };
            let whole = grid_box(&lo, &hi, per_axis).unwrap();
            assert_eq!(b.len() * 3, whole.len());
            let mut blocks = Vec::new();
            for first in (0..b.len()).step_by(5) {
                blocks.extend(b.rows(first, 5).unwrap());
            }
            assert_eq!(blocks, whole);
        }
        let b = BoxStates::Random {
            lo: lo.clone(),
            hi: hi.clone(),
            count: 50,
            seed: 7,
        };
        let whole = random_box(&lo, &hi, 50, 7).unwrap();
        assert_eq!(b.rows(0, 50).unwrap(), whole);
        assert_eq!(b.rows(48, 10).unwrap(), whole[48 * 3..].to_vec());
        assert_eq!(b.rows(60, 10).unwrap(), Vec::<f64>::new());
        assert!(BoxStates::Grid {
            lo: vec![0.0],
            hi: vec![],
            per_axis: 2
        }
        .rows(0, 1)
        .is_err());
    }

    #[test]
    fn a_box_of_unequal_sides_or_unsupported_order_is_an_error() {
        assert!(grid_box(&[0.0, 0.0], &[1.0], 2).is_err());
        assert!(random_box(&[], &[], 3, 0).is_err());
        assert!(grid_box(&[0.0; 9], &[1.0; 9], 2).is_err());
    }
}
