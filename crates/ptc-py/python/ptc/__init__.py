"""ptc: predefined-time controllers for chains of integrators.

After D. Gómez-Gutiérrez, "On the design of non-autonomous fixed-time
controllers with a predefined upper bound of the settling time", Int. J.
Robust Nonlinear Control, 2020 (doi 10.1002/rnc.4976). The numerics are the
Rust crate ``ptc-core``; this package binds it with numpy in and out, every
value a float64.

Contents:

* :class:`TimeBaseGenerator`: the gain ``kappa(t)`` and the time scaling
  ``tau = phi(t)``;
* :func:`aux_coefficients`, :func:`q_matrix`, :func:`q_inverse`: the
  auxiliary system's ``a_i`` and transform ``Q``;
* the laws :class:`LinearLaw`, :class:`BasinLaw`, :class:`AldanaLopezLaw`,
  :class:`PythonLaw` (any callable ``f(z, kappa) -> float``; slow), and the
  laws of :mod:`ptc.laws` (:class:`BhatBernsteinLaw`, ...), all re-exported here;
* :class:`PredefinedTimeController` (Theorem 1) and
  :class:`AutonomousController`, with ``.control(t, x)`` and
  ``.diagnostics(t, x)``;
* :mod:`ptc.examples`: the paper's configurations; :mod:`ptc.design`: the
  design helpers (``eta``, the gain bound, the slack, choosing ``alpha``,
  and ``sampled``: the gain cap for a sampled loop with period ``h``);
* :func:`simulate` (one closed-loop run, continuous or sampled, giving a
  :class:`SimulationResult` with ``.plot()`` and ``.to_pandas()``, the
  samples also shaped like python-control's ``TimeResponseData``
  (``.time``, ``.states``, ``.inputs``, ``.outputs``), and for a sampled run stopped as diverged its :class:`Divergence`) and
  :func:`sweep` (many initial states in parallel, giving a
  :class:`SweepResult`, with every run's columns, every failure's reason
  and ``to_pandas()``; on a Dask cluster with ``client=``, see
  :mod:`ptc.parallel`); :func:`worst_case` (a global search for the
  slowest-settling initial state and disturbance); :mod:`ptc.disturbance`:
  the built-in disturbances and their seeded families.
* :mod:`ptc.plants` (linear ``(A, B)``, normal form, the worked examples'
  DC motor, pendulum and two-link arm) and :mod:`ptc.references` (what a
  tracking run follows): ``simulate(..., plant=, reference=)`` gives a
  :class:`PlantSimulationResult`; :mod:`ptc.control` (import it
  explicitly; needs python-control): the loop as a python-control I/O system.

The plant order ``n`` is chosen at run time, from 1 to :data:`N_MAX` (8).
Every object is picklable and has a repr that rebuilds it.
"""

from __future__ import annotations

from . import design, disturbance, examples, laws, parallel, plants, references
from ._ptc import (
    N_MAX,
    AldanaLopezLaw,
    AutonomousController,
    BasinLaw,
    Disturbance,
    LinearLaw,
    PredefinedTimeController,
    PythonLaw,
    TimeBaseGenerator,
    __version__,
    aux_coefficients,
    q_inverse,
    q_matrix,
)
from .divergence import Divergence
from .laws import *  # noqa: F403  (every law class of ptc.laws, listed in laws.__all__)
from .plant_result import PlantSimulationResult
from .simulation import SimulationResult, simulate
from .sweep_result import Failures, SweepResult
from .sweeps import sweep
from .trajectory import Trajectory
from .worst_case import WorstCase, worst_case

__all__ = [
    "N_MAX",
    "AldanaLopezLaw",
    "AutonomousController",
    "BasinLaw",
    "Disturbance",
    "Divergence",
    "Failures",
    "LinearLaw",
    "PlantSimulationResult",
    "PredefinedTimeController",
    "PythonLaw",
    "SimulationResult",
    "SweepResult",
    "TimeBaseGenerator",
    "Trajectory",
    "WorstCase",
    "__version__",
    "aux_coefficients",
    "design",
    "disturbance",
    "examples",
    "laws",
    "parallel",
    "plants",
    "q_inverse",
    "q_matrix",
    "references",
    "simulate",
    "sweep",
    "worst_case",
]
__all__ += laws.__all__
