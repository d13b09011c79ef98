//! Run-time dispatch over the monomorphised plant orders `N = 1..=N_MAX`:
//! the one mechanism by which the `ptc` command and the Python bindings turn
//! a plant order read at run time into a `const N`.

/// The largest plant order dispatched at run time.
pub const N_MAX: usize = 8;

/// Evaluates `$body` with `const $N: usize` equal to the run-time order `$n`
/// when `1 <= $n <= N_MAX`; any other value is bound to `$other` and
/// `$fallback` is evaluated instead.
///
/// ```
/// use ptc_sim::with_n;
/// let len = |n: usize| -> Result<usize, String> {
///     with_n!(n, N => Ok([0.0f64; N].len()), other => Err(format!("n = {other}")))
/// };
/// assert_eq!(len(3), Ok(3));
/// assert!(len(9).is_err());
/// ```
#[macro_export]
macro_rules! with_n {
    ($n:expr, $N:ident => $body:expr, $other:pat => $fallback:expr) => {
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
            $other => $fallback,
        }
    };
}
