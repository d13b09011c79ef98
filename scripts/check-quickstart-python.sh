#!/usr/bin/env bash
# The README's Python blocks as a new user runs them: a fresh venv, the
# built wheel installed with the `all` extra (`pip install "<wheel>[all]"`,
# so the extras' names and bounds in pyproject.toml are what is tested), and
# each ```python block of README.md run verbatim as a script in an empty
# directory (matplotlib's Agg backend: no display).
#
# Usage: scripts/check-quickstart-python.sh <wheel>
set -euo pipefail
cd "$(dirname "$0")/.."
root=$(pwd)
wheel=${1:?usage: $0 <wheel>}
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
echo "--> fresh venv with ${wheel##*/}[all]"
python3 -m venv "$work/venv"
"$work/venv/bin/python" -m pip install --quiet --disable-pip-version-check "$wheel[all]"
awk -v dir="$work" '
    /^```python$/ { on = 1; n += 1; file = sprintf("%s/block%d.py", dir, n); next }
    on && /^```$/ { on = 0; close(file); next }
    on { print > file }
' README.md
blocks=("$work"/block*.py)
[ -e "${blocks[0]}" ] || { echo "error: no python block in README.md" >&2; exit 1; }
for block in "${blocks[@]}"; do
    echo "--> README.md ${block##*/}"
    (cd "$work" && MPLBACKEND=Agg "$work/venv/bin/python" "$block")
done
echo "README python blocks: ${#blocks[@]} ran in a fresh venv ($root)"
