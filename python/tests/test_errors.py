"""Bad input is an exception naming what is wrong; an exception in the user's compute stops
the solve with that exception."""

import traceback

import numpy as np
import pytest

import dymos_rs as dm
from brachistochrone import EXPR, BrachistochroneODE, problem


def new_phase():
    p = dm.Problem()
    traj = p.model.add_subsystem("traj", dm.Trajectory())
    return p, traj.add_phase("phase0", dm.Phase(ode=EXPR, transcription=dm.Radau(num_segments=5)))


def test_unknown_keyword_is_a_type_error():
    _, phase = new_phase()
    with pytest.raises(TypeError, match="fix_intial"):
        phase.add_state("x", rate_source="xdot", fix_intial=True)
    with pytest.raises(TypeError, match="num_segs"):
        dm.Radau(num_segs=10)
    p, _ = problem(ode=EXPR)
    with pytest.raises(TypeError, match="maxiter"):
        dm.run_problem(p, maxiter=3)


def test_bad_option_values_name_the_option():
    p, _ = problem(ode=EXPR)
    with pytest.raises(ValueError, match="hessian"):
        dm.run_problem(p, hessian="bfgs")
    with pytest.raises(dm.DymosError, match="unknown NLP solver 'snopt'"):
        dm.run_problem(p, optimizer="snopt")
    with pytest.raises(dm.DymosError, match="not_an_option"):
        dm.run_problem(p, options={"not_an_option": 3})
    _, phase = new_phase()
    with pytest.raises(ValueError, match="loc must be 'initial' or 'final'"):
        phase.add_boundary_constraint("x", loc="end", equals=10.0)


def test_core_errors_carry_the_rust_message():
    """An unknown rate source is refused at set-up with the core's message: the phase, the
    state, the option and what the ODE has."""
    p, phase = new_phase()
    phase.add_state("x", rate_source="xdott", fix_initial=True)
    phase.add_control("theta", units="deg")
    phase.add_objective("time")
    with pytest.raises(dm.DymosError) as e:
        p.setup()
    msg = str(e.value)
    assert "phase 'phase0'" in msg and "'x'" in msg and "xdott" in msg
    assert "ODE outputs: xdot, ydot, vdot" in msg


def test_unknown_variable():
    p, phase = problem(ode=EXPR)
    with pytest.raises(dm.DymosError, match="variable 'z'.*guess one of: x, y, v, theta"):
        phase.set_state_val("z", [0, 1])
    with pytest.raises(dm.DymosError, match="variable 'nope': is not in the timeseries"):
        p.get_val("traj.phase0.timeseries.nope")
    with pytest.raises(KeyError, match="trajectory's name"):
        p.get_val("trajectory.phase0.timeseries.x")


class Boom(RuntimeError):
    """The user's own exception type."""


class FailingODE(BrachistochroneODE):
    """Raises on its 31st evaluation, in the middle of the solve."""

    calls = 0

    def compute(self, inputs, outputs):
        FailingODE.calls += 1
        if FailingODE.calls == 31:
            raise Boom("the ODE gave up")
        super().compute(inputs, outputs)


def test_exception_in_compute_stops_the_solve_with_that_exception():
    FailingODE.calls = 0
    p, _ = problem(ode_class=FailingODE)
    with pytest.raises(Boom, match="the ODE gave up") as e:
        dm.run_problem(p)
    # The traceback reaches the user's compute, and the solve stopped there: no evaluation
    # after the failing one called Python again.
    frames = [f.name for f in traceback.extract_tb(e.value.__traceback__)]
    assert frames[-1] == "compute"
    assert FailingODE.calls == 31
    # The problem is usable afterwards: the next solve runs to the optimum.
    FailingODE.calls = 1000
    assert not dm.run_problem(p)


def test_ode_class_errors():
    class NoNodes(dm.ODE):
        def setup(self):
            self.add_input("v", val=1.0)
            self.add_output("xdot", shape=(self.options["num_nodes"],))

        def compute(self, inputs, outputs):
            outputs["xdot"] = inputs["v"]

    with pytest.raises(ValueError, match="'v' has shape .* without the node dimension"):
        dm.Phase(ode_class=NoNodes)
    with pytest.raises(TypeError, match="ODE class itself"):
        dm.Phase(ode_class=BrachistochroneODE())
