"""CasADi + IPOPT (exact Hessian) peer of `dymos run brachistochrone` (issue 17).

The same NLP as dymos' Radau transcription of the brachistochrone, written the way a CasADi
user writes it: `segments` segments of 3 Legendre-Gauss-Radau collocation nodes each (order
3), every segment's states at its 3 LGR nodes plus its end node, states and the control
shared at the segment boundaries (compressed), t_f free, the objective t_f. Boundary
conditions x0 = 0, y0 = 10, v0 = 0, xf = 10, yf = 5; theta in [0.01, 179.9] deg;
t_f in [0.5, 10]; g = 9.80665. IPOPT tol 1e-8, exact Hessian (CasADi's default), MUMPS.

Prints one JSON line per repeat: the whole time inside the process (building the
expressions, `nlpsol` with its sparsity and derivative generation, and the solve), the
iterations and t_f. Usage: python casadi_brachistochrone.py SEGMENTS [REPEATS].
"""
import json
import sys
import time

import casadi as ca
import numpy as np

G = 9.80665


def lgr_and_diff():
    """The 3 LGR nodes on [-1, 1) plus the end node, and the 3 x 4 differentiation matrix
    of the Lagrange basis on those 4 points, evaluated at the 3 LGR nodes."""
    s6 = np.sqrt(6.0)
    tau = np.array([-1.0, (1.0 - s6) / 5.0, (1.0 + s6) / 5.0, 1.0])
    n = len(tau)
    d = np.zeros((3, n))
    for i in range(3):
        for j in range(n):
            if i == j:
                d[i, j] = sum(1.0 / (tau[i] - tau[k]) for k in range(n) if k != i)
            else:
                # l_j'(tau_i) = prod_{k != i, j} (tau_i - tau_k) / prod_{k != j} (tau_j - tau_k)
                num = 1.0
                for k in range(n):
                    if k not in (i, j):
                        num *= tau[i] - tau[k]
                den = 1.0
                for k in range(n):
                    if k != j:
                        den *= tau[j] - tau[k]
                d[i, j] = num / den
    return tau, d


def solve(segments):
    t0 = time.perf_counter()
    _, dmat = lgr_and_diff()
    n_nodes = 3 * segments + 1
    x = ca.SX.sym("x", n_nodes)
    y = ca.SX.sym("y", n_nodes)
    v = ca.SX.sym("v", n_nodes)
    th = ca.SX.sym("theta", n_nodes)
    tf = ca.SX.sym("tf")
    g = []
    for s in range(segments):
        k = slice(3 * s, 3 * s + 4)
        xs, ys, vs, ts = x[k], y[k], v[k], th[k]
        half = tf / (2.0 * segments)
        for i in range(3):
            st, ct = ca.sin(ts[i]), ca.cos(ts[i])
            g.append(ca.mtimes(dmat[i : i + 1, :], xs) - half * vs[i] * st)
            g.append(ca.mtimes(dmat[i : i + 1, :], ys) + half * vs[i] * ct)
            g.append(ca.mtimes(dmat[i : i + 1, :], vs) - half * G * ct)
    w = ca.vertcat(x, y, v, th, tf)
    nlp = {"x": w, "f": tf, "g": ca.vertcat(*g)}
    solver = ca.nlpsol(
        "s", "ipopt", nlp, {"print_time": False, "ipopt": {"print_level": 0, "tol": 1e-8, "sb": "yes"}}
    )
    inf = np.inf
    lbx = np.concatenate(
        [np.full(n_nodes, -inf), np.full(n_nodes, -inf), np.full(n_nodes, -inf),
         np.full(n_nodes, np.radians(0.01)), [0.5]]
    )
    ubx = np.concatenate(
        [np.full(n_nodes, inf), np.full(n_nodes, inf), np.full(n_nodes, inf),
         np.full(n_nodes, np.radians(179.9)), [10.0]]
    )
    # Fixed ends: x0, y0, v0 and xf, yf.
    for idx, val in [(0, 0.0), (n_nodes, 10.0), (2 * n_nodes, 0.0), (n_nodes - 1, 10.0), (2 * n_nodes - 1, 5.0)]:
        lbx[idx] = ubx[idx] = val
    # dymos' guess: straight lines between the ends, theta 5 -> 100.5 deg, t_f = 2.
    lin = np.linspace(0.0, 1.0, n_nodes)
    x0 = np.concatenate([10.0 * lin, 10.0 - 5.0 * lin, 9.9 * lin, np.radians(5.0 + 95.5 * lin), [2.0]])
    t1 = time.perf_counter()
    sol = solver(x0=x0, lbx=lbx, ubx=ubx, lbg=0.0, ubg=0.0)
    elapsed = time.perf_counter() - t0
    stats = solver.stats()
    return {
        "segments": segments,
        "n": int(w.numel()),
        "m": len(g),
        "time_s": elapsed,
        "setup_s": t1 - t0,
        "iterations": stats["iter_count"],
        "status": stats["return_status"],
        "t_f": float(sol["f"]),
        "casadi": ca.__version__,
    }


if __name__ == "__main__":
    segments = int(sys.argv[1]) if len(sys.argv) > 1 else 10
    repeats = int(sys.argv[2]) if len(sys.argv) > 2 else 1
    for _ in range(repeats):
        print(json.dumps(solve(segments)), flush=True)
