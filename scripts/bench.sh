#!/usr/bin/env bash
# Regenerates every table of BENCHMARKS.md: the criterion control-call bench
# (with the ptc / hand-specialised ratio table), the simulator and sweep
# bench, the Rust peers bench (ode_solvers), ptc from Python against numpy
# (the wheel is rebuilt and installed first into the venv, created if
# missing), the scipy comparison and the compiled peers (numbalsoda LSODA
# and DOP853 with numba cfuncs), all in one run. Output: out/bench/*.txt;
# the peers table of BENCHMARKS.md (between its peers markers) is replaced
# by this run's out/bench/peers.md.
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p out/bench
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-)" | tee out/bench/machine.txt
cargo bench -p ptc-benches --bench control | tee out/bench/control.txt
cargo bench -p ptc-benches --bench sim | tee out/bench/sim.txt
cargo bench -p ptc-benches --bench peers | tee out/bench/peers_rs.txt
# The Python parts use the venv of ./scripts/test-python.sh (PTC_VENV, as
# there; default .venv), created here if missing, with what they need.
venv=${PTC_VENV:-.venv}
[ -x "$venv/bin/python" ] || python3 -m venv "$venv"
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check \
    "maturin>=1.9,<2" "numpy>=1.24" "scipy>=1.10"
# The compiled peers: numba, and numbalsoda (built from source: it needs a
# Fortran compiler, installed here as root if missing).
if ! command -v gfortran > /dev/null && [ "$(id -u)" = 0 ]; then
    apt-get install -y -qq gfortran > /dev/null || { apt-get update -qq && apt-get install -y -qq gfortran > /dev/null; }
fi
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check "numba>=0.59" "numbalsoda>=0.3.4"
# Python users: the ptc wheel is built from this tree and installed into the
# venv (as scripts/test-python.sh does), then timed against numpy.
wheels=$(mktemp -d)
trap 'rm -rf "$wheels"' EXIT
"$venv/bin/maturin" build --release --locked --quiet -m crates/ptc-py/Cargo.toml -o "$wheels"
rm -f crates/ptc-py/python/ptc/_ptc*.so
"$venv/bin/python" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps "$wheels"/ptc-*.whl
"$venv/bin/python" benches/python_compare.py out/bench/sim.txt | tee out/bench/python.txt
# The simulator against scipy's solve_ivp (RK45) with a numpy RHS.
"$venv/bin/python" benches/scipy_compare.py out/bench/sim.txt | tee out/bench/scipy.txt
# The compiled peers beside ptc.simulate and the Rust rows of this run; the
# summary states the goals met or missed.
"$venv/bin/python" benches/peers.py out/bench/peers_rs.txt out/bench/sim.txt \
    --markdown out/bench/peers.md --splice BENCHMARKS.md | tee out/bench/peers.txt
