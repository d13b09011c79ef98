//! Numbers for the README: for each law and phase, one control call (the
//! explicit law; with the feature `bench-implicit`, the implicit
//! discretization of the paper's three controllers instead) between
//! the markers `ptc_mark_start` / `ptc_mark_end` (counted from QEMU's
//! single-step exec trace by scripts/firmware-report.sh), and the stack
//! high-water mark of the same call (stack painting).
//!
//! Each call is preceded by an empty call of the same shape (`CAL`), whose
//! count is the measurement overhead (markers, argument passing, call and
//! return) that the report subtracts.
#![no_std]
#![no_main]

#[allow(dead_code)]
#[path = "../common.rs"]
mod common;
#[path = "../markers.rs"]
mod markers;
#[path = "../rt.rs"]
mod rt;

use common::*;
use markers::{ptc_mark_end, ptc_mark_start};
use core::hint::black_box;
use cortex_m_rt::entry;
use cortex_m_semihosting::hprintln;
use ptc_core::nalgebra::SVector;
#[cfg(feature = "bench-implicit")]
use ptc_core::ImplicitController;
use ptc_core::{examples, Controller};

include!(concat!(env!("OUT_DIR"), "/expected.rs"));

/// What is measured: one control call, explicit (`Controller::control`) or
/// implicit (`ImplicitController::control`, the solve with its law
/// evaluations).
trait Call<const N: usize> {
    fn u(&self, t: f32, x: &SVector<f32, N>) -> f32;
}

#[cfg(not(feature = "bench-implicit"))]
/// The explicit law (held by value: `&Explicit<C>` is a `&C`, the call
/// measured is the same as a direct `control` call).
struct Explicit<C>(C);

#[cfg(not(feature = "bench-implicit"))]
impl<C: Controller<f32, N>, const N: usize> Call<N> for Explicit<C> {
    #[inline(always)]
    fn u(&self, t: f32, x: &SVector<f32, N>) -> f32 {
        self.0.control(t, x)
    }
}

/// The implicit discretization of the law.
#[cfg(feature = "bench-implicit")]
struct Implicit<C, const N: usize>(ImplicitController<f32, N, C>);

#[cfg(feature = "bench-implicit")]
impl<C: Controller<f32, N>, const N: usize> Call<N> for Implicit<C, N> {
    #[inline(always)]
    fn u(&self, t: f32, x: &SVector<f32, N>) -> f32 {
        self.0.control(t, x)
    }
}

/// One control call, not inlined: what is measured.
#[inline(never)]
fn call<C: Call<N>, const N: usize>(c: &C, t: f32, x: &SVector<f32, N>) -> f32 {
    c.u(t, x)
}

/// The same shape with no work: the overhead.
#[inline(never)]
fn call_empty<C: Call<N>, const N: usize>(_c: &C, t: f32, _x: &SVector<f32, N>) -> f32 {
    black_box(t)
}

/// Bytes of stack below the caller's SP.
const PAINT: u32 = 2048;
const PATTERN: u32 = 0xC0FF_EE55;

/// Paints `PAINT` bytes below the current SP, runs `f` (which must call a
/// non-inlined function), returns the bytes of the painted region it touched.
#[inline(never)]
fn stack_used(f: impl FnOnce() -> f32) -> (u32, f32) {
    let sp: u32;
    // SAFETY: reads SP; then fills the free stack below it (no stack used by
    // the loop itself, registers only) with the pattern.
    unsafe {
        core::arch::asm!("mov {0}, sp", out(reg) sp);
        core::arch::asm!(
            "2:",
            "subs r2, r2, #4",
            "str r1, [r2]",
            "cmp r2, r0",
            "bhi 2b",
            in("r0") sp - PAINT,
            in("r1") PATTERN,
            inout("r2") sp => _,
        );
    }
    let u = black_box(f());
    let mut a = sp - PAINT;
    // SAFETY: the painted region is RAM below SP that nothing else uses.
    while a < sp && unsafe { core::ptr::read_volatile(a as *const u32) } == PATTERN {
        a += 4;
    }
    (sp - a, u)
}

fn measure<C: Call<N>, const N: usize>(name: &str, c: &C, tc: f64, exp: &[Expected<N>; 3]) -> bool {
    let Some(run) = exp.get(BENCH_RUN) else {
        return false;
    };
    let (t_e, x_e) = {
        let j = BENCH_CP[0];
        let k = checkpoints(tc)[j];
        ((k as f32) * (H as f32), run.cp32[j].1)
    };
    let small = x_e.map(|v| v * 1e-3);
    let phases = [
        ("early", t_e, x_e),
        ("nearTc", (tc - 10.0 * H) as f32, small),
        ("after", (tc + AFTER / 2.0) as f32, small),
    ];
    let mut ok = true;
    for (phase, t, x) in phases {
        let x = SVector::from(x);
        ptc_mark_start();
        let u0 = call_empty(black_box(c), black_box(t), black_box(&x));
        ptc_mark_end();
        black_box(u0);
        ptc_mark_start();
        let u = call(black_box(c), black_box(t), black_box(&x));
        ptc_mark_end();
        black_box(u);
        let (stack, u2) = stack_used(|| call(black_box(c), black_box(t), black_box(&x)));
        ok &= u.is_finite() && u.to_bits() == u2.to_bits() && u.abs() < f32::MAX;
        hprintln!("BENCH {} {} t={} u={:e} stack={}", name, phase, t, u, stack);
    }
    ok
}

#[entry]
fn main() -> ! {
    let mut ok = true;
    #[cfg(not(feature = "bench-implicit"))]
    match (
        examples::linear::<f32>(),
        linear2::<f32>(),
        examples::basin::<f32>(),
        examples::polyakov::<f32>(),
    ) {
        (Ok(l3), Ok(l2), Ok(b), Ok(a)) => {
            ok &= measure("linear3", &Explicit(l3), TC_LINEAR, &LINEAR3);
            ok &= measure("linear2", &Explicit(l2), TC_LINEAR, &LINEAR2);
            ok &= measure("basin3", &Explicit(b), TC_BASIN, &BASIN);
            ok &= measure("aldana2", &Explicit(a), TC_POLYAKOV, &ALDANA);
        }
        _ => ok = false,
    }
    // The implicit call at the same states as the explicit one.
    #[cfg(feature = "bench-implicit")]
    match (
        implicit(examples::linear::<f32>()),
        implicit(examples::basin::<f32>()),
        implicit(examples::polyakov::<f32>()),
    ) {
        (Ok(l3), Ok(b), Ok(a)) => {
            ok &= measure("linear3-implicit", &Implicit(l3), TC_LINEAR, &LINEAR3);
            ok &= measure("basin3-implicit", &Implicit(b), TC_BASIN, &BASIN);
            ok &= measure("aldana2-implicit", &Implicit(a), TC_POLYAKOV, &ALDANA);
        }
        _ => ok = false,
    }
    rt::exit(ok)
}
