#!/usr/bin/env bash
# Regenerates every table of BENCHMARKS.md: the criterion control-call bench
# (with the ptc / hand-specialised ratio table), the simulator and sweep
# bench, and (if the project venv at .venv has scipy) the scipy comparison,
# all in one run. Output: out/bench/*.txt
set -euo pipefail
cd "$(dirname "$0")/.."
mkdir -p out/bench
echo "machine: $(nproc) cores, $(grep -m1 'model name' /proc/cpuinfo | cut -d: -f2-)" | tee out/bench/machine.txt
cargo bench -p ptc-benches --bench control | tee out/bench/control.txt
cargo bench -p ptc-benches --bench sim | tee out/bench/sim.txt
if [ -x .venv/bin/python ] && .venv/bin/python -c "import scipy" 2>/dev/null; then
  .venv/bin/python benches/scipy_compare.py out/bench/sim.txt | tee out/bench/scipy.txt
else
  echo "skipping scipy comparison: no .venv with scipy (./scripts/test-python.sh, then .venv/bin/pip install scipy)"
fi
