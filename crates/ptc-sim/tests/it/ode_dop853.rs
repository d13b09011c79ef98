//! DOP853 behind the integrator's interface: convergence orders in
//! fixed-step mode (8th order for the solution, 7th for the dense output),
//! the lazily built interpolant, hard stops, events and adaptive accuracy.

use crate::common::{V1, V2};
use ptc_sim::ode::{
    solve, Control, Crossing, DenseOrder, DenseOutput, Direction, Dopri5, Event, Method, Options,
    Outcome, Output,
};

fn dop853() -> Options<1> {
    Options::new().with_method(Method::Dop853)
}

/// Logistic equation y' = y(1 − y), y(0) = 0.1: y = 1/(1 + 9e^{−t}).
fn logistic(_t: f64, y: &V1) -> V1 {
    V1::new(y[0] * (1.0 - y[0]))
}
fn logistic_exact(t: f64) -> f64 {
    1.0 / (1.0 + 9.0 * (-t).exp())
}

fn orders(errs: &[f64]) -> Vec<f64> {
    errs.windows(2).map(|w| (w[0] / w[1]).log2()).collect()
}

/// The harmonic oscillator y₁' = y₂, y₂' = −y₁ from (1, 0): (cos t, −sin t).
fn oscillator(_t: f64, y: &V2) -> V2 {
    V2::new(y[1], -y[0])
}
fn oscillator_exact(t: f64) -> V2 {
    V2::new(t.cos(), -t.sin())
}

/// Fixed steps over [0, 8π] of the oscillator: the global error falls as h⁸
/// (12 evaluations per step, plus 3 per interpolant).
#[test]
fn fixed_step_global_error_is_eighth_order() {
    let t_end = 8.0 * std::f64::consts::PI;
    let errs: Vec<f64> = [16usize, 32, 64, 128]
        .iter()
        .map(|&n| {
            let h = t_end / n as f64;
            let opts = Options::new()
                .with_method(Method::Dop853)
                .with_fixed_step(h);
            let mut ode = Dopri5::new(0.0, V2::new(1.0, 0.0), opts).unwrap();
            assert_eq!(ode.method(), Method::Dop853);
            let mut f = oscillator;
            let out = ode
                .advance(&mut f, t_end, &mut [], |_| Control::Continue)
                .unwrap();
            assert_eq!(out, Outcome::Finished);
            assert_eq!(ode.stats().accepted, n);
            assert_eq!(ode.stats().rhs_evals, 1 + 15 * n);
            assert_eq!(ode.stats().dense_evals, 3 * n);
            (ode.y() - oscillator_exact(t_end)).amax()
        })
        .collect();
    let p = orders(&errs);
    eprintln!("dop853 oscillator fixed-step global errors {errs:?}, orders {p:.3?}");
    // 7.92, 7.99, 8.02 measured (errors 5e-5 … 4e-12, above rounding).
    for q in &p {
        assert!((7.6..8.4).contains(q), "order {q}");
    }
}

/// One step of size h of the oscillator; returns (solution error, error of
/// the interpolant at θ = 0.4).
fn one_step(h: f64) -> (f64, f64) {
    let opts = Options::new()
        .with_method(Method::Dop853)
        .with_fixed_step(h);
    let mut ode = Dopri5::new(0.0, V2::new(1.0, 0.0), opts).unwrap();
    let mut f = oscillator;
    let mut dense: Option<DenseOutput<2>> = None;
    ode.advance(&mut f, h, &mut [], |s| {
        dense = Some(*s.dense);
        Control::Continue
    })
    .unwrap();
    let d = dense.unwrap();
    assert_eq!(d.order(), DenseOrder::Dop7);
    let tm = 0.4 * d.step_size();
    (
        (ode.y() - oscillator_exact(h)).amax(),
        (d.eval(tm) - oscillator_exact(tm)).amax(),
    )
}

/// Local errors: O(h⁹) for the 8th-order solution, O(h⁸) for the 7th-order
/// interpolant.
#[test]
fn local_errors_solution_order8_dense_order7() {
    let hs = [1.6, 0.8, 0.4, 0.2];
    let (sol, dense): (Vec<f64>, Vec<f64>) = hs.iter().map(|h| one_step(*h)).unzip();
    let (ps, pd) = (orders(&sol), orders(&dense));
    eprintln!("dop853 local errors {sol:?} slopes {ps:.3?}; dense {dense:?} slopes {pd:.3?}");
    // Measured: solution 9.04, 8.89, 8.98; interpolant 8.13, 8.03, 8.00.
    for q in &ps {
        assert!((8.5..9.5).contains(q), "solution slope {q}");
    }
    for q in &pd {
        assert!((7.6..8.6).contains(q), "dense slope {q}");
    }
}

/// The interpolant hits both ends exactly and has the end derivatives
/// `f(t_old, y_old)` and `f(t_new, y_new)`, both in its 7th-order and in its
/// cubic Hermite form; the two forms agree to the Hermite form's error.
#[test]
fn dense_output_end_conditions_and_hermite_form() {
    for every in [true, false] {
        let opts = dop853().with_fixed_step(0.5).with_dense_every_step(every);
        let mut ode = Dopri5::new(0.0, V1::new(0.1), opts).unwrap();
        let mut f = logistic;
        let mut dense: Option<DenseOutput<1>> = None;
        ode.advance(&mut f, 0.5, &mut [], |s| {
            dense = Some(*s.dense);
            Control::Continue
        })
        .unwrap();
        let d = dense.unwrap();
        let want = if every {
            DenseOrder::Dop7
        } else {
            DenseOrder::Hermite3
        };
        assert_eq!(d.order(), want);
        assert_eq!(ode.stats().dense_evals, if every { 3 } else { 0 });
        assert_eq!(d.eval(0.0), V1::new(0.1));
        assert_eq!(d.eval(0.5), *ode.y());
        let eps = 1e-6;
        let d0 = (d.eval_theta(eps)[0] - d.eval_theta(0.0)[0]) / (eps * 0.5);
        let d1 = (d.eval_theta(1.0)[0] - d.eval_theta(1.0 - eps)[0]) / (eps * 0.5);
        assert!((d0 - logistic(0.0, &V1::new(0.1))[0]).abs() < 1e-5, "{d0}");
        assert!((d1 - logistic(0.5, ode.y())[0]).abs() < 1e-5, "{d1}");
        // Cubic Hermite error bound h⁴/384·max|y''''| ≈ 0.0625/384·0.13.
        let tm = 0.25;
        let tol = if every { 1e-9 } else { 3e-5 };
        assert!((d.eval(tm)[0] - logistic_exact(tm)).abs() < tol);
    }
}

/// Adaptive runs: the global error follows the tolerance, and at rtol 1e-10
/// DOP853 needs far fewer evaluations than Dormand–Prince 5(4) for the same
/// or better accuracy on a smooth problem.
#[test]
fn adaptive_error_and_work_against_dopri5() {
    let exact = |t: f64| V2::new(t.cos(), -t.sin());
    let t_end = 20.0;
    let run = |m: Method, rtol: f64| {
        let opts = Options::new()
            .with_method(m)
            .with_rtol(rtol)
            .with_atol(rtol * 1e-2);
        let mut f = |_t: f64, y: &V2| V2::new(y[1], -y[0]);
        let sol = solve(
            &mut f,
            0.0,
            V2::new(1.0, 0.0),
            t_end,
            opts,
            &mut [],
            Output::Steps,
        )
        .unwrap();
        let err = (sol.y.last().unwrap() - exact(t_end)).amax();
        (err, sol.stats.rhs_evals)
    };
    let (e8, n8) = run(Method::Dop853, 1e-10);
    let (e5, n5) = run(Method::Dopri5, 1e-10);
    eprintln!(
        "oscillator rtol 1e-10: dop853 err {e8:.2e} evals {n8}; dopri5 err {e5:.2e} evals {n5}"
    );
    assert!(e8 < 1e-8, "{e8}");
    assert!(n8 * 2 < n5, "{n8} vs {n5}");
    let (e8_loose, _) = run(Method::Dop853, 1e-6);
    assert!(e8_loose < 1e-4 && e8_loose > e8, "{e8_loose}");
    // Auto picks DOP853 at 1e-10.
    let (ea, na) = run(Method::Auto, 1e-10);
    assert_eq!((ea, na), (e8, n8));
}

/// Hard stops: the step ends bitwise at each stop, and the right-hand side
/// can change there (y' = −y, then y' = −3y).
#[test]
fn hard_stops_are_hit_exactly_and_the_rhs_can_switch() {
    let opts = dop853()
        .with_rtol(1e-12)
        .with_atol(1e-14)
        .with_stops(&[0.3, 0.7]);
    let mut ode = Dopri5::new(0.0, V1::new(1.0), opts).unwrap();
    let mut p1 = |_t: f64, y: &V1| -y;
    assert_eq!(
        ode.advance(&mut p1, 2.0, &mut [], |_| Control::Continue)
            .unwrap(),
        Outcome::Stop { index: 0, t: 0.3 }
    );
    assert_eq!(ode.t(), 0.3);
    let mut p2 = |_t: f64, y: &V1| -3.0 * y;
    assert_eq!(
        ode.advance(&mut p2, 2.0, &mut [], |_| Control::Continue)
            .unwrap(),
        Outcome::Stop { index: 1, t: 0.7 }
    );
    assert_eq!(
        ode.advance(&mut p2, 2.0, &mut [], |_| Control::Continue)
            .unwrap(),
        Outcome::Finished
    );
    assert_eq!(ode.t(), 2.0);
    let exact = (-0.3f64).exp() * (-3.0 * 1.7f64).exp();
    assert!(
        (ode.y()[0] - exact).abs() < 1e-12 * exact.max(1e-3),
        "{}",
        ode.y()[0]
    );
    // Three starts: t = 0 and after each stop.
    assert_eq!(ode.stats().starts, 3);
}

/// Events are located on the 7th-order interpolant even when it is built
/// only on demand: the zeros of cos t of the oscillator, and a terminal
/// event that ends the run at the first of them.
#[test]
fn events_on_the_lazy_interpolant() {
    for every in [true, false] {
        let opts = Options::new()
            .with_method(Method::Dop853)
            .with_rtol(1e-10)
            .with_atol(1e-12)
            .with_dense_every_step(every);
        let mut f = |_t: f64, y: &V2| V2::new(y[1], -y[0]);
        let mut zero = |_t: f64, y: &V2| y[0];
        let mut events = [Event::new(&mut zero, Direction::Both, false)];
        let sol = solve(
            &mut f,
            0.0,
            V2::new(1.0, 0.0),
            10.0,
            opts.clone(),
            &mut events,
            Output::Steps,
        )
        .unwrap();
        let pi = std::f64::consts::PI;
        let want = [0.5 * pi, 1.5 * pi, 2.5 * pi];
        assert_eq!(sol.events.len(), 3);
        for (hit, w) in sol.events.iter().zip(want) {
            assert!((hit.t - w).abs() < 1e-9, "{} vs {w}", hit.t);
        }
        assert_eq!(sol.events[0].crossing, Crossing::Falling);
        if every {
            assert_eq!(sol.stats.dense_evals, 3 * sol.stats.accepted);
        } else {
            // One interpolant per step with a sign change.
            assert_eq!(sol.stats.dense_evals, 3 * 3);
        }
        // Terminal event.
        let mut zero = |_t: f64, y: &V2| y[0];
        let mut events = [Event::new(&mut zero, Direction::Falling, true)];
        let mut ode = Dopri5::new(0.0, V2::new(1.0, 0.0), opts).unwrap();
        let out = ode
            .advance(&mut f, 10.0, &mut events, |_| Control::Continue)
            .unwrap();
        let Outcome::TerminalEvent(hit) = out else {
            panic!("{out:?}");
        };
        assert!((hit.t - 0.5 * pi).abs() < 1e-9);
        assert_eq!(ode.t(), hit.t);
    }
}

/// A uniform output grid through the dense output stays within the
/// tolerance of the exact solution.
#[test]
fn grid_output_is_accurate() {
    let g = ptc_sim::ode::UniformGrid::new(0.0, 0.05, 201).unwrap();
    let opts = Options::new()
        .with_method(Method::Dop853)
        .with_rtol(1e-11)
        .with_atol(1e-13);
    let mut f = logistic;
    let sol = solve(
        &mut f,
        0.0,
        V1::new(0.1),
        10.0,
        opts,
        &mut [],
        Output::Grid(g),
    )
    .unwrap();
    assert_eq!(sol.t.len(), 201);
    let worst = sol
        .t
        .iter()
        .zip(sol.y.iter())
        .map(|(t, y)| (y[0] - logistic_exact(*t)).abs())
        .fold(0.0, f64::max);
    assert!(worst < 1e-10, "{worst}");
}
