import numpy as np
from scipy.integrate import solve_ivp
def lgr(n):
    c = np.zeros(n + 1); c[n - 1] = 1; c[n] = 1
    return np.sort(np.polynomial.legendre.legroots(c))
def segment(k, h, x0, n=3):
    tau = np.append(lgr(n), 1.0); m = len(tau); D = np.zeros((n, m))
    for j in range(m):
        others = [tau[i] for i in range(m) if i != j]
        p = np.poly1d(others, r=True) / np.prod([tau[j] - o for o in others])
        for i in range(n):
            D[i, j] = p.deriv()(tau[i])
    A = D.copy(); A[:, :n] -= (h / 2) * k * np.eye(n)
    return tau, np.concatenate([[x0], np.linalg.solve(A[:, 1:], -A[:, 0] * x0)])
def run(k, T, N, n=3):
    h = T / N; t0 = 0.0; x0 = 1.0; ts = []; xs = []
    for s in range(N):
        tau, x = segment(k, h, x0, n)
        ts += list(t0 + (tau + 1) * h / 2); xs += list(x); t0 += h; x0 = x[-1]
    ts, xs = np.array(ts), np.array(xs); u = np.unique(np.clip(ts, 0.0, T)); ts = np.clip(ts, 0.0, T)
    sol = solve_ivp(lambda t, y: k * y, (0, T), [1.0], t_eval=u, rtol=1e-12, atol=1e-12).y[0]
    sim = np.interp(ts, u, sol)
    err = np.abs(xs - sim) / max(1.0, np.abs(xs).max()); i = err.argmax()
    return xs[-1], err.max(), ts[i], sim[i], xs[i]
for n in [3,4,5,6,7,8,10]:
    print(n, run(1.0, 4.0, 1, n))
