"""run_problem's recording, restart= and make_plots=; units= in get_val/set_val and the
guesses; per-phase targets of a trajectory parameter."""

import math
import pathlib
import sqlite3

import numpy as np
import pytest

import dymos_rs as dm
from brachistochrone import EXPR, T_F, problem


def test_restart_from_the_recording_of_another_grid():
    """Dymos' pattern: a run records dymos_solution.db; a second problem (a finer
    Gauss-Lobatto grid) restarts from it and, starting at the solution, needs far fewer
    iterations than from the linear guess."""
    a, _ = problem(ode=EXPR)
    assert not dm.run_problem(a)
    assert pathlib.Path("dymos_solution.db").stat().st_size > 0
    cold, _ = problem(ode=EXPR, transcription=dm.GaussLobatto(num_segments=20, order=3))
    assert not dm.run_problem(cold, solution_record_file=None)
    warm, _ = problem(ode=EXPR, transcription=dm.GaussLobatto(num_segments=20, order=3))
    assert not dm.run_problem(warm, restart="dymos_solution.db", solution_record_file="b.db")
    assert abs(warm.get_val("traj.phase0.timeseries.time")[-1, 0] - T_F) < 1e-4
    assert warm.result.iterations < cold.result.iterations / 2, (
        warm.result.iterations, cold.result.iterations)


def test_restart_errors_name_the_file():
    p, _ = problem(ode=EXPR)
    with pytest.raises(dm.DymosError, match="missing.db"):
        dm.run_problem(p, restart="missing.db")
    with pytest.raises(TypeError, match="restart"):
        dm.run_problem(p, restart=42)


def test_recording_holds_the_final_case_and_simulation():
    p, _ = problem(ode=EXPR)
    dm.run_problem(p, simulate=True, solution_record_file="sol.db")
    with sqlite3.connect("sol.db") as db:
        tables = {r[0] for r in db.execute("select name from sqlite_master where type='table'")}
    assert tables, "an empty recording"
    assert p.simulation()["phase0.x"][-1] == pytest.approx(10.0, abs=1e-3)


def test_make_plots_writes_every_timeseries_variable():
    p, _ = problem(ode=EXPR)
    dm.run_problem(p, make_plots=True, plot_dir="myplots", solution_record_file=None)
    for var in ("x", "y", "v", "theta"):
        for ext, magic in (("png", b"\x89PNG"), ("svg", b"<svg")):
            f = pathlib.Path("myplots") / f"phase0_{var}.{ext}"
            files = list(pathlib.Path("myplots").glob(f"*{var}.{ext}"))
            assert files, f"no plot of {var} ({ext}) in {sorted(pathlib.Path('myplots').iterdir())}"
            head = files[0].read_bytes()[:400]
            assert magic in head, f
    assert len(p.result.plots) >= 8


def test_units_in_get_val_and_set_val():
    """Factors are the definitions: 1 ft = 0.3048 m, 1 deg = pi/180 rad, 1 ms = 1e-3 s."""
    p, phase = problem(ode=EXPR)
    p.set_val("traj.phase0.t_duration", 1500.0, units="ms")
    assert p.get_val("traj.phase0.t_duration")[0] == pytest.approx(1.5, rel=1e-15)
    assert p.get_val("traj.phase0.t_duration", units="ms")[0] == pytest.approx(1500.0, rel=1e-15)
    x = p.get_val("traj.phase0.states:x")
    np.testing.assert_allclose(p.get_val("traj.phase0.states:x", units="ft"), x / 0.3048,
                               rtol=1e-14)
    # Guesses in other units: the state in feet, the control in radians, the time in ms.
    phase.set_state_val("y", [10 / 0.3048, 5 / 0.3048], units="ft")
    phase.set_control_val("theta", [0.1, 1.7], units="rad")
    phase.set_time_val(initial=0.0, duration=1800.0, units="ms")
    y = p.get_val("traj.phase0.states:y")
    assert y[0] == pytest.approx(10.0, rel=1e-14) and y[-1] == pytest.approx(5.0, rel=1e-14)
    th = p.get_val("traj.phase0.controls:theta")
    assert th[0] == pytest.approx(math.degrees(0.1), rel=1e-14)
    assert p.get_val("traj.phase0.t_duration")[0] == pytest.approx(1.8, rel=1e-15)
    p.set_val("traj.phase0.parameters:g", 32.174048556430446, units="ft/s**2")
    assert p.get_val("traj.phase0.parameters:g")[0] == pytest.approx(9.80665, rel=1e-14)
    with pytest.raises(dm.DymosError):
        p.get_val("traj.phase0.states:x", units="s")


def _fall(input_name):
    """x' = v, v' = -a with the acceleration read from the input `input_name`."""
    return dm.ExprODE(inputs={"v": "m/s", input_name: "m/s**2"},
                      outputs=[("xdot", "v", "m/s"), ("vdot", f"-{input_name}", "m/s**2")])


def test_per_phase_parameter_targets():
    """One trajectory parameter g feeding differently named ODE inputs in two phases
    (Dymos' targets={'phase': [...]}), optimized so that the fall from rest reaches
    v = -19.6133 m/s after 1 + 1 s: g = 9.80665 (closed form v(T) = -g T; collocation is
    exact for this linear v)."""
    p = dm.Problem()
    traj = p.model.add_subsystem("traj", dm.Trajectory())
    tx = dm.Radau(num_segments=2, order=3)
    a = traj.add_phase("a", dm.Phase(ode=_fall("g_a"), transcription=tx))
    b = traj.add_phase("b", dm.Phase(ode=_fall("grav"), transcription=tx))
    for ph, t0 in ((a, 0.0), (b, 1.0)):
        ph.set_time_options(fix_initial=True, fix_duration=True)
        ph.add_state("x", rate_source="xdot", units="m", fix_initial=ph is a)
        ph.add_state("v", rate_source="vdot", units="m/s", fix_initial=ph is a)
    b.add_boundary_constraint("v", loc="final", equals=-2 * 9.80665)
    b.add_objective("time", loc="final")
    traj.add_parameter("g", val=5.0, units="m/s**2", opt=True, lower=0.0, upper=100.0,
                       targets={"a": ["g_a"], "b": ["grav"]})
    traj.link_phases(["a", "b"], vars=["x", "v"])
    p.setup()
    for ph, t0 in ((a, 0.0), (b, 1.0)):
        ph.set_time_val(initial=t0, duration=1.0)
        ph.set_state_val("x", [0.0, 0.0])
        ph.set_state_val("v", [0.0, 0.0])
    assert not dm.run_problem(p, solution_record_file=None)
    assert p.get_val("traj.parameters:g")[0] == pytest.approx(9.80665, rel=1e-8)
    # Both phases read it: the speed at the linkage is -g * 1 s.
    assert p.get_val("traj.a.timeseries.v")[-1, 0] == pytest.approx(-9.80665, rel=1e-8)
    assert p.get_val("traj.b.timeseries.x")[-1, 0] == pytest.approx(-0.5 * 9.80665 * 4, rel=1e-8)


def test_per_phase_targets_errors():
    traj = dm.Trajectory()
    traj.add_phase("a", dm.Phase(ode=_fall("g"), transcription=dm.Radau(num_segments=2)))
    traj.add_parameter("g", val=1.0, targets={"nope": ["g"]})
    with pytest.raises(ValueError, match="nope"):
        traj._spec()


def test_constraint_units():
    """A boundary constraint in feet (Dymos' units= of a constraint): the end point
    x = 10 m given as 10 / 0.3048 ft reaches the same t_f = 1.8016 s."""
    p, phase = problem(ode=EXPR, ends="final-constrained", build=False)
    phase._boundary = [b for b in phase._boundary if b[0] != "x"]
    phase.add_boundary_constraint("x", loc="final", equals=10 / 0.3048, units="ft")
    p.setup()
    phase.set_time_val(initial=0.0, duration=2.0)
    for name, vals in (("x", [0, 10]), ("y", [10, 5]), ("v", [0, 9.9])):
        phase.set_state_val(name, vals)
    phase.set_control_val("theta", [5, 100.5])
    assert not dm.run_problem(p, solution_record_file=None)
    assert abs(p.get_val("traj.phase0.timeseries.time")[-1, 0] - T_F) < 1e-4
    assert p.get_val("traj.phase0.timeseries.x")[-1, 0] == pytest.approx(10.0, abs=1e-8)
