#!/usr/bin/env bash
# Regenerates every table of BENCHMARKS.md: the criterion control-call bench
# (with the ptc / hand-specialised ratio table), the simulator and sweep
# bench, then (if the project venv at .venv, or $PTC_VENV, exists) ptc from
# Python against numpy (the wheel is rebuilt and installed first) and (if it
# has scipy) the scipy comparison, all in one run. Output: out/bench/*.txt
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p out/bench
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-)" | tee out/bench/machine.txt
cargo bench -p ptc-benches --bench control | tee out/bench/control.txt
cargo bench -p ptc-benches --bench sim | tee out/bench/sim.txt
# The Python parts use the venv of ./scripts/test-python.sh (PTC_VENV, as
# there; default .venv).
venv=${PTC_VENV:-.venv}
# Python users: the ptc wheel is built from this tree and installed into the
# venv (as scripts/test-python.sh does), then timed against numpy.
if [ -x "$venv/bin/python" ] && [ -x "$venv/bin/maturin" ]; then
  wheels=$(mktemp -d)
  trap 'rm -rf "$wheels"' EXIT
  "$venv/bin/maturin" build --release --locked --quiet -m crates/ptc-py/Cargo.toml -o "$wheels"
  rm -f crates/ptc-py/python/ptc/_ptc*.so
  "$venv/bin/python" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps "$wheels"/ptc-*.whl
  "$venv/bin/python" benches/python_compare.py out/bench/sim.txt | tee out/bench/python.txt
else
  echo "skipping the Python comparison: no $venv with maturin (./scripts/test-python.sh creates it)"
fi
if [ -x "$venv/bin/python" ] && "$venv/bin/python" -c "import scipy" 2>/dev/null; then
  "$venv/bin/python" benches/scipy_compare.py out/bench/sim.txt | tee out/bench/scipy.txt
else
  echo "skipping scipy comparison: no $venv with scipy (./scripts/test-python.sh, then $venv/bin/pip install scipy)"
fi
