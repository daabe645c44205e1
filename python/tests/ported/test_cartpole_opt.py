"""Dymos' cart-pole swing-up (dymos/examples/cart_pole/test/test_cartpole_opt.py, Dymos
1.16), ported by hand as a new user would: the import changed, the ODE written as
expressions (the equations of Dymos' CartPoleDynamics.compute, g = 9.81), the driver lines
dropped. Every other line is Dymos'; the changes are marked ``# PORT:``.

Known answer (Dymos' test): the integral of f^2 over the 2 s swing-up, 58.8839489745 N^2 s,
to 1e-3 relative.
"""
import unittest

import numpy as np

# PORT: `import openmdao.api as om` dropped; `import dymos as dm` -> dymos_rs.
import dymos_rs as dm

# PORT: CartPoleDynamics (an om.ExplicitComponent with hand-written partials) as
# expressions: the same equations, exact derivatives from the core.
CartPoleDynamics = dm.ExprODE(
    inputs={"m_cart": "kg", "m_pole": "kg", "l_pole": "m", "theta": "rad",
            "theta_dot": "rad/s", "f": "N"},
    constants={"g": 9.81},
    outputs=[
        {"name": "det", "local": True,
         "expr": "m_pole * l_pole * cos(theta)**2 - l_pole * (m_cart + m_pole)"},
        ("x_dotdot", "(-m_pole * l_pole * g * sin(theta) * cos(theta) - l_pole * (f + m_pole * l_pole * theta_dot**2 * sin(theta))) / det", "m/s**2"),
        ("theta_dotdot", "((m_cart + m_pole) * g * sin(theta) + cos(theta) * (f + m_pole * l_pole * theta_dot**2 * sin(theta))) / det", "rad/s**2"),
        ("e_dot", "f**2", "N**2"),
    ],
)


class TestCartPoleOptimization(unittest.TestCase):
    # PORT: @require_pyoptsparse(optimizer="SNOPT") and @use_tempdirs dropped (the
    # suite's conftest runs every test in a temporary directory).
    def test_optimization(self):

        p = dm.Problem()  # PORT: om.Problem() -> dm.Problem()

        # --- instantiate trajectory and phase, setup transcription ---
        traj = dm.Trajectory()
        p.model.add_subsystem("traj", traj)
        phase = dm.Phase(
            transcription=dm.GaussLobatto(num_segments=40, order=3, compressed=True, solve_segments=False),
            ode_class=CartPoleDynamics,
        )
        # NOTE: set solve_segments=True to do solver-based shooting
        traj.add_phase("phase", phase)

        # --- set state and control variables ---
        phase.set_time_options(fix_initial=True, fix_duration=True, duration_val=2.0, units="s")
        # declare state variables. You can also set lower/upper bounds and scalings here.
        phase.add_state("x", fix_initial=True, lower=-2, upper=2, rate_source="x_dot", shape=(1,), ref=1, defect_ref=1, units="m")
        phase.add_state("x_dot", fix_initial=True, rate_source="x_dotdot", shape=(1,), ref=1, defect_ref=1, units="m/s")
        phase.add_state("theta", fix_initial=True, rate_source="theta_dot", shape=(1,), ref=1, defect_ref=1, units="rad")
        phase.add_state("theta_dot", fix_initial=True, rate_source="theta_dotdot", shape=(1,), ref=1, defect_ref=1, units="rad/s")
        phase.add_state(
            "energy", fix_initial=True, rate_source="e_dot", shape=(1,), ref=1, defect_ref=1, units="N**2*s"
        )  # integration of force**2. This does not have the energy unit, but I call it "energy" anyway.

        # declare control inputs
        phase.add_control("f", fix_initial=False, rate_continuity=False, lower=-20, upper=20, shape=(1,), ref=0.01, units="N")

        # add cart-pole parameters (set static_target=True because these params are not time-depencent)
        # PORT: opt=False added. Dymos' add_parameter defaults to opt=True, so the script
        # as written also optimizes the masses and the pole length; from this guess our
        # solver then finds the NLP's better (and meaningless) optimum: masses -> 0,
        # energy -> 3e-12 N^2 s. Dymos' 58.88 is a local optimum its driver stops at.
        phase.add_parameter("m_cart", val=1.0, units="kg", static_target=True, opt=False)
        phase.add_parameter("m_pole", val=0.3, units="kg", static_target=True, opt=False)
        phase.add_parameter("l_pole", val=0.5, units="m", static_target=True, opt=False)

        # --- set terminal constraint ---
        # alternatively, you can impose those by setting `fix_final=True` in phase.add_state()
        phase.add_boundary_constraint("x", loc="final", equals=1, ref=1.0, units="m")  # final horizontal displacement
        phase.add_boundary_constraint("theta", loc="final", equals=np.pi, ref=1.0, units="rad")  # final pole angle
        phase.add_boundary_constraint("x_dot", loc="final", equals=0, ref=1.0, units="m/s")  # 0 velocity at the and
        phase.add_boundary_constraint("theta_dot", loc="final", equals=0, ref=1.0, units="rad/s")  # 0 angular velocity at the end
        phase.add_boundary_constraint("f", loc="final", equals=0, ref=1.0, units="N")  # 0 force at the end

        # --- set objective function ---
        # we minimize the integral of force**2.
        phase.add_objective("energy", loc="final", ref=1.0)

        # PORT: the pyOptSparseDriver / IPOPT settings and declare_coloring dropped
        # (dymos_rs colors and solves by itself; settings go to run_problem by keyword).

        p.setup(check=False)

        # --- set initial guess ---
        # The initial condition of cart-pole (i.e., state values at time 0) is set here
        # because we set `fix_initial=True` when declaring the states.
        phase.set_time_val(initial=0.0)  # set initial time to 0.
        phase.set_state_val('x', vals=[0, 1, 1], time_vals=[0, 1, 2], units='m')
        phase.set_state_val('x_dot', vals=[0, 0.1, 0], time_vals=[0, 1, 2], units='m/s')
        phase.set_state_val('theta', vals=[0, np.pi/2, np.pi], time_vals=[0, 1, 2], units='rad')
        phase.set_state_val('theta_dot', vals=[0, 1, 0], time_vals=[0, 1, 2], units='rad/s')
        phase.set_state_val('energy', vals=[0, 30, 60], time_vals=[0, 1, 2])
        phase.set_control_val('f', vals=[3, -1, 0], time_vals=[0, 1, 2], units='N')

        # --- run optimization ---
        dm.run_problem(p, run_driver=True, simulate=False, simulate_kwargs={"method": "Radau", "times_per_seg": 10})

        # --- check outputs ---
        # objective value
        obj = p.get_val("traj.phase.states:energy", units="N**2*s")[-1]
        # PORT: assert_near_equal(obj, 58.8839489745, tolerance=1e-3) written out.
        self.assertLess(abs(obj - 58.8839489745) / 58.8839489745, 1e-3)


if __name__ == "___main__":
    unittest.main()
