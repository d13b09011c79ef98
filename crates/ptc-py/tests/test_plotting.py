"""Trajectory.plot: the kinds, ax=, units, the marks, and one display in a notebook."""

from __future__ import annotations

import numpy as np
import pytest

import ptc
from ptc import examples
from ptc.examples import BASIN_X0, LINEAR_X0

mpl = pytest.importorskip("matplotlib")
mpl.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402


@pytest.fixture(scope="module")
def run() -> ptc.SimulationResult:
    return ptc.simulate(examples.linear(), LINEAR_X0[0], 12.0)


def _vlines_at(ax: object, x: float) -> int:
    return sum(
        1
        for line in ax.get_lines()  # type: ignore[attr-defined]
        if len(line.get_xdata()) == 2 and np.all(np.asarray(line.get_xdata(), dtype=float) == x)
    )


def test_states_kind_has_units_and_tc(run: ptc.SimulationResult) -> None:
    fig = run.plot(title="Ex:Linear")
    axes = fig.get_axes()
    assert len(axes) == 4
    assert axes[-1].get_xlabel() == "$t$ [s]"
    assert axes[-1].get_yscale() == "symlog"
    assert all(_vlines_at(a, 10.0) == 1 for a in axes)
    (label,) = [t for t in axes[0].texts if "T_c" in t.get_text()]
    # drawn in axes-fraction y below the top, so never clipped by the title
    assert label.get_position()[1] < 1.0 and label.get_va() == "top"
    plt.close(fig)


def test_norm_kind_marks_the_settling_time(run: ptc.SimulationResult) -> None:
    fig = run.plot(kind="norm", eps=1e-3, time_unit="min")
    (ax,) = fig.get_axes()
    assert ax.get_yscale() == "log"
    assert ax.get_xlabel() == "$t$ [min]"
    settle = run.settling_time(1e-3)
    assert settle is not None and settle < 10.0
    assert _vlines_at(ax, settle) == 1
    dots = [line for line in ax.get_lines() if line.get_marker() == "o"]
    assert len(dots) == 1 and dots[0].get_xdata()[0] == settle
    plt.close(fig)


def test_norm_kind_skips_the_exact_origin() -> None:
    r = ptc.simulate(examples.basin(), BASIN_X0[0], 70.0, origin_cutoff=1e-12)
    assert np.any(np.all(r.x == 0.0, axis=1))
    fig = r.plot(kind="norm")
    y = np.asarray(fig.get_axes()[0].get_lines()[0].get_ydata(), dtype=float)
    assert np.all(np.isnan(y) | (y > 0.0))
    plt.close(fig)


def test_given_axes_are_used(run: ptc.SimulationResult) -> None:
    fig, ax = plt.subplots()
    assert run.plot(kind="control", ax=ax) is fig
    assert ax.get_yscale() == "symlog"
    fig2, grid = plt.subplots(4, 1)
    assert run.plot(ax=grid) is fig2
    assert all(len(a.get_lines()) >= 2 for a in grid)
    with pytest.raises(ValueError, match=r"^argument `ax`: kind='states' draws on 4 axes, got 1"):
        run.plot(ax=ax)
    plt.close(fig)
    plt.close(fig2)


def test_bad_arguments(run: ptc.SimulationResult) -> None:
    with pytest.raises(ValueError, match="^argument `kind`: must be one of"):
        run.plot(kind="phase")  # type: ignore[arg-type]
    with pytest.raises(ValueError, match="^argument `eps`: must be finite and > 0"):
        run.plot(kind="norm", eps=0.0)


def test_notebook_shows_the_figure_once(run: ptc.SimulationResult, monkeypatch: pytest.MonkeyPatch) -> None:
    """Under the inline backend the new figure leaves pyplot (the notebook
    then displays only the returned value); otherwise pyplot keeps it."""
    fig = run.plot()
    assert fig.number in plt.get_fignums()
    plt.close(fig)
    monkeypatch.setattr(plt, "get_backend", lambda: "module://matplotlib_inline.backend_inline")
    fig = run.plot(kind="norm")
    assert fig.number not in plt.get_fignums()
