//! The tick-driven controller (docs/method.md §2.1): the same control as the
//! absolute-time call at `t − t0 = k/hz`, the phase decided on integers, and
//! the uptime test: the f32 sampled loop armed at 0 s, 1 h and 30 days of
//! uptime gives the same max |u| and settling time.

use ptc_core::nalgebra::SVector;
use ptc_core::{examples, Controller, ControllerExt, Law, Phase, Real, TickController};

/// Inside the window `control_elapsed(k)` is `control(k/hz)` (`t0 = 0`) bit
/// for bit, with `k/hz` as the clock rounds it; from `K` on it is `w_L`.
#[test]
fn control_elapsed_is_control_at_k_over_hz() {
    let inner = examples::basin::<f32>().unwrap();
    let c = TickController::new(inner, 1000).unwrap();
    assert_eq!(c.clock().window_ticks(), 65_000);
    let x = [1.5f32, -4.0, 20.0];
    for k in [0u64, 1, 999, 6_500, 64_990, 64_999, 65_000, 65_001, 1 << 40] {
        let got = c.control_elapsed(k, x);
        let want = match c.clock().elapsed_in_window(k) {
            Some(dt) => inner.control_at(dt, x),
            None => inner.w_l().linear_row().unwrap().dot(&SVector::from(x)),
        };
        assert_eq!(got.to_bits(), want.to_bits(), "k = {k}");
        let d = c.diagnostics_elapsed(k, x);
        assert_eq!(d.u.to_bits(), got.to_bits(), "k = {k}");
        let phase = if k < 65_000 {
            Phase::Window
        } else {
            Phase::After
        };
        assert_eq!(d.phase, phase, "k = {k}");
        if let Some(dt) = c.clock().elapsed_in_window(k) {
            assert_eq!(d, inner.diagnostics(dt, &SVector::from(x)), "k = {k}");
        }
    }
}

/// Before the arming tick the controller applies `w_L` and reports
/// `Phase::Before` with `τ = 0`, as the absolute-time controller does for
/// `t < t0`; re-arming moves the window.
#[test]
fn before_the_arming_tick_is_w_l() {
    let inner = examples::linear::<f64>().unwrap();
    let mut c = TickController::new(inner, 100).unwrap();
    c.arm(1_000);
    assert_eq!(c.armed_at(), 1_000);
    let x = [1.0, 2.0, 3.0];
    let d = c.diagnostics(999, x);
    assert_eq!(d.phase, Phase::Before);
    assert_eq!(d.tau, 0.0);
    assert_eq!(c.control(999, x), -(6.0 + 22.0 + 18.0));
    assert_eq!(c.control(1_000, x), inner.control_at(0.0, x));
    let by_ref: &[f64; 3] = &x; // a reference is a State too
    assert_eq!(c.control(1_250, by_ref), inner.control_at(2.5, by_ref));
    assert_eq!(c.diagnostics(2_000, x).phase, Phase::After);
    assert_eq!(c.diagnostics(2_000, x).tau, inner.gain().tau(10.0));
}

/// `x ← e^{A h} x + Γ u` for the chain of 3 integrators under zero-order
/// hold, exactly: `x1 + h x2 + h²/2 x3 + h³/6 u`, `x2 + h x3 + h²/2 u`,
/// `x3 + h u` (Horner's rule).
fn zoh3<T: Real>(x: &mut [T; 3], u: T, h: T) {
    let (h2, h3) = (h / T::of_f64(2.0), h / T::of_f64(3.0));
    let [x1, x2, x3] = *x;
    *x = [
        x1 + h * (x2 + h2 * (x3 + h3 * u)),
        x2 + h * (x3 + h2 * u),
        x3 + h * u,
    ];
}

/// max |u| over the window up to `Tc − 10 h` (before the end of the window,
/// where `h κ` grows and a sampled loop no longer follows the continuous
/// one: docs/method.md §7.6) and the settling time (the first sample with
/// `‖x‖∞ <= 1e-3 ‖x0‖∞`) of the sampled loop at `h = 1 ms`,
/// `u_k = control(k, x_k)`, from `x0`.
fn sampled_loop<T: Real>(x0: [f64; 3], control: impl Fn(u64, &[T; 3]) -> T) -> (f64, f64) {
    let h = T::of_f64(1e-3);
    let mut x = x0.map(T::of_f64);
    let tol = 1e-3 * x0.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let (mut max_u, mut settle) = (0.0f64, f64::INFINITY);
    for k in 0..9_990u64 {
        let u = control(k, &x);
        max_u = max_u.max(u.as_f64().abs());
        if settle.is_infinite() && x.iter().all(|v| v.as_f64().abs() <= tol) {
            settle = k as f64 * 1e-3;
        }
        zoh3(&mut x, u, h);
    }
    (max_u, settle)
}

/// The uptime test. Ex:Linear in f32 on a 1 kHz tick, armed at an uptime
/// of 0 s, 1 h and 30 days: max |u| and settling time are identical (the
/// loop sees the same ticks since the arming), and within the f32 law's
/// tolerance (1e-3, relative) of the f64 loop, the settling time on the
/// same millisecond. The absolute-time f32 call re-armed at the uptime in
/// seconds (`t0`, `t` in f32) does not pass this: at 30 days f32 spaces the
/// time by 0.25 s, and its settling time moves by 88 samples.
#[test]
fn uptime_does_not_change_the_f32_loop() {
    let x0 = examples::LINEAR_X0[0];
    let c64 = examples::linear::<f64>().unwrap();
    let (u64_, settle64) = sampled_loop::<f64>(x0, |k, x| c64.control_at(k as f64 * 1e-3, x));
    let mut runs = [(0.0, 0.0); 3];
    let mut absolute = [(0.0, 0.0); 3];
    for ((run, abs_run), uptime_s) in
        runs.iter_mut()
            .zip(absolute.iter_mut())
            .zip([0u64, 3_600, 30 * 86_400])
    {
        let mut c = TickController::new(examples::linear::<f32>().unwrap(), 1000).unwrap();
        let armed = uptime_s * 1000;
        c.arm(armed);
        *run = sampled_loop::<f32>(x0, |k, x| c.control(armed + k, x));
        let mut abs = examples::linear::<f32>().unwrap();
        abs.rearm(uptime_s as f32).unwrap();
        *abs_run = sampled_loop::<f32>(x0, |k, x| abs.control_at((armed + k) as f32 * 1e-3, x));
        std::eprintln!(
            "armed at {uptime_s} s: ticks max|u| = {:.6e}, settling {:.3} s; absolute f32 time max|u| = {:.4e}, settling {:.3} s",
            run.0,
            run.1,
            abs_run.0,
            abs_run.1
        );
    }
    std::eprintln!("f64: max|u| = {u64_:.6e}, settling {settle64:.3} s");
    for run in &runs[1..] {
        assert_eq!(run.0.to_bits(), runs[0].0.to_bits());
        assert_eq!(run.1, runs[0].1);
    }
    assert!(
        (runs[0].0 - u64_).abs() <= 1e-3 * u64_,
        "{} vs {u64_}",
        runs[0].0
    );
    assert!(
        (runs[0].1 - settle64).abs() <= 1e-3 + 1e-9,
        "{} vs {settle64}",
        runs[0].1
    );
    // The absolute f32 time at 30 days (spacing 0.25 s): the settling time
    // moves by more than a sample.
    assert!((absolute[2].1 - settle64).abs() > 1e-3 + 1e-9);
}

/// `diagnostics_at` takes the state as an array and agrees with
/// `diagnostics`; the tick controller exposes its inner controller and
/// its clock's rate.
#[test]
fn diagnostics_at_and_accessors() {
    let c = examples::linear::<f64>().unwrap();
    let x = [1.0, -2.0, 0.5];
    for t in [0.0, 5.0, 10.0, 12.0] {
        assert_eq!(c.diagnostics_at(t, x), c.diagnostics(t, &SVector::from(x)));
    }
    let tc = TickController::new(c, 250).unwrap();
    assert_eq!(tc.clock().hz(), 250);
    assert_eq!(tc.inner().gain().tc(), 10.0);
    // Tc = 10 s at 250 Hz: 2500 ticks.
    assert_eq!(tc.clock().window_ticks(), 2500);
}
