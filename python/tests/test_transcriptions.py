"""The brachistochrone under the transcriptions beyond Radau and Gauss-Lobatto, built
from Python with Dymos 1.16's keyword names: t_f = 1.801603 s (the literature's answer).

Tolerances: Birkhoff and Picard at 25 / 10x10 nodes converge spectrally (1e-6, as the
Rust tests of the same grids); explicit shooting's 10 RK4 steps per segment leave a
discretization error of about 1e-5 (1e-4, as Rust's tests/suite/explicit_shooting.rs).
"""

import pytest

import dymos_rs as dm
from brachistochrone import EXPR, BrachistochroneODE, problem

T_F = 1.801603


def t_final(p):
    return p.get_val("traj.phase0.timeseries.time")[-1, 0]


@pytest.mark.parametrize("grid_type", ["cgl", "lgl"])
def test_birkhoff(grid_type):
    p, _ = problem(ode=EXPR, transcription=dm.Birkhoff(num_nodes=25, grid_type=grid_type))
    assert not dm.run_problem(p)
    assert abs(t_final(p) - T_F) < 1e-6
    assert len(p.get_val("traj.phase0.timeseries.time")) == 25


def test_explicit_shooting():
    tx = dm.ExplicitShooting(num_segments=10, order=3, num_steps_per_segment=10)
    p, _ = problem(ode=EXPR, transcription=tx, ends="final-constrained")
    assert not dm.run_problem(p)
    assert abs(t_final(p) - T_F) < 1e-4
    x = p.get_val("traj.phase0.timeseries.x")[:, 0]
    assert abs(x[-1] - 10.0) < 1e-6
    # The timeseries holds the step points of every segment: 10 x (10 + 1).
    assert len(x) == 110


@pytest.mark.parametrize("solver", ["newton", "gauss-seidel"])
def test_picard_shooting(solver):
    tx = dm.PicardShooting(num_segments=10, nodes_per_seg=10, ode_nonlinear_solver=solver)
    p, _ = problem(ode=EXPR, transcription=tx, ends="final-constrained")
    assert not dm.run_problem(p)
    assert abs(t_final(p) - T_F) < 1e-4


def test_picard_backward_with_a_python_ode():
    tx = dm.PicardShooting(num_segments=10, nodes_per_seg=10, grid_type="lgl",
                           solve_segments="backward")
    p, _ = problem(ode_class=BrachistochroneODE, transcription=tx, ends="initial-constrained")
    assert not dm.run_problem(p)
    assert abs(t_final(p) - T_F) < 1e-4


def test_solve_segments_on_radau():
    p, _ = problem(ode=EXPR, transcription=dm.Radau(num_segments=10, order=3,
                                                    solve_segments="forward"),
                   ends="final-constrained")
    assert not dm.run_problem(p)
    assert abs(t_final(p) - T_F) < 1e-4
    # The states are solved: far fewer design variables than the plain grid's.
    q, _ = problem(ode=EXPR, transcription=dm.Radau(num_segments=10, order=3))
    dm.run_problem(q)
    assert p.result.n_vars < q.result.n_vars / 2


def test_dymos_keywords_that_cannot_be_honoured_are_refused():
    with pytest.raises(NotImplementedError, match="fixed steps"):
        dm.ExplicitShooting(num_segments=3, method="DOP853")
    with pytest.raises(NotImplementedError, match="adaptive"):
        dm.ExplicitShooting(num_segments=3, atol=1e-9)
    with pytest.raises(ValueError, match="grid_type"):
        dm.Birkhoff(num_nodes=10, grid_type="lgr")
    with pytest.raises(TypeError, match="num_segments"):
        dm.Birkhoff(num_segments=2, num_nodes=10)
    with pytest.raises(ValueError, match="solve_segments"):
        dm.PicardShooting(solve_segments="sideways")
    with pytest.raises(ValueError, match="num_nodes"):
        dm.Birkhoff(num_nodes=1)
