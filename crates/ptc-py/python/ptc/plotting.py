"""Figures of a run: what :meth:`ptc.Trajectory.plot` draws.

Three kinds:

* ``"states"``: one row per ``x_i(t)``, then ``u(t)`` on a symlog axis;
* ``"norm"``: ``||x(t)||_2`` on a log axis, with the settling time at ``eps``
  (a dot and a dotted line) and ``t0 + Tc`` marked;
* ``"control"``: ``u(t)`` on a symlog axis.

Every kind marks ``t0 + Tc`` with a dashed line and labels it inside the top
axes (never clipped), and puts ``time_unit`` on the time axis. The figure is
returned, not shown. In a Jupyter notebook (matplotlib's inline backend) a new
figure is detached from pyplot, so that the cell shows it once, as its value;
elsewhere it stays a pyplot figure (``plt.show()`` shows it).
"""

from __future__ import annotations

from typing import Any, Literal, Protocol

import numpy as np
import numpy.typing as npt

__all__ = ["KINDS", "Drawable", "plot"]

KINDS: tuple[str, ...] = ("states", "norm", "control")
"""The values of ``kind``."""


class Drawable(Protocol):
    """What :func:`plot` draws: a run's samples, its order, ``t0 + Tc`` and settling time.

    ``t``; ``x`` of shape ``(T, n)``; ``u`` of shape ``(T,)`` or ``(T, m)``;
    ``n``; ``tc`` (``t0 + Tc``, or ``None``) and ``settling_time(eps)``; a
    tracking run also has ``error`` (what ``kind="norm"`` draws then).
    :class:`ptc.SimulationResult`, :class:`ptc.Trajectory` and
    :class:`ptc.PlantSimulationResult` are drawables.

    Examples
    --------
    >>> import ptc
    >>> from ptc.plotting import Drawable
    >>> r: Drawable = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0)
    >>> r.n, r.tc
    (3, 10.0)
    """

    t: npt.NDArray[np.float64]
    x: npt.NDArray[np.float64]
    u: npt.NDArray[np.float64]
    tc: float | None

    @property
    def n(self) -> int:
        """The plant order ``n``."""
        ...

    def settling_time(self, eps: float) -> float | None:
        """Return the first time the run is within ``eps`` of the origin (or reference).

        Parameters
        ----------
        eps : float
            The threshold.

        Returns
        -------
        float or None
            The time, or ``None`` if the run did not settle to ``eps``.

        Examples
        --------
        >>> import ptc
        >>> ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0).settling_time(1e-3) < 10.0
        True
        """
        ...


def _pyplot() -> Any:
    try:
        import matplotlib.pyplot as plt
    except ImportError as e:  # pragma: no cover - depends on the venv
        raise ImportError(
            "plot() needs matplotlib, which is not installed: "
            "pip install matplotlib (or the ptc[plot] extra)"
        ) from e
    return plt


def _detach_in_notebook(plt: Any, fig: Any) -> None:
    """Close ``fig`` in pyplot under the inline backend: the notebook then
    displays it once, as the cell's value, instead of twice."""
    if "inline" in str(plt.get_backend()).lower():
        plt.close(fig)


def _axes_for(plt: Any, ax: Any, rows: int, kind: str) -> tuple[Any, list[Any], bool]:
    """The figure and ``rows`` axes to draw on, and whether they are new."""
    if ax is None:
        fig, grid = plt.subplots(rows, 1, sharex=True, figsize=(7.0, 1.7 * rows + 0.6), squeeze=False)
        return fig, [grid[i, 0] for i in range(rows)], True
    axes = list(np.ravel(np.asarray(ax, dtype=object)))
    if len(axes) != rows:
        raise ValueError(f"argument `ax`: kind={kind!r} draws on {rows} axes, got {len(axes)}")
    return axes[0].figure, axes, False


def _mark_tc(axes: list[Any], tc: float | None) -> None:
    if tc is None:
        return
    for a in axes:
        a.axvline(tc, ls="--", lw=0.8, color="k")
    axes[0].text(
        tc, 0.97, r" $t_0 + T_c$", transform=axes[0].get_xaxis_transform(), ha="left", va="top", fontsize=9
    )


def _control_row(a: Any, t: Any, u: Any) -> None:
    a.plot(t, u, lw=1.0, color="C3")
    a.set_yscale("symlog", linthresh=1.0)
    a.set_ylabel("$u$")


def plot(
    traj: Drawable,
    *,
    kind: Literal["states", "norm", "control"] = "states",
    ax: Any = None,
    title: str | None = None,
    eps: float = 1e-3,
    time_unit: str = "s",
) -> Any:
    """Draw ``traj`` as a matplotlib figure; see the module's doc for the kinds.

    The figure is returned without being shown twice in a notebook.

    Parameters
    ----------
    traj : Drawable
        The run.
    kind : {"states", "norm", "control"}, default "states"
        What to draw.
    ax : matplotlib.axes.Axes or sequence of Axes, optional
        Axes to draw on: one for ``"norm"`` and ``"control"``, ``n + 1`` (a
        sequence or an array) for ``"states"``; ``None``: a new figure.
    title : str, optional
        A title over the top axes.
    eps : float, default 1e-3
        The settling threshold marked by ``kind="norm"``.
    time_unit : str, default "s"
        The unit of the time axis; ``""`` for none.

    Returns
    -------
    matplotlib.figure.Figure
        The figure drawn on (``ax``'s, when given).

    Raises
    ------
    ValueError
        An unknown ``kind``, a wrong number of axes, or an ``eps`` that is not
        finite and positive, naming it.
    ImportError
        matplotlib is not installed.

    Examples
    --------
    >>> import matplotlib.pyplot as plt, ptc
    >>> r = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0)
    >>> fig, axes = plt.subplots(4, 1)
    >>> ptc.plotting.plot(r, ax=axes, time_unit="min") is fig
    True
    """
    if kind not in KINDS:
        raise ValueError(f"argument `kind`: must be one of {', '.join(map(repr, KINDS))}, got {kind!r}")
    if not (np.isfinite(eps) and eps > 0.0):
        raise ValueError(f"argument `eps`: must be finite and > 0, got {eps!r}")
    plt = _pyplot()
    rows = traj.n + 1 if kind == "states" else 1
    fig, axes, new = _axes_for(plt, ax, rows, kind)
    t = traj.t
    if kind == "states":
        for i in range(traj.n):
            axes[i].plot(t, traj.x[:, i], lw=1.2)
            axes[i].set_ylabel(f"$x_{i + 1}$")
        _control_row(axes[-1], t, traj.u)
    elif kind == "control":
        _control_row(axes[0], t, traj.u)
    else:
        err = getattr(traj, "error", traj.x)  # a tracking run: the error
        norms = np.sqrt(np.sum(err * err, axis=1))
        shown = np.where(norms > 0.0, norms, np.nan)  # log axis: the exact origin is not drawn
        a = axes[0]
        a.plot(t, shown, lw=1.2)
        a.set_yscale("log")
        a.set_ylabel(r"$\|e\|_2$" if hasattr(traj, "error") else r"$\|x\|_2$")
        a.axhline(eps, ls=":", lw=0.8, color="C2")
        settle = traj.settling_time(eps)
        if settle is not None:
            a.axvline(settle, ls=":", lw=0.8, color="C2")
            a.plot([settle], [eps], "o", color="C2", ms=4, label=f"settled ({eps:g}) at {settle:.4g}")
            a.legend(loc="lower left", fontsize=8)
    _mark_tc(axes, traj.tc)
    unit = f" [{time_unit}]" if time_unit else ""
    axes[-1].set_xlabel(f"$t${unit}")
    for a in axes:
        a.grid(True, alpha=0.3)
    if title is not None:
        axes[0].set_title(title)
    if new:
        fig.tight_layout()
        _detach_in_notebook(plt, fig)
    return fig
