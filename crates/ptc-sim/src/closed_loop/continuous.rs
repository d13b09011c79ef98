//! The continuous (ideal) closed-loop simulator: a hybrid automaton over the
//! Dormand–Prince integrator that
//!
//! * never steps across a switch time of the controller (`t0`, `t0 + Tc`):
//!   they are hard stops, and the new law starts with a fresh derivative;
//! * ends the window cleanly when the step size collapses just before `Tc`
//!   (expected for `η = 1`, where `κ → ∞`): the state at the last good time
//!   is carried to `Tc` (`‖x‖` is then ~1e-13, and `x(Tc) = 0` in theory);
//! * computes the **Filippov solution** for a discontinuous law with a
//!   switching function `σ` (Aldana-López): in [`Mode::Free`] the law's sign
//!   is held on one side of `σ = 0` for whole steps (so the right-hand side
//!   is smooth within a step and the crossing is located on the dense output,
//!   not stalled on), and at a located crossing the simulator checks whether
//!   the other side's vector field points back; if so it follows the sliding
//!   motion ([`Mode::Sliding`]): `x_1 … x_{n−1}` are integrated and `x_n` is
//!   solved from `σ(t, x) = 0` at every evaluation (so the state never drifts
//!   off the surface, and the sliding motion is independent of `δ`, as it
//!   must be); for `n = 2` the integrated coordinate is `w = sig(x_1, 1/2)`,
//!   in which the square-root approach to the origin is smooth; the
//!   equivalent control `u_eq = d x_n/dt − δ` is reported;
//! * reaching the origin while sliding (for `n = 2`, `x_1 = 0` on the
//!   surface), or, with the optional converged-state cut-off, `‖x‖ <= cutoff`
//!   under a law that can hold the origin, switches to [`Mode::AtOrigin`]:
//!   `x ≡ 0`, `u = −δ`.
//!
//! Sliding assumes that `σ` is increasing in `x_n` (true for Aldana-López:
//! `∂σ/∂z_2 = 1 + |z_2|/√|·| > 0`) and that sliding, once started, persists
//! until a switch time or the origin (the law's reaching term dominates the
//! disturbance, `ζ >= L`).

use super::chain_dynamics::{ChainDynamics, IntegratorChain};
use super::events::{EventKind, EventPlan, SegmentEvents};
use super::options::SimOptions;
use super::recorder::{Recorder, Sample};
use super::result::{Mode, SimError, SimResult, SimStats};
use super::root_solver::{side_of, RootSolver};
use super::sliding::{
    equivalent_control, from_sliding_coords, sliding_field, sqrt_finish, to_sliding_coords,
};
use crate::disturbance::Disturbance;
use crate::ode::{Control, Dopri5, NonFiniteKind, OdeError, Options, Outcome, StepView};
use crate::readable;
use nalgebra::SVector;
use ptc_core::SwitchingController;
use std::cell::Cell;

/// `v` with its last component `x_n` replaced by `xn`.
fn with_last<const N: usize>(mut v: SVector<f64, N>, xn: f64) -> SVector<f64, N> {
    if let Some(last) = v.iter_mut().last() {
        *last = xn;
    }
    v
}

/// A point to record, produced in `mode`.
fn sample<const N: usize>(t: f64, x: &SVector<f64, N>, u: f64, mode: Mode) -> Sample<'_, N> {
    Sample {
        t,
        x,
        u,
        regime: mode.into(),
    }
}

/// Shared context of one run.
struct Run<'a, C: ?Sized, P: ?Sized, D: ?Sized, const N: usize> {
    ctrl: &'a C,
    /// The closed loop in the controller's coordinates.
    plant: &'a P,
    dist: &'a D,
    /// `dist.is_zero()`, asked once (`δ` is then not evaluated per RHS call).
    dist_zero: bool,
    switches: Vec<f64>,
    control_evals: Cell<usize>,
    sigma_evals: Cell<usize>,
    /// The solver of `σ(t, x) = 0` for `x_n`.
    roots: RootSolver,
    /// The last law evaluation `(t, x, side, u)`: the integrator's last
    /// stage is `f(t_new, x_new)` (FSAL), so the recorder's `u` at the end
    /// of a step is this value, not a second evaluation of the law.
    last_u: Cell<Option<LastControl<N>>>,
    /// The last sliding-coordinates point put on the surface:
    /// the integrator's FSAL stage `f(t_new, v_new)` solves the surface at
    /// the step's end, where the events and the recorder then ask again.
    last_surface: Cell<Option<SurfacePoint<N>>>,
}

/// A point put on the sliding surface.
#[derive(Debug, Clone, Copy)]
struct SurfacePoint<const N: usize> {
    /// The time.
    t: f64,
    /// The sliding coordinates.
    v: SVector<f64, N>,
    /// The full state on the surface.
    x: SVector<f64, N>,
}

/// One evaluation of the law: `u` at `(t, x)` with the law held on `side`.
#[derive(Debug, Clone, Copy)]
struct LastControl<const N: usize> {
    t: f64,
    x: SVector<f64, N>,
    side: f64,
    u: f64,
}

impl<
        C: SwitchingController<f64, N> + ?Sized,
        P: ChainDynamics<N> + ?Sized,
        D: Disturbance + ?Sized,
        const N: usize,
    > Run<'_, C, P, D, N>
{
    fn sigma(&self, t: f64, x: &SVector<f64, N>) -> Option<f64> {
        self.sigma_evals.set(self.sigma_evals.get() + 1);
        self.ctrl.switching(t, x)
    }

    /// The law at `(t, x)` on `side`, evaluated (and remembered).
    fn eval_control(&self, t: f64, x: &SVector<f64, N>, side: f64) -> f64 {
        self.control_evals.set(self.control_evals.get() + 1);
        let u = self.ctrl.control_on_side(t, x, side);
        self.last_u.set(Some(LastControl { t, x: *x, side, u }));
        u
    }

    /// The law at `(t, x)` on `side`: the remembered value if the last
    /// evaluation was at this point (the law is a function of `(t, x, side)`).
    fn control(&self, t: f64, x: &SVector<f64, N>, side: f64) -> f64 {
        match self.last_u.get() {
            Some(last) if last.t == t && last.side == side && last.x == *x => last.u,
            _ => self.eval_control(t, x, side),
        }
    }

    /// `x' = f(t, x)` with the law held on `side`.
    fn free_rhs(&self, t: f64, x: &SVector<f64, N>, side: f64) -> SVector<f64, N> {
        let delta = if self.dist_zero {
            0.0
        } else {
            self.dist.eval(t)
        };
        self.plant.rhs(t, x, self.eval_control(t, x, side), delta)
    }

    /// `π(t)`, the disturbance at the chain's input at `(t, x)`.
    fn chain_disturbance(&self, t: f64, x: &SVector<f64, N>) -> f64 {
        self.plant.chain_disturbance(t, x, self.dist.eval(t))
    }

    /// The next switch time strictly after `t`.
    fn next_switch(&self, t: f64) -> Option<f64> {
        self.switches.iter().copied().find(|&s| s > t)
    }

    /// `x` with `x_n` solved from `σ(t, x) = 0` (σ increasing in `x_n`).
    ///
    /// If the controller knows the surface in closed form
    /// ([`SwitchingController::surface_last`], e.g. Aldana-López) and its
    /// value is finite, that is the root (one evaluation, counted in
    /// `sigma_evals`). Otherwise the [`RootSolver`] finds it from the last
    /// solves, starting from `x_n` itself on the first one.
    fn on_surface(&self, t: f64, x: &SVector<f64, N>) -> SVector<f64, N> {
        if let Some(root) = self.ctrl.surface_last(t, x) {
            self.sigma_evals.set(self.sigma_evals.get() + 1);
            if root.is_finite() {
                self.roots.record(t, root);
                return with_last(*x, root);
            }
        }
        let fallback = x.iter().next_back().copied().unwrap_or(0.0);
        // The magnitude of x_1 … x_{n−1}.
        let scale = x
            .iter()
            .take(N.saturating_sub(1))
            .fold(0.0, |m: f64, v| m.max(v.abs()));
        let mut v = *x;
        let root = self.roots.solve(t, fallback, scale, |xn| {
            v = with_last(v, xn);
            self.sigma(t, &v).unwrap_or(0.0)
        });
        with_last(*x, root)
    }

    /// The state on the surface from the integrator's sliding coordinates
    /// ([`from_sliding_coords`], then `x_n` solved from `σ = 0`). The last
    /// such point is remembered (the surface is a function of `(t, v)`).
    fn on_surface_of(&self, t: f64, v: &SVector<f64, N>) -> SVector<f64, N> {
        if let Some(last) = self.last_surface.get() {
            if last.t == t && last.v == *v {
                return last.x;
            }
        }
        let full = self.on_surface(t, &from_sliding_coords(v));
        self.last_surface
            .set(Some(SurfacePoint { t, v: *v, x: full }));
        full
    }

    /// The integrator's state for `x` in `mode`.
    fn integrator_state(&self, mode: Mode, x: &SVector<f64, N>) -> SVector<f64, N> {
        if mode == Mode::Sliding {
            to_sliding_coords(x)
        } else {
            *x
        }
    }

    /// The sliding motion's right-hand side in the sliding coordinates
    /// ([`sliding_field`] at the state on the surface).
    fn sliding_rhs(&self, t: f64, v: &SVector<f64, N>) -> SVector<f64, N> {
        let full = self.on_surface_of(t, v);
        if !self.plant.admissible(t, &full) {
            return SVector::repeat(f64::NAN);
        }
        sliding_field(&full, v)
    }

    /// The equivalent control along the sliding motion at `full` (on the
    /// surface at `t`); its probe of the surface does not steer the next
    /// solve, which starts from the trajectory's solves.
    fn equivalent_control(&self, t: f64, full: &SVector<f64, N>) -> f64 {
        let start = self.roots.history();
        let u = equivalent_control(
            t,
            full,
            self.next_switch(t),
            |ts, x| self.on_surface(ts, x),
            |ts| self.chain_disturbance(ts, full),
        );
        self.roots.restore(start);
        u
    }

    /// `dσ/dt` along the flow with the law held on `side`, by a forward
    /// difference.
    fn sigma_rate(&self, t: f64, x: &SVector<f64, N>, side: f64) -> f64 {
        let h = 1e-8 * t.abs().max(1.0);
        let s0 = self.sigma(t, x).unwrap_or(0.0);
        let f = self.free_rhs(t, x, side);
        let s1 = self.sigma(t + h, &(x + f * h)).unwrap_or(0.0);
        (s1 - s0) / h
    }

    /// Whether the law at `(t, x)` can hold the origin: `δ ≡ 0`, or it slides.
    fn can_hold_origin(&self, t: f64) -> bool {
        self.dist.is_zero() || self.ctrl.switching(t, &SVector::zeros()).is_some()
    }

    /// The mode to start a segment in at `(t, x)`; `side` is the side
    /// `x` lies on (for a discontinuous law).
    fn initial_mode(&self, t: f64, x: &SVector<f64, N>) -> (Mode, f64) {
        match self.sigma(t, x) {
            None => (Mode::Free, 1.0),
            Some(s) if s != 0.0 => (Mode::Free, side_of(s)),
            Some(_) => {
                let up = self.sigma_rate(t, x, 1.0);
                let down = self.sigma_rate(t, x, -1.0);
                if up < 0.0 && down > 0.0 {
                    (Mode::Sliding, 0.0)
                } else {
                    (Mode::Free, if down > 0.0 { 1.0 } else { -1.0 })
                }
            }
        }
    }
}

/// Simulates the closed loop `x_i' = x_{i+1}`, `x_n' = u(t, x) + δ(t)` from
/// `x0` at `opts.t_start` to `opts.t_end` (see the module docs).
///
/// Errors: invalid options or a non-finite `x0`; an integrator failure that
/// is not the expected collapse before a switch time (the message suggests
/// the converged-state cut-off where it would help).
pub fn simulate<C, D, const N: usize>(
    ctrl: &C,
    dist: &D,
    x0: SVector<f64, N>,
    opts: &SimOptions,
) -> Result<SimResult<N>, SimError>
where
    C: SwitchingController<f64, N> + ?Sized,
    D: Disturbance + ?Sized,
{
    simulate_on(ctrl, &IntegratorChain, dist, x0, opts)
}

/// [`simulate`] with the closed loop `e' = plant.rhs(t, e, u(t, e), δ(t))`
/// in the controller's coordinates `e` (from `e0`): the recorded states are
/// `e` and the recorded control is the controller's output (the equivalent
/// control while sliding, `−π` at the origin). With [`IntegratorChain`] it
/// is [`simulate`].
pub fn simulate_on<C, P, D, const N: usize>(
    ctrl: &C,
    plant: &P,
    dist: &D,
    x0: SVector<f64, N>,
    opts: &SimOptions,
) -> Result<SimResult<N>, SimError>
where
    C: SwitchingController<f64, N> + ?Sized,
    P: ChainDynamics<N> + ?Sized,
    D: Disturbance + ?Sized,
{
    opts.validate().map_err(SimError::InvalidInput)?;
    if x0.iter().any(|v| !v.is_finite()) {
        return Err(SimError::InvalidInput("x0 must be finite".into()));
    }
    let (t_start, t_end) = (opts.t_start, opts.t_end);
    let mut switches: Vec<f64> = ctrl
        .switch_times()
        .iter()
        .flatten()
        .copied()
        .filter(|&s| s > t_start && s < t_end)
        .collect();
    switches.sort_by(f64::total_cmp);
    switches.dedup();
    let run = Run {
        ctrl,
        plant,
        dist,
        dist_zero: dist.is_zero(),
        switches: switches.clone(),
        control_evals: Cell::new(0),
        sigma_evals: Cell::new(0),
        roots: RootSolver::default(),
        last_u: Cell::new(None),
        last_surface: Cell::new(None),
    };
    let mut rec = Recorder::new(
        &opts.settle_eps,
        opts.record_steps,
        opts.grid_dt,
        (t_start, t_end),
        opts.stream.as_ref(),
    );
    let mut notes: Vec<String> = Vec::new();
    let mut mode_changes = 0usize;
    let mut ode_opts = Options::<N>::new()
        .with_rtol(opts.rtol)
        .with_atol(opts.atol)
        .with_max_steps(opts.max_steps)
        .with_stops(&switches)
        .with_cancel(opts.cancel.clone())
        .with_method(opts.method)
        .with_dense_every_step(opts.grid_dt.is_some());
    if opts.h_max.is_finite() {
        ode_opts = ode_opts.with_h_max(opts.h_max);
    }
    if let Some(&last) = switches.last() {
        ode_opts =
            ode_opts.with_underflow_ok_after(last - opts.collapse_window * last.abs().max(1.0));
    }
    let mut ode = Dopri5::new(t_start, x0, ode_opts)?;

    let (mut mode, mut side) = run.initial_mode(t_start, &x0);
    let mut x_now = x0;
    let mut t_now = t_start;
    rec.settle_within(t_start, x0.norm());
    if mode == Mode::Sliding {
        x_now = run.on_surface(t_start, &x0);
        ode.reset_state(t_start, run.integrator_state(mode, &x_now))?;
        notes.push(format!("t = {t_start}: starts on the sliding surface"));
    }
    let u0 = applied_control(&run, mode, side, t_start, &x_now);
    rec.point(ctrl, sample(t_start, &x_now, u0, mode));
    rec.grid_until(ctrl, t_start, mode.into(), |_| (x_now, u0));

    while t_now < t_end {
        if mode == Mode::AtOrigin {
            // x ≡ 0 until the next switch (where the new law may not hold it).
            let seg_end = run.next_switch(t_now).unwrap_or(t_end).min(t_end);
            let zero = SVector::<f64, N>::zeros();
            let samples = 200usize;
            for j in 1..=samples {
                let tj = t_now + (seg_end - t_now) * j as f64 / samples as f64;
                rec.point(
                    ctrl,
                    sample(tj, &zero, -run.chain_disturbance(tj, &zero), mode),
                );
            }
            rec.grid_until(ctrl, seg_end, mode.into(), |tg| {
                (zero, -run.chain_disturbance(tg, &zero))
            });
            t_now = seg_end;
            x_now = zero;
            if t_now >= t_end {
                break;
            }
            if !run.can_hold_origin(t_now) {
                ode.reset_state(t_now, zero)?;
                mode = Mode::Free;
                side = 1.0;
                mode_changes += 1;
                notes.push(format!(
                    "t = {t_now}: the law after the switch cannot hold the origin; integrating again"
                ));
            }
            continue;
        }

        // Events of this mode.
        let sliding = mode == Mode::Sliding;
        let run_ref = &run;
        let full = move |t: f64, x: &SVector<f64, N>| -> SVector<f64, N> {
            if sliding {
                run_ref.on_surface_of(t, x)
            } else {
                *x
            }
        };
        let settle: Vec<(usize, f64)> = rec
            .unsettled()
            .into_iter()
            .map(|k| (k, opts.settle_eps.get(k).copied().unwrap_or(0.0)))
            .collect();
        let plan = EventPlan {
            settle: &settle,
            sigma: mode == Mode::Free && run.sigma(t_now, &x_now).is_some(),
            cutoff: opts
                .origin_cutoff
                .filter(|_| !sliding && run.can_hold_origin(t_now)),
            // For n = 2 the sliding motion reaches the origin in finite time
            // along x_2 ≈ −C √x_1, a non-Lipschitz approach on which an
            // explicit solver stalls (its map has spurious fixed points near
            // x_1 = 0). Once |x_1| <= 1e3·atol the rest is finished in closed
            // form (see `sqrt_finish`); a located sign change of x_1 is the
            // origin itself. The threshold is 1e3·atol, not ~atol: on
            // x_1' ≈ −C √x_1 the error in √x_1 is not damped, so local errors
            // of size atol made at x_1 ~ atol become time errors
            // ~ atol/(C √x_1) per step, while the closed form's own error,
            // from the variation of κ(t) over the remaining ~√x_1/(C κ), is
            // smaller there (tests/it/accuracy.rs checks the settling times).
            sliding_finish: (sliding && N == 2).then_some(1e3 * opts.atol),
        };
        let SegmentEvents { kinds, mut events } =
            SegmentEvents::new(plan, full, move |t, x| run_ref.sigma(t, x).unwrap_or(0.0));

        let mut rhs = |t: f64, x: &SVector<f64, N>| {
            if sliding {
                run.sliding_rhs(t, x)
            } else {
                run.free_rhs(t, x, side)
            }
        };
        let state_u = |t: f64, x: &SVector<f64, N>| -> (SVector<f64, N>, f64) {
            if sliding {
                let f = run.on_surface_of(t, x);
                (f, run.equivalent_control(t, &f))
            } else {
                (*x, run.control(t, x, side))
            }
        };
        let outcome = {
            let rec_ref = &mut rec;
            let kinds_ref = &kinds;
            ode.advance(&mut rhs, t_end, &mut events, |step: &StepView<'_, N>| {
                for hit in step.events {
                    if let Some(EventKind::Settle(k)) = kinds_ref.get(hit.index) {
                        rec_ref.settle(*k, hit.t);
                    }
                }
                let dense = step.dense;
                rec_ref.grid_until(ctrl, step.t, mode.into(), |tg| state_u(tg, &dense.eval(tg)));
                let (x, u) = state_u(step.t, step.y);
                rec_ref.point(ctrl, sample(step.t, &x, u, mode));
                Control::Continue
            })
        };
        drop(events);
        match outcome {
            Err(e) => {
                let at = e.time().zip(e.state().copied());
                let overflow =
                    matches!(e, OdeError::NonFinite { kind, .. } if kind != NonFiniteKind::State);
                let underflow = matches!(e, OdeError::StepSizeUnderflow { .. });
                let mut err = SimError::from(e);
                if let (SimError::Integrator { message, .. }, Some((t, y))) = (&mut err, at) {
                    let (x, u) = state_u(t, &y);
                    if overflow {
                        let delta = if run.dist_zero { 0.0 } else { run.dist.eval(t) };
                        *message = non_finite_rhs(&x, u, delta);
                    } else if underflow
                        && opts.origin_cutoff.is_none()
                        && opts.settle_eps.iter().any(|eps| readable::norm(&x) <= *eps)
                    {
                        // Only a state within a settling threshold had
                        // converged; elsewhere the hint would mislead.
                        message.push_str(
                            " (if the state had converged, set origin_cutoff to end the run there)",
                        );
                    }
                }
                return Err(err);
            }
            Ok(Outcome::Finished) | Ok(Outcome::Interrupted) => {
                t_now = ode.t();
                x_now = full(t_now, ode.y());
                break;
            }
            Ok(Outcome::Stop { t, .. }) => {
                t_now = t;
                x_now = full(t, ode.y());
                let (m, s) = run.initial_mode(t, &x_now);
                if m != mode {
                    mode_changes += 1;
                }
                mode = m;
                side = s;
                if mode == Mode::Sliding {
                    x_now = run.on_surface(t, &x_now);
                }
                ode.reset_state(t, run.integrator_state(mode, &x_now))?;
                let u = applied_control(&run, mode, side, t, &x_now);
                rec.point(ctrl, sample(t, &x_now, u, mode));
            }
            Ok(Outcome::StepSizeCollapse { t, h }) => {
                let xc = full(t, ode.y());
                let Some(sw) = run.next_switch(t) else {
                    return Err(SimError::Integrator {
                        t,
                        message: format!("step size collapsed (h = {h:e}) with no switch ahead"),
                    });
                };
                notes.push(format!(
                    "t = {}: step size collapsed (h = {h:e}, |x| = {:e}) {:e} before the switch at {sw}; the phase ends there",
                    readable::num(t),
                    readable::norm(&xc),
                    sw - t
                ));
                t_now = sw;
                let (m, s) = run.initial_mode(sw, &xc);
                mode = m;
                side = s;
                x_now = if mode == Mode::Sliding {
                    run.on_surface(sw, &xc)
                } else {
                    xc
                };
                ode.reset_state(sw, run.integrator_state(mode, &x_now))?;
                let u = applied_control(&run, mode, side, sw, &x_now);
                rec.point(ctrl, sample(sw, &x_now, u, mode));
            }
            Ok(Outcome::TerminalEvent(hit)) => {
                t_now = hit.t;
                x_now = full(hit.t, &hit.y);
                match kinds.get(hit.index) {
                    Some(EventKind::Sigma) => {
                        // Crossing from `side`: slide if the other side's field points back.
                        let back = run.sigma_rate(t_now, &x_now, -side);
                        if side * back > 0.0 {
                            mode = Mode::Sliding;
                            x_now = run.on_surface(t_now, &x_now);
                            notes.push(format!("t = {t_now}: reached sigma = 0; sliding"));
                        } else {
                            side = -side;
                        }
                        mode_changes += 1;
                        ode.reset_state(t_now, run.integrator_state(mode, &x_now))?;
                    }
                    Some(EventKind::SlidingFinish) => {
                        let t_arrive = sqrt_finish(&mut rec, t_now, &x_now);
                        notes.push(format!(
                            "t = {t_now}: |x1| = {:e} on the sliding surface; origin reached at t = {t_arrive} (square-root asymptotics)",
                            x_now.iter().next().copied().unwrap_or(0.0).abs()
                        ));
                        let u = applied_control(&run, mode, side, t_now, &x_now);
                        rec.point(ctrl, sample(t_now, &x_now, u, mode));
                        t_now = t_arrive.min(t_end);
                        x_now = SVector::zeros();
                        rec.settle_all_at(t_now);
                        mode = Mode::AtOrigin;
                        mode_changes += 1;
                    }
                    Some(EventKind::Cutoff) | Some(EventKind::OriginSliding) => {
                        notes.push(format!(
                            "t = {t_now}: {} (|x| = {:e}); held at the origin",
                            if kinds.get(hit.index) == Some(&EventKind::Cutoff) {
                                "converged-state cut-off"
                            } else {
                                "reached the origin while sliding"
                            },
                            x_now.norm()
                        ));
                        rec.settle_all_at(t_now);
                        mode = Mode::AtOrigin;
                        mode_changes += 1;
                    }
                    _ => {}
                }
                let u = applied_control(&run, mode, side, t_now, &x_now);
                rec.point(ctrl, sample(t_now, &x_now, u, mode));
            }
        }
    }
    // Grid points left at the very end (t_end itself).
    let (xe, ue) = (x_now, applied_control(&run, mode, side, t_now, &x_now));
    rec.grid_until(ctrl, t_end, mode.into(), |_| (xe, ue));

    let recording = rec.finish();
    Ok(SimResult {
        steps: recording.steps,
        grid: recording.grid,
        settling: recording.settling,
        max_abs_u: recording.max_abs_u,
        max_kappa: recording.max_kappa,
        x_end: x_now,
        stats: SimStats {
            ode: ode.stats(),
            control_evals: run.control_evals.get(),
            sigma_evals: run.sigma_evals.get(),
            mode_changes,
            samples: 0,
        },
        notes,
        divergence: None,
    })
}

/// The control applied at `(t, x)` in `mode` (at every recorded point, not
/// only at the start of a segment): the equivalent control while sliding,
/// `−δ` at the origin, the law held on `side` otherwise.
fn applied_control<C, P, D, const N: usize>(
    run: &Run<'_, C, P, D, N>,
    mode: Mode,
    side: f64,
    t: f64,
    x: &SVector<f64, N>,
) -> f64
where
    C: SwitchingController<f64, N> + ?Sized,
    P: ChainDynamics<N> + ?Sized,
    D: Disturbance + ?Sized,
{
    match mode {
        Mode::Sliding => run.equivalent_control(t, x),
        Mode::AtOrigin => -run.chain_disturbance(t, x),
        _ => run.control(t, x, side),
    }
}

/// The message of a run whose right-hand side at `x` is not finite or
/// overflows every trial step: the largest of the law's output `u`, the
/// disturbance `delta` and the state is named (a non-finite `u` was
/// clamped to `±u_max` by the controller). Starts with `non-finite`, the
/// integrator's wording ([`FailureKind::of_error`](crate::sweep::FailureKind::of_error)).
fn non_finite_rhs<const N: usize>(x: &SVector<f64, N>, u: f64, delta: f64) -> String {
    let x_max = x.iter().fold(0.0f64, |m, v| m.max(v.abs()));
    let at = readable::state(x.as_slice());
    let what = if !u.is_finite() || u.abs() >= f64::MAX {
        "the law returned inf or NaN".to_string()
    } else if !delta.is_finite() || (delta.abs() >= u.abs() && delta.abs() >= x_max) {
        format!("the disturbance returned {}", readable::num(delta))
    } else if u.abs() >= x_max {
        format!("the law returned u = {}", readable::num(u))
    } else {
        "the state grows too large for f64".to_string()
    };
    format!("non-finite right-hand side: {what} at x = {at}")
}
