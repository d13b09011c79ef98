"""The result of :func:`ptc.sweep`: :class:`SweepResult` (one entry per run)
and its failures, :class:`Failures`.
"""

from __future__ import annotations

from collections.abc import Sequence
from typing import Any, overload

import numpy as np
import numpy.typing as npt

from ._types import _Array

__all__ = ["Failures", "SweepResult"]


class Failures(Sequence[str]):
    """Every failed run of a sweep, in input order: a sequence of messages (``str``).

    The compact rows behind it are arrays: :attr:`run_index` (the run's row
    in the result), :attr:`kind` (the reason's name, see :attr:`kinds`) and
    :attr:`t` (when it failed; NaN when the simulator gave no time). The first
    10 messages are the simulator's own; the others are made on access from
    the rows (``"x0 = [...]: <kind> at t = ..."``), so that a sweep with
    millions of failures holds 24 bytes per failure, not a string. Compares
    equal to a list of the same messages.

    Parameters
    ----------
    data : dict
        The sweep's columns (built by :func:`sweep`, not by hand).

    Examples
    --------
    >>> import ptc
    >>> s = ptc.sweep(ptc.examples.linear(), [[1.0, 0.0, 0.0], [1e300, 0.0, 0.0]], 12.0)
    >>> len(s.failures), s.failures == list(s.failures)
    (1, True)
    """

    #: Every reason a run can fail with, in the order of their codes.
    kinds: list[str]
    #: The failed runs' rows in the result, shape ``(n_failed,)``.
    run_index: npt.NDArray[np.int64]
    #: The failed runs' time of failure, shape ``(n_failed,)``.
    t: _Array

    def __init__(self, data: dict[str, Any]) -> None:
        self._messages = list(data["failures"])
        self.kinds = list(data["failure_kinds"])
        self.run_index = np.asarray(data["failed_index"]).astype(np.int64)
        self._codes = np.asarray(data["failed_kind"]).astype(np.int64)
        self.t = np.asarray(data["failed_t"], dtype=np.float64)
        self._x0 = data["x0"]

    @property
    def kind(self) -> list[str]:
        """Each failed run's reason, e.g. ``"too_many_steps"`` (a list of ``n_failed`` str)."""
        return [self.kinds[c] for c in self._codes]

    def counts(self) -> dict[str, int]:
        """Count the failed runs by reason.

        Returns
        -------
        dict of str to int
            How many runs failed with each reason that occurred.

        Examples
        --------
        >>> import ptc
        >>> s = ptc.sweep(ptc.examples.linear(), [[1.0, 0.0, 0.0]], 12.0)
        >>> s.failures.counts()
        {}
        """
        codes, counts = np.unique(self._codes, return_counts=True)
        return {self.kinds[int(c)]: int(k) for c, k in zip(codes, counts)}

    def __len__(self) -> int:
        return int(self.run_index.shape[0])

    def _message(self, i: int) -> str:
        if i < len(self._messages):
            return str(self._messages[i])
        x0 = [float(v) for v in self._x0[self.run_index[i]]]
        return f"x0 = {x0}: {self.kinds[self._codes[i]]} at t = {float(self.t[i]):g}"

    @overload
    def __getitem__(self, i: int) -> str: ...
    @overload
    def __getitem__(self, i: slice) -> list[str]: ...
    def __getitem__(self, i: int | slice) -> str | list[str]:
        if isinstance(i, slice):
            return [self._message(j) for j in range(*i.indices(len(self)))]
        n = len(self)
        if not -n <= i < n:
            raise IndexError(f"failure {i} out of range ({n} failures)")
        return self._message(i % n)

    def __eq__(self, other: object) -> bool:
        if isinstance(other, (Failures, list, tuple)):
            return len(self) == len(other) and all(a == b for a, b in zip(self, other))
        return NotImplemented

    __hash__ = None  # type: ignore[assignment]

    def __repr__(self) -> str:
        return f"Failures({len(self)}: {self.counts()})"


class SweepResult:
    """The result of :func:`sweep`, one entry per run in input order.

    A sweep over several scenarios runs every initial state under each:
    scenario ``s``, state ``i`` is run ``s * m + i``.

    * ``x0``: the initial states, shape ``(runs, n)``;
    * ``settle``: their settling times for ``eps`` (NaN: not settled within
      the run, or the run failed), shape ``(runs,)``;
    * ``settle_at``: ``{threshold: settling times}`` for ``eps`` and every
      ``settle_eps`` (arrays as ``settle``);
    * ``max_abs_u``, ``max_kappa``: each run's ``max |u|`` and largest gain
      ``kappa``; ``final_norm``: its ``||x(t_end)||_2`` (scaled, no overflow)
      (NaN for a run that failed; a diverged sampled run's are up to the
      divergence);
    * ``max_settle``: the empirical least UBST (the largest settling time),
      ``argmax``: the state attaining it, ``slack``: ``ubst - max_settle``;
    * ``unsettled``: runs that did not settle; ``n_failed``: how many runs
      failed (every one), ``failures``: every failed run's reason
      (:class:`Failures`: messages, with ``.run_index``, ``.kind``, ``.t`` and
      ``.counts()``); ``rhs_evals``: total work;
    * ``scenario``: each run's scenario index, shape ``(runs,)``, and
      ``scenarios``: what each scenario was (``disturbance``, ``h``,
      ``noise``, ``u_sat``);
    * ``note``: why fewer threads than requested ran (at most
      ``min(4 x cores, states)``), or ``None``.

    :meth:`to_pandas` gives one row per run.

    Parameters
    ----------
    data : dict
        The sweep's columns (built by :func:`sweep`, not by hand).

    Examples
    --------
    >>> import ptc
    >>> s = ptc.sweep(ptc.examples.linear(), ptc.examples.LINEAR_X0, 12.0, ubst=10.0)
    >>> s.settle.shape, s.n_failed, s.slack > 0
    ((3,), 0, True)
    """

    x0: _Array
    settle: _Array
    max_settle: float | None
    argmax: _Array | None
    slack: float | None
    unsettled: int
    failures: Failures
    n_failed: int
    note: str | None
    rhs_evals: int
    eps: float
    ubst: float | None
    settle_at: dict[float, _Array]
    max_abs_u: _Array
    max_kappa: _Array
    final_norm: _Array
    scenario: npt.NDArray[np.int64]
    scenarios: list[dict[str, Any]]

    def __init__(self, data: dict[str, Any]) -> None:
        self.x0 = data["x0"]
        self.settle = data["settle"]
        self.max_settle = data["max_settle"]
        self.argmax = data["argmax"]
        self.slack = data["slack"]
        self.unsettled = int(data["unsettled"])
        self.failures = Failures(data)
        self.n_failed = int(data["n_failed"])
        self.note = data["note"]
        self.rhs_evals = int(data["rhs_evals"])
        self.eps = float(data["eps"])
        self.ubst = data["ubst"]
        self.settle_at = {float(e): data["settle_at"][k] for k, e in enumerate(data["settle_eps"])}
        self.max_abs_u = data["max_abs_u"]
        self.max_kappa = data["max_kappa"]
        self.final_norm = data["final_norm"]
        runs = len(self.settle)
        self.scenario = np.asarray(data.get("scenario", np.zeros(runs, dtype=np.int64)), dtype=np.int64)
        self.scenarios = list(data.get("scenarios", [{}]))

    def to_pandas(self) -> Any:
        """Return the sweep as a pandas DataFrame, one row per run.

        Needs pandas (``pip install pandas``, or the ``ptc[pandas]`` extra).

        Returns
        -------
        pandas.DataFrame
            Columns ``x1`` ... ``xn``, ``settle``, ``settle@<eps>`` for each
            threshold, ``max_abs_u``, ``max_kappa``, ``final_norm``, ``failure``
            (the reason, or ``None``), ``scenario`` and, for a sweep over several
            scenarios, the scenario's ``disturbance`` (repr), ``h``, ``noise`` and
            ``u_sat``.

        Raises
        ------
        ImportError
            Without pandas.

        Examples
        --------
        >>> import ptc
        >>> df = ptc.sweep(ptc.examples.linear(), ptc.examples.LINEAR_X0, 12.0).to_pandas()
        >>> len(df), list(df.columns[:4])
        (3, ['x1', 'x2', 'x3', 'settle'])
        """
        try:
            import pandas as pd  # type: ignore[import-untyped,unused-ignore]
        except ImportError as e:  # pragma: no cover - depends on the venv
            raise ImportError(
                "to_pandas() needs pandas, which is not installed: "
                "pip install pandas (or the ptc[pandas] extra)"
            ) from e
        cols: dict[str, Any] = {}
        for i in range(self.x0.shape[1]):
            cols[f"x{i + 1}"] = self.x0[:, i]
        cols["settle"] = self.settle
        for threshold, v in self.settle_at.items():
            cols[f"settle@{threshold:g}"] = v
        cols.update(max_abs_u=self.max_abs_u, max_kappa=self.max_kappa, final_norm=self.final_norm)
        failure: list[str | None] = [None] * len(self.settle)
        for i, k in zip(self.failures.run_index, self.failures.kind):
            failure[int(i)] = k
        cols["failure"] = failure
        cols["scenario"] = self.scenario
        if len(self.scenarios) > 1:
            for key in ("disturbance", "h", "noise", "u_sat"):
                vals = [self.scenarios[int(s)].get(key) for s in self.scenario]
                cols[key] = [repr(v) if key == "disturbance" else v for v in vals]
        return pd.DataFrame(cols)

    def __repr__(self) -> str:
        return (
            f"SweepResult(runs={len(self.settle)}, eps={self.eps:g}, max_settle={self.max_settle}, "
            f"slack={self.slack}, unsettled={self.unsettled}, failures={self.n_failed})"
        )
