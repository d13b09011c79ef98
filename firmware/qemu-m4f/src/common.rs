//! Shared by the build script (host, std) and the firmware (target, no_std):
//! the controllers under test, the sampled closed loop, the checkpoints.
//! The host runs exactly this code to produce the expected values.

use ptc_core::nalgebra::SVector;
use ptc_core::{
    Controller, Error, ImplicitController, LinearLaw, PredefinedTimeController, Real,
    TimeBaseGenerator,
};

/// Sampling period `h` (s).
pub const H: f64 = 1e-3;
/// Simulated time after `Tc` (s).
pub const AFTER: f64 = 1.0;
/// Evenly spaced checkpoints per run (plus the fixed ones below).
pub const N_EVEN: usize = 24;
/// Checkpoints per run.
pub const NCP: usize = N_EVEN + 9;
/// Which checkpoints are the benchmark states (early window, near `Tc`, after `Tc`).
pub const BENCH_CP: [usize; 3] = [N_EVEN, N_EVEN + 6, N_EVEN + 8];
/// Which initial state the benchmark states come from.
pub const BENCH_RUN: usize = 0;

/// Ex:Linear with `n = 2`: `Tc = 10, α = η = 1`, `w_L0` with
/// `s² + 7 s + 12 = (s + 3)(s + 4)` (Lemma 2: roots left of `−α n = −2`),
/// `w_L = −2 x1 − 3 x2`.
pub type Linear2<T> = PredefinedTimeController<T, 2, LinearLaw<T, 2>, LinearLaw<T, 2>>;

/// The `n = 2` linear controller (see [`Linear2`]).
pub fn linear2<T: Real>() -> Result<Linear2<T>, Error> {
    let c = T::of_f64;
    let gain = TimeBaseGenerator::new(c(10.0), c(1.0), c(1.0))?;
    PredefinedTimeController::new(
        gain,
        LinearLaw::new([c(7.0), c(12.0)])?,
        LinearLaw::new([c(3.0), c(2.0)])?,
    )
}

/// Initial states of the `n = 2` linear example: the first two components of
/// Ex:Linear's.
pub fn linear2_x0() -> [[f64; 2]; 3] {
    let x = ptc_core::examples::LINEAR_X0;
    [[x[0][0], x[0][1]], [x[1][0], x[1][1]], [x[2][0], x[2][1]]]
}

/// `Tc` of each example.
pub const TC_LINEAR: f64 = 10.0;
/// `Tc` of Ex:Basin1.
pub const TC_BASIN: f64 = 65.0;
/// `Tc` of Ex:Polyakov.
pub const TC_POLYAKOV: f64 = 10.0;

/// Number of samples of a run and the first sample index at or after `Tc`.
pub fn steps(tc: f64) -> (usize, usize) {
    let k_tc = (tc / H + 0.5) as usize;
    (k_tc + (AFTER / H + 0.5) as usize, k_tc)
}

/// The sample indices recorded: `N_EVEN` evenly spaced, then the benchmark
/// and edge ones: 10 % of `Tc`, the last five before `Tc`, `Tc`, `Tc + h`,
/// `Tc + AFTER/2`. Not sorted.
pub fn checkpoints(tc: f64) -> [usize; NCP] {
    let (steps, k_tc) = steps(tc);
    let mut cp = [0usize; NCP];
    for (j, c) in cp.iter_mut().take(N_EVEN).enumerate() {
        *c = j * (steps - 1) / (N_EVEN - 1);
    }
    let tail = [
        k_tc / 10,
        k_tc - 5,
        k_tc - 4,
        k_tc - 3,
        k_tc - 2,
        k_tc - 1,
        k_tc - 10,
        k_tc,
        k_tc + (AFTER / H / 2.0) as usize,
    ];
    for (c, t) in cp.iter_mut().skip(N_EVEN).zip(tail) {
        *c = t;
    }
    cp
}

/// `x ← e^{A h} x + Γ u` for the chain of `N` integrators under zero-order
/// hold (exact): `x_i ← Σ_{m=0}^{N−i} v_{i+m} h^m / m!` with `v = (x, u)`,
/// by Horner's rule (`x_i + h (x_{i+1} + h/2 (x_{i+2} + …)))`).
#[inline(never)]
pub fn zoh_step<T: Real, const N: usize>(x: &mut [T; N], u: T, hm: &[T; N]) {
    let old = *x;
    for i in 0..N {
        let mut acc = u;
        // m = N − i down to 1: acc = v_{i+m−1} + acc · h/m
        let mut m = N - i;
        while m >= 1 {
            acc = old[i + m - 1] + acc * hm[m - 1];
            m -= 1;
        }
        x[i] = acc;
    }
}

/// FNV-1a over the bits of `u` and `x` (as `f64`, exact for `f32`).
#[inline]
pub fn fnv<T: Real, const N: usize>(mut s: u64, u: T, x: &[T; N]) -> u64 {
    let mut eat = |v: T| {
        for b in v.as_f64().to_bits().to_le_bytes() {
            s ^= u64::from(b);
            s = s.wrapping_mul(0x0000_0100_0000_01b3);
        }
    };
    eat(u);
    for &xi in x {
        eat(xi);
    }
    s
}

/// FNV-1a offset basis.
pub const FNV0: u64 = 0xcbf2_9ce4_8422_2325;

/// The sampled closed loop of the chain of `N` integrators from `x0` over
/// `steps` periods of [`H`]: for each `k`, `u_k = control(k, t_k, x_k)`
/// (`t_k = k h` formed in `T`), then `x_{k+1} = e^{A h} x_k + Γ u_k`
/// ([`zoh_step`]) and `disturb(t_k, x_{k+1})`, the disturbance's effect
/// over the period. Every run of the check (on the host for the expected
/// values, which include the bench's states, and on the target) and of
/// the loop measurement is this loop.
pub fn sampled_loop<T: Real, const N: usize>(
    x0: [f64; N],
    steps: usize,
    mut control: impl FnMut(usize, T, &[T; N]) -> T,
    disturb: impl Fn(T, &mut [T; N]),
) {
    let h = T::of_f64(H);
    let mut hm = [T::zero(); N];
    for (m, v) in hm.iter_mut().enumerate() {
        *v = h / T::of_f64((m + 1) as f64);
    }
    let mut x = [T::zero(); N];
    for (xi, &v) in x.iter_mut().zip(x0.iter()) {
        *xi = T::of_f64(v);
    }
    for k in 0..steps {
        let t = T::of_f64(k as f64) * h;
        let u = control(k, t, &x);
        zoh_step(&mut x, u, &hm);
        disturb(t, &mut x);
    }
}

/// `‖x‖∞`.
pub fn sup_norm<T: Real, const N: usize>(x: &[T; N]) -> T {
    let mut xn = T::zero();
    for &xi in x.iter() {
        xn = xn.max(xi.abs());
    }
    xn
}

/// Runs the sampled closed loop from `x0` over `[0, Tc + AFTER)`:
/// `u_k = control(k h, x_k)`, `x_{k+1} = e^{A h} x_k + Γ u_k`. Calls
/// `on_cp(j, u_k, x_k)` for every checkpoint `j` with index `k`, and returns
/// the checksum over all `(u_k, x_k)` and the first `k` at which
/// `|u_k| h > ‖x_k‖∞` (one sample of control moves the state by more than
/// its size: past it the sampled loop no longer follows the continuous one,
/// and rounding differences are amplified; `steps` if never).
pub fn simulate<T: Real, const N: usize, C: Controller<T, N>>(
    c: &C,
    x0: [f64; N],
    tc: f64,
    mut on_cp: impl FnMut(usize, T, &[T; N]),
) -> (u64, usize) {
    let (steps, _) = steps(tc);
    let mut k_break = steps;
    let cps = checkpoints(tc);
    let h = T::of_f64(H);
    let mut sum = FNV0;
    let control = |k: usize, t: T, x: &[T; N]| {
        let u = c.control(t, &SVector::from(*x));
        sum = fnv(sum, u, x);
        if k_break == steps && u.abs() * h > sup_norm(x) {
            k_break = k;
        }
        for (j, &ck) in cps.iter().enumerate() {
            if ck == k {
                on_cp(j, u, x);
            }
        }
        u
    };
    sampled_loop(x0, steps, control, |_, _| {});
    (sum, k_break)
}

/// The implicit sampled loop's controller: `c` (one of the paper's
/// examples) wrapped in `ptc_core::discrete::ImplicitController` with period
/// [`H`] and its defaults (horizon `θ = 1.5` for `n = 3`, `1.25` for `n = 2`).
pub fn implicit<T: Real, const N: usize, C: Controller<T, N>>(
    c: Result<C, Error>,
) -> Result<ImplicitController<T, N, C>, Error> {
    ImplicitController::new(c?, T::of_f64(H))
}

/// Ex:Polyakov's matched disturbance `δ(t) = sin(ω t)`, `ω = 2π/5`, added
/// exactly over one period to the `n = 2` chain `x1' = x2, x2' = u + δ`:
///
/// ```text
/// Δx2 = ∫ δ       = (cos a (1 − cos b) + sin a sin b) / ω
/// Δx1 = ∫∫ δ      = (cos a (b − sin b) + sin a · 2 sin²(b/2)) / ω²
/// ```
///
/// with `a = ω t_k`, `b = ω h` (the forms without cancellation of
/// `(cos a − cos(a + b))/ω` and `h cos a/ω − (sin(a + b) − sin a)/ω²`).
/// The constants are computed once in `f64`; `sin a`, `cos a` in `T` with
/// Rust's `libm`, the same code on the host and the target.
pub struct SineDisturbance<T> {
    omega: T,
    /// `(1 − cos b)/ω`, `sin b/ω`, `(b − sin b)/ω²`, `2 sin²(b/2)/ω²`.
    k: [T; 4],
}

impl<T: Real> SineDisturbance<T> {
    /// `sin(2π t/5)` for the period [`H`].
    pub fn polyakov() -> Self {
        let w = 2.0 * core::f64::consts::PI / 5.0;
        let b = w * H;
        // b − sin b and 1 − cos b by their alternating series (|b| < 1e-2:
        // four terms are exact to f64 rounding), no f64 libm needed.
        let b2 = b * b;
        let b_sin = b * b2 / 6.0 * (1.0 - b2 / 20.0 * (1.0 - b2 / 42.0 * (1.0 - b2 / 72.0)));
        let one_cos = b2 / 2.0 * (1.0 - b2 / 12.0 * (1.0 - b2 / 30.0 * (1.0 - b2 / 56.0)));
        let sin_b = b - b_sin;
        Self {
            omega: T::of_f64(w),
            k: [
                T::of_f64(one_cos / w),
                T::of_f64(sin_b / w),
                T::of_f64(b_sin / (w * w)),
                T::of_f64(one_cos / (w * w)),
            ],
        }
    }

    /// Adds the disturbance's effect over `[t, t + H)` to the `n = 2` state.
    pub fn apply(&self, t: T, x: &mut [T; 2]) {
        let a = self.omega * t;
        let (s, c) = (a.sin(), a.cos());
        let [d2c, d2s, d1c, d1s] = self.k;
        x[0] += c * d1c + s * d1s;
        x[1] += c * d2c + s * d2s;
    }
}

/// What one implicit run gives: the checksum, the residual ball, the cost.
#[derive(Clone, Copy, Debug, PartialEq)]
pub struct ImplicitRun<T> {
    /// FNV-1a over every `(u_k, x_k)`.
    pub sum: u64,
    /// `sup ‖x_k‖∞` over the samples in `[Tc, Tc + AFTER)`.
    pub residual: T,
    /// `max ‖x_k‖∞` over the samples before `Tc` (to show the loop did not
    /// leave the region before settling).
    pub peak: T,
    /// Law evaluations over the run.
    pub evaluations: u64,
    /// The most law evaluations in one sample.
    pub max_evaluations: u32,
}

/// Runs the implicit sampled loop from `x0` over `[0, t_end)`:
/// `u_k = ImplicitController::step(k h, x_k).u`, `x_{k+1} = e^{A h} x_k + Γ u_k`,
/// then `disturb(t_k, x_{k+1})` adds the disturbance's effect over the
/// period (nothing for the undisturbed examples).
pub fn simulate_implicit<T: Real, const N: usize, C: Controller<T, N>>(
    c: &ImplicitController<T, N, C>,
    x0: [f64; N],
    tc: f64,
    t_end: f64,
    disturb: impl Fn(T, &mut [T; N]),
) -> ImplicitRun<T> {
    let steps = (t_end / H + 0.5) as usize;
    let k_tc = (tc / H + 0.5) as usize;
    let mut run = ImplicitRun {
        sum: FNV0,
        residual: T::zero(),
        peak: T::zero(),
        evaluations: 0,
        max_evaluations: 0,
    };
    let control = |k: usize, t: T, x: &[T; N]| {
        let step = c.step(t, &SVector::from(*x));
        run.sum = fnv(run.sum, step.u, x);
        run.evaluations += u64::from(step.evaluations);
        run.max_evaluations = run.max_evaluations.max(step.evaluations);
        let xn = sup_norm(x);
        if k >= k_tc {
            run.residual = run.residual.max(xn);
        } else {
            run.peak = run.peak.max(xn);
        }
        step.u
    };
    sampled_loop(x0, steps, control, disturb);
    run
}
