"""The brachistochrone (Radau 10x3) and the minimum-time climb (GL 15x3) through the
Python package in each ODE form, against our Rust API (`dymos run`) and Dymos from PyPI
(ScipyOptimizeDriver SLSQP), interleaved, median of N rounds.

    /tmp/venv-py/bin/pip install ./python dymos
    /tmp/venv-py/bin/python python/benches/side_by_side.py target/release/dymos 7 [--climb]

Each Python case is timed in this process from building the problem to the end of the
solve (imports and one warm-up run excluded; no recording, no simulation); the Rust case
is `dymos run <problem> --no-files --no-coloring-cache --json -`'s own `time_s.total`
(set-up, coloring and solve inside the process; its process wall time is printed too).
The ratios of one interleaved run are what counts (the machine is shared).
"""

import json
import os
import pathlib
import statistics
import subprocess
import sys
import time

import numpy as np

HERE = pathlib.Path(__file__).resolve().parent
REPO = HERE.parents[1]
sys.path.insert(0, str(HERE.parent / "tests"))

import dymos_rs as dm  # noqa: E402
from brachistochrone import EXPR, BrachistochroneODE, problem  # noqa: E402


def ours_brach(form):
    t0 = time.perf_counter()
    if form == "file":
        p = dm.load(REPO / "examples" / "problems" / "brachistochrone.toml")
    else:
        p, _ = problem(ode=EXPR) if form == "expr" else problem(ode_class=BrachistochroneODE)
    failed = dm.run_problem(p, solution_record_file=None)
    dt = time.perf_counter() - t0
    return dt, p.get_val("traj.phase0.timeseries.time")[-1, 0], failed, p.result.iterations


def ours_climb(form):
    from test_min_time_climb import climb_problem
    t0 = time.perf_counter()
    if form == "file":
        p = dm.load(REPO / "examples" / "problems" / "min_time_climb.toml")
    else:
        p = climb_problem(dm.GaussLobatto(num_segments=15, order=3))
    failed = dm.run_problem(p, solution_record_file=None)
    dt = time.perf_counter() - t0
    return dt, p.get_val("traj.phase0.timeseries.time")[-1, 0], failed, p.result.iterations


def rust(binary, name):
    t0 = time.perf_counter()
    out = subprocess.run([binary, "run", name, "--no-files", "--no-coloring-cache", "--json", "-", "-q"],
                         capture_output=True, text=True, check=True).stdout
    wall = time.perf_counter() - t0
    d = json.loads(out)
    return d["time_s"]["total"], d["objective"], d["status"] != "optimal", d["iterations"], wall


def dymos_brach():
    import openmdao.api as om
    import dymos
    from dymos.examples.brachistochrone.brachistochrone_ode import BrachistochroneODE as ODE
    t0 = time.perf_counter()
    p = om.Problem(model=om.Group())
    p.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-9, maxiter=500, disp=False)
    p.driver.declare_coloring()
    traj = p.model.add_subsystem("traj", dymos.Trajectory())
    ph = traj.add_phase("phase0", dymos.Phase(ode_class=ODE,
                                              transcription=dymos.Radau(num_segments=10, order=3)))
    ph.set_time_options(fix_initial=True, duration_bounds=(0.5, 10.0), units="s")
    ph.add_state("x", fix_initial=True, fix_final=True)
    ph.add_state("y", fix_initial=True, fix_final=True)
    ph.add_state("v", fix_initial=True)
    ph.add_control("theta", units="deg", lower=0.01, upper=179.9)
    ph.add_parameter("g", units="m/s**2", val=9.80665, opt=False)
    ph.add_objective("time", loc="final")
    p.setup()
    ph.set_time_val(initial=0.0, duration=2.0)
    ph.set_state_val("x", [0, 10])
    ph.set_state_val("y", [10, 5])
    ph.set_state_val("v", [0, 9.9])
    ph.set_control_val("theta", [5, 100.5])
    dymos.run_problem(p)
    dt = time.perf_counter() - t0
    # Dymos 1.15.1's run_problem returns the problem, not `failed`: the driver's flag.
    failed = bool(getattr(p.driver, "fail", False))
    return dt, p.get_val("traj.phase0.timeseries.time")[-1, 0], failed, p.driver.iter_count


def dymos_climb():
    import openmdao.api as om
    import dymos
    from dymos.examples.min_time_climb.min_time_climb_ode import MinTimeClimbODE
    t0 = time.perf_counter()
    p = om.Problem(model=om.Group())
    p.driver = om.ScipyOptimizeDriver(optimizer="SLSQP", tol=1e-6, maxiter=500, disp=False)
    p.driver.declare_coloring()
    traj = p.model.add_subsystem("traj", dymos.Trajectory())
    ph = traj.add_phase("phase0", dymos.Phase(ode_class=MinTimeClimbODE,
                                              transcription=dymos.GaussLobatto(num_segments=15, order=3)))
    ph.set_time_options(fix_initial=True, duration_bounds=(50, 400), duration_ref=100.0)
    for name, src, units, lo, hi, ref in (("r", "flight_dynamics.r_dot", "m", 0, 1e6, 1e3),
                                          ("h", "flight_dynamics.h_dot", "m", 0, 20000, 1e3),
                                          ("v", "flight_dynamics.v_dot", "m/s", 10, None, 1e2),
                                          ("gam", "flight_dynamics.gam_dot", "rad", -1.5, 1.5, 1.0),
                                          ("m", "prop.m_dot", "kg", 10, 1e5, 1e3)):
        ph.add_state(name, fix_initial=True, lower=lo, upper=hi, ref=ref, defect_ref=ref,
                     units=units, rate_source=src)
    ph.add_control("alpha", units="deg", lower=-8.0, upper=8.0, rate_continuity=True)
    ph.add_parameter("S", val=49.2386, units="m**2", opt=False, targets=["S"])
    ph.add_parameter("Isp", val=1600.0, units="s", opt=False, targets=["Isp"])
    ph.add_parameter("throttle", val=1.0, opt=False, targets=["throttle"])
    ph.add_boundary_constraint("h", loc="final", equals=20000, scaler=1.0e-3)
    ph.add_boundary_constraint("aero.mach", loc="final", equals=1.0)
    ph.add_boundary_constraint("gam", loc="final", equals=0.0)
    ph.add_path_constraint(name="h", lower=100.0, upper=20000, ref=20000)
    ph.add_path_constraint(name="aero.mach", lower=0.1, upper=1.8)
    ph.add_objective("time", loc="final", ref=1.0)
    p.model.linear_solver = om.DirectSolver()
    p.setup()
    ph.set_time_val(initial=0.0, duration=350.0)
    ph.set_state_val("r", [0.0, 111319.54])
    ph.set_state_val("h", [100.0, 20000.0])
    ph.set_state_val("v", [135.964, 283.159])
    ph.set_state_val("gam", [0.0, 0.0])
    ph.set_state_val("m", [19030.468, 16841.431])
    ph.set_control_val("alpha", [0.0, 0.0])
    dymos.run_problem(p)
    dt = time.perf_counter() - t0
    # Dymos 1.15.1's run_problem returns the problem, not `failed`: the driver's flag.
    failed = bool(getattr(p.driver, "fail", False))
    return dt, p.get_val("traj.phase0.timeseries.time")[-1, 0], failed, p.driver.iter_count


def main():
    binary, rounds = os.path.abspath(sys.argv[1]), int(sys.argv[2])
    climb = "--climb" in sys.argv
    no_dymos = "--no-dymos" in sys.argv
    cases = {
        "brachistochrone: Rust API (dymos run)": lambda: rust(binary, "brachistochrone"),
        "brachistochrone: Rust, the problem file (dymos run file.toml)": lambda: rust(
            binary, str(REPO / "examples" / "problems" / "brachistochrone.toml")),
        "brachistochrone: dymos_rs ExprODE": lambda: ours_brach("expr"),
        "brachistochrone: dymos_rs numpy ODE class": lambda: ours_brach("class"),
        "brachistochrone: dymos_rs problem file": lambda: ours_brach("file"),
    }
    if not no_dymos:
        cases["brachistochrone: Dymos (PyPI) SLSQP"] = dymos_brach
    if climb:
        cases["min-time-climb: Rust API (dymos run)"] = lambda: rust(binary, "min-time-climb")
        cases["min-time-climb: Rust, the problem file (dymos run file.toml)"] = lambda: rust(
            binary, str(REPO / "examples" / "problems" / "min_time_climb.toml"))
        cases["min-time-climb: dymos_rs ExprODE + tables"] = lambda: ours_climb("expr")
        cases["min-time-climb: dymos_rs problem file"] = lambda: ours_climb("file")
        if not no_dymos:
            cases["min-time-climb: Dymos (PyPI) SLSQP"] = dymos_climb
    cwd = os.getcwd()
    os.chdir(os.environ.get("TMPDIR", "/tmp"))  # Dymos writes its recordings and reports
    try:
        times = {k: [] for k in cases}
        info = {}
        for f in cases.values():  # warm-up (imports, first-touch), not timed
            f()
        for r in range(rounds):
            for k, f in cases.items():
                res = f()
                times[k].append(res[0])
                info[k] = res
    finally:
        os.chdir(cwd)
    print(json.dumps({k: times[k] for k in cases}))
    print(f"load average at the end: {os.getloadavg()}")
    base = {}
    for k in cases:
        prob = k.split(":")[0]
        med = statistics.median(times[k])
        if "Rust API" in k:  # the built-in problem with its native Rust ODE
            base[prob] = med
        res = info[k]
        extra = f", process wall {res[4]:.3f} s" if len(res) > 4 else ""
        print(f"{k:62s} median {med:.4f} s (min {min(times[k]):.4f}, max {max(times[k]):.4f}) "
              f"x{med / base[prob]:.2f} of Rust; t_f {res[1]:.4f}, failed={res[2]}, "
              f"{res[3]} it.{extra}")


if __name__ == "__main__":
    main()
