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


@pytest.mark.parametrize("order", [1, 3])
def test_polynomial_control(order):
    """On the cycloid the wire's angle grows linearly in time (theta = omega t, closed
    form), so one polynomial of order 1 over the phase holds the optimal control: the same
    t_f, and a theta that is a straight line."""
    p = dm.Problem()
    traj = p.model.add_subsystem("traj", dm.Trajectory())
    phase = traj.add_phase("phase0", dm.Phase(ode=EXPR, transcription=dm.Radau(num_segments=10)))
    phase.set_time_options(fix_initial=True, duration_bounds=(0.5, 10.0))
    phase.add_state("x", rate_source="xdot", units="m", fix_initial=True, fix_final=True)
    phase.add_state("y", rate_source="ydot", units="m", fix_initial=True, fix_final=True)
    phase.add_state("v", rate_source="vdot", units="m/s", fix_initial=True)
    phase.add_control("theta", control_type="polynomial", order=order, units="deg",
                      lower=0.01, upper=179.9)
    phase.add_parameter("g", units="m/s**2", val=9.80665, opt=False)
    phase.add_objective("time", loc="final")
    p.setup()
    phase.set_time_val(initial=0.0, duration=2.0)
    phase.set_state_val("x", [0, 10])
    phase.set_state_val("y", [10, 5])
    phase.set_state_val("v", [0, 9.9])
    phase.set_polynomial_control_val("theta", [5, 100.5])
    assert not dm.run_problem(p)
    assert abs(final_time(p) - T_F) < 1e-4
    t = p.get_val("traj.phase0.timeseries.time")[:, 0]
    theta = p.get_val("traj.phase0.timeseries.theta")[:, 0]
    fit = np.polyfit(t, theta, 1)
    assert np.max(np.abs(np.polyval(fit, t) - theta)) < 0.05  # degrees
