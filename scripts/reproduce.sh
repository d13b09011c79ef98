#!/usr/bin/env bash
# Reproduce the paper's three examples (Gómez-Gutiérrez 2020, docs/method.md §6):
# builds the `ptc` command in release and runs `ptc reproduce --out out/`.
# Installs what it needs on a fresh Debian machine with rustup: a TrueType
# font for the figures' text (fonts-dejavu-core), only if missing.
# Usage: scripts/reproduce.sh [OUT_DIR]   (default: out/)
# The PNG figures are also copied to docs/figures/, where the README shows them.
set -euo pipefail
cd "$(dirname "$0")/.."
OUT="${1:-out}"

if ! command -v cargo >/dev/null 2>&1; then
    if [ -x "$HOME/.cargo/bin/cargo" ]; then
        export PATH="$HOME/.cargo/bin:$PATH"
    else
        echo "error: cargo not found; install Rust with rustup first" >&2
        exit 1
    fi
fi

font_found() {
    [ -n "${PTC_FONT:-}" ] && [ -f "$PTC_FONT" ] && return 0
    for f in /usr/share/fonts/truetype/dejavu/DejaVuSans.ttf \
             /usr/share/fonts/dejavu/DejaVuSans.ttf \
             /usr/share/fonts/TTF/DejaVuSans.ttf \
             /usr/share/fonts/truetype/liberation/LiberationSans-Regular.ttf \
             /usr/share/fonts/truetype/freefont/FreeSans.ttf; do
        [ -f "$f" ] && return 0
    done
    return 1
}

if ! font_found; then
    echo "installing fonts-dejavu-core (the figures' font)..." >&2
    SUDO=""
    if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq fonts-dejavu-core >/dev/null
fi

cargo build --release -p ptc-cli --bin ptc
TARGET_DIR="${CARGO_TARGET_DIR:-target}"
"$TARGET_DIR/release/ptc" reproduce --out "$OUT"
# The README shows the PNG figures from docs/figures/: refresh those copies.
mkdir -p docs/figures
cp "$OUT"/fig_*.png docs/figures/
echo
echo "figures: $OUT/fig_linear.png, $OUT/fig_basin.png, $OUT/fig_polyakov.png (and .svg)"
echo "table:   $OUT/summary.md   (machine-readable: $OUT/summary.json)"
echo "plants:  $OUT/fig_dc_motor_linear.png, fig_dc_motor_basin, fig_pendulum, fig_two_link_arm; $OUT/plants.md"
echo "copies:  docs/figures/fig_*.png (shown by the README)"
