//! The paper's examples under both Runge–Kutta pairs: Dormand–Prince 5(4)
//! and DOP853 give the same settling times to within their own errors,
//! measured against a DOP853 run at rtol 1e-13 (which agrees with a
//! Dormand–Prince 5(4) run at rtol 1e-13 to about 1e-11 relative), and
//! `Method::Auto` at the default tolerance is DOP853.

use crate::common::{sine, tight_options};
use nalgebra::SVector;
use ptc_core::examples::{self, BASIN_X0, LINEAR_X0, POLYAKOV_X0};
use ptc_core::SwitchingController;
use ptc_sim::closed_loop::{simulate, SimOptions};
use ptc_sim::disturbance::{BuiltinDisturbance, Disturbance};
use ptc_sim::ode::Method;

/// `(t_settle(1e-3), t_settle(1e-6), rhs_evals)` of one run.
fn run<C, D, const N: usize>(
    ctrl: &C,
    dist: &D,
    x0: [f64; N],
    t_end: f64,
    cutoff: Option<f64>,
    method: Method,
    rtol: f64,
) -> (f64, f64, usize)
where
    C: SwitchingController<f64, N>,
    D: Disturbance,
{
    let opts = SimOptions {
        method,
        rtol,
        atol: rtol * 1e-2,
        ..tight_options(t_end, vec![1e-3, 1e-6], cutoff)
    };
    let r = simulate(ctrl, dist, SVector::from(x0), &opts).unwrap();
    let t3 = r.settling_time(1e-3).unwrap();
    let t6 = r.settling_time(1e-6).unwrap();
    (t3, t6, r.stats.ode.rhs_evals)
}

/// Relative difference.
fn rel(a: f64, b: f64) -> f64 {
    (a - b).abs() / b.abs()
}

/// Both pairs at rtol 1e-10 against the reference; `bound` is the largest
/// relative settling-time error allowed for either (the measured errors
/// are printed).
fn check<C, D, const N: usize>(
    what: &str,
    ctrl: &C,
    dist: &D,
    x0: [f64; N],
    t_end: f64,
    cutoff: Option<f64>,
    bound: f64,
) where
    C: SwitchingController<f64, N>,
    D: Disturbance,
{
    let reference = run(ctrl, dist, x0, t_end, cutoff, Method::Dop853, 1e-13);
    let d5 = run(ctrl, dist, x0, t_end, cutoff, Method::Dopri5, 1e-10);
    let d8 = run(ctrl, dist, x0, t_end, cutoff, Method::Dop853, 1e-10);
    let auto = run(ctrl, dist, x0, t_end, cutoff, Method::Auto, 1e-10);
    assert_eq!(auto, d8, "{what}: Auto at rtol 1e-10 is DOP853");
    for (name, r) in [("dopri5", d5), ("dop853", d8)] {
        let (e3, e6) = (rel(r.0, reference.0), rel(r.1, reference.1));
        eprintln!(
            "{what} {x0:?} {name}: t3 {:.12} (rel err {e3:.1e}), t6 {:.12} (rel err {e6:.1e}), evals {}",
            r.0, r.1, r.2
        );
        assert!(
            e3 < bound && e6 < bound,
            "{what} {x0:?} {name}: {e3:e}, {e6:e}"
        );
    }
}

#[test]
fn linear_under_both_pairs() {
    let ctrl = examples::linear::<f64>().unwrap();
    for x0 in LINEAR_X0 {
        // Settling within 1e-4 of Tc = 10: both pairs agree to ~1e-12.
        check(
            "linear",
            &ctrl,
            &BuiltinDisturbance::Zero,
            x0,
            12.0,
            None,
            1e-10,
        );
    }
}

#[test]
fn basin_under_both_pairs() {
    let red = examples::basin::<f64>().unwrap();
    let aut = examples::basin_autonomous::<f64>().unwrap();
    for x0 in BASIN_X0 {
        // The 1e-6 crossing is where atol = 1e-12 dominates the error
        // (‖x‖ ~ 1e-6): Dormand–Prince 5(4) is off by up to 1.0e-7
        // relative there, DOP853 by up to 1.6e-8 (measured).
        let zero = BuiltinDisturbance::Zero;
        check("basin redesigned", &red, &zero, x0, 70.0, Some(1e-12), 3e-7);
        check("basin autonomous", &aut, &zero, x0, 70.0, Some(1e-12), 3e-7);
    }
}

#[test]
fn polyakov_under_both_pairs() {
    let red = examples::polyakov::<f64>().unwrap();
    let aut = examples::polyakov_autonomous::<f64>().unwrap();
    for x0 in POLYAKOV_X0 {
        check("polyakov redesigned", &red, &sine(), x0, 12.0, None, 1e-9);
        check("polyakov autonomous", &aut, &sine(), x0, 12.0, None, 1e-9);
    }
}

/// Ex:Basin1 run past convergence without the cut-off, where the law is
/// stiff near the origin: `Method::Auto` starts with DOP853, detects the
/// stiffness and switches to Dormand–Prince 5(4), costing fewer
/// evaluations than either pair alone, with the same settling times as
/// DOP853 (the switch comes after them).
#[test]
fn basin_past_convergence_switches_on_stiffness() {
    let ctrl = examples::basin::<f64>().unwrap();
    let zero = BuiltinDisturbance::Zero;
    for x0 in BASIN_X0 {
        let opts = |method| SimOptions {
            method,
            ..tight_options(64.0, vec![1e-3, 1e-6], None)
        };
        let r = |m| simulate(&ctrl, &zero, SVector::from(x0), &opts(m)).unwrap();
        let (auto, d8, d5) = (r(Method::Auto), r(Method::Dop853), r(Method::Dopri5));
        eprintln!(
            "basin to 64 {x0:?}: auto {} evals ({} switch), dop853 {}, dopri5 {}",
            auto.stats.ode.rhs_evals,
            auto.stats.ode.stiff_switches,
            d8.stats.ode.rhs_evals,
            d5.stats.ode.rhs_evals
        );
        assert!(auto.stats.ode.stiff_switches >= 1);
        assert_eq!(d8.stats.ode.stiff_switches, 0, "only Auto switches");
        assert!(auto.stats.ode.rhs_evals < d8.stats.ode.rhs_evals);
        assert!(auto.stats.ode.rhs_evals < d5.stats.ode.rhs_evals);
        assert_eq!(auto.settling_time(1e-6), d8.settling_time(1e-6));
    }
}

/// The paper's examples under RODAS (hard stops at the law switch, the
/// settle events, the step-size collapse before `Tc` on Ex:Linear, the
/// Filippov sliding of Ex:Polyakov's sign law): its settling times against
/// the default run's (`Method::Auto`) and against the rtol-1e-13 DOP853
/// reference. Measured: within 1.3e-12 relative of the default on
/// Ex:Linear and Ex:Polyakov; on Ex:Basin1 within 2e-9 at 1e-3, and at the
/// 1e-6 crossing, where atol dominates and the default itself is off the
/// reference by up to 1.6e-8 (`basin_under_both_pairs`), within 8.6e-9 of
/// the reference (up to 2e-8 from the default).
#[test]
fn paper_examples_under_rodas() {
    fn compare<C, D, const N: usize>(
        what: &str,
        ctrl: &C,
        dist: &D,
        x0: [f64; N],
        t_end: f64,
        cutoff: Option<f64>,
        against_reference: bool,
    ) where
        C: SwitchingController<f64, N>,
        D: Disturbance,
    {
        let default = run(ctrl, dist, x0, t_end, cutoff, Method::Auto, 1e-10);
        let rodas = run(ctrl, dist, x0, t_end, cutoff, Method::Rodas, 1e-10);
        let reference = run(ctrl, dist, x0, t_end, cutoff, Method::Dop853, 1e-13);
        let (d3, d6) = (rel(rodas.0, default.0), rel(rodas.1, default.1));
        let r6 = rel(rodas.1, reference.1);
        eprintln!(
            "{what} {x0:?} rodas: t3 rel diff {d3:.1e}, t6 rel diff {d6:.1e} (to the reference {r6:.1e}), evals {} vs {}",
            rodas.2, default.2
        );
        assert!(d3 < 1e-8, "{what} {x0:?}: {d3:e}");
        if against_reference {
            assert!(r6 < 2e-8, "{what} {x0:?}: {r6:e}");
        } else {
            assert!(d6 < 1e-8, "{what} {x0:?}: {d6:e}");
        }
    }
    let lin = examples::linear::<f64>().unwrap();
    let zero = BuiltinDisturbance::Zero;
    for x0 in [LINEAR_X0[0], LINEAR_X0[1]] {
        compare("linear", &lin, &zero, x0, 12.0, None, false);
    }
    let red = examples::polyakov::<f64>().unwrap();
    let aut = examples::polyakov_autonomous::<f64>().unwrap();
    for x0 in POLYAKOV_X0 {
        compare("polyakov redesigned", &red, &sine(), x0, 12.0, None, false);
        compare("polyakov autonomous", &aut, &sine(), x0, 12.0, None, false);
    }
    let red = examples::basin::<f64>().unwrap();
    let aut = examples::basin_autonomous::<f64>().unwrap();
    for x0 in BASIN_X0 {
        compare("basin redesigned", &red, &zero, x0, 70.0, Some(1e-12), true);
        compare("basin autonomous", &aut, &zero, x0, 70.0, Some(1e-12), true);
    }
}
