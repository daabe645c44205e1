"""Two linked phases with a trajectory parameter, and the cannonball problem file.

Closed form: a point mass launched from the ground at speed v0 in vacuum reaches the
range v0**2 / g at the optimal angle of 45 degrees, its apex at t = v0 sin(45 deg) / g.
"""

import math
import pathlib

import numpy as np

import dymos_rs as dm

REPO = pathlib.Path(__file__).resolve().parents[2]
V0, G = 100.0, 9.80665

FLIGHT = dm.ExprODE(
    inputs={"v": "m/s", "gam": "rad", "g": "m/s**2"},
    outputs=[
        ("rdot", "v * cos(gam)", "m/s"),
        ("hdot", "v * sin(gam)", "m/s"),
        ("vdot", "-g * sin(gam)", "m/s**2"),
        ("gamdot", "-g * cos(gam) / v", "rad/s"),
    ],
)


class FlightODE(dm.ODE):
    """The same equations as a numpy class (the descent uses this one)."""

    def setup(self):
        nn = self.options["num_nodes"]
        for name, units in (("v", "m/s"), ("gam", "rad"), ("g", "m/s**2")):
            self.add_input(name, shape=(nn,), units=units)
        for name, units in (("rdot", "m/s"), ("hdot", "m/s"), ("vdot", "m/s**2"),
                            ("gamdot", "rad/s")):
            self.add_output(name, shape=(nn,), units=units)

    def compute(self, inputs, outputs):
        v, gam, g = inputs["v"], inputs["gam"], inputs["g"]
        outputs["rdot"] = v * np.cos(gam)
        outputs["hdot"] = v * np.sin(gam)
        outputs["vdot"] = -g * np.sin(gam)
        outputs["gamdot"] = -g * np.cos(gam) / v


def add_states(phase, first):
    phase.add_state("r", rate_source="rdot", units="m", fix_initial=first)
    phase.add_state("h", rate_source="hdot", units="m", fix_initial=first, lower=0.0)
    phase.add_state("v", rate_source="vdot", units="m/s", fix_initial=first, lower=1.0)
    phase.add_state("gam", rate_source="gamdot", units="rad")


def test_two_phase_vacuum_range():
    p = dm.Problem()
    traj = p.model.add_subsystem("traj", dm.Trajectory())
    ascent = traj.add_phase("ascent", dm.Phase(ode=FLIGHT, transcription=dm.Radau(num_segments=5, order=3)))
    descent = traj.add_phase("descent", dm.Phase(ode_class=FlightODE,
                                                 transcription=dm.GaussLobatto(num_segments=5, order=3)))
    ascent.set_time_options(fix_initial=True, duration_bounds=(1.0, 100.0))
    descent.set_time_options(initial_bounds=(1.0, 100.0), duration_bounds=(1.0, 100.0))
    add_states(ascent, True)
    add_states(descent, False)
    ascent.add_boundary_constraint("gam", loc="final", equals=0.0)
    descent.add_boundary_constraint("h", loc="final", equals=0.0)
    descent.add_objective("r", loc="final", scaler=-1.0)
    traj.add_parameter("g", val=G, units="m/s**2", opt=False)
    traj.link_phases(["ascent", "descent"], vars=["*"])
    p.setup()
    apex = V0 * math.sin(math.pi / 4) / G
    ascent.set_time_val(initial=0.0, duration=apex)
    descent.set_time_val(initial=apex, duration=apex)
    for ph, (r, h, v, gam) in ((ascent, ([0, 500], [0, 250], [V0, 70], [0.8, 0])),
                               (descent, ([500, 1000], [250, 0], [70, V0], [0, -0.8]))):
        for name, vals in zip("r h v gam".split(), (r, h, v, gam)):
            ph.set_state_val(name, vals)
    assert not dm.run_problem(p)
    r_f = p.get_val("traj.descent.timeseries.r")[-1, 0]
    assert abs(r_f - V0**2 / G) < 1e-3 * V0**2 / G
    gam0 = p.get_val("traj.ascent.timeseries.gam")[0, 0]
    assert abs(gam0 - math.pi / 4) < 1e-3
    t_apex = p.get_val("traj.ascent.timeseries.time")[-1, 0]
    assert abs(t_apex - apex) < 1e-3 * apex
    # The linkage: the descent starts where the ascent ends.
    for s in ("time", "r", "h", "v", "gam"):
        a = p.get_val(f"traj.ascent.timeseries.{s}")[-1, 0]
        b = p.get_val(f"traj.descent.timeseries.{s}")[0, 0]
        assert abs(a - b) < 1e-6, s


def test_cannonball_problem_file():
    """Dymos' two-phase cannonball (drag in the 1976 atmosphere, a sizing system, linked
    phases and trajectory parameters) from its problem file: range 3183.25 m (Dymos, 1%)."""
    p = dm.load(REPO / "examples" / "problems" / "cannonball.toml")
    assert not dm.run_problem(p)
    r_f = p.get_val("traj.descent.timeseries.r")[-1, 0]
    assert abs(r_f - 3183.25) < 1e-2 * 3183.25
