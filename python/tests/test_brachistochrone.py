"""The brachistochrone in the three ODE forms reaches Dymos' t_f = 1.8016 s."""

import pathlib

import numpy as np
import pytest

import dymos_rs as dm
from brachistochrone import EXPR, T_F, BrachistochroneODE, problem

REPO = pathlib.Path(__file__).resolve().parents[2]


def final_time(p):
    return p.get_val("traj.phase0.timeseries.time")[-1, 0]


@pytest.mark.parametrize("tx", [dm.Radau(num_segments=10, order=3),
                                dm.GaussLobatto(num_segments=10, order=3)], ids=repr)
def test_expression_ode(tx):
    p, _ = problem(ode=EXPR, transcription=tx)
    assert not dm.run_problem(p)
    assert p.result.status == "optimal"
    assert abs(final_time(p) - T_F) < 1e-4
    # Exact Hessian: the expressions give second derivatives.
    assert p.result.hessian.startswith("exact")


@pytest.mark.parametrize("tx", [dm.Radau(num_segments=10, order=3),
                                dm.GaussLobatto(num_segments=10, order=3)], ids=repr)
def test_python_ode_class(tx):
    p, _ = problem(ode_class=BrachistochroneODE, transcription=tx)
    assert not dm.run_problem(p)
    assert abs(final_time(p) - T_F) < 1e-4


def test_python_ode_matches_expression_ode():
    """The same problem through both ODE forms: the same optimum, to the solver's tolerance."""
    a, _ = problem(ode=EXPR)
    b, _ = problem(ode_class=BrachistochroneODE)
    dm.run_problem(a)
    dm.run_problem(b)
    assert abs(final_time(a) - final_time(b)) < 1e-7


def test_problem_file():
    p = dm.load(REPO / "examples" / "problems" / "brachistochrone.toml")
    assert not dm.run_problem(p)
    assert abs(final_time(p) - T_F) < 1e-4
    # Overrides as `dymos run --set` takes them: a finer grid, the same answer.
    q = dm.load(REPO / "examples" / "problems" / "brachistochrone.toml",
                set=["phases.phase0.segments=20"])
    dm.run_problem(q)
    assert len(q.get_val("traj.phase0.timeseries.time")) == 2 * len(
        p.get_val("traj.phase0.timeseries.time"))
    assert abs(final_time(q) - T_F) < 1e-4


def test_solver_keywords():
    """optimizer, hessian, tol and max_iter reach the solver."""
    p, _ = problem(ode=EXPR)
    assert not dm.run_problem(p, optimizer="ripopt", hessian="lbfgs", tol=1e-7)
    assert p.result.solver == "ripopt"
    assert "limited-memory" in p.result.hessian
    assert abs(final_time(p) - T_F) < 1e-4
    q, _ = problem(ode=EXPR)
    assert dm.run_problem(q, max_iter=2, recovery=False)  # failed
    assert q.result.status == "iteration_limit"
    assert q.result.iterations == 2
