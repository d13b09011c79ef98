//! Several chains: a [`MultiChainPlant`] (the two-link arm, a user
//! multivariable normal form) under one chain controller per chain, with the
//! decoupling feedback ([`simulate_multi`], [`simulate_arm`]).
//!
//! * Continuous mode: the decoupling feedback linearizes the plant exactly
//!   (`y_j^(n) = v_j + δ`), so each chain's error is its own chain, simulated
//!   by [`simulate_plant`] on [`Chain`] (with the Filippov sliding of a sign
//!   law per chain); the inputs `u = U(t, x, v)` are formed on the common
//!   uniform grid, where the feedback's conditions (a singular decoupling
//!   matrix, a user model's error) are checked and stop the run.
//! * Sampled mode: the plant itself is integrated between samples with `u`
//!   held (the input computed from the measured, noisy state, each input
//!   saturated at `u_sat`).
//!
//! In both modes `δ(t)` is a matched disturbance at every chain's input
//! (`y_j^(n) = a_j(t, x, u) + δ`, a joint acceleration for the arm).
//!
//! The settling time of a run at `eps` is the first time after which every
//! chain's error is within `eps`, `max_j ‖e_j‖₂ <= eps` (in continuous mode
//! the largest of the chains' own settling times).

use super::chain::Chain;
use super::error::{PlantError, PlantFault, PlantRunError};
use super::multi_plant::MultiChainPlant;
use super::reference::{Reference, REFERENCE_LEN};
use super::run::simulate_plant;
use super::two_link_arm::TwoLinkArm;
use crate::closed_loop::{SampledOptions, SimError, SimOptions};
use crate::disturbance::{uniform_pm1, Disturbance};
use crate::ode::{Control, Dopri5, Options, Outcome};
use crate::sweep::{
    scaled_norm, sweep_records, FailureKind, RunRecord, SweepResult, SweepSettings,
};
use nalgebra::{SVector, Vector2, Vector4};
use ptc_core::SwitchingController;
use std::cell::RefCell;

/// The samples of a several-chain run, row-major, at the uniform grid
/// (continuous) or every sample (sampled).
#[derive(Debug, Clone, Default, PartialEq)]
pub struct MultiTrajectory {
    /// The number of chains `m` (and of inputs).
    pub chains: usize,
    /// The order `n` of each chain (the state has `m n` entries).
    pub order: usize,
    /// Times.
    pub t: Vec<f64>,
    /// The state `x`, `(len, m n)`, chain-major.
    pub x: Vec<f64>,
    /// The inputs `u`, `(len, m)`.
    pub u: Vec<f64>,
    /// The chains' inputs `v` (the top derivatives asked for), `(len, m)`.
    pub v: Vec<f64>,
    /// The tracking error `x − (r_j, …, r_j^(n−1))_j`, `(len, m n)`.
    pub error: Vec<f64>,
}

impl MultiTrajectory {
    /// The number of samples.
    pub fn len(&self) -> usize {
        self.t.len()
    }

    /// `true` if nothing was recorded.
    pub fn is_empty(&self) -> bool {
        self.t.is_empty()
    }

    /// `max |u_j|` over the samples and inputs.
    pub fn max_abs_u(&self) -> f64 {
        self.u.iter().fold(0.0, |m: f64, u| m.max(u.abs()))
    }

    /// The first sample time after which `max_j ‖e_j‖₂ <= eps` at every
    /// later sample (`None` if the last sample is not within `eps`).
    pub fn settled_after(&self, eps: f64) -> Option<f64> {
        let n = self.order.max(1);
        let width = (self.chains * n).max(1);
        let mut since = None;
        for (t, row) in self.t.iter().zip(self.error.chunks_exact(width)) {
            let within = row
                .chunks_exact(n)
                .all(|e| e.iter().map(|v| v * v).sum::<f64>().sqrt() <= eps);
            if within {
                since.get_or_insert(*t);
            } else {
                since = None;
            }
        }
        since
    }
}

/// A several-chain run.
#[derive(Debug, Clone, PartialEq)]
pub struct MultiResult {
    /// The samples.
    pub trajectory: MultiTrajectory,
    /// Integrator right-hand-side evaluations (all chains, or the plant's).
    pub rhs_evals: usize,
    /// The simulators' notes.
    pub notes: Vec<String>,
    /// The settling time at each threshold of the options' `settle_eps`, in
    /// that order (see the module docs).
    pub settle_at: Vec<Option<f64>>,
    /// The largest gain `κ` of the chain controllers over the run.
    pub max_kappa: f64,
    /// How, when and why the run stopped as diverged, if it did.
    pub diverged: Option<(FailureKind, f64, String)>,
    /// The state at the end.
    pub x_end: Vec<f64>,
}

impl MultiResult {
    /// The settling time for `eps` if it was one of the options'
    /// `settle_eps` and reached (`opts` the run's options).
    pub fn settling_time(&self, opts: &SimOptions, eps: f64) -> Option<f64> {
        opts.settle_eps
            .iter()
            .zip(&self.settle_at)
            .find(|(e, _)| **e == eps)
            .and_then(|(_, t)| *t)
    }
}

/// The chain `j`'s part of the chain-major state `x`, as a chain state of
/// order `N`.
fn chain_part<const N: usize>(x: &[f64], j: usize) -> SVector<f64, N> {
    SVector::<f64, N>::from_fn(|i, _| x.get(j * N + i).copied().unwrap_or(0.0))
}

/// The plant `plant` (`m` chains of order `N`) from `x0` (chain-major, `m N`
/// entries), chain `j` tracking `references[j]` (`None`: to 0) under
/// `ctrls[j]` (see the module docs). `sampling = None` is continuous mode;
/// its output grid is `opts.grid_dt` (`(t_end − t_start)/1000` if unset).
/// Sampled mode needs `m N <= 8`. Every size mismatch is a named
/// [`PlantError::DimensionMismatch`].
#[allow(clippy::too_many_arguments)]
pub fn simulate_multi<C, R, D, const N: usize>(
    plant: &dyn MultiChainPlant,
    ctrls: &[&C],
    references: &[Option<&R>],
    dist: &D,
    x0: &[f64],
    opts: &SimOptions,
    sampling: Option<&SampledOptions>,
) -> Result<MultiResult, PlantRunError>
where
    C: SwitchingController<f64, N> + ?Sized,
    R: Reference,
    D: Disturbance + ?Sized,
{
    let m = plant.chains();
    let checks = [
        ("controller (order)", N, plant.order()),
        ("controllers", ctrls.len(), m),
        ("reference (chains)", references.len(), m),
        ("x0", x0.len(), m * N),
    ];
    for (what, have, expected) in checks {
        if have != expected {
            return Err(PlantError::DimensionMismatch {
                what,
                have,
                expected,
            }
            .into());
        }
    }
    if m == 0 || N + 1 > REFERENCE_LEN {
        return Err(PlantError::DimensionMismatch {
            what: "plant",
            have: N,
            expected: REFERENCE_LEN - 1,
        }
        .into());
    }
    if !x0.iter().all(|v| v.is_finite()) {
        return Err(SimError::InvalidInput("x0 must be finite".into()).into());
    }
    match sampling {
        None => continuous(plant, ctrls, references, dist, x0, opts),
        Some(s) => {
            let control = |j: usize, t: f64, e: &[f64]| -> f64 {
                ctrls
                    .get(j)
                    .map_or(0.0, |c| c.control(t, &chain_part::<N>(e, 0)))
            };
            let kappa = |j: usize, t: f64| ctrls.get(j).map_or(1.0, |c| c.kappa(t));
            let reference = |j: usize, t: f64, out: &mut [f64]| -> Result<(), PlantFault> {
                match references.get(j).copied().flatten() {
                    Some(r) => r.derivatives(t, out),
                    None => Ok(()),
                }
            };
            let eval = |t: f64| dist.eval(t);
            let parts = Loop {
                plant,
                n: N,
                control: &control,
                kappa: &kappa,
                reference: &reference,
                dist: &eval,
            };
            crate::with_n!(m * N, S => sampled::<S>(&parts, x0, opts, s), other => Err(
                PlantError::DimensionMismatch {
                    what: "plant state (sampled mode)",
                    have: other,
                    expected: crate::dispatch::N_MAX,
                }
                .into()
            ))
        }
    }
}

fn continuous<C, R, D, const N: usize>(
    plant: &dyn MultiChainPlant,
    ctrls: &[&C],
    references: &[Option<&R>],
    dist: &D,
    x0: &[f64],
    opts: &SimOptions,
) -> Result<MultiResult, PlantRunError>
where
    C: SwitchingController<f64, N> + ?Sized,
    R: Reference,
    D: Disturbance + ?Sized,
{
    let m = plant.chains();
    let mut o = opts.clone();
    o.grid_dt = Some(opts.grid_dt.unwrap_or((opts.t_end - opts.t_start) / 1000.0));
    let mut runs = Vec::with_capacity(m);
    for (j, (ctrl, reference)) in ctrls.iter().zip(references).enumerate() {
        runs.push(simulate_plant(
            *ctrl,
            &Chain,
            *reference,
            dist,
            chain_part::<N>(x0, j),
            &o,
        )?);
    }
    let mut grids = Vec::with_capacity(m);
    for r in &runs {
        let Some(g) = &r.grid else {
            return Err(SimError::InvalidInput("the chains recorded no grid".into()).into());
        };
        grids.push(g);
    }
    let len = grids.iter().map(|g| g.len()).min().unwrap_or(0);
    let mut out = MultiTrajectory {
        chains: m,
        order: N,
        ..MultiTrajectory::default()
    };
    let mut u = vec![0.0; m];
    let mut x = Vec::with_capacity(m * N);
    let mut v = Vec::with_capacity(m);
    for k in 0..len {
        let Some(&t) = grids.first().and_then(|g| g.t.get(k)) else {
            break;
        };
        x.clear();
        v.clear();
        for g in &grids {
            let (Some(xj), Some(&vj), Some(ej)) = (g.x.get(k), g.v.get(k), g.error.get(k)) else {
                return Err(SimError::InvalidInput("the chains' grids differ".into()).into());
            };
            x.extend(xj.iter().copied());
            v.push(vj);
            out.error.extend(ej.iter().copied());
        }
        plant.feedback(t, &x, &v, &mut u)?;
        out.t.push(t);
        out.x.extend_from_slice(&x);
        out.u.extend_from_slice(&u);
        out.v.extend_from_slice(&v);
    }
    let mut notes = Vec::new();
    for (j, r) in runs.iter().enumerate() {
        notes.extend(r.sim.notes.iter().map(|n| format!("chain {}: {n}", j + 1)));
    }
    let settle_at = opts
        .settle_eps
        .iter()
        .map(|&e| {
            runs.iter().try_fold(f64::NEG_INFINITY, |acc, r| {
                r.sim.settling_time(e).map(|t| acc.max(t))
            })
        })
        .collect();
    let diverged = runs.iter().enumerate().find_map(|(j, r)| {
        r.sim.divergence.as_ref().map(|d| {
            (
                FailureKind::of_divergence(d),
                d.t,
                format!("chain {}: {d}", j + 1),
            )
        })
    });
    let x_end = runs
        .iter()
        .flat_map(|r| r.x_end.iter().copied().collect::<Vec<_>>())
        .collect();
    Ok(MultiResult {
        trajectory: out,
        rhs_evals: runs.iter().map(|r| r.sim.stats.ode.rhs_evals).sum(),
        notes,
        settle_at,
        max_kappa: runs.iter().fold(1.0, |k: f64, r| k.max(r.sim.max_kappa)),
        diverged,
        x_end,
    })
}

/// Chain `j`'s reference derivatives at `t` into the slice.
type ReferenceFn<'a> = dyn Fn(usize, f64, &mut [f64]) -> Result<(), PlantFault> + 'a;

/// What the sampled loop calls, with the controllers' order erased.
struct Loop<'a> {
    plant: &'a dyn MultiChainPlant,
    /// The order of each chain.
    n: usize,
    /// Chain `j`'s controller at `(t, e_j)`.
    control: &'a dyn Fn(usize, f64, &[f64]) -> f64,
    /// Chain `j`'s gain `κ(t)`.
    kappa: &'a dyn Fn(usize, f64) -> f64,
    /// Chain `j`'s reference derivatives `r, …, r^(n)` into the slice (left
    /// at 0 for regulation).
    reference: &'a ReferenceFn<'a>,
    /// `δ(t)`.
    dist: &'a dyn Fn(f64) -> f64,
}

/// `(r_j, …, r_j^(n))` of chain `j` at `t`, checked finite.
fn reference_row(parts: &Loop<'_>, j: usize, t: f64) -> Result<[f64; REFERENCE_LEN], PlantFault> {
    let mut out = [0.0; REFERENCE_LEN];
    if let Some(head) = out.get_mut(..=parts.n) {
        (parts.reference)(j, t, head)?;
        if !head.iter().all(|v| v.is_finite()) {
            return Err(PlantError::NonFiniteReference { t }.into());
        }
    }
    Ok(out)
}

/// The sampled loop on the state of `S = m n` entries.
fn sampled<const S: usize>(
    parts: &Loop<'_>,
    x0: &[f64],
    opts: &SimOptions,
    sampling: &SampledOptions,
) -> Result<MultiResult, PlantRunError> {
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
    let (plant, n) = (parts.plant, parts.n);
    let m = plant.chains();
    let x0 = SVector::<f64, S>::from_fn(|i, _| x0.get(i).copied().unwrap_or(0.0));
    let bound = opts
        .divergence_bound
        .unwrap_or(crate::closed_loop::DEFAULT_DIVERGENCE_RATIO * x0.amax().max(1.0));
    let h = sampling.h;
    let mut ode = Dopri5::new(
        opts.t_start,
        x0,
        Options::<S>::new()
            .with_rtol(opts.rtol)
            .with_atol(opts.atol)
            .with_max_steps(opts.max_steps)
            .with_cancel(opts.cancel.clone()),
    )
    .map_err(SimError::from)?;
    let mut out = MultiTrajectory {
        chains: m,
        order: n,
        ..MultiTrajectory::default()
    };
    let mut notes = Vec::new();
    let mut diverged = None;
    let mut max_kappa: f64 = 1.0;
    let mut x = x0;
    let mut v = vec![0.0; m];
    let mut u = vec![0.0; m];
    let mut k: u64 = 0;
    loop {
        let t = opts.t_start + h * k as f64;
        if t > opts.t_end + 1e-12 * h {
            break;
        }
        if let Some(i) = x.iter().position(|v| !(v.is_finite() && v.abs() <= bound)) {
            let note = format!("t = {t}: diverged (|x{}| beyond {bound:e}); stopped", i + 1);
            let kind = match x.get(i) {
                Some(v) if v.is_finite() => FailureKind::BeyondBound,
                _ => FailureKind::NonFiniteState,
            };
            diverged = Some((kind, t, note.clone()));
            notes.push(note);
            break;
        }
        let mut measured = x;
        if let Some((a, seed)) = sampling.noise {
            for (i, mm) in measured.iter_mut().enumerate() {
                let idx = (k as i64).wrapping_mul(S as i64).wrapping_add(i as i64);
                *mm += a * uniform_pm1(seed, idx);
            }
        }
        let mut x_ref = SVector::<f64, S>::zeros();
        for (j, vj) in v.iter_mut().enumerate() {
            let r = reference_row(parts, j, t)?;
            for i in 0..n {
                if let (Some(xr), Some(&ri)) = (x_ref.get_mut(j * n + i), r.get(i)) {
                    *xr = ri;
                }
            }
            let e = measured - x_ref;
            let ej = e.as_slice().get(j * n..(j + 1) * n).unwrap_or(&[]);
            *vj = r.get(n).copied().unwrap_or(0.0) + (parts.control)(j, t, ej);
            max_kappa = max_kappa.max((parts.kappa)(j, t));
        }
        plant.feedback(t, measured.as_slice(), &v, &mut u)?;
        if let Some(s) = sampling.u_sat {
            u.iter_mut().for_each(|ui| *ui = ui.clamp(-s, s));
        }
        out.t.push(t);
        out.x.extend(x.iter().copied());
        out.u.extend_from_slice(&u);
        out.v.extend_from_slice(&v);
        out.error.extend((x - x_ref).iter().copied());
        if !u.iter().all(|ui| ui.is_finite()) {
            notes.push(format!("t = {t}: the input is not finite; stopped"));
            break;
        }
        if t >= opts.t_end {
            break;
        }
        let t_next = (opts.t_start + h * (k + 1) as f64).min(opts.t_end);
        let fault: RefCell<Option<PlantFault>> = RefCell::new(None);
        ode.invalidate_derivative();
        let mut acc = vec![0.0; m];
        let mut rhs = |tt: f64, xx: &SVector<f64, S>| -> SVector<f64, S> {
            let d = (parts.dist)(tt);
            match plant.top_derivatives(tt, xx.as_slice(), &u, &mut acc) {
                Ok(()) => SVector::<f64, S>::from_fn(|i, _| {
                    if (i + 1) % n == 0 {
                        acc.get(i / n).copied().unwrap_or(0.0) + d
                    } else {
                        xx.get(i + 1).copied().unwrap_or(0.0)
                    }
                }),
                Err(e) => {
                    fault.borrow_mut().get_or_insert(e);
                    SVector::repeat(f64::NAN)
                }
            }
        };
        let r = ode.advance(&mut rhs, t_next, &mut [], |_| Control::Continue);
        if let Some(e) = fault.into_inner() {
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
    let settle_at = opts
        .settle_eps
        .iter()
        .map(|&e| match diverged {
            None => out.settled_after(e),
            Some(_) => None,
        })
        .collect();
    Ok(MultiResult {
        trajectory: out,
        rhs_evals: ode.stats().rhs_evals,
        notes,
        settle_at,
        max_kappa,
        diverged,
        x_end: x.iter().copied().collect(),
    })
}

/// A sweep of [`simulate_multi`] over the plant states `x0s` (`S = m n`
/// entries each), in parallel ([`crate::sweep::sweep_records`]): continuous
/// mode when `sampling` is `None`; settling on the chains' errors
/// (`max_j ‖e_j‖₂ <= eps`, see the module docs); a plant fault fails that
/// run (with its message).
#[allow(clippy::too_many_arguments)]
pub fn sweep_multi<C, R, D, const N: usize, const S: usize>(
    plant: &dyn MultiChainPlant,
    ctrls: &[&C],
    references: &[Option<&R>],
    dist: &D,
    x0s: &[SVector<f64, S>],
    opts: &SimOptions,
    sampling: Option<&SampledOptions>,
    settings: SweepSettings<'_>,
) -> Result<SweepResult<S>, String>
where
    C: SwitchingController<f64, N> + Sync + ?Sized,
    R: Reference,
    D: Disturbance + ?Sized,
{
    if S != plant.chains() * N {
        return Err(PlantError::DimensionMismatch {
            what: "x0s (a state)",
            have: S,
            expected: plant.chains() * N,
        }
        .to_string());
    }
    sweep_records(x0s, opts, settings, |x0, o| {
        let r = simulate_multi(plant, ctrls, references, dist, x0.as_slice(), o, sampling);
        multi_record(&r, o, x0.as_slice())
    })
}

/// The sweep's record of one several-chain run.
fn multi_record(
    r: &Result<MultiResult, PlantRunError>,
    opts: &SimOptions,
    x0: &[f64],
) -> RunRecord {
    let message = |e: &dyn core::fmt::Display| format!("x0 = {x0:?}: {e}");
    match r {
        Ok(r) => {
            let failure = r
                .diverged
                .as_ref()
                .map(|(kind, t, m)| (*kind, *t, message(m)));
            RunRecord {
                settle_at: match failure {
                    None => r.settle_at.clone(),
                    Some(_) => vec![None; r.settle_at.len()],
                },
                max_abs_u: r.trajectory.max_abs_u(),
                max_kappa: r.max_kappa,
                final_norm: scaled_norm(&r.x_end),
                rhs_evals: r.rhs_evals,
                failure,
            }
        }
        Err(e) => {
            let (kind, t) = match e {
                PlantRunError::Sim(s) => {
                    let row = crate::sweep::FailedRun::of_error(0, s);
                    (row.kind, row.t)
                }
                _ => (FailureKind::InvalidInput, f64::NAN),
            };
            RunRecord::failed(opts.settle_eps.len(), kind, t, message(e))
        }
    }
}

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

    /// The arm's samples of a several-chain trajectory (of 2 chains of
    /// order 2).
    fn of_multi(tr: &MultiTrajectory) -> Self {
        Self {
            t: tr.t.clone(),
            x: tr
                .x
                .chunks_exact(4)
                .map(Vector4::from_column_slice)
                .collect(),
            tau: tr
                .u
                .chunks_exact(2)
                .map(Vector2::from_column_slice)
                .collect(),
            v: tr
                .v
                .chunks_exact(2)
                .map(Vector2::from_column_slice)
                .collect(),
            error: tr
                .error
                .chunks_exact(4)
                .map(Vector4::from_column_slice)
                .collect(),
        }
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

/// The arm from `x0 = (q1, q1', q2, q2')`, joint `j` tracking
/// `references[j]` (`None`: to 0) under `ctrls[j]`: [`simulate_multi`] of
/// the arm. The controllers are of order `N = 2`
/// ([`PlantError::DimensionMismatch`] otherwise).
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
    let r = simulate_multi(
        &arm,
        &ctrls,
        &references,
        dist,
        x0.as_slice(),
        opts,
        sampling,
    )?;
    let notes = r
        .notes
        .iter()
        .map(|n| match n.strip_prefix("chain ") {
            Some(rest) => format!("joint {rest}"),
            None => n.clone(),
        })
        .collect();
    Ok(ArmResult {
        trajectory: ArmTrajectory::of_multi(&r.trajectory),
        rhs_evals: r.rhs_evals,
        notes,
    })
}
