"""dymos_rs: optimal control with Dymos' API on the Rust core of dymos-rs.

``import dymos_rs as dm``, then as in Dymos: ``dm.Trajectory``, ``dm.Phase(ode_class=...,
transcription=dm.Radau(num_segments=10, order=3))``, ``phase.add_state(...)``,
``dm.Problem``, ``p.setup()``, ``phase.set_state_val(...)``, ``dm.run_problem(p)``,
``p.get_val('traj.phase0.timeseries.x')``. The ODE is a :class:`ExprODE` (expressions,
compiled by the core), an :class:`ODE` subclass (numpy, vectorized over the nodes), or a
problem file read by :func:`load`. Errors of the core are :class:`DymosError`.
"""

from ._core import DymosError
from .expr import ExprODE, Table
from .ode import ODE
from .phase import Phase
from .problem import Problem, RunResult, load, run_problem
from .trajectory import Trajectory
from .transcriptions import (Birkhoff, ExplicitShooting, GaussLobatto, PicardShooting,
                             Radau)

__all__ = [
    "DymosError", "ODE", "ExprODE", "Phase", "Problem", "RunResult", "load", "run_problem",
    "Trajectory", "Table", "GaussLobatto", "Radau", "Birkhoff", "ExplicitShooting",
    "PicardShooting",
]
