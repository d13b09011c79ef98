#!/usr/bin/env bash
# Python stage: builds the `ptc` abi3 wheel (crates/ptc-py) with
# scripts/build-wheel.sh, installs it into a venv, checks the stub against
# the compiled module (mypy's stubtest), type-checks the package (mypy --strict) and runs the
# pytest suite (warnings are errors, see crates/ptc-py/pyproject.toml), the
# Dask tests included (a LocalCluster of two worker processes; dask,
# distributed and scipy are pinned below), the docstring checks (numpydoc's
# validator, pinned below, and the Examples as doctests) and the check that
# the stub's docstrings are the compiled module's (tools/gen_stub.py).
#
# Environment:
#   PTC_VENV          the venv to create/update (default: <repo>/.venv)
#   PTC_DIST          where build-wheel.sh writes (default: <repo>/dist)
#   CARGO_TARGET_DIR  honoured by maturin (default: <repo>/target)
#   PTC_PY_DEVELOP=1  `maturin develop --release` (editable) instead of
#                     building and installing the wheel
set -euo pipefail
cd "$(dirname "$0")/.."
repo=$(pwd)
venv=${PTC_VENV:-$repo/.venv}
crate=crates/ptc-py

if [ ! -x "$venv/bin/python" ]; then
    echo "--> creating venv $venv"
    python3 -m venv "$venv"
fi
py="$venv/bin/python"
# Test requirements (no network traffic when they are already satisfied).
"$py" -m pip install --quiet --disable-pip-version-check \
    "maturin>=1.9,<2" "numpy>=1.24" "pytest>=8" "hypothesis>=6.100" "mypy>=1.10" \
    "matplotlib>=3.7" "pandas>=2.0" "control==0.10.2" \
    "dask==2026.8.0" "distributed==2026.8.0" "scipy==1.17.1" "tqdm==4.70.1" "numpydoc==1.11.0"

start=$(date +%s)
if [ "${PTC_PY_DEVELOP:-0}" = 1 ]; then
    echo "--> maturin develop --release"
    (cd "$crate" && VIRTUAL_ENV="$venv" "$venv/bin/maturin" develop --release --locked --quiet)
else
    # The wheel users install: scripts/build-wheel.sh writes it (and the
    # sdist) to dist/ and prints its path last.
    wheel=$(PTC_VENV="$venv" ./scripts/build-wheel.sh | tail -n 1)
    # The wheel itself, not an editable install (a stale develop build of
    # the extension in the source tree is not what gets tested).
    rm -f "$crate"/python/ptc/_ptc*.so
    "$py" -m pip install --quiet --disable-pip-version-check --force-reinstall --no-deps "$wheel"
fi
echo "--> wheel built and installed in $(( $(date +%s) - start )) s"

# Run the checks from outside the source tree, so that `import ptc` is the
# installed package.
cd "$repo/$crate/tests"
echo "--> stubtest"
"$py" -m mypy.stubtest ptc --mypy-config-file "$repo/$crate/pyproject.toml" \
    --allowlist "$repo/$crate/stubtest-allowlist.txt"
echo "--> mypy --strict"
"$py" -m mypy --strict --config-file "$repo/$crate/pyproject.toml" "$repo/$crate/python/ptc"
echo "--> pytest"
start=$(date +%s)
"$py" -m pytest -c "$repo/$crate/pyproject.toml" --rootdir "$repo/$crate" -q "$repo/$crate/tests"
echo "--> pytest took $(( $(date +%s) - start )) s"
if [ "${PTC_PY_DEVELOP:-0}" != 1 ]; then
    # What a new user does: the README's Python blocks, verbatim, in a fresh
    # venv with the wheel and its `all` extra.
    "$repo/scripts/check-quickstart-python.sh" "$wheel"
fi
