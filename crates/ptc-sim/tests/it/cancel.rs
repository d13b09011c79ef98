//! Cancellation (`CancelToken` in `ode::Options::cancel` and
//! `SimOptions::cancel`): a token cancelled before the run ends it at `t0`
//! with the typed error; one cancelled from another thread during a long run
//! ends it within milliseconds; an unused token changes nothing.

use crate::common::V1;
use nalgebra::SVector;
use ptc_core::examples::{self, LINEAR_X0, POLYAKOV_X0};
use ptc_sim::closed_loop::{simulate, simulate_sampled, SampledOptions, SimError, SimOptions};
use ptc_sim::disturbance::BuiltinDisturbance;
use ptc_sim::ode::{solve, CancelToken, Dopri5, OdeError, Options, Output, CANCEL_CHECK_INTERVAL};
use std::time::{Duration, Instant};

const SINE: BuiltinDisturbance = BuiltinDisturbance::Sine {
    amplitude: 0.5,
    period: 2.0,
    phase: 0.0,
};

fn cancelled_token() -> CancelToken {
    let c = CancelToken::new();
    c.cancel();
    c
}

/// Runs `run` while another thread cancels `token` after 50 ms; returns the
/// run's result and how long after the cancellation it returned.
fn cancel_during<T: Send>(token: &CancelToken, run: impl FnOnce() -> T + Send) -> (T, Duration) {
    std::thread::scope(|s| {
        let canceller = s.spawn(|| {
            std::thread::sleep(Duration::from_millis(50));
            token.cancel();
            Instant::now()
        });
        let out = run();
        let done = Instant::now();
        let at = canceller.join().unwrap();
        (out, done.saturating_duration_since(at))
    })
}

/// The token's check interval is a power of two (a mask on the step count).
#[test]
fn interval_is_a_power_of_two() {
    assert!(CANCEL_CHECK_INTERVAL.is_power_of_two());
}

#[test]
fn token_clones_share_the_flag() {
    let a = CancelToken::new();
    let b = a.clone();
    assert_eq!(a, b);
    assert_ne!(a, CancelToken::new());
    assert!(!b.is_cancelled());
    a.cancel();
    assert!(b.is_cancelled());
    assert_eq!(format!("{b:?}"), "CancelToken(true)");
}

#[test]
fn ode_cancelled_before_the_run_stops_at_t0() {
    let opts = Options::new().with_cancel(Some(cancelled_token()));
    let mut ode = Dopri5::new(0.5, V1::new(2.0), opts).unwrap();
    let mut f = |_t: f64, y: &V1| -y;
    let err = ode.advance(&mut f, 10.0, &mut [], |_| ptc_sim::ode::Control::Continue);
    assert_eq!(
        err,
        Err(OdeError::Cancelled {
            t: 0.5,
            y: V1::new(2.0)
        })
    );
    assert_eq!(err.unwrap_err().time(), Some(0.5));
    assert_eq!(ode.stats().steps(), 0);
    assert_eq!(ode.t(), 0.5);
}

#[test]
fn ode_cancelled_from_another_thread_stops_quickly() {
    let token = CancelToken::new();
    // 1e9 steps of at most 1e-8: minutes of work without the token (the
    // step limit keeps a failure finite).
    let opts = Options::new()
        .with_h_max(1e-8)
        .with_max_steps(20_000_000)
        .with_cancel(Some(token.clone()));
    let mut ode = Dopri5::new(0.0, V1::new(1.0), opts).unwrap();
    let (r, late) = cancel_during(&token, || {
        let mut f = |_t: f64, y: &V1| -y;
        ode.advance(&mut f, 10.0, &mut [], |_| ptc_sim::ode::Control::Continue)
    });
    let Err(OdeError::Cancelled { t, y }) = r else {
        panic!("expected Cancelled, got {r:?}");
    };
    assert!(late < Duration::from_millis(500), "{late:?}");
    assert!(t > 0.0 && t < 10.0, "{t}");
    assert_eq!((t, y), (ode.t(), *ode.y()));
    assert_eq!(ode.stats().steps() % CANCEL_CHECK_INTERVAL, 0);
    assert!((y[0] - (-t).exp()).abs() < 1e-9);
}

#[test]
fn ode_unused_token_changes_nothing() {
    let run = |cancel: Option<CancelToken>| {
        let mut f = |t: f64, y: &V1| V1::new(-y[0] + t.sin());
        let opts = Options::new()
            .with_rtol(1e-10)
            .with_atol(1e-12)
            .with_h_max(1e-3)
            .with_cancel(cancel);
        solve(
            &mut f,
            0.0,
            V1::new(1.0),
            20.0,
            opts,
            &mut [],
            Output::Steps,
        )
        .unwrap()
    };
    let plain = run(None);
    let hooked = run(Some(CancelToken::new()));
    assert!(plain.stats.steps() > 4 * CANCEL_CHECK_INTERVAL);
    assert_eq!(plain, hooked);
}

fn sim_opts(t_end: f64, cancel: Option<CancelToken>) -> SimOptions {
    SimOptions {
        cancel,
        ..SimOptions::new(0.0, t_end)
    }
}

#[test]
fn sampled_cancelled_before_the_run_stops_at_t0() {
    let ctrl = examples::linear::<f64>().unwrap();
    let x0 = SVector::from(LINEAR_X0[0]);
    for dist in [BuiltinDisturbance::Zero, SINE] {
        let opts = SimOptions {
            t_start: 1.0,
            ..sim_opts(12.0, Some(cancelled_token()))
        };
        let r = simulate_sampled(&ctrl, &dist, x0, &opts, &SampledOptions::new(1e-3));
        assert_eq!(r, Err(SimError::Cancelled { t: 1.0 }), "{dist:?}");
    }
}

#[test]
fn sampled_cancelled_from_another_thread_stops_quickly() {
    let ctrl = examples::linear::<f64>().unwrap();
    let x0 = SVector::from(LINEAR_X0[0]);
    // Exact ZOH steps (δ = 0) and Dormand–Prince between samples (δ ≠ 0):
    // 1.2e7 samples either way.
    for dist in [BuiltinDisturbance::Zero, SINE] {
        let token = CancelToken::new();
        let opts = sim_opts(12.0, Some(token.clone()));
        let (r, late) = cancel_during(&token, || {
            simulate_sampled(&ctrl, &dist, x0, &opts, &SampledOptions::new(1e-6))
        });
        let Err(SimError::Cancelled { t }) = r else {
            panic!("{dist:?}: expected Cancelled, got {r:?}");
        };
        assert!(late < Duration::from_millis(500), "{dist:?}: {late:?}");
        assert!(t > 0.0 && t < 12.0, "{dist:?}: {t}");
    }
}

#[test]
fn sampled_unused_token_changes_nothing() {
    let ctrl = examples::polyakov::<f64>().unwrap();
    let x0 = SVector::from(POLYAKOV_X0[0]);
    for dist in [BuiltinDisturbance::Zero, SINE] {
        let sampling = SampledOptions::new(1e-3);
        let plain = simulate_sampled(&ctrl, &dist, x0, &sim_opts(8.0, None), &sampling).unwrap();
        let opts = sim_opts(8.0, Some(CancelToken::new()));
        let hooked = simulate_sampled(&ctrl, &dist, x0, &opts, &sampling).unwrap();
        assert!(plain.stats.samples > 4 * CANCEL_CHECK_INTERVAL);
        assert_eq!(plain, hooked, "{dist:?}");
    }
}

#[test]
fn continuous_cancelled_before_the_run_stops_at_t0() {
    let ctrl = examples::polyakov::<f64>().unwrap();
    let x0 = SVector::from(POLYAKOV_X0[0]);
    let r = simulate(&ctrl, &SINE, x0, &sim_opts(12.0, Some(cancelled_token())));
    assert_eq!(r, Err(SimError::Cancelled { t: 0.0 }));
}

#[test]
fn continuous_cancelled_from_another_thread_stops_quickly() {
    let ctrl = examples::linear::<f64>().unwrap();
    let x0 = SVector::from(LINEAR_X0[0]);
    let token = CancelToken::new();
    // 1.2e9 steps of at most 1e-8 (not recorded; the step limit keeps a
    // failure finite).
    let opts = SimOptions {
        h_max: 1e-8,
        max_steps: 20_000_000,
        record_steps: false,
        ..sim_opts(12.0, Some(token.clone()))
    };
    let (r, late) = cancel_during(&token, || simulate(&ctrl, &SINE, x0, &opts));
    let Err(SimError::Cancelled { t }) = r else {
        panic!("expected Cancelled, got {r:?}");
    };
    assert!(late < Duration::from_millis(500), "{late:?}");
    assert!(t > 0.0 && t < 12.0, "{t}");
    assert_eq!(
        SimError::Cancelled { t: 0.25 }.to_string(),
        "cancelled at t = 0.25"
    );
}

#[test]
fn continuous_unused_token_changes_nothing() {
    let ctrl = examples::polyakov::<f64>().unwrap();
    for x0 in POLYAKOV_X0 {
        let x0 = SVector::from(x0);
        let plain = simulate(&ctrl, &SINE, x0, &sim_opts(12.0, None)).unwrap();
        let hooked = simulate(&ctrl, &SINE, x0, &sim_opts(12.0, Some(CancelToken::new()))).unwrap();
        assert_eq!(plain, hooked);
    }
}

#[test]
fn a_polled_token_stops_the_run_on_its_own_thread() {
    // The poll says stop at its third call: the run's checks before its
    // first step and after 1024 steps pass, the one after 2048 stops it, on
    // the run's own thread.
    let calls = std::sync::Arc::new(std::sync::atomic::AtomicUsize::new(0));
    let counter = std::sync::Arc::clone(&calls);
    let token = CancelToken::with_poll(move || {
        counter.fetch_add(1, std::sync::atomic::Ordering::Relaxed) + 1 >= 3
    });
    let opts = Options::new()
        .with_h_max(1e-6)
        .with_max_steps(20_000_000)
        .with_cancel(Some(token.clone()));
    let mut ode = Dopri5::new(0.0, V1::new(1.0), opts).unwrap();
    let mut f = |_t: f64, y: &V1| -y;
    let r = ode.advance(&mut f, 10.0, &mut [], |_| ptc_sim::ode::Control::Continue);
    let Err(OdeError::Cancelled { t, .. }) = r else {
        panic!("expected Cancelled, got {r:?}");
    };
    assert_eq!(ode.stats().steps(), 2 * CANCEL_CHECK_INTERVAL);
    assert!(t > 0.0, "{t}");
    assert_eq!(calls.load(std::sync::atomic::Ordering::Relaxed), 3);
    // Cancelled for good: the poll is not asked again.
    assert!(token.is_cancelled());
    assert_eq!(calls.load(std::sync::atomic::Ordering::Relaxed), 3);
    assert_eq!(format!("{token:?}"), "CancelToken(true)");
}

#[test]
fn a_poll_that_never_stops_changes_nothing() {
    let ctrl = examples::polyakov::<f64>().unwrap();
    let x0 = SVector::from(POLYAKOV_X0[0]);
    let plain = simulate(&ctrl, &SINE, x0, &sim_opts(12.0, None)).unwrap();
    let polled = CancelToken::with_poll(|| false);
    let hooked = simulate(&ctrl, &SINE, x0, &sim_opts(12.0, Some(polled))).unwrap();
    assert_eq!(plain, hooked);
}
