"""The result of a run with a plant or a reference: :class:`PlantSimulationResult`."""

from __future__ import annotations

from typing import Any, Literal

import numpy as np
import numpy.typing as npt

from . import plotting

__all__ = ["PlantSimulationResult"]

_Array = npt.NDArray[np.float64]


class PlantSimulationResult:
    """What :func:`ptc.simulate` returns when given ``plant=`` or ``reference=``.

    Sample-major arrays, one row per recorded sample:

    * ``t`` (also :attr:`time`), shape ``(T,)``;
    * ``x``: the plant's state, ``(T, n_x)`` (``n_x = n * chains``);
    * ``u``: the plant's input (volts, torques, ...), ``(T, m)`` with ``m``
      the number of chains;
    * ``v``: the chain controller's output, ``(T, m)``;
    * ``error``: the state minus the reference, in the plant's state
      coordinates, ``(T, n_x)`` (``x`` itself for regulation of a plant
      whose state is the chain's).

    Also :attr:`states` (``x.T``), :attr:`inputs` (``u.T``) and
    :attr:`outputs` (``x.T`` over ``u.T``), as python-control's
    ``TimeResponseData``; ``grid`` (the same on the uniform grid of
    ``grid_dt``, or ``None``); ``max_abs_u``; ``x_end``; ``rhs_evals``;
    ``notes``; ``plant`` (the plant's kind); ``sim_mode``; ``tc``
    (``t0 + Tc``, or ``None``).

    Parameters
    ----------
    data : dict
        The simulator's result (built by :func:`ptc.simulate`, not by hand).
    tc : float or None
        ``t0 + Tc`` of a predefined-time controller.
    steps : dict, optional
        The samples to hold instead of ``data["steps"]`` (the grid's).

    Examples
    --------
    >>> import ptc
    >>> r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0,
    ...                  plant=ptc.plants.dc_motor(), reference=ptc.references.polynomial([1.0]))
    >>> r.plant, r.states.shape[0], r.inputs.shape[0]
    ('dc_motor', 3, 1)
    """

    t: _Array
    x: _Array
    u: _Array
    v: _Array
    error: _Array
    grid: PlantSimulationResult | None
    max_abs_u: float
    x_end: _Array
    rhs_evals: int
    notes: list[str]
    plant: str
    sim_mode: str
    tc: float | None

    def __init__(self, data: dict[str, Any], tc: float | None, steps: dict[str, Any] | None = None) -> None:
        s = data["steps"] if steps is None else steps
        self.t = s["t"]
        self.x = s["x"]
        self.u = s["u"]
        self.v = s["v"]
        self.error = s["error"]
        self.tc = tc
        self.plant = str(data["plant"])
        self.sim_mode = str(data["mode"])
        self.max_abs_u = float(data["max_abs_u"])
        self.x_end = data["x_end"]
        self.rhs_evals = int(data["rhs_evals"])
        self.notes = list(data["notes"])
        self.grid = None
        if steps is None and data["grid"] is not None:
            self.grid = PlantSimulationResult(data, tc, data["grid"])

    def __len__(self) -> int:
        return len(self.t)

    @property
    def n(self) -> int:
        """The length of the plant's state."""
        return int(self.x.shape[1])

    @property
    def time(self) -> _Array:
        """The sample times: :attr:`t` (python-control's name)."""
        return self.t

    @property
    def states(self) -> _Array:
        """The plant's states, one row each: ``x.T``, shape ``(n_x, T)``."""
        return self.x.T

    @property
    def inputs(self) -> _Array:
        """The plant's inputs, one row each: ``u.T``, shape ``(m, T)``."""
        return self.u.T

    @property
    def outputs(self) -> _Array:
        """The states over the inputs: ``x.T`` over ``u.T``, shape ``(n_x + m, T)``."""
        return np.vstack((self.states, self.inputs))

    def settling_time(self, eps: float) -> float | None:
        """Return the first recorded time after which the tracking error stays within ``eps``.

        That is ``max_i |error_i| <= eps`` at every later sample (on the grid
        when there is one).

        Parameters
        ----------
        eps : float
            The bound on the error, finite and ``> 0``.

        Returns
        -------
        float or None
            The time, or ``None`` if the last sample is not within ``eps``.

        Raises
        ------
        ValueError
            If ``eps`` is not finite and positive, naming ``eps``.

        Examples
        --------
        >>> import ptc
        >>> r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0,
        ...                  plant=ptc.plants.dc_motor(), reference=ptc.references.polynomial([1.0]))
        >>> r.settling_time(1e-6) < 10.0
        True
        """
        if not (np.isfinite(eps) and eps > 0.0):
            raise ValueError(f"argument `eps`: must be finite and > 0, got {eps!r}")
        src = self.grid if self.grid is not None else self
        if len(src.t) == 0:
            return None
        inside = np.max(np.abs(src.error), axis=1) <= eps
        if not inside[-1]:
            return None
        outside = np.nonzero(~inside)[0]
        k = 0 if outside.size == 0 else int(outside[-1]) + 1
        return float(src.t[k])

    def plot(
        self,
        title: str | None = None,
        *,
        kind: Literal["states", "norm", "control"] = "states",
        ax: Any = None,
        eps: float = 1e-3,
        time_unit: str = "s",
    ) -> Any:
        """Draw the run as a matplotlib figure, as :meth:`ptc.Trajectory.plot`.

        ``kind="norm"`` draws ``||error||_2`` and ``kind="control"`` the plant's
        inputs ``u``.

        Parameters
        ----------
        title : str, optional
            The figure's title.
        kind : {"states", "norm", "control"}, default "states"
            What to draw.
        ax : matplotlib.axes.Axes or sequence of Axes, optional
            The axes to draw on; a new figure when ``None``.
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
            For an unknown ``kind`` or the wrong number of axes.
        ImportError
            Without matplotlib.

        Examples
        --------
        >>> import ptc
        >>> r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0,
        ...                  plant=ptc.plants.dc_motor(), reference=ptc.references.polynomial([1.0]))
        >>> fig = r.plot(kind="control")
        >>> len(fig.axes)
        1
        """
        return plotting.plot(self, kind=kind, ax=ax, title=title, eps=eps, time_unit=time_unit)

    def to_pandas(self) -> Any:
        """Return the samples as a pandas DataFrame, one row per sample.

        Returns
        -------
        pandas.DataFrame
            Columns ``time``, ``x1..``, ``u1..``, ``v1..``, ``e1..``.

        Raises
        ------
        ImportError
            Without pandas.

        Examples
        --------
        >>> import ptc
        >>> r = ptc.simulate(ptc.examples.linear(), [0.0, 0.0, 0.0], 12.0,
        ...                  plant=ptc.plants.dc_motor(), reference=ptc.references.polynomial([1.0]))
        >>> list(r.to_pandas().columns)
        ['time', 'x1', 'x2', 'x3', 'u1', 'v1', 'e1', 'e2', 'e3']
        """
        try:
            import pandas as pd  # type: ignore[import-untyped,unused-ignore]
        except ImportError as e:  # pragma: no cover - depends on the venv
            raise ImportError(
                "to_pandas() needs pandas, which is not installed: pip install pandas (or the ptc[pandas] extra)"
            ) from e
        cols: dict[str, Any] = {"time": self.t}
        for name, arr in (("x", self.x), ("u", self.u), ("v", self.v), ("e", self.error)):
            for i in range(arr.shape[1]):
                cols[f"{name}{i + 1}"] = arr[:, i]
        return pd.DataFrame(cols)

    def __repr__(self) -> str:
        return (
            f"PlantSimulationResult(plant={self.plant!r}, mode={self.sim_mode!r}, samples={len(self)}, "
            f"max_abs_u={self.max_abs_u:g})"
        )
