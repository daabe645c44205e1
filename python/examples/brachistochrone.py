"""Dymos' brachistochrone with dymos_rs: the wire along which a bead slides from (0, 10) to
(10, 5) in the least time. The script of Dymos' quick start, with the import and the ODE's
base class changed (and no partials to write: complex step, colored per node).

    pip install ./python && python python/examples/brachistochrone.py
"""

import numpy as np

import dymos_rs as dm


class BrachistochroneODE(dm.ODE):
    def initialize(self):
        self.options.declare("num_nodes", types=int)

    def setup(self):
        nn = self.options["num_nodes"]
        self.add_input("v", val=np.zeros(nn), desc="velocity", units="m/s")
        self.add_input("g", val=9.80665 * np.ones(nn), desc="gravity", units="m/s**2")
        self.add_input("theta", val=np.zeros(nn), desc="angle of wire", units="rad")
        self.add_output("xdot", val=np.zeros(nn), desc="horizontal velocity", units="m/s")
        self.add_output("ydot", val=np.zeros(nn), desc="vertical velocity", units="m/s")
        self.add_output("vdot", val=np.zeros(nn), desc="acceleration", units="m/s**2")

    def compute(self, inputs, outputs):
        theta, g, v = inputs["theta"], inputs["g"], inputs["v"]
        outputs["vdot"] = g * np.cos(theta)
        outputs["xdot"] = v * np.sin(theta)
        outputs["ydot"] = -v * np.cos(theta)


p = dm.Problem()
traj = p.model.add_subsystem("traj", dm.Trajectory())
phase = dm.Phase(ode_class=BrachistochroneODE, transcription=dm.Radau(num_segments=10, order=3))
traj.add_phase("phase0", phase)

phase.set_time_options(fix_initial=True, duration_bounds=(0.5, 10.0), units="s")
phase.add_state("x", fix_initial=True, fix_final=True, rate_source="xdot", units="m")
phase.add_state("y", fix_initial=True, fix_final=True, rate_source="ydot", units="m")
phase.add_state("v", fix_initial=True, fix_final=False, rate_source="vdot", units="m/s")
phase.add_control("theta", units="deg", lower=0.01, upper=179.9,
                  continuity=True, rate_continuity=True)
phase.add_parameter("g", units="m/s**2", val=9.80665, opt=False)
phase.add_objective("time", loc="final")

p.setup()
phase.set_time_val(initial=0.0, duration=2.0)
phase.set_state_val("x", [0, 10])
phase.set_state_val("y", [10, 5])
phase.set_state_val("v", [0, 9.9])
phase.set_control_val("theta", [5, 100.5])

failed = dm.run_problem(p, simulate=True)

t = p.get_val("traj.phase0.timeseries.time")
x = p.get_val("traj.phase0.timeseries.x")
y = p.get_val("traj.phase0.timeseries.y")
print(f"{p.result.status} in {p.result.iterations} iterations: t_f = {t[-1, 0]:.4f} s "
      f"(Dymos: 1.8016 s), end at ({x[-1, 0]:.4f}, {y[-1, 0]:.4f})")
if failed:
    raise SystemExit(1)
