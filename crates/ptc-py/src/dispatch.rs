//! Run-time dispatch over the monomorphised plant orders `N = 1..=8`.
//!
//! * [`with_n!`](crate::with_n) turns a run-time order into a `const N`.
//! * [`DynController`] erases the controller type: implemented once for
//!   every `ptc_core::Controller<f64, N>` through [`Erased`]. To bind the
//!   simulator, add its entry points to this trait and implement them in the
//!   same generic impl: every controller of every order then has them.

use crate::laws::pending;
use numpy::ndarray::{ArrayView1, ArrayView2};
use ptc_core::nalgebra::SVector;
use ptc_core::{Controller, Diagnostics};

/// The largest plant order the bindings monomorphise.
pub const N_MAX: usize = 8;

/// Evaluates `$body` with `const $N: usize` equal to the run-time `$n`
/// (`1..=8`); any other `$n` gives `Err(errors::unsupported(n))`. `$body`
/// must be a `PyResult<_>`.
///
/// ```ignore
/// let coeffs = with_n!(n, N => {
///     let aux = AuxiliarySystem::<f64, N>::new(alpha).map_err(core_err)?;
///     Ok(aux.coefficients().iter().copied().collect::<Vec<_>>())
/// })?;
/// ```
#[macro_export]
macro_rules! with_n {
    ($n:expr, $N:ident => $body:expr) => {
        match $n {
            1 => {
                const $N: usize = 1;
                $body
            }
            2 => {
                const $N: usize = 2;
                $body
            }
            3 => {
                const $N: usize = 3;
                $body
            }
            4 => {
                const $N: usize = 4;
                $body
            }
            5 => {
                const $N: usize = 5;
                $body
            }
            6 => {
                const $N: usize = 6;
                $body
            }
            7 => {
                const $N: usize = 7;
                $body
            }
            8 => {
                const $N: usize = 8;
                $body
            }
            other => Err($crate::errors::unsupported(other)),
        }
    };
}

/// A row of an `(m, n)` view as a `SVector` (zeros past the row's end, which
/// the callers rule out by checking the shape first).
#[inline]
pub fn row_vector<const N: usize>(row: ArrayView1<'_, f64>) -> SVector<f64, N> {
    let mut v = SVector::<f64, N>::zeros();
    for (d, s) in v.iter_mut().zip(row.iter()) {
        *d = *s;
    }
    v
}

/// A controller of some order `n`, its type erased.
pub trait DynController: Send + Sync {
    /// The plant order `n`.
    fn n(&self) -> usize;

    /// `u(t_i, x_i)` for a batch: `t` and `x` (shape `(k, n)`) broadcast to
    /// `m` rows (each of length 1 or `m`). Stops early once a Python law has
    /// raised (the error is left in [`pending`]).
    fn control_batch(&self, t: ArrayView1<'_, f64>, x: ArrayView2<'_, f64>, m: usize) -> Vec<f64>;

    /// The diagnostics of each row of a batch (same broadcasting).
    fn diagnostics_batch(
        &self,
        t: ArrayView1<'_, f64>,
        x: ArrayView2<'_, f64>,
        m: usize,
    ) -> Vec<Diagnostics<f64>>;
}

/// Wraps a `Controller<f64, N>` as a [`DynController`].
pub struct Erased<C, const N: usize>(pub C);

/// Row `i` of a broadcast batch.
#[inline]
fn at<'a>(
    t: &ArrayView1<'a, f64>,
    x: &'a ArrayView2<'a, f64>,
    i: usize,
) -> (f64, Option<ArrayView1<'a, f64>>) {
    let ti = if t.len() == 1 { 0 } else { i };
    let xi = if x.nrows() == 1 { 0 } else { i };
    let tv = t.get(ti).copied().unwrap_or(f64::NAN);
    let row = (xi < x.nrows()).then(|| x.row(xi));
    (tv, row)
}

impl<C, const N: usize> DynController for Erased<C, N>
where
    C: Controller<f64, N> + Send + Sync,
{
    fn n(&self) -> usize {
        N
    }

    fn control_batch(&self, t: ArrayView1<'_, f64>, x: ArrayView2<'_, f64>, m: usize) -> Vec<f64> {
        let mut out = Vec::with_capacity(m);
        for i in 0..m {
            let (ti, row) = at(&t, &x, i);
            let Some(row) = row else { break };
            out.push(self.0.control(ti, &row_vector::<N>(row)));
            if pending::is_set() {
                break;
            }
        }
        out
    }

    fn diagnostics_batch(
        &self,
        t: ArrayView1<'_, f64>,
        x: ArrayView2<'_, f64>,
        m: usize,
    ) -> Vec<Diagnostics<f64>> {
        let mut out = Vec::with_capacity(m);
        for i in 0..m {
            let (ti, row) = at(&t, &x, i);
            let Some(row) = row else { break };
            out.push(self.0.diagnostics(ti, &row_vector::<N>(row)));
            if pending::is_set() {
                break;
            }
        }
        out
    }
}
