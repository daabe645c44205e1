"""CasADi + IPOPT (exact Hessian) peers of the six cases of issue 17.

Each case builds, with CasADi SX expressions, the NLP that `dymos run <problem>` builds for
the same grid (checked against our recording's variable and constraint names: the same
number of variables and constraints, the same kinds of rows), in the same scaled
variables (our `ref`s and `defect_ref`s), and solves it with IPOPT through `nlpsol`:

- Radau (order 3): per segment the 3 Legendre-Gauss-Radau nodes plus the end node; states
  at all 4 nodes (shared at segment boundaries when compressed, else a continuity row per
  boundary); the control at the 3 LGR nodes, interpolated (degree 2) to the end node, with
  value and rate continuity rows at every boundary; the defects `D x - dt/dstau f` at the
  LGR nodes.
- Gauss-Lobatto (order 3): nodes -1, 0, 1 per segment; states at the segment ends, the
  control at every node (shared at boundaries); the state at the middle node by cubic
  Hermite interpolation, the defect `dt/dstau f_c - x'_c` there; rate continuity rows.

Cases: brach-radau-10, brach-radau-50, brach-gl-10, lcb-radau-50 (the length-constrained
brachistochrone, uncompressed, the wire length by the trapezoidal rule over the 200
timeseries nodes, S <= 11.4), climb-gl-15, climb-radau-50 (the minimum-time climb with
Dymos 1.15.1's data; the atmosphere and the thrust table through CasADi's cubic `bspline`
interpolant, where dymos-rs uses Akima and a natural cubic spline: the same data, answers
equal to about 1e-3 relative).

IPOPT options: tol 1e-8, exact Hessian (CasADi's default), MUMPS, mu_strategy adaptive
(dymos-rs' collocation default for pounce), print_level 0; every other option IPOPT's
default. `--mu monotone` gives IPOPT's own default instead.

Prints one JSON line per repeat: the whole time inside the process (building the
expressions, `nlpsol` with its sparsity and derivative generation, and the solve), the
iterations and the objective. Usage:

    python casadi_peers.py CASE [REPEATS] [--mu adaptive|monotone]
"""
import json
import sys
import time

import casadi as ca
import numpy as np

from peer_data import (ATM_FT, ATM_RHO, ATM_TEMP, THRUST_H_FT, THRUST_LBF, THRUST_MACH)

G = 9.80665
DEG = np.pi / 180.0


def lagrange_diff(pts, at):
    """(L, D): the Lagrange basis of the points `pts` and its derivative, evaluated at `at`
    (rows: `at`, columns: `pts`)."""
    pts, at = np.asarray(pts, float), np.asarray(at, float)
    n = len(pts)
    lm = np.zeros((len(at), n))
    dm = np.zeros((len(at), n))
    for j in range(n):
        others = [k for k in range(n) if k != j]
        den = np.prod([pts[j] - pts[k] for k in others])
        for i, t in enumerate(at):
            lm[i, j] = np.prod([t - pts[k] for k in others]) / den
            dm[i, j] = sum(
                np.prod([t - pts[k] for k in others if k != m]) for m in others
            ) / den
    return lm, dm


S6 = np.sqrt(6.0)
LGR = np.array([-1.0, (1.0 - S6) / 5.0, (1.0 + S6) / 5.0])
RADAU_NODES = np.append(LGR, 1.0)


class Nlp:
    """Variables (scaled), constraints (scaled) and their bounds."""

    def __init__(self):
        self.w, self.lbw, self.ubw, self.w0 = [], [], [], []
        self.g, self.lbg, self.ubg = [], [], []

    def var(self, name, guess, lo, hi, ref=1.0):
        """A design variable seen by IPOPT as value / ref; returns the unscaled expression."""
        z = ca.SX.sym(name)
        self.w.append(z)
        self.lbw.append(lo / ref)
        self.ubw.append(hi / ref)
        self.w0.append(guess / ref)
        return z * ref

    def con(self, expr, lo, hi, ref=1.0):
        self.g.append(expr / ref)
        self.lbg.append(lo / ref)
        self.ubg.append(hi / ref)


class State:
    def __init__(self, name, guess, lo=-np.inf, hi=np.inf, ref=1.0, defect_ref=None,
                 initial=None, final=None):
        self.name, self.guess, self.lo, self.hi, self.ref = name, guess, lo, hi, ref
        self.defect_ref = ref if defect_ref is None else defect_ref
        self.initial, self.final = initial, final


def state_nodes(nlp, st, n_pts, frac):
    """The state's design values at `n_pts` points with guesses on its straight line at the
    fractions `frac`; the fixed ends are parameters (IPOPT drops fixed variables)."""
    vals = []
    for k in range(n_pts):
        g = st.guess[0] + (st.guess[1] - st.guess[0]) * frac[k]
        fixed = st.initial if k == 0 else (st.final if k == n_pts - 1 else None)
        if fixed is not None:
            vals.append(ca.SX(fixed))
        else:
            vals.append(nlp.var(f"{st.name}{k}", g, st.lo, st.hi, st.ref))
    return vals


def build(tx, segments, compressed, states, ctrl, dur, ode):
    """The collocation NLP; returns (nlp, node values dict with 'time', states, control and
    the ODE's outputs at every node, in node order, segment by segment)."""
    nlp = Nlp()
    c_name, c_guess, c_lo, c_hi, c_scale = ctrl
    t_dur = nlp.var("t_dur", dur[0], dur[1], dur[2], dur[3])
    dt_dstau = t_dur / (2.0 * segments)
    nodes = {"time": []}
    for st in states:
        nodes[st.name] = []
    nodes[c_name] = []
    if tx == "radau":
        n_state = 3 * segments + 1 if compressed else 4 * segments
        seg_of = lambda s, i: 3 * s + i if compressed else 4 * s + i  # noqa: E731
        frac_nodes = [(s + (RADAU_NODES[i] + 1) / 2) / segments for s in range(segments) for i in range(4)]
        if compressed:
            frac = [frac_nodes[4 * s + i] for s in range(segments) for i in range(3)] + [1.0]
        else:
            frac = frac_nodes
        xs = {st.name: state_nodes(nlp, st, n_state, frac) for st in states}
        frac_c = [frac_nodes[4 * s + i] for s in range(segments) for i in range(3)]
        u = [nlp.var(f"u{k}", c_guess[0] + (c_guess[1] - c_guess[0]) * frac_c[k], c_lo, c_hi)
             for k in range(3 * segments)]
        lm, dm = lagrange_diff(LGR, RADAU_NODES)
        _, dx = lagrange_diff(RADAU_NODES, LGR)
        ends = []
        for s in range(segments):
            us = ca.vertcat(*u[3 * s: 3 * s + 3])
            uv = ca.mtimes(lm, us)
            ur = ca.mtimes(dm, us) / dt_dstau
            ends.append((uv, ur))
            seg_states = {n: ca.vertcat(*[xs[n][seg_of(s, i)] for i in range(4)]) for n in xs}
            outs = [ode({n: seg_states[n][i] for n in xs}, uv[i] * c_scale)
                    for i in range(4)]
            for i in range(4):
                nodes["time"].append(t_dur * frac_nodes[4 * s + i])
                for n in xs:
                    nodes[n].append(seg_states[n][i])
                nodes[c_name].append(uv[i])
                for k, v in outs[i].items():
                    nodes.setdefault(k, []).append(v)
            for st in states:
                d = ca.mtimes(dx, seg_states[st.name])
                for i in range(3):
                    nlp.con(d[i] - dt_dstau * outs[i][st.name + "_dot"], 0.0, 0.0, st.defect_ref)
        # Constraint order as ours: control value, control rate, then per state its
        # defects and its continuity (the order does not change IPOPT's iterates beyond
        # round-off; kept for a like-for-like structure).
        defects = nlp.g[:]
        lo_d, hi_d = nlp.lbg[:], nlp.ubg[:]
        nlp.g, nlp.lbg, nlp.ubg = [], [], []
        for s in range(segments - 1):
            nlp.con(ends[s + 1][0][0] - ends[s][0][3], 0.0, 0.0)
        for s in range(segments - 1):
            nlp.con(ends[s + 1][1][0] - ends[s][1][3], 0.0, 0.0)
        per_state = len(defects) // len(states)
        for j, st in enumerate(states):
            # defects were appended segment by segment, state by state
            for s in range(segments):
                for i in range(3):
                    idx = s * 3 * len(states) + j * 3 + i
                    nlp.g.append(defects[idx])
                    nlp.lbg.append(lo_d[idx])
                    nlp.ubg.append(hi_d[idx])
            if not compressed:
                for s in range(segments - 1):
                    nlp.con(xs[st.name][4 * s + 4] - xs[st.name][4 * s + 3], 0.0, 0.0, st.ref)
        assert per_state == 3 * segments
        final_states = {n: xs[n][-1] for n in xs}
        all_states = xs
    else:  # Gauss-Lobatto, order 3, compressed
        frac_d = [s / segments for s in range(segments + 1)]
        xs = {st.name: state_nodes(nlp, st, segments + 1, frac_d) for st in states}
        frac_c = [k / (2 * segments) for k in range(2 * segments + 1)]
        u = [nlp.var(f"u{k}", c_guess[0] + (c_guess[1] - c_guess[0]) * frac_c[k], c_lo, c_hi)
             for k in range(2 * segments + 1)]
        _, dm = lagrange_diff([-1.0, 0.0, 1.0], [-1.0, 0.0, 1.0])
        disc_out = [ode({n: xs[n][k] for n in xs}, u[2 * k] * c_scale) for k in range(segments + 1)]
        rates, defects, all_states = [], [], {n: [] for n in xs}
        for s in range(segments):
            x0 = {n: xs[n][s] for n in xs}
            x1 = {n: xs[n][s + 1] for n in xs}
            f0, f1 = disc_out[s], disc_out[s + 1]
            xc, xcdot = {}, {}
            for n in xs:
                a0, a1 = f0[n + "_dot"] * dt_dstau, f1[n + "_dot"] * dt_dstau
                xc[n] = 0.5 * (x0[n] + x1[n]) + 0.25 * (a0 - a1)
                xcdot[n] = 0.75 * (x1[n] - x0[n]) - 0.25 * (a0 + a1)
            fc = ode(xc, u[2 * s + 1] * c_scale)
            defects.append([(fc[n + "_dot"] * dt_dstau - xcdot[n]) for n in xs])
            us = ca.vertcat(u[2 * s], u[2 * s + 1], u[2 * s + 2])
            rates.append(ca.mtimes(dm, us) / dt_dstau)
            for i, (xv, out) in enumerate([(x0, f0), (xc, fc)] + ([(x1, f1)] if s == segments - 1 else [])):
                nodes["time"].append(t_dur * (s + 0.5 * i) / segments)
                for n in xs:
                    nodes[n].append(xv[n])
                    all_states[n].append(xv[n])
                nodes[c_name].append(u[2 * s + i])
                for k, v in out.items():
                    nodes.setdefault(k, []).append(v)
        for s in range(segments - 1):
            nlp.con(rates[s + 1][0] - rates[s][2], 0.0, 0.0)
        for j, st in enumerate(states):
            for s in range(segments):
                nlp.con(defects[s][j], 0.0, 0.0, st.defect_ref)
        final_states = {n: xs[n][-1] for n in xs}
    return nlp, nodes, t_dur, final_states, all_states


def brach_ode(x, theta):
    v = x["v"]
    return {"x_dot": v * ca.sin(theta), "y_dot": -v * ca.cos(theta), "v_dot": G * ca.cos(theta)}


def brachistochrone(tx, segments, compressed=True, length=False):
    states = [
        State("x", (0.0, 10.0), initial=0.0, final=10.0),
        State("y", (10.0, 5.0), initial=10.0, final=5.0),
        State("v", (0.0, 9.9), initial=0.0),
    ]
    ctrl = ("theta", (5.0, 100.5), 0.01, 179.9, DEG)
    nlp, nodes, t_dur, _, _ = build(tx, segments, compressed, states, ctrl, (2.0, 0.5, 10.0, 1.0), brach_ode)
    if length:
        x = nodes["x"]
        w = [ca.sqrt(1.0 + 1.0 / ca.tan(th * DEG) ** 2) for th in nodes["theta"]]
        s = sum(0.5 * (x[k + 1] - x[k]) * (w[k] + w[k + 1]) for k in range(len(x) - 1))
        nlp.con(s, -np.inf, 11.4)
    return nlp, t_dur


# --- the minimum-time climb (Dymos 1.15.1's data, SI) ---
FT, LBF, SLUG_FT3 = 0.3048, 4.4482216152605, 515.378818393
S_REF, ISP = 49.2386, 1600.0
_ATM = {}


def atm_tables():
    if not _ATM:
        _ATM["rho"] = ca.interpolant("rho", "bspline", [ATM_FT], ATM_RHO)
        _ATM["temp"] = ca.interpolant("temp", "bspline", [ATM_FT], ATM_TEMP)
        _ATM["thrust"] = ca.interpolant("thr", "bspline", [THRUST_MACH, THRUST_H_FT],
                                        np.asarray(THRUST_LBF).ravel(order="F"))
    return _ATM


def climb_ode(x, alpha):
    t = atm_tables()
    h, v, gam, m = x["h"], x["v"], x["gam"], x["m"]
    h_ft = h / FT
    rho = t["rho"](h_ft) * SLUG_FT3
    sos = ca.sqrt(t["temp"](h_ft) * (1.4 * 1716.49)) * FT
    mach = v / sos
    sech2 = lambda z: 1.0 - ca.tanh(z) ** 2  # noqa: E731
    sup = mach - 1.15
    cla = ca.if_else(mach < 1.15, 3.44 + sech2((mach - 1.0) / 0.06),
                     3.44 + sech2(0.15 / 0.06) - (0.96 / 0.63) * sup)
    cd0 = ca.if_else(mach < 1.15, 0.013 + 0.0144 * (1.0 + ca.tanh((mach - 0.98) / 0.06)),
                     0.013 + 0.0144 * (1.0 + np.tanh(0.17 / 0.06)) - 0.011 * sup)
    kap = ca.if_else(mach < 1.15, 0.54 + 0.15 * (1.0 + ca.tanh((mach - 0.9) / 0.06)),
                     0.54 + 0.15 * (1.0 + np.tanh(0.25 / 0.06)) + 0.14 * sup)
    qs = 0.5 * rho * v * v * S_REF
    lift = qs * cla * alpha
    drag = qs * (cd0 + kap * cla * alpha * alpha)
    thrust = t["thrust"](ca.vertcat(mach, h_ft)) * LBF
    sa, cal, sg, cg = ca.sin(alpha), ca.cos(alpha), ca.sin(gam), ca.cos(gam)
    return {
        "r_dot": v * cg, "h_dot": v * sg,
        "v_dot": (thrust * cal - drag) / m - G * sg,
        "gam_dot": (thrust * sa + lift) / (m * v) - G * cg / v,
        "m_dot": -thrust / (G * ISP), "mach": mach,
    }


def climb(tx, segments):
    states = [
        State("r", (0.0, 111319.54), 0.0, 1e6, 1e3, initial=0.0),
        State("h", (100.0, 20000.0), 0.0, 20000.0, 1e3, initial=100.0),
        State("v", (135.964, 283.159), 10.0, np.inf, 1e2, initial=135.964),
        State("gam", (0.0, 0.0), -1.5, 1.5, 1.0, initial=0.0),
        State("m", (19030.468, 16841.431), 10.0, 1e5, 1e3, initial=19030.468),
    ]
    ctrl = ("alpha", (0.0, 0.0), -8.0, 8.0, DEG)
    nlp, nodes, t_dur, fin, all_states = build(tx, segments, True, states, ctrl,
                                               (350.0, 50.0, 400.0, 100.0), climb_ode)
    # Our order: final h, path mach (every node) + final mach, final gam, path h.
    nlp.con(fin["h"], 20000.0, 20000.0, 1e3)
    mach = nodes["mach"]
    if tx == "radau":
        path_h = all_states["h"]  # the state nodes (compressed)
    else:
        path_h = nodes["h"]  # every node, the middle ones interpolated
    for mk in mach:
        nlp.con(mk, 0.1, 1.8)
    nlp.con(mach[-1], 1.0, 1.0)
    nlp.con(fin["gam"], 0.0, 0.0)
    for hk in path_h:
        nlp.con(hk, 100.0, 20000.0, 20000.0)
    return nlp, t_dur


CASES = {
    "brach-radau-10": lambda: brachistochrone("radau", 10),
    "brach-radau-50": lambda: brachistochrone("radau", 50),
    "brach-gl-10": lambda: brachistochrone("gl", 10),
    "lcb-radau-50": lambda: brachistochrone("radau", 50, compressed=False, length=True),
    "climb-gl-15": lambda: climb("gl", 15),
    "climb-radau-50": lambda: climb("radau", 50),
}


def solve(case, mu):
    t0 = time.perf_counter()
    nlp, t_dur = CASES[case]()
    w = ca.vertcat(*nlp.w)
    prob = {"x": w, "f": t_dur, "g": ca.vertcat(*nlp.g)}
    opts = {"tol": 1e-8, "print_level": 0, "sb": "yes", "mu_strategy": mu}
    solver = ca.nlpsol("s", "ipopt", prob, {"print_time": False, "ipopt": opts})
    t1 = time.perf_counter()
    sol = solver(x0=nlp.w0, lbx=nlp.lbw, ubx=nlp.ubw, lbg=nlp.lbg, ubg=nlp.ubg)
    elapsed = time.perf_counter() - t0
    stats = solver.stats()
    return {
        "case": case,
        "n": int(w.numel()),
        "m": len(nlp.g),
        "time_s": elapsed,
        "setup_s": t1 - t0,
        "iterations": stats["iter_count"],
        "status": stats["return_status"],
        "objective": float(sol["f"]),
        "mu_strategy": mu,
        "casadi": ca.__version__,
    }


if __name__ == "__main__":
    args = [a for a in sys.argv[1:] if not a.startswith("--")]
    mu = "adaptive"
    if "--mu" in sys.argv:
        mu = sys.argv[sys.argv.index("--mu") + 1]
        args = [a for a in args if a != mu]
    case = args[0] if args else "brach-radau-10"
    repeats = int(args[1]) if len(args) > 1 else 1
    for _ in range(repeats):
        print(json.dumps(solve(case, mu)), flush=True)
