"""Dymos (from PyPI) peers of the six cases of issue 17, posed as a Dymos user poses them
from Dymos' own examples, with the options and scaling of the matching `dymos run` problem
(dymos-rs' built-ins follow Dymos' examples; where the examples' scaling differs, ours is
used so that the NLP is the same): brachistochrone (Radau 10x3, 50x3, Gauss-Lobatto
10x3), the length-constrained brachistochrone (Radau 50x3 uncompressed, Dymos'
`ArcLengthComp`, S <= 11.4), the minimum-time climb (Dymos' `MinTimeClimbODE`, GL 15x3 and
Radau 50x3).

Driver: `ScipyOptimizeDriver(optimizer='SLSQP', tol=1e-8, maxiter=500)` with
`declare_coloring()` (the driver a pip user has: IPOPT needs pyOptSparse, which is not on
PyPI, and cyipopt has no OpenMDAO driver). Whole time inside the process: building the
model, `setup`, `final_setup`, `run_driver` (with the total coloring); reports off.

Prints one JSON line per repeat. Usage: python dymos_peers.py CASE [REPEATS]
"""
import json
import os
import sys
import tempfile
import time
import warnings
from contextlib import redirect_stdout

os.environ.setdefault("OPENMDAO_REPORTS", "0")
warnings.filterwarnings("ignore")

import numpy as np  # noqa: E402
import openmdao.api as om  # noqa: E402
import dymos as dm  # noqa: E402
from dymos.examples.brachistochrone.brachistochrone_ode import BrachistochroneODE  # noqa: E402
from dymos.examples.length_constrained_brachistochrone.arc_length_comp import ArcLengthComp  # noqa: E402
from dymos.examples.min_time_climb.min_time_climb_ode import MinTimeClimbODE  # noqa: E402


def driver():
    d = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-8, maxiter=500)
    d.options["disp"] = False
    d.declare_coloring()
    return d


def brachistochrone(tx, length=False):
    p = om.Problem(model=om.Group(), reports=False)
    p.driver = driver()
    traj = dm.Trajectory()
    phase = dm.Phase(ode_class=BrachistochroneODE, transcription=tx)
    traj.add_phase("phase0", phase)
    p.model.add_subsystem("traj", traj)
    phase.set_time_options(fix_initial=True, duration_bounds=(0.5, 10))
    phase.add_state("x", units="m", rate_source="xdot", fix_initial=True, fix_final=True)
    phase.add_state("y", units="m", rate_source="ydot", fix_initial=True, fix_final=True)
    phase.add_state("v", units="m/s", rate_source="vdot", fix_initial=True)
    phase.add_control("theta", units="deg", lower=0.01, upper=179.9,
                      continuity=True, rate_continuity=True)
    phase.add_parameter("g", units="m/s**2", opt=False, val=9.80665)
    phase.add_objective("time", loc="final", scaler=1)
    if length:
        p.model.add_subsystem("arc_length_comp", ArcLengthComp(num_nodes=tx.grid_data.num_nodes))
        p.model.connect("traj.phase0.timeseries.theta", "arc_length_comp.theta")
        p.model.connect("traj.phase0.timeseries.x", "arc_length_comp.x")
        p.model.add_constraint("arc_length_comp.S", upper=11.4, ref=1)
    p.setup()
    phase.set_time_val(initial=0.0, duration=2.0)
    phase.set_state_val("x", [0, 10])
    phase.set_state_val("y", [10, 5])
    phase.set_state_val("v", [0, 9.9])
    phase.set_control_val("theta", [5, 100.5])
    phase.set_parameter_val("g", 9.80665)
    return p, "traj.phase0.timeseries.time"


def climb(tx):
    p = om.Problem(model=om.Group(), reports=False)
    p.driver = driver()
    traj = dm.Trajectory()
    phase = dm.Phase(ode_class=MinTimeClimbODE, transcription=tx)
    traj.add_phase("phase0", phase)
    p.model.add_subsystem("traj", traj)
    phase.set_time_options(fix_initial=True, duration_bounds=(50, 400), duration_ref=100.0)
    for name, lo, hi, ref, src in [
        ("r", 0.0, 1e6, 1e3, "flight_dynamics.r_dot"),
        ("h", 0.0, 20000.0, 1e3, "flight_dynamics.h_dot"),
        ("v", 10.0, None, 1e2, "flight_dynamics.v_dot"),
        ("gam", -1.5, 1.5, 1.0, "flight_dynamics.gam_dot"),
        ("m", 10.0, 1e5, 1e3, "prop.m_dot"),
    ]:
        units = {"r": "m", "h": "m", "v": "m/s", "gam": "rad", "m": "kg"}[name]
        targets = [] if name == "r" else [name]
        phase.add_state(name, fix_initial=True, lower=lo, upper=hi, ref=ref, defect_ref=ref,
                        units=units, rate_source=src, targets=targets)
    phase.add_control("alpha", units="deg", lower=-8.0, upper=8.0, continuity=True,
                      rate_continuity=True, targets=["alpha"])
    phase.add_parameter("S", val=49.2386, units="m**2", opt=False, targets=["S"])
    phase.add_parameter("Isp", val=1600.0, units="s", opt=False, targets=["Isp"])
    phase.add_parameter("throttle", val=1.0, opt=False, targets=["throttle"])
    phase.add_boundary_constraint("h", loc="final", equals=20000, ref=1.0e3)
    phase.add_boundary_constraint("aero.mach", loc="final", equals=1.0)
    phase.add_boundary_constraint("gam", loc="final", equals=0.0)
    phase.add_path_constraint(name="h", lower=100.0, upper=20000, ref=20000)
    phase.add_path_constraint(name="aero.mach", lower=0.1, upper=1.8)
    phase.add_objective("time", loc="final", ref=1.0)
    p.model.linear_solver = om.DirectSolver()
    p.setup()
    phase.set_time_val(initial=0.0, duration=350.0)
    phase.set_state_val("r", [0.0, 111319.54])
    phase.set_state_val("h", [100.0, 20000.0])
    phase.set_state_val("v", [135.964, 283.159])
    phase.set_state_val("gam", [0.0, 0.0])
    phase.set_state_val("m", [19030.468, 16841.431])
    phase.set_control_val("alpha", [0.0, 0.0])
    return p, "traj.phase0.timeseries.time"


CASES = {
    "brach-radau-10": lambda: brachistochrone(dm.Radau(num_segments=10, order=3, compressed=True)),
    "brach-radau-50": lambda: brachistochrone(dm.Radau(num_segments=50, order=3, compressed=True)),
    "brach-gl-10": lambda: brachistochrone(dm.GaussLobatto(num_segments=10, order=3, compressed=True)),
    "lcb-radau-50": lambda: brachistochrone(dm.Radau(num_segments=50, order=3, compressed=False),
                                            length=True),
    "climb-gl-15": lambda: climb(dm.GaussLobatto(num_segments=15, order=3, compressed=True)),
    "climb-radau-50": lambda: climb(dm.Radau(num_segments=50, order=3, compressed=True)),
}


def solve(case):
    cwd = os.getcwd()
    with tempfile.TemporaryDirectory() as d:
        os.chdir(d)  # OpenMDAO writes its coloring files under the working directory
        try:
            t0 = time.perf_counter()
            p, tname = CASES[case]()
            p.final_setup()
            t1 = time.perf_counter()
            with open(os.devnull, "w") as null, redirect_stdout(null):
                failed = p.run_driver()
            elapsed = time.perf_counter() - t0
        finally:
            os.chdir(cwd)
    return {
        "case": case,
        "time_s": elapsed,
        "setup_s": t1 - t0,
        "iterations": int(p.driver.iter_count),
        "success": bool(getattr(failed, "success", not failed)),
        "objective": float(np.asarray(p.get_val(tname))[-1, 0]),
        "dymos": dm.__version__,
        "openmdao": __import__("openmdao").__version__,
    }


if __name__ == "__main__":
    case = sys.argv[1] if len(sys.argv) > 1 else "brach-radau-10"
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    for _ in range(repeats):
        print(json.dumps(solve(case)), flush=True)
