"""The stub ``_ptc.pyi`` carries the compiled module's docstrings, word for word.

The Rust doc comments are the one source; ``tools/gen_stub.py`` copies them
into the stub. These tests fail when the two drift apart: run the generator
(see docs/python.md, "Editing the documentation").
"""

from __future__ import annotations

import ast
import importlib.util
import inspect
import sys
from pathlib import Path
from typing import Any

from ptc import _ptc

CRATE = Path(__file__).resolve().parents[1]
STUB = CRATE / "python" / "ptc" / "_ptc.pyi"
TOOL = CRATE / "tools" / "gen_stub.py"


def _tool() -> Any:
    spec = importlib.util.spec_from_file_location("gen_stub", TOOL)
    assert spec is not None and spec.loader is not None
    mod = importlib.util.module_from_spec(spec)
    sys.modules.setdefault("gen_stub", mod)
    spec.loader.exec_module(mod)
    return mod


def _runtime(owner: Any, name: str) -> str | None:
    obj = inspect.getattr_static(owner, name) if inspect.isclass(owner) else getattr(owner, name)
    if isinstance(obj, staticmethod):
        obj = obj.__func__
    doc = obj.__doc__
    return inspect.cleandoc(doc) if isinstance(doc, str) and doc.strip() else None


def test_stub_is_current() -> None:
    source = STUB.read_text(encoding="utf-8")
    assert _tool().rewrite(source, _ptc) == source, "the stub's docstrings are stale: run tools/gen_stub.py"


def test_each_stub_docstring_is_the_runtime_one() -> None:
    # Independently of the generator: every class, function, method and
    # property of the stub that has a docstring has the runtime object's
    # (the first of several overloads), and a runtime docstring is never
    # missing from the stub.
    tree = ast.parse(STUB.read_text(encoding="utf-8"))
    checked = 0

    def visit(body: list[ast.stmt], owner: Any, prefix: str) -> None:
        nonlocal checked
        seen: set[str] = set()
        for node in body:
            if not isinstance(node, (ast.ClassDef, ast.FunctionDef)):
                continue
            name = node.name
            first = name not in seen
            seen.add(name)
            if name.startswith("__") and name.endswith("__"):
                continue
            stub_doc = ast.get_docstring(node)
            if not first:
                assert stub_doc is None, f"{prefix}{name}: only the first overload carries the docstring"
                continue
            assert hasattr(owner, name), f"{prefix}{name} is in the stub but not in the module"
            assert stub_doc == _runtime(owner, name), f"{prefix}{name}: the stub's docstring is not the module's"
            checked += 1
            if isinstance(node, ast.ClassDef):
                visit(node.body, getattr(owner, name), f"{prefix}{name}.")

    visit(tree.body, _ptc, "_ptc.")
    assert checked > 80


def test_rewrite_replaces_adds_and_removes_docstrings() -> None:
    class Module:
        class K:
            """New class doc.

            More.
            """

            def m(self) -> None:
                """New method doc."""

        @staticmethod
        def f() -> None:
            """New function doc."""

    src = (
        "class K:\n"
        '    """Old."""\n'
        "    def m(self) -> None: ...\n"
        "    def gone(self) -> int:\n"
        '        """Stale."""\n'
        "    def __call__(self) -> None:\n"
        '        """A special method."""\n'
        "def f() -> None: ...\n"
    )
    out = _tool().rewrite(src, Module)
    assert out == (
        "class K:\n"
        '    """New class doc.\n'
        "\n"
        "    More.\n"
        '    """\n'
        "    def m(self) -> None:\n"
        '        """New method doc."""\n'
        "    def gone(self) -> int: ...\n"
        "    def __call__(self) -> None: ...\n"
        "def f() -> None:\n"
        '    """New function doc."""\n'
    )
    assert _tool().rewrite(out, Module) == out
