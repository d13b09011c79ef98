//! Several chains: the two-link arm under two chain controllers, one per
//! joint, with the computed torque ([`simulate_arm`]).
//!
//! * Continuous mode: the computed torque decouples the arm exactly
//!   (`q_j'' = v_j + δ`), so each joint's error is its own chain, simulated by
//!   [`simulate_plant`] on [`Chain`] (with the Filippov sliding of a sign law
//!   per joint); the torques are `τ = M(q) v + c + g` on the common uniform
//!   grid.
//! * Sampled mode: the arm itself is integrated between samples with `τ`
//!   held (the torque computed from the measured, noisy state, each joint's
//!   torque saturated at `u_sat`).
//!
//! In both modes `δ(t)` is a matched disturbance at both chains' inputs
//! (a joint acceleration, rad/s²): `q'' = M⁻¹(τ − c − g) + δ (1, 1)`.

use super::chain::Chain;
use super::error::{PlantError, PlantFault, PlantRunError};
use super::reference::Reference;
use super::run::simulate_plant;
use super::two_link_arm::TwoLinkArm;
use crate::closed_loop::{SampledOptions, SimError, SimOptions};
use crate::disturbance::{uniform_pm1, Disturbance};
use crate::ode::{Control, Dopri5, Options, Outcome};
use nalgebra::{SVector, Vector2, Vector4};
use ptc_core::SwitchingController;
use std::cell::Cell;

/// The samples of an arm run, at the uniform grid (continuous) or every
/// sample (sampled).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct ArmTrajectory {
    /// Times.
    pub t: Vec<f64>,
    /// The state `(q1, q1', q2, q2')`.
    pub x: Vec<Vector4<f64>>,
    /// The joint torques `τ` (N·m).
    pub tau: Vec<Vector2<f64>>,
    /// The chains' inputs `v` (joint accelerations asked for).
    pub v: Vec<Vector2<f64>>,
    /// The tracking error `x − (r1, r1', r2, r2')`.
    pub error: Vec<Vector4<f64>>,
}

impl ArmTrajectory {
    /// `max |τ_j|` for each joint.
    pub fn max_abs_tau(&self) -> [f64; 2] {
        self.tau.iter().fold([0.0, 0.0], |m, t| {
            [m[0].max(t.x.abs()), m[1].max(t.y.abs())]
        })
    }

    /// The first time after which `‖error‖∞ <= eps` at every later sample.
    pub fn settled_after(&self, eps: f64) -> Option<f64> {
        let mut since = None;
        for (t, e) in self.t.iter().zip(&self.error) {
            if e.amax() <= eps {
                since.get_or_insert(*t);
            } else {
                since = None;
            }
        }
        since
    }
}

/// An arm run.
#[derive(Debug, Clone, PartialEq)]
pub struct ArmResult {
    /// The samples.
    pub trajectory: ArmTrajectory,
    /// Integrator right-hand-side evaluations (both chains, or the arm's).
    pub rhs_evals: usize,
    /// The simulators' notes.
    pub notes: Vec<String>,
}

/// The joint `j`'s part `(q_j, q_j')` of the chain-major state, as the
/// state of a chain of order `N = 2`.
fn joint<const N: usize>(x: &Vector4<f64>, j: usize) -> SVector<f64, N> {
    SVector::<f64, N>::from_fn(|i, _| {
        if i < 2 {
            x.get(2 * j + i).copied().unwrap_or(0.0)
        } else {
            0.0
        }
    })
}

/// `(q, q')` of a chain state of order `N = 2`.
fn pair<const N: usize>(x: &SVector<f64, N>) -> (f64, f64) {
    (
        x.get(0).copied().unwrap_or(0.0),
        x.get(1).copied().unwrap_or(0.0),
    )
}

/// `(r, r', r'')` of a reference at `t`, checked finite.
fn reference3<R: Reference + ?Sized>(r: Option<&R>, t: f64) -> Result<[f64; 3], PlantFault> {
    let mut out = [0.0; 3];
    if let Some(r) = r {
        r.derivatives(t, &mut out)?;
    }
    if out.iter().all(|v| v.is_finite()) {
        Ok(out)
    } else {
        Err(PlantError::NonFiniteReference { t }.into())
    }
}

/// The arm from `x0 = (q1, q1', q2, q2')`, joint `j` tracking
/// `references[j]` (`None`: to 0) under `ctrls[j]` (see the module docs).
/// `sampling = None` is continuous mode; its output grid is `opts.grid_dt`
/// (`(t_end − t_start)/1000` if unset). The controllers are of order
/// `N = 2` ([`PlantError::DimensionMismatch`] otherwise).
pub fn simulate_arm<C, R, D, const N: usize>(
    arm: &TwoLinkArm,
    ctrls: [&C; 2],
    references: [Option<&R>; 2],
    dist: &D,
    x0: Vector4<f64>,
    opts: &SimOptions,
    sampling: Option<&SampledOptions>,
) -> Result<ArmResult, PlantRunError>
where
    C: SwitchingController<f64, N> + ?Sized,
    R: Reference,
    D: Disturbance + ?Sized,
{
    if N != 2 {
        return Err(PlantError::DimensionMismatch {
            what: "controller (order)",
            have: N,
            expected: 2,
        }
        .into());
    }
    let arm = arm.validate()?;
    if !x0.iter().all(|v| v.is_finite()) {
        return Err(SimError::InvalidInput("x0 must be finite".into()).into());
    }
    match sampling {
        None => continuous(&arm, ctrls, references, dist, x0, opts),
        Some(s) => sampled(&arm, ctrls, references, dist, x0, opts, s),
    }
}

fn continuous<C, R, D, const N: usize>(
    arm: &TwoLinkArm,
    ctrls: [&C; 2],
    references: [Option<&R>; 2],
    dist: &D,
    x0: Vector4<f64>,
    opts: &SimOptions,
) -> Result<ArmResult, PlantRunError>
where
    C: SwitchingController<f64, N> + ?Sized,
    R: Reference,
    D: Disturbance + ?Sized,
{
    let mut o = opts.clone();
    o.grid_dt = Some(opts.grid_dt.unwrap_or((opts.t_end - opts.t_start) / 1000.0));
    let mut runs = Vec::with_capacity(2);
    for (j, (ctrl, reference)) in ctrls.iter().zip(references).enumerate() {
        runs.push(simulate_plant(
            *ctrl,
            &Chain,
            reference,
            dist,
            joint::<N>(&x0, j),
            &o,
        )?);
    }
    let (Some(a), Some(b)) = (runs.first(), runs.get(1)) else {
        return Err(SimError::InvalidInput("two chains are needed".into()).into());
    };
    let (Some(ga), Some(gb)) = (&a.grid, &b.grid) else {
        return Err(SimError::InvalidInput("the chains recorded no grid".into()).into());
    };
    let mut out = ArmTrajectory::default();
    for k in 0..ga.len().min(gb.len()) {
        let (Some(&t), Some(xa), Some(xb), Some(&va), Some(&vb), Some(ea), Some(eb)) = (
            ga.t.get(k),
            ga.x.get(k),
            gb.x.get(k),
            ga.v.get(k),
            gb.v.get(k),
            ga.error.get(k),
            gb.error.get(k),
        ) else {
            break;
        };
        let ((qa, dqa), (qb, dqb)) = (pair(xa), pair(xb));
        let ((ra, dra), (rb, drb)) = (pair(ea), pair(eb));
        let x = Vector4::new(qa, dqa, qb, dqb);
        let v = Vector2::new(va, vb);
        out.t.push(t);
        out.tau.push(arm.computed_torque(&x, &v));
        out.v.push(v);
        out.error.push(Vector4::new(ra, dra, rb, drb));
        out.x.push(x);
    }
    let mut notes = Vec::new();
    for (j, r) in runs.iter().enumerate() {
        notes.extend(r.sim.notes.iter().map(|n| format!("joint {}: {n}", j + 1)));
    }
    Ok(ArmResult {
        trajectory: out,
        rhs_evals: runs.iter().map(|r| r.sim.stats.ode.rhs_evals).sum(),
        notes,
    })
}

#[allow(clippy::too_many_arguments)]
fn sampled<C, R, D, const N: usize>(
    arm: &TwoLinkArm,
    ctrls: [&C; 2],
    references: [Option<&R>; 2],
    dist: &D,
    x0: Vector4<f64>,
    opts: &SimOptions,
    sampling: &SampledOptions,
) -> Result<ArmResult, PlantRunError>
where
    C: SwitchingController<f64, N> + ?Sized,
    R: Reference,
    D: Disturbance + ?Sized,
{
    opts.validate().map_err(SimError::InvalidInput)?;
    sampling
        .validate(opts.t_end - opts.t_start)
        .map_err(SimError::InvalidInput)?;
    if sampling.discretization != crate::closed_loop::Discretization::Explicit {
        return Err(PlantError::UnsupportedMode(
            "implicit discretization: only for the chain of integrators",
        )
        .into());
    }
    let bound = opts
        .divergence_bound
        .unwrap_or(crate::closed_loop::DEFAULT_DIVERGENCE_RATIO * x0.amax().max(1.0));
    let h = sampling.h;
    let mut ode = Dopri5::new(
        opts.t_start,
        x0,
        Options::<4>::new()
            .with_rtol(opts.rtol)
            .with_atol(opts.atol)
            .with_max_steps(opts.max_steps)
            .with_cancel(opts.cancel.clone()),
    )
    .map_err(SimError::from)?;
    let mut out = ArmTrajectory::default();
    let mut notes = Vec::new();
    let mut x = x0;
    let mut k: u64 = 0;
    loop {
        let t = opts.t_start + h * k as f64;
        if t > opts.t_end + 1e-12 * h {
            break;
        }
        if let Some(i) = x.iter().position(|v| !(v.is_finite() && v.abs() <= bound)) {
            notes.push(format!(
                "t = {t}: diverged (|x{}| beyond {bound:e}); stopped",
                i + 1
            ));
            break;
        }
        let mut measured = x;
        if let Some((a, seed)) = sampling.noise {
            for (i, m) in measured.iter_mut().enumerate() {
                let idx = (k as i64).wrapping_mul(4).wrapping_add(i as i64);
                *m += a * uniform_pm1(seed, idx);
            }
        }
        let [ref_a, ref_b] = references;
        let [ctrl_a, ctrl_b] = ctrls;
        let [ra, rb] = [reference3(ref_a, t)?, reference3(ref_b, t)?];
        let x_ref = Vector4::new(ra[0], ra[1], rb[0], rb[1]);
        let e = measured - x_ref;
        let v = Vector2::new(
            ra[2] + ctrl_a.control(t, &joint::<N>(&e, 0)),
            rb[2] + ctrl_b.control(t, &joint::<N>(&e, 1)),
        );
        let mut tau = arm.computed_torque(&measured, &v);
        if let Some(s) = sampling.u_sat {
            tau.iter_mut().for_each(|u| *u = u.clamp(-s, s));
        }
        out.t.push(t);
        out.x.push(x);
        out.tau.push(tau);
        out.v.push(v);
        out.error.push(x - x_ref);
        if !tau.iter().all(|u| u.is_finite()) {
            notes.push(format!("t = {t}: the torque is not finite; stopped"));
            break;
        }
        if t >= opts.t_end {
            break;
        }
        let t_next = (opts.t_start + h * (k + 1) as f64).min(opts.t_end);
        let fault = Cell::new(None);
        ode.invalidate_derivative();
        let mut rhs = |tt: f64, xx: &Vector4<f64>| -> Vector4<f64> {
            let d = dist.eval(tt);
            match arm.accelerations(tt, xx, &tau) {
                Ok(a) => Vector4::new(xx.y, a.x + d, xx.w, a.y + d),
                Err(e) => {
                    fault.set(Some(e));
                    Vector4::repeat(f64::NAN)
                }
            }
        };
        let r = ode.advance(&mut rhs, t_next, &mut [], |_| Control::Continue);
        if let Some(e) = fault.get() {
            return Err(e.into());
        }
        match r.map_err(SimError::from)? {
            Outcome::Finished => x = *ode.y(),
            other => {
                return Err(SimError::Integrator {
                    t: ode.t(),
                    message: format!("unexpected end of a sample interval: {other:?}"),
                }
                .into())
            }
        }
        k += 1;
    }
    Ok(ArmResult {
        trajectory: out,
        rhs_evals: ode.stats().rhs_evals,
        notes,
    })
}
