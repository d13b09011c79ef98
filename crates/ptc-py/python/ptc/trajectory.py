"""The recorded trajectory of a run: :class:`Trajectory`, the base of the
simulation results (times, states, controls, settling times, plots).
"""

from __future__ import annotations

from typing import Any, Literal

import numpy as np

from . import plotting
from ._types import _Array, _Dist

__all__ = ["Trajectory"]


class Trajectory:
    """Recorded samples of a run.

    ``t``, ``x`` (shape ``(len(t), n)``), ``u`` (the control applied; the
    equivalent control while sliding), ``kappa``, ``tau`` (numpy arrays),
    ``phase`` (``"before"``, ``"window"``, ``"after"``) and ``mode``
    (``"free"``, ``"sliding"``, ``"at_origin"``, ``"sampled"``) (lists of str).

    :attr:`delta` is the matched disturbance ``delta(t)`` at the recorded
    times (the run's disturbance is a function of ``t`` alone, so this is what
    the simulator applied there).

    The same samples shaped like python-control's ``TimeResponseData`` (and
    scipy's ``solve_ivp`` result), one row per signal, one column per sample:
    :attr:`time` (``t``), :attr:`states` (``x.T``, shape ``(n, len(t))``),
    :attr:`inputs` (``u`` over ``delta``, shape ``(2, len(t))``) and
    :attr:`outputs` (``x.T`` over ``u``, shape ``(n + 1, len(t))``). ``t``,
    ``x`` and ``u`` stay as the sample-major aliases.

    Parameters
    ----------
    data : dict
        The simulator's samples (built by :func:`simulate`, not by hand).
    tc : float, optional
        ``t0 + Tc`` of a predefined-time controller.
    disturbance : Disturbance or callable, optional
        The run's disturbance, evaluated for :attr:`delta`.

    Examples
    --------
    >>> import ptc
    >>> r = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0, grid_dt=1.0)
    >>> g = r.grid
    >>> g.states.shape == (3, len(g.time)), g.inputs.shape[0], g.outputs.shape[0]
    (True, 2, 4)
    """

    t: _Array
    x: _Array
    u: _Array
    kappa: _Array
    tau: _Array
    phase: list[str]
    mode: list[str]
    #: ``t0 + Tc`` of a predefined-time controller (``None`` for an autonomous one).
    tc: float | None

    def __init__(
        self, data: dict[str, Any], tc: float | None = None, disturbance: _Dist = None
    ) -> None:
        self._disturbance = disturbance
        self._delta: _Array | None = None
        self.t = data["t"]
        self.x = data["x"]
        self.u = data["u"]
        self.kappa = data["kappa"]
        self.tau = data["tau"]
        self.phase = data["phase"]
        self.mode = data["mode"]
        self.tc = tc

    def __len__(self) -> int:
        return len(self.t)

    @property
    def n(self) -> int:
        """The plant order."""
        return int(self.x.shape[1])

    @property
    def time(self) -> _Array:
        """The sample times, shape ``(len(t),)``: :attr:`t` itself (python-control's name)."""
        return self.t

    @property
    def states(self) -> _Array:
        """The states, one row per ``x_i``: ``x.T``, shape ``(n, len(t))``.

        python-control's and scipy's layout; a view of :attr:`x`.
        """
        return self.x.T

    @property
    def delta(self) -> _Array:
        """The disturbance ``delta(t)`` at the recorded times, shape ``(len(t),)``.

        Zeros without a disturbance; computed once, on first use.
        """
        if self._delta is None:
            d = self._disturbance
            if d is None:
                self._delta = np.zeros(len(self.t))
            else:
                self._delta = np.fromiter((float(d(float(t))) for t in self.t), dtype=np.float64, count=len(self.t))
            self._delta.setflags(write=False)
        return self._delta

    @property
    def inputs(self) -> _Array:
        """The closed loop's inputs, one row each: ``u(t)`` over :attr:`delta`.

        Shape ``(2, len(t))`` (a new array).
        """
        return np.vstack((self.u, self.delta))

    @property
    def outputs(self) -> _Array:
        """The closed loop's outputs ``y = (x_1, ..., x_n, u)``: :attr:`states` over ``u``.

        Shape ``(n + 1, len(t))`` (a new array).
        """
        return np.vstack((self.states, self.u))

    def settling_time(self, eps: float) -> float | None:
        """Return the first recorded time with ``||x(t)||_2 <= eps``.

        Resolution: the recorded samples. The true first crossing lies in
        ``(t[k-1], t[k]]``, so the value is an upper bound within one recorded
        step (or grid spacing). :meth:`SimulationResult.settling_time` returns
        the simulator's event-located time instead for the ``settle_eps`` the
        run was asked for.

        Parameters
        ----------
        eps : float
            The threshold on ``||x||_2``.

        Returns
        -------
        float or None
            The time, or ``None`` if no sample is within ``eps``.

        Examples
        --------
        >>> import ptc
        >>> r = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0, grid_dt=0.5)
        >>> r.grid.settling_time(1e-3) <= 10.0
        True
        """
        if len(self.t) == 0:
            return None
        norms = np.sqrt(np.sum(self.x * self.x, axis=1))
        hit = np.nonzero(norms <= eps)[0]
        return float(self.t[hit[0]]) if hit.size else None

    def plot(
        self,
        title: str | None = None,
        *,
        kind: Literal["states", "norm", "control"] = "states",
        ax: Any = None,
        eps: float = 1e-3,
        time_unit: str = "s",
    ) -> Any:
        """Draw the run as a matplotlib figure.

        Needs matplotlib (``pip install matplotlib``, or the ``ptc[plot]``
        extra). A dashed line marks ``t0 + Tc``. The figure is returned without
        being shown (once in a notebook). See :func:`ptc.plotting.plot`.

        Parameters
        ----------
        title : str, optional
            The figure's title.
        kind : {"states", "norm", "control"}, default "states"
            ``"states"``: one row per ``x_i(t)``, then ``u(t)`` (symlog);
            ``"norm"``: ``||x||_2`` on a log axis with the settling time at
            ``eps`` marked; ``"control"``: ``u(t)``.
        ax : matplotlib.axes.Axes or sequence of Axes, optional
            The axes to draw on (one, or ``n + 1`` for ``"states"``); a new figure
            when ``None``.
        eps : float, default 1e-3
            The threshold of the settling time marked by ``kind="norm"``.
        time_unit : str, default "s"
            The unit on the time axis.

        Returns
        -------
        matplotlib.figure.Figure
            The figure drawn on.

        Raises
        ------
        ValueError
            For an unknown ``kind`` or the wrong number of axes, naming it.
        ImportError
            Without matplotlib.

        Examples
        --------
        >>> import ptc
        >>> r = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0)
        >>> fig = r.plot(kind="norm", title="Ex:Linear")
        >>> len(fig.axes)
        1
        """
        return plotting.plot(self, kind=kind, ax=ax, title=title, eps=eps, time_unit=time_unit)

    def to_pandas(self) -> Any:
        """Return the samples as a pandas DataFrame, one row per sample.

        Needs pandas (``pip install pandas``, or the ``ptc[pandas]`` extra).

        Returns
        -------
        pandas.DataFrame
            Columns ``time`` (python-control's name for :attr:`t`), ``x1`` ...
            ``xn``, ``u``, ``delta``, ``kappa``, ``tau``, ``phase``, ``mode``.

        Raises
        ------
        ImportError
            Without pandas.

        Examples
        --------
        >>> import ptc
        >>> df = ptc.simulate(ptc.examples.linear(), [1.0, 0.0, 0.0], 12.0).to_pandas()
        >>> list(df.columns[:5])
        ['time', 'x1', 'x2', 'x3', 'u']
        """
        try:
            import pandas as pd  # type: ignore[import-untyped,unused-ignore]
        except ImportError as e:  # pragma: no cover - depends on the venv
            raise ImportError(
                "to_pandas() needs pandas, which is not installed: "
                "pip install pandas (or the ptc[pandas] extra)"
            ) from e
        cols: dict[str, Any] = {"time": self.t}
        for i in range(self.n):
            cols[f"x{i + 1}"] = self.x[:, i]
        cols.update(u=self.u, delta=self.delta, kappa=self.kappa, tau=self.tau, phase=self.phase, mode=self.mode)
        return pd.DataFrame(cols)

    def __repr__(self) -> str:
        return f"{type(self).__name__}(n={self.n}, samples={len(self)})"
