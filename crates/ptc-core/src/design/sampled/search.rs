//! The one-dimensional searches of the design: a geometric scan refined by
//! bisection (critical periods, upward), and the largest gain that passes a
//! test (downward), each with a fixed bound on its evaluations.

/// Number of grid points per octave of the scans.
pub(super) const GRID_PER_OCTAVE: u32 = 8;
/// Octaves scanned above the first grid point (`1e-3/scale` to `~1e15/scale`).
pub(super) const GRID_OCTAVES: u32 = 60;

/// The scan and bisection of the critical-period searches: the last grid
/// point `start · 2^(j/8)` up to which `stable` holds, refined by bisection
/// against the first point where it fails; `0` if it fails at `start`,
/// `∞` if it never fails on the grid.
pub(super) fn scan_then_bisect(start: f64, stable: impl Fn(f64) -> bool) -> f64 {
    let step = libm::exp2(1.0 / GRID_PER_OCTAVE as f64);
    let mut lo = 0.0;
    let mut d = start;
    let mut hi = f64::INFINITY;
    for _ in 0..=(GRID_PER_OCTAVE * GRID_OCTAVES) {
        if stable(d) {
            lo = d;
            d *= step;
        } else {
            hi = d;
            break;
        }
    }
    if !hi.is_finite() || lo == 0.0 {
        return if hi.is_finite() { 0.0 } else { f64::INFINITY };
    }
    for _ in 0..60 {
        let mid = 0.5 * (lo + hi);
        if stable(mid) {
            lo = mid;
        } else {
            hi = mid;
        }
        if hi - lo <= 1e-12 * hi {
            break;
        }
    }
    lo
}

/// The largest gain in `[lo, hi]` at which `converges` holds, searched
/// downward from `hi` on a grid of 4 points per octave and refined by
/// bisection to relative `1e-3` against the grid point above; `None` if it
/// holds at no grid point.
pub(super) fn largest_converging(lo: f64, hi: f64, converges: impl Fn(f64) -> bool) -> Option<f64> {
    if converges(hi) {
        return Some(hi);
    }
    let step = libm::exp2(0.25);
    let mut above = hi;
    for _ in 0..(4 * GRID_OCTAVES) {
        let k = above / step;
        if k < lo {
            break;
        }
        if converges(k) {
            let (mut a, mut b) = (k, above);
            for _ in 0..12 {
                let mid = 0.5 * (a + b);
                if converges(mid) {
                    a = mid;
                } else {
                    b = mid;
                }
                if b - a <= 1e-3 * b {
                    break;
                }
            }
            return Some(a);
        }
        above = k;
    }
    None
}

/// The largest `k` in `[lo, hi]` with `ok(k)` (assumed monotone), or `lo`.
pub(super) fn bisect_down(lo: f64, hi: f64, ok: impl Fn(f64) -> bool) -> f64 {
    let (mut a, mut b) = (lo, hi);
    for _ in 0..60 {
        let mid = 0.5 * (a + b);
        if ok(mid) {
            a = mid;
        } else {
            b = mid;
        }
        if b - a <= 1e-12 * b {
            break;
        }
    }
    a
}
