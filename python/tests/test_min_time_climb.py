"""Bryson's supersonic minimum time to climb (the paper's section III.A, Dymos'
min_time_climb example) with an expression ODE and the repository's tables: the 1976
standard atmosphere (Akima) and the engines' maximum thrust (natural cubic, OpenMDAO's
'cubic'), read from the CSV files the Rust problem reads.

Known answer (known-answers.md): t_f = 318-327 s (the paper about 321 s; Dymos 1.15.1 on
this data 325.26 s on Gauss-Lobatto 15x3, 324.65 s on Radau 50x3; the spread comes from the
interpolation). The same problem posed by the problem file must give the same optimum.
"""

import pathlib

import numpy as np

import dymos_rs as dm

REPO = pathlib.Path(__file__).resolve().parents[2]
ATM = REPO / "crates" / "dymos-components" / "data" / "us1976_atmosphere_dymos.csv"
THRUST = REPO / "crates" / "dymos-problems" / "data" / "min_time_climb" / "max_thrust_dymos_table.csv"


def climb_ode():
    """Atmosphere and thrust from tables; Dymos' smooth fits of Bryson's aero data."""
    return dm.ExprODE(
        inputs={"h": "m", "v": "m/s", "gam": "rad", "m": "kg", "alpha": "rad"},
        constants={"S": 49.2386, "isp": 1600.0, "g0": 9.80665, "ft": 0.3048,
                   "lbf": 4.4482216152605, "slug_ft3": 515.3788183931962},
        tables={
            "temp_table": dm.Table.from_csv(ATM, ["alt_ft"], "temp_degR", method="akima"),
            "rho_table": dm.Table.from_csv(ATM, ["alt_ft"], "rho_slug_per_ft3", method="akima"),
            "thrust_table": dm.Table.from_csv_wide(THRUST, method="natural-cubic"),
        },
        outputs=[
            {"name": "rho", "expr": "rho_table(h / ft) * slug_ft3", "local": True},
            {"name": "sos", "expr": "sqrt(1.4 * 1716.49 * temp_table(h / ft)) * ft", "local": True},
            ("mach", "v / sos", None),
            {"name": "CLa", "local": True, "expr": "where(mach < 1.15, 3.44 + 1 - tanh((mach - 1) / 0.06)**2, 3.44 + 1 - tanh(0.15 / 0.06)**2 - (mach - 1.15) * 0.96 / 0.63)"},
            {"name": "CD0", "local": True, "expr": "where(mach < 1.15, 0.013 + 0.0144 * (1 + tanh((mach - 0.98) / 0.06)), 0.013 + 0.0144 * (1 + tanh(0.17 / 0.06)) - 0.011 * (mach - 1.15))"},
            {"name": "kappa", "local": True, "expr": "where(mach < 1.15, 0.54 + 0.15 * (1 + tanh((mach - 0.9) / 0.06)), 0.54 + 0.15 * (1 + tanh(0.25 / 0.06)) + 0.14 * (mach - 1.15))"},
            {"name": "q", "expr": "0.5 * rho * v**2", "local": True},
            ("f_lift", "q * S * CLa * alpha", "N"),
            ("f_drag", "q * S * (CD0 + kappa * CLa * alpha**2)", "N"),
            ("thrust", "thrust_table(h / ft, mach) * lbf", "N"),
            ("r_dot", "v * cos(gam)", "m/s"),
            ("h_dot", "v * sin(gam)", "m/s"),
            ("v_dot", "(thrust * cos(alpha) - f_drag) / m - g0 * sin(gam)", "m/s**2"),
            ("gam_dot", "(thrust * sin(alpha) + f_lift) / (m * v) - g0 * cos(gam) / v", "rad/s"),
            ("m_dot", "-thrust / (g0 * isp)", "kg/s"),
        ],
    )


def climb_problem(transcription):
    """The phase of Dymos' example (its options and scaling, its guess)."""
    p = dm.Problem()
    traj = p.model.add_subsystem("traj", dm.Trajectory())
    phase = traj.add_phase("phase0", dm.Phase(ode=climb_ode(), transcription=transcription))
    phase.set_time_options(fix_initial=True, duration_bounds=(50, 400), duration_ref=100.0)
    for name, rate, units, lo, hi, ref in (("r", "r_dot", "m", 0, 1e6, 1e3),
                                           ("h", "h_dot", "m", 0, 20000, 1e3),
                                           ("v", "v_dot", "m/s", 10, None, 1e2),
                                           ("gam", "gam_dot", "rad", -1.5, 1.5, 1.0),
                                           ("m", "m_dot", "kg", 10, 1e5, 1e3)):
        phase.add_state(name, fix_initial=True, lower=lo, upper=hi, ref=ref, defect_ref=ref,
                        rate_source=rate, units=units)
    phase.add_control("alpha", units="deg", lower=-8.0, upper=8.0, continuity=True,
                      rate_continuity=True)
    phase.add_boundary_constraint("h", loc="final", equals=20000, scaler=1.0e-3)
    phase.add_boundary_constraint("mach", loc="final", equals=1.0)
    phase.add_boundary_constraint("gam", loc="final", equals=0.0)
    phase.add_path_constraint(name="h", lower=100.0, upper=20000, ref=20000)
    phase.add_path_constraint(name="mach", lower=0.1, upper=1.8)
    phase.add_objective("time", loc="final", ref=1.0)
    p.setup()
    phase.set_time_val(initial=0.0, duration=350.0)
    phase.set_state_val("r", [0.0, 111319.54])
    phase.set_state_val("h", [100.0, 20000.0])
    phase.set_state_val("v", [135.964, 283.159])
    phase.set_state_val("gam", [0.0, 0.0])
    phase.set_state_val("m", [19030.468, 16841.431])
    phase.set_control_val("alpha", [0.0, 0.0])
    return p


def test_min_time_climb_with_tables():
    p = climb_problem(dm.GaussLobatto(num_segments=15, order=3))
    assert not dm.run_problem(p)
    t = p.get_val("traj.phase0.timeseries.time")[:, 0]
    assert 318.0 < t[-1] < 327.0, t[-1]
    # The final conditions, and the path constraints at every node.
    h, mach = (p.get_val(f"traj.phase0.timeseries.{n}")[:, 0] for n in ("h", "mach"))
    gam = p.get_val("traj.phase0.timeseries.gam", units="deg")[:, 0]
    assert abs(h[-1] - 20000.0) < 1e-6 * 20000.0
    assert abs(mach[-1] - 1.0) < 1e-6 and abs(gam[-1]) < 1e-5
    assert np.all((mach > 0.1 - 1e-6) & (mach < 1.8 + 1e-6))
    assert np.all((h > 100.0 - 1e-3) & (h < 20000.0 + 1e-3))
    # The same problem from the problem file (the same tables and expressions, posed by
    # the file reader): the same optimum, to the solver's tolerance.
    q = dm.load(REPO / "examples" / "problems" / "min_time_climb.toml")
    assert not dm.run_problem(q)
    assert abs(q.get_val("traj.phase0.timeseries.time")[-1, 0] - t[-1]) < 1e-5 * t[-1]


def test_table_from_arrays():
    """A table from numpy arrays is the grid's interpolant: linear in 2-D reproduces a
    bilinear function exactly, at and between the grid points (closed form)."""
    x, y = np.array([0.0, 1.0, 3.0]), np.array([-1.0, 2.0])
    f = lambda a, b: 2.0 + 3.0 * a - b + 0.5 * a * b  # noqa: E731
    tab = dm.Table([x, y], f(x[:, None], y[None, :]), method="slinear")
    ode = dm.ExprODE(inputs={"a": None}, tables={"f": tab},
                     outputs=["adot = 1", "z = f(a, 0.5)"])
    p = dm.Problem()
    traj = p.model.add_subsystem("traj", dm.Trajectory())
    ph = traj.add_phase("p", dm.Phase(ode=ode, transcription=dm.Radau(num_segments=2, order=3)))
    ph.set_time_options(fix_initial=True, fix_duration=True)
    ph.add_state("a", rate_source="adot", fix_initial=True)
    ph.add_objective("time")
    p.setup()
    ph.set_time_val(initial=0.0, duration=3.0)
    ph.set_state_val("a", [0.0, 3.0])
    p.run_model()
    a = p.get_val("traj.p.timeseries.a")[:, 0]
    z = p.get_val("traj.p.timeseries.z")[:, 0]
    np.testing.assert_allclose(z, f(a, 0.5), rtol=0, atol=1e-12)


def test_table_errors():
    import pytest
    with pytest.raises(ValueError, match="shape"):
        dm.Table([[0.0, 1.0]], [1.0, 2.0, 3.0])
    with pytest.raises(ValueError, match="method"):
        dm.Table([[0.0, 1.0]], [1.0, 2.0], method="spline")
    ode = dm.ExprODE(inputs={"a": None}, outputs=["adot = f(a)"],
                     tables={"f": dm.Table.from_csv(REPO / "no-such.csv", ["x"], "y")})
    with pytest.raises(dm.DymosError, match="no-such.csv"):
        traj = dm.Trajectory()
        ph = traj.add_phase("p", dm.Phase(ode=ode, transcription=dm.Radau(num_segments=2)))
        ph.add_state("a", rate_source="adot")
        dm.Problem(traj).setup()
