#!/usr/bin/env bash
# Firmware stage: builds firmware/qemu-m4f (its own workspace) for the
# Cortex-M4F and the Cortex-M0, runs the on-target closed-loop check under
# QEMU on both (each under `timeout`; any mismatch, panic or HardFault exits
# nonzero), runs the SysTick example, checks that the per-sample calls
# cannot panic (no-panic crate, host release build), builds and runs the
# README's Rust quickstart as an external crate, and runs the cheap part of the report (the M4F
# instruction counts and stack, checked against the budgets).
# Installs what it needs (qemu-system-arm, rustup targets, llvm-tools).
set -euo pipefail
cd "$(dirname "$0")/.."
source firmware/qemu-m4f/setup.sh

echo "--> firmware: build (thumbv7em-none-eabihf, thumbv6m-none-eabi)"
(cd "$FW" && cargo build --release --locked --target thumbv7em-none-eabihf --bins)
(cd "$FW" && cargo build --release --locked --target thumbv6m-none-eabi --bin check)

echo "--> firmware: closed-loop check on the Cortex-M4F (mps2-an386)"
timeout 120 "${QEMU_M4F[@]}" "$FW_TARGET/thumbv7em-none-eabihf/release/check"
echo "--> firmware: closed-loop check on the Cortex-M0 (microbit, soft float)"
timeout 300 "${QEMU_M0[@]}" "$FW_TARGET/thumbv6m-none-eabi/release/check"

echo "--> firmware: the SysTick example (1 kHz interrupt, uptime 0 s / 1 h / 30 days) on the Cortex-M4F"
# -icount: virtual time follows the instructions, idle time is skipped (the
# 30 000 interrupts take a second, not 30).
timeout 60 "${QEMU_M4F[@]}" "$FW_TARGET/thumbv7em-none-eabihf/release/systick" -icount shift=0,sleep=off

echo "--> firmware: no-panic proof (host, release)"
(cd firmware/no-panic-check && cargo test --release --locked)

./scripts/check-quickstart.sh

echo "--> firmware: instructions per call and stack against the budgets (M4F)"
./scripts/firmware-report.sh --quick
echo "firmware: 6 passed, 0 failed"  # M4F check, M0 check, SysTick example, no-panic, quickstart, budgets
