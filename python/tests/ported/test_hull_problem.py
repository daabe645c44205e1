"""Dymos' Hull problem (dymos/examples/hull_problem/test/test_hull_problem.py, Dymos 1.16),
ported by hand as a new user would: the import changed, the ODE's base class changed, the
driver lines dropped. Every other line is Dymos'; the changes are marked ``# PORT:``.

The problem (Hull, "Optimal Control Theory for Applications", 2003): minimize
c x(tf)^2 / 2 + integral of u^2 / 2 with x' = u constant (a parameter), x(0) = 1.5, tf = 5;
closed form x(tf) = x0 - c x0 tf / (1 + c tf), u = -c x0 / (1 + c tf). Dymos checks both to
1e-4 under its four transcriptions; so do we.
"""
import unittest

import numpy as np

# PORT: `from openmdao.api import Problem, Group, pyOptSparseDriver` and the pyoptsparse
# requirement dropped; the classes come from dymos_rs.
import dymos_rs as dm
from dymos_rs import Trajectory, GaussLobatto, Phase, Radau, ExplicitShooting, PicardShooting
from dymos_rs import Problem

c = 5


# PORT: the ODE file (hull_ode.py) inlined; `om.ExplicitComponent` -> `dm.ODE`.
class HullProblemODE(dm.ODE):

    def initialize(self):
        self.options.declare('num_nodes', types=int)

    def setup(self):
        nn = self.options['num_nodes']

        self.add_input('u', val=np.zeros(nn), desc='control', units='1/s')

        self.add_output('L', val=np.zeros(nn), desc='Lagrangian', units='1/s')

        # Setup partials
        self.declare_partials(of='L', wrt='u', rows=np.arange(nn), cols=np.arange(nn))

    def compute(self, inputs, outputs, discrete_inputs=None, discrete_outputs=None):
        u = inputs['u']

        outputs['L'] = 0.5 * u ** 2

    def compute_partials(self, inputs, partials, discrete_inputs=None):
        u = inputs['u']
        partials['L', 'u'] = u


class TestHull(unittest.TestCase):

    @staticmethod
    def make_problem(transcription):
        # PORT: `Problem(model=Group())` -> `Problem()`; the pyOptSparseDriver / IPOPT
        # settings dropped (dymos_rs solves with its own interior-point backend; settings
        # go to run_problem by keyword).
        p = Problem()

        traj = p.model.add_subsystem('traj', Trajectory())
        phase0 = traj.add_phase('phase', Phase(ode_class=HullProblemODE,
                                               transcription=transcription))
        phase0.set_time_options(fix_initial=True, fix_duration=True)
        phase0.add_state('x', fix_initial=True, fix_final=False, rate_source='u')
        phase0.add_state('xL', fix_initial=True, fix_final=False, rate_source='L')
        phase0.add_parameter('u', opt=True, targets=['u'], units='1/s')
        phase0.add_timeseries_output('u')

        phase0.add_objective(f'J = {c}*x**2/2 + xL')

        p.setup(check=True)

        phase0.set_state_val('x', [1.5, 1])
        phase0.set_state_val('xL', [0, 1])
        phase0.set_time_val(initial=0.0, duration=5.0)
        phase0.set_parameter_val('u', 0.8)
        return p

    @staticmethod
    def solution(x0, td):

        xf = x0 - c * x0 * td / (1 + c * td)
        uf = -c * x0 / (1 + c * td)

        return xf, uf

    def check(self, p):
        # PORT: openmdao's assert_near_equal (relative error) written out.
        xf, uf = self.solution(1.5, 5)
        x = p.get_val('traj.phase.timeseries.x')[-1]
        u = p.get_val('traj.phase.timeseries.u')[-1]
        self.assertLess(abs(x - xf).max() / abs(xf), 1e-4)
        self.assertLess(abs(u - uf).max() / abs(uf), 1e-4)

    def test_hull_gauss_lobatto(self):
        p = self.make_problem(transcription=GaussLobatto(num_segments=30, order=3))
        dm.run_problem(p, simulate=True)
        self.check(p)

    def test_hull_radau(self):
        p = self.make_problem(transcription=Radau(num_segments=30, order=3))
        dm.run_problem(p, simulate=True)
        self.check(p)

    def test_hull_shooting(self):
        p = self.make_problem(transcription=ExplicitShooting(num_segments=30, order=3))
        dm.run_problem(p, simulate=True)
        self.check(p)

    def test_hull_picard(self):
        p = self.make_problem(transcription=PicardShooting(num_segments=3, nodes_per_seg=11))
        dm.run_problem(p, run_driver=True, simulate=True)
        self.check(p)


if __name__ == '__main__':
    unittest.main()
