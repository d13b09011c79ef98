"""Help at the prompt: every public name has a numpydoc docstring whose examples run.

The public names are ``ptc.__all__`` and the ``__all__`` of each pure-Python
module of the package, with the public methods and properties of each class
among them. The docstrings are checked by numpydoc's own validator (the
checks in ``CHECKS``) and their Examples run as doctests.
"""

from __future__ import annotations

import doctest
import importlib
import inspect
import pydoc
from collections.abc import Iterator
from typing import Any

import numpy as np
import pytest

import ptc

validate = pytest.importorskip("numpydoc.validate")

#: The pure-Python modules of the package (``ptc.control`` needs python-control).
MODULES = [
    "ptc.control",
    "ptc.design",
    "ptc.disturbance",
    "ptc.examples",
    "ptc.laws",
    "ptc.parallel",
    "ptc.plant_result",
    "ptc.plants",
    "ptc.plotting",
    "ptc.references",
    "ptc.divergence",
    "ptc.simulation",
    "ptc.sweep_result",
    "ptc.sweeps",
    "ptc.trajectory",
    "ptc.worst_case",
]

#: numpydoc checks every public name must pass: a docstring (GL08), its
#: layout (GL01-GL03, GL05-GL07, GL10), a one-line summary starting with a
#: capital and ending with a period (SS01-SS04, SS06), the parameters
#: documented, existing and in order, each with a type and a description
#: (PR01-PR04, PR06, PR07), the Returns section of a Python function (RT01).
#: Left out: ES01 (an extended summary), SA01 (See Also), SS05 (a heuristic
#: on the summary's first word), PR08/PR09 and RT03-RT05 (the capital and
#: period of each description). Examples (EX01) are required of everything
#: but data and properties, see ``test_examples_exist``.
CHECKS = {
    "GL01", "GL02", "GL03", "GL05", "GL06", "GL07", "GL08", "GL10",
    "SS01", "SS02", "SS03", "SS04", "SS06",
    "PR01", "PR02", "PR03", "PR04", "PR06", "PR07",
    "RT01",
}  # fmt: skip
#: Where the quotes of a docstring in Python source stand: not applicable to
#: the ``__doc__`` of a compiled object, which has no quotes.
LAYOUT = {"GL01", "GL02"}


def _module(name: str) -> Any:
    if name == "ptc.control":
        pytest.importorskip("control")
    return importlib.import_module(name)


def _is_property(obj: object) -> bool:
    return isinstance(obj, property) or inspect.isgetsetdescriptor(obj) or inspect.ismemberdescriptor(obj)


def _compiled(obj: object) -> bool:
    """Whether ``obj`` has no Python source (an object of ``ptc._ptc``)."""
    try:
        inspect.getsource(obj)  # type: ignore[arg-type]
    except (OSError, TypeError):
        return True
    return False


def _members(cls: type, qual: str) -> Iterator[tuple[str, object]]:
    """Yield the public methods and properties ``cls`` defines or takes from ``ptc``'s classes."""
    for klass in cls.__mro__:
        if klass is object or not klass.__module__.startswith("ptc"):
            continue
        for name, obj in vars(klass).items():
            if name.startswith("_"):
                continue
            if isinstance(obj, (staticmethod, classmethod)):
                obj = obj.__func__
            if callable(obj) or _is_property(obj):
                yield f"{qual}.{name}", obj


def _documented(module: str) -> Iterator[tuple[str, object]]:
    mod = _module(module)
    for name in mod.__all__:
        obj = getattr(mod, name)
        if inspect.ismodule(obj) or not (callable(obj) or inspect.isclass(obj)):
            continue  # data (constants) and submodules
        qual = f"{module}.{name}"
        yield qual, obj
        if inspect.isclass(obj):
            yield from _members(obj, qual)


def public_objects() -> dict[str, object]:
    """Map each public name (its qualified name) to its object, each object once."""
    seen: set[int] = set()
    out: dict[str, object] = {}
    for module in ["ptc", *MODULES]:
        try:
            items = list(_documented(module))
        except pytest.skip.Exception:
            continue
        for qual, obj in items:
            if id(obj) in seen:
                continue
            seen.add(id(obj))
            out[qual] = obj
    return out


OBJECTS = public_objects()
IDS = sorted(OBJECTS)


def test_the_public_names_are_found() -> None:
    # Spot checks that the walk reaches compiled and Python classes, their
    # methods and properties, and module functions.
    for name in [
        "ptc.simulate",
        "ptc.PredefinedTimeController",
        "ptc.PredefinedTimeController.control",
        "ptc.PredefinedTimeController.switch_times",
        "ptc.TimeBaseGenerator.kappa",
        "ptc.SimulationResult.plot",
        "ptc.design.eta",
        "ptc.disturbance.Family.members",
        "ptc.plants.dc_motor",
    ]:
        assert name in OBJECTS, name
    assert len(OBJECTS) > 150


@pytest.mark.parametrize("name", IDS)
def test_has_docstring(name: str) -> None:
    doc = inspect.getdoc(OBJECTS[name])
    assert doc and doc.strip(), f"{name} has no docstring"


@pytest.mark.parametrize("name", IDS)
def test_numpydoc(name: str) -> None:
    obj = OBJECTS[name]
    result = validate.validate(validate.get_doc_object(obj))
    checks = CHECKS - LAYOUT if _compiled(obj) else CHECKS
    if getattr(obj, "_is_protocol", False):
        # A Protocol has no constructor of its own: its signature is (*args, **kwargs).
        checks = checks - {"PR01", "PR02"}
    errors = [f"{code}: {msg}" for code, msg in result["errors"] if code in checks]
    assert not errors, f"{name}:\n" + "\n".join(errors)


def _sections(obj: object) -> Any:
    from numpydoc.docscrape import NumpyDocString

    return NumpyDocString(inspect.getdoc(obj) or "")


@pytest.mark.parametrize("name", [n for n in IDS if not _is_property(OBJECTS[n])])
def test_examples_exist(name: str) -> None:
    assert _sections(OBJECTS[name])["Examples"], f"{name} has no Examples section"


@pytest.mark.parametrize(
    "name",
    [n for n in IDS if callable(OBJECTS[n]) and not inspect.isclass(OBJECTS[n]) and not _is_property(OBJECTS[n])],
)
def test_returns_documented(name: str) -> None:
    # numpydoc's RT01 looks at Python functions only; this covers the
    # compiled methods and functions too.
    assert _sections(OBJECTS[name])["Returns"], f"{name} has no Returns section"


@pytest.mark.parametrize("name", [n for n in IDS if not _is_property(OBJECTS[n])])
def test_examples_run(name: str, tmp_path: Any, monkeypatch: pytest.MonkeyPatch) -> None:
    doc = inspect.getdoc(OBJECTS[name]) or ""
    test = doctest.DocTestParser().get_doctest(doc, {"np": np, "ptc": ptc}, name, None, 0)
    assert test.examples, f"{name}: no doctest examples"
    if "plot(" in doc:
        pytest.importorskip("matplotlib")
        import matplotlib

        matplotlib.use("Agg")
    if "to_pandas" in doc:
        pytest.importorskip("pandas")
    monkeypatch.chdir(tmp_path)
    runner = doctest.DocTestRunner(optionflags=doctest.ELLIPSIS | doctest.NORMALIZE_WHITESPACE)
    out: list[str] = []
    result = runner.run(test, out=out.append)
    if "plot(" in doc:
        import matplotlib.pyplot as plt

        plt.close("all")
    assert result.failed == 0, "".join(out)


def test_help_simulate_shows_parameters() -> None:
    text = pydoc.render_doc(ptc.simulate, renderer=pydoc.plaintext)
    for word in ["Parameters", "controller", "x0", "t_end", "mode", "Returns", "SimulationResult", "Examples"]:
        assert word in text


def test_help_control_is_more_than_one_line() -> None:
    ctrl = ptc.examples.linear()
    text = pydoc.render_doc(ctrl.control, renderer=pydoc.plaintext)
    body = [line for line in text.splitlines() if line.strip()]
    assert len(body) > 10
    assert "Parameters" in text and "Returns" in text
    # The signature comes from the compiled method.
    assert str(inspect.signature(ctrl.control)) == "(t, x)"


def test_signatures_of_compiled_classes() -> None:
    assert str(inspect.signature(ptc.TimeBaseGenerator)) == "(tc, alpha, eta, t0=0.0, kappa_max=None)"
    assert str(inspect.signature(ptc.PredefinedTimeController)) == "(gain, law, post_law, u_max=None, n=None)"
