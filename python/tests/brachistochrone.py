"""The brachistochrone posed three ways (shared by the tests).

Known answer (Dymos' example and its literature): t_f = 1.8016 s for the bead from (0, 10)
to (10, 5) under g = 9.80665 m/s^2.
"""

import numpy as np

import dymos_rs as dm

T_F = 1.8016

EXPR = dm.ExprODE(
    inputs={"v": "m/s", "theta": "rad", "g": "m/s**2"},
    outputs=[
        ("xdot", "v * sin(theta)", "m/s"),
        ("ydot", "-v * cos(theta)", "m/s"),
        ("vdot", "g * cos(theta)", "m/s**2"),
    ],
)


class BrachistochroneODE(dm.ODE):
    """Dymos' BrachistochroneODE, vectorized over the nodes with numpy."""

    def initialize(self):
        self.options.declare("num_nodes", types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("v", val=np.zeros(nn), units="m/s")
        self.add_input("g", val=9.80665 * np.ones(nn), units="m/s**2")
        self.add_input("theta", val=np.zeros(nn), units="rad")
        self.add_output("xdot", val=np.zeros(nn), units="m/s")
        self.add_output("ydot", val=np.zeros(nn), units="m/s")
        self.add_output("vdot", val=np.zeros(nn), units="m/s**2")
        self.declare_partials(["xdot", "ydot"], ["v", "theta"])
        self.declare_partials("vdot", ["g", "theta"])

    def compute(self, inputs, outputs):
        theta, g, v = inputs["theta"], inputs["g"], inputs["v"]
        outputs["vdot"] = g * np.cos(theta)
        outputs["xdot"] = v * np.sin(theta)
        outputs["ydot"] = -v * np.cos(theta)


def problem(ode=None, transcription=None, ode_class=None, ends="fixed", build=True):
    """Set up and guess the brachistochrone with the given ODE (not solved). ``ends``:
    ``'fixed'`` (fix_initial/fix_final), ``'final-constrained'`` (the end point by final
    boundary constraints, for shooting forward) or ``'initial-constrained'`` (the start by
    initial boundary constraints, for solving backward). ``build=False``: the problem before
    ``setup()``, without guesses."""
    p = dm.Problem()
    traj = p.model.add_subsystem("traj", dm.Trajectory())
    tx = transcription or dm.Radau(num_segments=10, order=3)
    phase = traj.add_phase("phase0", dm.Phase(ode=ode, ode_class=ode_class, transcription=tx))
    phase.set_time_options(fix_initial=True, duration_bounds=(0.5, 10.0), units="s")
    first = ends != "initial-constrained"
    phase.add_state("x", rate_source="xdot", units="m", fix_initial=first, fix_final=ends != "final-constrained")
    phase.add_state("y", rate_source="ydot", units="m", fix_initial=first, fix_final=ends != "final-constrained")
    phase.add_state("v", rate_source="vdot", units="m/s", fix_initial=first)
    if ends == "final-constrained":
        phase.add_boundary_constraint("x", loc="final", equals=10.0)
        phase.add_boundary_constraint("y", loc="final", equals=5.0)
    elif ends == "initial-constrained":
        for name, val in (("x", 0.0), ("y", 10.0), ("v", 0.0)):
            phase.add_boundary_constraint(name, loc="initial", equals=val)
    phase.add_control("theta", units="deg", lower=0.01, upper=179.9)
    phase.add_parameter("g", units="m/s**2", val=9.80665, opt=False)
    phase.add_objective("time", loc="final")
    if not build:
        return p, phase
    p.setup()
    phase.set_time_val(initial=0.0, duration=2.0)
    phase.set_state_val("x", [0, 10])
    phase.set_state_val("y", [10, 5])
    phase.set_state_val("v", [0, 9.9])
    phase.set_control_val("theta", [5, 100.5])
    return p, phase
