//! The two marker functions between which scripts/firmware-report.sh counts
//! a call's instructions in QEMU's exec trace (found by their symbols).

/// Start marker.
#[inline(never)]
#[no_mangle]
pub extern "C" fn ptc_mark_start() {
    // SAFETY: a no-op; an asm block is never removed, and the two markers'
    // bodies differ so that the linker cannot fold them into one.
    unsafe { core::arch::asm!("nop", options(nomem, nostack)) }
}

/// End marker.
#[inline(never)]
#[no_mangle]
pub extern "C" fn ptc_mark_end() {
    // SAFETY: as above.
    unsafe { core::arch::asm!("nop", "nop", options(nomem, nostack)) }
}
