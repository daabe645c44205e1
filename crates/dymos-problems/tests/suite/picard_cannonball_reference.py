# Independent optimum of Dymos' two-phase cannonball (issue 16): one scipy integration of
# the same ODE (ascent and descent are one flight; the split at gam = 0 is a phase boundary,
# not physics), the launch kinetic energy at its bound 400 kJ, maximize the range over the
# radius (0.01..0.10 m) and the launch angle. The US 1976 table Dymos interpolates (Akima), as dymos-components does.
import numpy as np
from scipy.integrate import solve_ivp
from scipy.optimize import minimize

G = 9.80665
import os
from scipy.interpolate import Akima1DInterpolator
_tab = np.loadtxt(os.path.join(os.path.dirname(os.path.abspath(__file__)), "..", "..", "dymos-components", "data", "us1976_atmosphere_dymos.csv"), delimiter=",", skiprows=1)
_rho = Akima1DInterpolator(_tab[:, 0], _tab[:, 3])
SLUG_FT3 = 14.593902937206364 / 0.3048 ** 3
def rho(h):
    return float(_rho(h / 0.3048)) * SLUG_FT3

def flight(radius, gam0):
    m = 7870.0 * 4.0 / 3.0 * np.pi * radius ** 3
    S = np.pi * radius ** 2
    v0 = np.sqrt(2.0 * 4e5 / m)
    def f(t, y):
        r, h, v, gam = y
        D = 0.5 * rho(h) * v * v * S * 0.5
        return [v * np.cos(gam), v * np.sin(gam), -D / m - G * np.sin(gam), -G * np.cos(gam) / v]
    ground = lambda t, y: y[1] if t > 0 else 1.0
    ground.terminal, ground.direction = True, -1
    s = solve_ivp(f, (0, 200), [0, 0, v0, gam0], events=ground, rtol=1e-12, atol=1e-10, method="DOP853")
    return s.y_events[0][0], s.t_events[0][0], v0

def neg_range(z):
    return -flight(z[0], z[1])[0][0] / 1000.0

best = minimize(neg_range, [0.045, 0.7], method="Nelder-Mead", bounds=[(0.01, 0.1), (0.05, 1.5)],
                options={"xatol": 1e-10, "fatol": 1e-13, "maxiter": 4000})
y, tf, v0 = flight(*best.x)
print(f"radius {best.x[0]:.10f} m, gam0 {best.x[1]:.10f} rad, v0 {v0:.8f} m/s")
print(f"range {y[0]:.6f} m, t_f {tf:.8f} s, v_f {y[2]:.6f} m/s, gam_f {y[3]:.8f} rad")
