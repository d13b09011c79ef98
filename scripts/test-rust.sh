#!/usr/bin/env bash
# Rust stage: rustfmt, clippy (-D warnings, all targets), cargo test, the
# no_std builds of ptc-core on three bare-metal targets, and cargo doc with
# -D warnings and --cfg docsrs.
set -euo pipefail
cd "$(dirname "$0")/.."
targets=(thumbv7em-none-eabihf thumbv6m-none-eabi riscv32imac-unknown-none-elf)
installed=$(rustup target list --installed)
for t in "${targets[@]}"; do
    grep -qx "$t" <<<"$installed" || rustup target add "$t"
done
rustup component list --installed | grep -q '^rustfmt' || rustup component add rustfmt
rustup component list --installed | grep -q '^clippy' || rustup component add clippy

cargo fmt --all --check
RUSTFLAGS="-D warnings" cargo clippy --workspace --all-targets --locked -- -D warnings -D missing_docs
cargo test --workspace --locked
for t in "${targets[@]}"; do
    echo "--> no_std build for $t"
    cargo build -p ptc-core --no-default-features --target "$t" --release --locked
done
RUSTDOCFLAGS="-D warnings --cfg docsrs" cargo doc --workspace --no-deps --locked
