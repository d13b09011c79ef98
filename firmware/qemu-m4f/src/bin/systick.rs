//! The firmware example to copy: a 1 kHz SysTick interrupt runs the control
//! loop (src/control_loop.rs) on a controller built once at start-up and
//! shared with the interrupt through a `critical_section::Mutex`.
//!
//! The check: the loop armed at an uptime of 0 s, 1 h and 30 days (the
//! uptime counter is started there) gives max |u|, settling time and the
//! checksum of every `u` bit-identical to the host's run of the same code
//! (build.rs) and to each other. Exits QEMU nonzero otherwise.
#![no_std]
#![no_main]

#[allow(dead_code)]
#[path = "../common.rs"]
mod common;
#[allow(dead_code)]
#[path = "../control_loop.rs"]
mod control_loop;
#[path = "../rt.rs"]
mod rt;

use control_loop::{ControlLoop, HZ, TICKS, UPTIMES};
use core::cell::RefCell;
use cortex_m::peripheral::syst::SystClkSource;
use cortex_m_rt::{entry, exception};
use cortex_m_semihosting::hprintln;
use critical_section::Mutex;

/// The host's values (build.rs).
#[allow(dead_code)]
mod expected {
    use super::common::*;
    include!(concat!(env!("OUT_DIR"), "/expected.rs"));
}
use expected::SYSTICK;

/// The core clock of the board (MPS2 AN386: 25 MHz).
const CORE_HZ: u32 = 25_000_000;

/// The loop, shared by `main` (which builds it) and the interrupt (which
/// runs it). `None` until start-up has built the controller: the
/// constructors validate their parameters and compute `Q⁻¹`, which a
/// `static` initialiser cannot do.
static LOOP: Mutex<RefCell<Option<ControlLoop>>> = Mutex::new(RefCell::new(None));

#[exception]
fn SysTick() {
    critical_section::with(|cs| {
        if let Some(l) = LOOP.borrow_ref_mut(cs).as_mut() {
            if l.uptime - l.ctrl.armed_at() < u64::from(TICKS) {
                l.tick();
            }
        }
    });
}

#[entry]
fn main() -> ! {
    let Some(mut cp) = cortex_m::Peripherals::take() else {
        rt::exit(false)
    };
    // Start-up: build the controller once (a `Result`: check it here, not
    // in the interrupt).
    let ctrl = match control_loop::build() {
        Ok(c) => c,
        Err(e) => {
            hprintln!("FAIL construction: {:?}", e);
            rt::exit(false)
        }
    };
    cp.SYST.set_clock_source(SystClkSource::Core);
    cp.SYST.set_reload(CORE_HZ / HZ - 1);
    cp.SYST.clear_current();
    let mut ok = true;
    for (run, (&uptime_s, exp)) in UPTIMES.iter().zip(SYSTICK.iter()).enumerate() {
        let uptime = uptime_s * u64::from(HZ);
        critical_section::with(|cs| {
            LOOP.borrow(cs)
                .replace(Some(ControlLoop::new(ctrl, uptime, control_loop::x0())));
        });
        cp.SYST.enable_interrupt();
        cp.SYST.enable_counter();
        // The interrupt does the work; wait until the run is over.
        let result = loop {
            cortex_m::asm::wfi();
            let done = critical_section::with(|cs| {
                LOOP.borrow_ref(cs).as_ref().and_then(|l| {
                    (l.uptime - l.ctrl.armed_at() >= u64::from(TICKS)).then_some((
                        l.sum,
                        l.max_u,
                        l.settled_at,
                    ))
                })
            });
            if let Some(r) = done {
                break r;
            }
        };
        cp.SYST.disable_counter();
        cp.SYST.disable_interrupt();
        let (sum, max_u, settled_at) = result;
        let same = sum == exp.0 && max_u.to_bits() == exp.1.to_bits() && settled_at == exp.2;
        let (first_sum, first_u, first_settle) = SYSTICK[0];
        let as_first =
            sum == first_sum && max_u.to_bits() == first_u.to_bits() && settled_at == first_settle;
        hprintln!(
            "{} systick run {}: armed at uptime {} s: max|u| = {:e}, settled at {} ms; host {}; same as at 0 s: {}",
            if same && as_first { "ok  " } else { "FAIL" },
            run,
            uptime_s,
            max_u,
            settled_at,
            if same { "bit-identical" } else { "DIFFER" },
            as_first
        );
        ok &= same && as_first;
    }
    hprintln!("{}", if ok { "ALL PASSED" } else { "SOME FAILED" });
    rt::exit(ok)
}
