//! Instructions per control call along the implicit sampled loops: for
//! each paper controller and initial state (Ex:Polyakov with its
//! disturbance), the loop of the firmware check (src/main.rs) is run over
//! `[0, Tc + AFTER)` and every sample's implicit call
//! (`ImplicitController::control`) is measured, and so is the explicit
//! call (`Controller::control` of the same controller) at the same state.
//! Per phase (the window up to `Tc − 10 h`, the last ten samples before
//! `Tc`, after `Tc`) the binary prints the largest and the mean count of
//! each and the largest per-sample ratio: what a firmware engineer budgets
//! for the interrupt (the worst case over the loop) and what it costs on
//! average.
//!
//! The counter: QEMU with `-icount shift=10,sleep=off` advances virtual
//! time by 1024 ns per instruction, and SysTick counts the 25 MHz core
//! clock, so one instruction is 25.6 ticks and a call's count is its tick
//! difference divided by 25.6, rounded (exact: the rounding error of the
//! tick counter is below one tick). The empty call of the same shape is
//! subtracted, as in the bench binary (scripts/firmware-report.sh checks
//! that both methods give the same count at the bench states).
#![no_std]
#![no_main]

#[allow(dead_code)]
#[path = "../common.rs"]
mod common;
#[cfg(feature = "loops-trace")]
#[path = "../markers.rs"]
mod markers;
#[path = "../rt.rs"]
mod rt;

use common::*;
use core::hint::black_box;
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m::peripheral::SYST;
use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use ptc_core::nalgebra::SVector;
use ptc_core::{examples, Controller, ImplicitController};

/// SysTick ticks per instruction under `-icount shift=10` (1024 ns an
/// instruction), as the ratio `TICKS_PER_INSN / TICKS_PER_INSN_DEN`: the
/// M4F board's 25 MHz core clock gives 25.6.
#[cfg(target_abi = "eabihf")]
const TICKS_PER_INSN: u64 = 256;
#[cfg(target_abi = "eabihf")]
const TICKS_PER_INSN_DEN: u64 = 10;
/// The M0 board's (micro:bit) 16 MHz core clock gives 16.384.
#[cfg(not(target_abi = "eabihf"))]
const TICKS_PER_INSN: u64 = 16_384;
#[cfg(not(target_abi = "eabihf"))]
const TICKS_PER_INSN_DEN: u64 = 1_000;
/// The SysTick reload: the full 24-bit range (655 k instructions a wrap on
/// the M4F board, 1.02 M on the M0's).
const RELOAD: u32 = 0x00FF_FFFF;

/// Ticks elapsed from `a` to `b` on the down-counter (one wrap at most).
fn elapsed(a: u32, b: u32) -> u32 {
    a.wrapping_sub(b) & RELOAD
}

/// The SysTick ticks `f` takes (with the two counter reads), and its value.
/// With the feature `loops-trace`, between the bench binary's markers, so
/// that scripts/firmware-report.sh can count the same calls from QEMU's
/// exec trace and compare.
#[inline(always)]
fn ticks_of(f: impl FnOnce() -> f32) -> (u32, f32) {
    #[cfg(feature = "loops-trace")]
    markers::ptc_mark_start();
    let a = SYST::get_current();
    let u = black_box(f());
    let b = SYST::get_current();
    #[cfg(feature = "loops-trace")]
    markers::ptc_mark_end();
    (elapsed(a, b), u)
}

/// Samples per run: all of them, or with `loops-trace` the first few.
fn samples(steps: usize) -> usize {
    if cfg!(feature = "loops-trace") {
        steps.min(TRACED)
    } else {
        steps
    }
}

/// Samples per run traced with `loops-trace`.
const TRACED: usize = 4;

/// One control call, not inlined: what is measured.
#[inline(never)]
fn implicit_call<C: Controller<f32, N>, const N: usize>(
    c: &ImplicitController<f32, N, C>,
    t: f32,
    x: &SVector<f32, N>,
) -> f32 {
    c.control(t, x)
}

/// The explicit call at the same state.
#[inline(never)]
fn explicit_call<C: Controller<f32, N>, const N: usize>(c: &C, t: f32, x: &SVector<f32, N>) -> f32 {
    c.control(t, x)
}

/// The same shape with no work: the overhead.
#[inline(never)]
fn empty_call<const N: usize>(t: f32, _x: &SVector<f32, N>) -> f32 {
    black_box(t)
}

/// Ticks to instructions, rounded.
fn insns(ticks: u32, overhead: u32) -> u32 {
    let t = u64::from(ticks.saturating_sub(overhead));
    let n = (t * TICKS_PER_INSN_DEN + TICKS_PER_INSN / 2) / TICKS_PER_INSN;
    u32::try_from(n).unwrap_or(u32::MAX)
}

/// The statistics of one phase.
#[derive(Clone, Copy, Default)]
struct Phase {
    samples: u32,
    imp_max: u32,
    imp_sum: u64,
    exp_max: u32,
    exp_sum: u64,
    /// The largest per-sample ratio implicit / explicit, in hundredths.
    ratio_max: u32,
    /// Samples whose implicit call took more than twice the explicit one.
    over_2x: u32,
}

impl Phase {
    fn add(&mut self, imp: u32, exp: u32) {
        self.samples += 1;
        self.imp_max = self.imp_max.max(imp);
        self.exp_max = self.exp_max.max(exp);
        self.imp_sum += u64::from(imp);
        self.exp_sum += u64::from(exp);
        self.ratio_max = self.ratio_max.max(imp * 100 / exp.max(1));
        self.over_2x += u32::from(imp > 2 * exp);
    }
    fn merge(&mut self, o: &Phase) {
        self.samples += o.samples;
        self.imp_max = self.imp_max.max(o.imp_max);
        self.exp_max = self.exp_max.max(o.exp_max);
        self.imp_sum += o.imp_sum;
        self.exp_sum += o.exp_sum;
        self.ratio_max = self.ratio_max.max(o.ratio_max);
        self.over_2x += o.over_2x;
    }
}

/// The names of the phases.
const PHASES: [&str; 3] = ["window", "nearTc", "after"];

/// The implicit loop of `c` from each of `x0s` (the firmware check's
/// loop, `control` in place of `step`); prints one line per phase.
fn measure<const N: usize, C: Controller<f32, N>>(
    name: &str,
    c: &ImplicitController<f32, N, C>,
    x0s: &[[f64; N]],
    tc: f64,
    overhead: u32,
    disturb: impl Fn(f32, &mut [f32; N]),
) -> bool {
    let (steps, k_tc) = steps(tc);
    let mut phases = [Phase::default(); 3];
    let mut ok = true;
    for x0 in x0s {
        let control = |k: usize, t: f32, x: &[f32; N]| {
            let xs = SVector::from(*x);
            let (ti, u) = ticks_of(|| implicit_call(black_box(c), black_box(t), black_box(&xs)));
            let (te, ue) =
                ticks_of(|| explicit_call(black_box(c.inner()), black_box(t), black_box(&xs)));
            ok &= u.is_finite() && !ue.is_nan();
            let phase = if k + 10 < k_tc {
                0
            } else if k < k_tc {
                1
            } else {
                2
            };
            if let Some(p) = phases.get_mut(phase) {
                p.add(insns(ti, overhead), insns(te, overhead));
            }
            if cfg!(feature = "loops-trace") {
                hprintln!("COUNT {} {}", insns(ti, overhead), insns(te, overhead));
            }
            u
        };
        sampled_loop(*x0, samples(steps), control, &disturb);
    }
    let mut all = Phase::default();
    for (p, phase) in phases.iter().zip(PHASES) {
        all.merge(p);
        report(name, phase, p);
    }
    report(name, "all", &all);
    ok
}

fn report(name: &str, phase: &str, p: &Phase) {
    let n = u64::from(p.samples.max(1));
    hprintln!(
        "LOOP {} {} samples={} implicit_max={} implicit_mean={} explicit_max={} explicit_mean={} ratio_max={}.{:02} over_2x={}",
        name,
        phase,
        p.samples,
        p.imp_max,
        p.imp_sum / n,
        p.exp_max,
        p.exp_sum / n,
        p.ratio_max / 100,
        p.ratio_max % 100,
        p.over_2x
    );
}

#[entry]
fn main() -> ! {
    let Some(mut cp) = cortex_m::Peripherals::take() else {
        rt::exit(false)
    };
    cp.SYST.set_clock_source(SystClkSource::Core);
    cp.SYST.set_reload(RELOAD);
    cp.SYST.clear_current();
    cp.SYST.enable_counter();
    // The overhead: the empty call of the same shape, the least of a few.
    let x = SVector::from([0.0f32; 3]);
    let mut overhead = u32::MAX;
    for _ in 0..8 {
        let (t, _) = ticks_of(|| empty_call(black_box(0.0), black_box(&x)));
        overhead = overhead.min(t);
    }
    let mut ok = true;
    let none = |_: f32, _: &mut [f32; 3]| {};
    match (
        implicit(examples::linear::<f32>()),
        implicit(examples::basin::<f32>()),
        implicit(examples::polyakov::<f32>()),
    ) {
        (Ok(l3), Ok(b), Ok(a)) => {
            ok &= measure("linear3", &l3, &examples::LINEAR_X0, TC_LINEAR, overhead, none);
            ok &= measure("basin3", &b, &examples::BASIN_X0, TC_BASIN, overhead, none);
            let sine = SineDisturbance::<f32>::polyakov();
            ok &= measure(
                "aldana2",
                &a,
                &examples::POLYAKOV_X0,
                TC_POLYAKOV,
                overhead,
                |t, x| sine.apply(t, x),
            );
        }
        _ => ok = false,
    }
    rt::exit(ok)
}
