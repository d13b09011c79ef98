#!/usr/bin/env bash
# The whole test suite: Rust (fmt, clippy, tests, no_std builds, docs),
# the firmware under QEMU, and the Python package. Installs what it needs.
# Usage: ./scripts/test.sh
set -euo pipefail
cd "$(dirname "$0")/.."
for part in rust firmware python; do
    script="scripts/test-$part.sh"
    if [ -x "$script" ]; then
        echo "==> $script"
        "$script"
    fi
done
echo "==> all test stages passed"
