"""The Python code blocks of README.md and docs/python.md run verbatim."""

from __future__ import annotations

import re
from pathlib import Path

import pytest

ROOT = Path(__file__).resolve().parents[3]
BLOCK = re.compile(r"^```python\n(.*?)^```", re.DOTALL | re.MULTILINE)


def _blocks(name: str) -> list[str]:
    return BLOCK.findall((ROOT / name).read_text(encoding="utf-8"))


CASES = [
    pytest.param(name, i, code, id=f"{name}#{i}")
    for name in ("README.md", "docs/python.md")
    for i, code in enumerate(_blocks(name))
]


def test_every_document_has_blocks() -> None:
    assert len(_blocks("README.md")) >= 1
    assert len(_blocks("docs/python.md")) >= 2


@pytest.mark.parametrize(("name", "index", "code"), CASES)
def test_block_runs(name: str, index: int, code: str, tmp_path: Path, monkeypatch: pytest.MonkeyPatch) -> None:
    if "control" in code:
        pytest.importorskip("control")
    if "plot(" in code or "savefig" in code:
        pytest.importorskip("matplotlib")
        import matplotlib

        matplotlib.use("Agg")
    if "to_pandas" in code:
        pytest.importorskip("pandas")
    monkeypatch.chdir(tmp_path)
    monkeypatch.setenv("MPLBACKEND", "Agg")
    exec(compile(code, f"{name} block {index}", "exec"), {"__name__": "__docs__"})
