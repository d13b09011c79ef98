"""Rewrite the docstrings of ``python/ptc/_ptc.pyi`` from the built module ``ptc._ptc``.

The Rust ``///`` doc comments on the ``#[pyclass]``, ``#[pymethods]`` and
``#[pyfunction]`` items are the one source of the native module's
documentation: PyO3 makes them the objects' ``__doc__``. The stub keeps its
hand-written type annotations; this tool replaces only its docstrings, so
that ``help()`` at the prompt and an editor reading the stub show the same
text.

For every ``def`` and ``class`` of the stub (top level, and the methods,
properties and static methods of each class) the docstring becomes
``inspect.getdoc`` of the runtime object, or is removed when the runtime
object has none. Of several ``@overload`` definitions only the first carries
the docstring. Special methods (``__new__``, ``__call__``, ...) carry none:
their class's docstring documents them.

Usage (in a venv where the package is built, e.g. by ``maturin develop``)::

    python crates/ptc-py/tools/gen_stub.py          # rewrite the stub
    python crates/ptc-py/tools/gen_stub.py --check  # exit 1 if it would change

``tests/test_stub_docs.py`` fails when the stub and the module drift apart.
"""

from __future__ import annotations

import argparse
import ast
import inspect
import sys
from pathlib import Path
from typing import Any

STUB = Path(__file__).resolve().parents[1] / "python" / "ptc" / "_ptc.pyi"

Node = ast.FunctionDef | ast.ClassDef


def _is_dunder(name: str) -> bool:
    return name.startswith("__") and name.endswith("__")


def _decorators(node: ast.FunctionDef) -> set[str]:
    names = set()
    for d in node.decorator_list:
        if isinstance(d, ast.Name):
            names.add(d.id)
        elif isinstance(d, ast.Attribute):
            names.add(d.attr)
    return names


def runtime_doc(owner: Any, name: str) -> str | None:
    """Return the cleaned docstring of ``owner.name`` as Python shows it.

    Parameters
    ----------
    owner : object
        The module or class that holds the object.
    name : str
        The attribute name.

    Returns
    -------
    str or None
        ``inspect.getdoc`` of the attribute (a property's own docstring,
        not its value's), or ``None`` when it has none or does not exist.
    """
    if inspect.isclass(owner):
        obj = inspect.getattr_static(owner, name, None)
        if isinstance(obj, staticmethod):
            obj = obj.__func__
    else:
        obj = getattr(owner, name, None)
    if obj is None:
        return None
    doc = obj.__doc__
    if not isinstance(doc, str) or not doc.strip():
        return None
    return inspect.cleandoc(doc)


def documented_nodes(tree: ast.Module, module: Any) -> list[tuple[Node, str | None]]:
    """List each stub definition with the docstring it should carry.

    Parameters
    ----------
    tree : ast.Module
        The parsed stub.
    module : module
        The runtime module ``ptc._ptc``.

    Returns
    -------
    list of tuple
        ``(node, docstring or None)`` for every ``def`` and ``class`` of the
        stub, in source order.
    """
    out: list[tuple[Node, str | None]] = []

    def visit(body: list[ast.stmt], owner: Any) -> None:
        seen: set[str] = set()
        for node in body:
            if isinstance(node, ast.ClassDef):
                cls = getattr(owner, node.name, None)
                out.append((node, runtime_doc(owner, node.name)))
                visit(node.body, cls)
            elif isinstance(node, ast.FunctionDef):
                first = node.name not in seen
                seen.add(node.name)
                if _is_dunder(node.name) or not first or owner is None:
                    out.append((node, None))
                else:
                    out.append((node, runtime_doc(owner, node.name)))

    visit(tree.body, module)
    return out


def _literal(doc: str, indent: str) -> str:
    if '"""' in doc:
        raise ValueError(f'a docstring contains """: {doc[:60]!r}')
    prefix = "r" if "\\" in doc else ""
    lines = doc.split("\n")
    if len(lines) == 1:
        return f'{prefix}"""{doc}"""'
    body = "\n".join((indent + line) if line.strip() else "" for line in lines[1:])
    return f'{prefix}"""{lines[0]}\n{body}\n{indent}"""'


def _offset(lines: list[str], lineno: int, col: int) -> int:
    # ast columns are UTF-8 byte offsets.
    before = sum(len(line) for line in lines[: lineno - 1])
    return before + len(lines[lineno - 1].encode("utf-8")[:col].decode("utf-8"))


def rewrite(source: str, module: Any) -> str:
    """Return ``source`` (the stub) with every docstring taken from ``module``.

    Parameters
    ----------
    source : str
        The stub's text.
    module : module
        The runtime module ``ptc._ptc``.

    Returns
    -------
    str
        The stub's text with its docstrings replaced; annotations and
        everything else are kept as they are.

    Raises
    ------
    ValueError
        If a runtime docstring contains three double quotes in a row.
    """
    tree = ast.parse(source)
    lines = source.splitlines(keepends=True)
    edits: list[tuple[int, int, str]] = []
    for node, doc in documented_nodes(tree, module):
        indent = " " * (node.col_offset + 4)
        first = node.body[0]
        has_doc = (
            isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) and isinstance(first.value.value, str)
        )
        if has_doc:
            start = _offset(lines, first.lineno, first.col_offset)
            end = _offset(lines, first.end_lineno or first.lineno, first.end_col_offset or 0)
            rest = node.body[1:]
            if doc is None:
                if rest:
                    # Drop the docstring statement and its line.
                    line_start = _offset(lines, first.lineno, 0)
                    line_end = _offset(lines, (first.end_lineno or first.lineno) + 1, 0)
                    edits.append((line_start, line_end, ""))
                else:
                    # `def f(...) -> T:` then the docstring: `def f(...) -> T: ...`.
                    header_end = _offset(lines, first.lineno, 0) - 1
                    edits.append((header_end, end, " ..."))
            else:
                edits.append((start, end, _literal(doc, indent)))
        elif doc is not None:
            # A body of `...` (on the def's line or the next one) gets the
            # docstring in its place; any other body gets it put in front.
            start = _offset(lines, first.lineno, first.col_offset)
            is_ellipsis = (
                isinstance(first, ast.Expr) and isinstance(first.value, ast.Constant) and first.value.value is Ellipsis
            )
            line = lines[first.lineno - 1].encode("utf-8")
            same_line = line[: first.col_offset].strip() != b""
            text = _literal(doc, indent)
            if is_ellipsis and len(node.body) == 1:
                end = _offset(lines, first.end_lineno or first.lineno, first.end_col_offset or 0)
                if same_line:
                    # Also drop the space between the colon and the `...`.
                    while start > 0 and source[start - 1] == " ":
                        start -= 1
                    edits.append((start, end, "\n" + indent + text))
                else:
                    edits.append((start, end, text))
            elif same_line:
                edits.append((start, start, "\n" + indent + text + "\n" + indent))
            else:
                edits.append((start, start, text + "\n" + indent))
    text = "".join(lines)
    for start, end, new in sorted(edits, reverse=True):
        text = text[:start] + new + text[end:]
    return text


def main(argv: list[str] | None = None) -> int:
    """Rewrite the stub, or with ``--check`` report whether it is current.

    Parameters
    ----------
    argv : list of str, optional
        The command-line arguments (default: ``sys.argv[1:]``).

    Returns
    -------
    int
        The exit status: 0, or 1 when ``--check`` finds a stale stub.
    """
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--check", action="store_true", help="exit 1 if the stub is not current")
    parser.add_argument("--stub", type=Path, default=STUB, help="the stub to rewrite")
    args = parser.parse_args(argv)
    from ptc import _ptc

    old = args.stub.read_text(encoding="utf-8")
    new = rewrite(old, _ptc)
    if args.check:
        if new != old:
            print(f"{args.stub} is stale: run {Path(__file__).name}", file=sys.stderr)
            return 1
        return 0
    if new != old:
        args.stub.write_text(new, encoding="utf-8")
        print(f"rewrote {args.stub}")
    return 0


if __name__ == "__main__":
    raise SystemExit(main())
