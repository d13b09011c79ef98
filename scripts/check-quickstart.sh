#!/usr/bin/env bash
# The README's Rust quickstart as a user's crate: the first ```rust block of
# README.md becomes src/main.rs of a crate (its own workspace) that depends
# on ptc-core by path and on nothing else (no nalgebra of its own); it must
# build and run. Uses the workspace's lock file for the versions and a
# subdirectory of the target dir.
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
target="${CARGO_TARGET_DIR:-$root/target}/quickstart"
crate=$(mktemp -d)
trap 'rm -rf "$crate"' EXIT
mkdir -p "$crate/src"
awk '/^```rust$/ { on = 1; next } on && /^```$/ { exit } on { print }' README.md >"$crate/src/main.rs"
[ -s "$crate/src/main.rs" ] || { echo "error: no rust block in README.md" >&2; exit 1; }
cat >"$crate/Cargo.toml" <<TOML
[package]
name = "ptc-quickstart"
version = "0.0.0"
edition = "2021"
publish = false

[workspace]

[dependencies]
ptc-core = { path = "$root/crates/ptc-core" }
TOML
cp Cargo.lock "$crate/Cargo.lock"
echo "--> README quickstart as an external crate (ptc-core by path, no nalgebra)"
(cd "$crate" && CARGO_TARGET_DIR="$target" cargo run -q)
echo "quickstart: ok"
