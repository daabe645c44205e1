"""Results read back as numpy arrays, with Dymos' paths, and the complex-step partials."""

import numpy as np

import dymos_rs as dm
from brachistochrone import EXPR, T_F, BrachistochroneODE, problem
from dymos_rs.ode import _PyOdeEvaluator

G = 9.80665


def test_timeseries_arrays():
    p, _ = problem(ode=EXPR)
    dm.run_problem(p, simulate=True)
    t = p.get_val("traj.phase0.timeseries.time")
    x, y, v = (p.get_val(f"traj.phase0.timeseries.{s}") for s in "xyv")
    theta = p.get_val("traj.phase0.timeseries.theta")
    assert isinstance(t, np.ndarray) and t.shape == (40, 1)  # 10 segments x 4 Radau nodes
    assert x.shape == y.shape == v.shape == theta.shape == (40, 1)
    assert np.all(np.diff(t[:, 0]) >= 0)
    # Boundary conditions of the problem.
    assert abs(x[0, 0]) < 1e-12 and abs(x[-1, 0] - 10) < 1e-9
    assert abs(y[0, 0] - 10) < 1e-12 and abs(y[-1, 0] - 5) < 1e-9
    # Energy: v^2 = 2 g (10 - y) along the exact solution (no friction); the collocated one
    # keeps it to the discretization error.
    assert np.max(np.abs(v[:, 0] ** 2 - 2 * G * (10 - y[:, 0]))) < 1e-3
    # Units: theta is a control in degrees, read in radians.
    rad = p.get_val("traj.phase0.timeseries.theta", units="rad")
    assert np.allclose(rad, np.radians(theta), rtol=1e-14)
    # Dymos' other paths.
    assert abs(p.get_val("traj.phase0.t_duration")[0] - T_F) < 1e-4
    assert p.get_val("traj.phase0.t_initial")[0] == 0.0
    assert p.get_val("traj.phase0.parameters:g")[0] == G
    # The whole timeseries as a dict, and the explicit simulation landing on the solution.
    ts = p.timeseries()
    assert list(ts)[0] == "phase0.time"
    assert np.array_equal(ts["phase0.x"], x[:, 0])
    sim = p.simulation()
    assert abs(sim["phase0.x"][-1] - 10) < 1e-3 and abs(sim["phase0.y"][-1] - 5) < 1e-3


def test_guesses_by_interp_and_samples():
    """phase.interp with set_val, and set_state_val at times, give the same start (and
    the same optimum) as the linear guesses."""
    p, phase = problem(ode=EXPR)
    p.set_val("traj.phase0.states:x", phase.interp("x", [0, 5, 10]))
    phase.set_state_val("y", [10, 7.5, 5], time_vals=[0.0, 1.0, 2.0])
    p.run_model()
    x0 = p.get_val("traj.phase0.timeseries.x")[:, 0]
    t0 = p.get_val("traj.phase0.timeseries.time")[:, 0]
    y0 = p.get_val("traj.phase0.timeseries.y")[:, 0]
    assert t0[0] == 0.0 and abs(t0[-1] - 2.0) < 1e-15
    assert np.allclose(x0, 5 * t0, atol=1e-12)  # the line from 0 to 10 over 2 s
    assert np.allclose(y0, 10 - 2.5 * t0, atol=1e-12)
    assert not dm.run_problem(p)
    assert abs(p.get_val("traj.phase0.timeseries.time")[-1, 0] - T_F) < 1e-4


def test_complex_step_partials_are_the_analytic_ones():
    """The per-node blocks from complex step equal the closed-form partials to rounding."""
    ev = _PyOdeEvaluator(BrachistochroneODE, {}, 5)
    rng = np.random.default_rng(1)
    v, g, th = rng.uniform(0.5, 9, 5), np.full(5, G), rng.uniform(0.1, 3, 5)
    x = np.concatenate([v, g, th])
    d = np.frombuffer(ev.partials(x.astype("<f8").tobytes()), dtype="<f8")
    blocks = dict(zip(ev.pairs, np.split(d, len(ev.pairs))))
    assert set(ev.pairs) == {("xdot", "v"), ("xdot", "theta"), ("ydot", "v"),
                             ("ydot", "theta"), ("vdot", "g"), ("vdot", "theta")}
    exact = {
        ("xdot", "v"): np.sin(th), ("xdot", "theta"): v * np.cos(th),
        ("ydot", "v"): -np.cos(th), ("ydot", "theta"): v * np.sin(th),
        ("vdot", "g"): np.cos(th), ("vdot", "theta"): -g * np.sin(th),
    }
    for k, want in exact.items():
        assert np.allclose(blocks[k], want, rtol=1e-14, atol=1e-15), k


def test_finite_difference_partials():
    class FdODE(BrachistochroneODE):
        def setup(self):
            super().setup()
            self._partials = []
            self.declare_partials("*", "*", method="fd")

    ev = _PyOdeEvaluator(FdODE, {}, 3)
    v, g, th = np.array([1.0, 2.0, 3.0]), np.full(3, G), np.array([0.3, 1.0, 2.0])
    d = np.frombuffer(ev.partials(np.concatenate([v, g, th]).tobytes()), dtype="<f8")
    blocks = dict(zip(ev.pairs, np.split(d, len(ev.pairs))))
    assert np.allclose(blocks[("xdot", "theta")], v * np.cos(th), rtol=1e-8)
    assert np.allclose(blocks[("xdot", "g")], 0.0, atol=1e-12)


class HandPartialsODE(BrachistochroneODE):
    """Dymos' BrachistochroneODE with its hand-written partials (OpenMDAO's rows/cols)."""

    def setup(self):
        super().setup()
        self._partials = []
        nn = self.options["num_nodes"]
        ar = np.arange(nn)
        for of, wrt in (("vdot", "g"), ("vdot", "theta"), ("xdot", "v"), ("xdot", "theta"),
                        ("ydot", "v"), ("ydot", "theta")):
            self.declare_partials(of=of, wrt=wrt, rows=ar, cols=ar)

    def compute_partials(self, inputs, partials):
        theta, g, v = inputs["theta"], inputs["g"], inputs["v"]
        partials["vdot", "g"] = np.cos(theta)
        partials["vdot", "theta"] = -g * np.sin(theta)
        partials["xdot", "v"] = np.sin(theta)
        partials["xdot", "theta"] = v * np.cos(theta)
        partials["ydot", "v"] = -np.cos(theta)
        partials["ydot", "theta"] = v * np.sin(theta)


def test_hand_written_partials():
    """compute_partials with rows/cols gives the same blocks as complex step, and solves."""
    x = np.concatenate([np.array([1.0, 2.0, 5.0]), np.full(3, G), np.array([0.3, 1.0, 2.5])])
    hand = _PyOdeEvaluator(HandPartialsODE, {}, 3)
    cs = _PyOdeEvaluator(BrachistochroneODE, {}, 3)
    assert set(hand.methods.values()) == {"exact"}
    dh = dict(zip(hand.pairs, np.split(np.frombuffer(hand.partials(x.tobytes())), 6)))
    dc = dict(zip(cs.pairs, np.split(np.frombuffer(cs.partials(x.tobytes())), 6)))
    for k in dc:
        assert np.allclose(dh[k], dc[k], rtol=1e-14, atol=1e-15), k
    p, _ = problem(ode_class=HandPartialsODE)
    assert not dm.run_problem(p)
    assert abs(p.get_val("traj.phase0.timeseries.time")[-1, 0] - T_F) < 1e-4


def test_partials_coupling_nodes_are_refused():
    class Coupled(HandPartialsODE):
        def setup(self):
            super().setup()
            nn = self.options["num_nodes"]
            self.declare_partials("xdot", "v", rows=np.arange(nn), cols=(np.arange(nn) + 1) % nn)

    ev = _PyOdeEvaluator(Coupled, {}, 3)
    x = np.concatenate([np.ones(3), np.full(3, G), np.ones(3)])
    import pytest
    with pytest.raises(ValueError, match="couple different nodes"):
        ev.partials(x.tobytes())
