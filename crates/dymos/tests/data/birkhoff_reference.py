"""Extended-precision reference values for the Birkhoff grids (crates/dymos/tests/suite/birkhoff_grid.rs).

Run: python3 birkhoff_reference.py > birkhoff_reference.txt   (mpmath 1.3, about a minute)

Everything is computed in 40-digit arithmetic, independently of the Rust algorithms:
* LGL nodes: Newton on P'_N (Legendre recurrence in mpmath), CGL nodes: -cos(pi i/N);
* quadrature weights and Birkhoff entries B[i][j] = int_{-1}^{tau_i} l_j(s) ds by Gauss-Legendre
  quadrature (mpmath's nodes, exact for the degree-N integrand) of the Lagrange basis evaluated as
  a plain product prod_{k != j} (s - x_k)/(x_j - x_k) -- no orthogonal expansion, no recurrence;
* barycentric weight ratios w_j/w_0 with w_j = 1/prod_{k != j}(x_j - x_k) (mpmath's exponent
  range does not overflow).
Output lines: <family> <n> <kind> <i> <j> <value>, kind in node, weight, bary, B.
"""
import mpmath
from mpmath import mp, mpf
from mpmath.calculus.quadrature import GaussLegendre

mp.dps = 40


def legendre_d(N, x):
    """P_N(x), P'_N(x), P''_N(x) by recurrence."""
    p0, p1 = mpf(1), x
    d0, d1 = mpf(0), mpf(1)
    e0, e1 = mpf(0), mpf(0)
    if N == 0:
        return p0, d0, e0
    for k in range(1, N):
        p2 = ((2 * k + 1) * x * p1 - k * p0) / (k + 1)
        d2 = d0 + (2 * k + 1) * p1
        e2 = e0 + (2 * k + 1) * d1
        p0, p1, d0, d1, e0, e1 = p1, p2, d1, d2, e1, e2
    return p1, d1, e1


def lgl_nodes(n):
    N = n - 1
    xs = [mpf(-1)]
    for i in range(1, N):
        x = -mpmath.cos(mp.pi * i / N)
        for _ in range(100):
            _, d, e = legendre_d(N, x)
            dx = d / e
            x -= dx
            if abs(dx) < mpf(10) ** (-36):
                break
        xs.append(x)
    xs.append(mpf(1))
    return xs


def cgl_nodes(n):
    N = n - 1
    return [-mpmath.cos(mp.pi * i / N) for i in range(n)]


def gl_rule(n):
    degree = 1
    while 3 * 2 ** (degree - 1) < n // 2 + 2:
        degree += 1
    return GaussLegendre(mp).calc_nodes(degree, mp.prec)


def basis(xs, j, s):
    v = mpf(1)
    for k, xk in enumerate(xs):
        if k != j:
            v *= (s - xk) / (xs[j] - xk)
    return v


def integral(xs, rule, j, upper):
    # int_{-1}^{upper} l_j = (upper + 1)/2 int_{-1}^{1} l_j(a + b sigma) d sigma
    a, b = (upper - 1) / 2, (upper + 1) / 2
    return b * mpmath.fsum(w * basis(xs, j, a + b * sg) for sg, w in rule)


def bary(xs, j):
    v = mpf(1)
    for k, xk in enumerate(xs):
        if k != j:
            v *= xs[j] - xk
    return 1 / v


for family, make in [("lgl", lgl_nodes), ("cgl", cgl_nodes)]:
    for n in [10, 100, 1000]:
        xs = make(n)
        rule = gl_rule(n)
        picks = sorted({0, 1, 2, n // 3, n // 2, n - 2, n - 1})
        for i in picks:
            print(family, n, "node", i, 0, mpmath.nstr(xs[i], 25))
        for j in picks:
            print(family, n, "weight", j, 0, mpmath.nstr(integral(xs, rule, j, mpf(1)), 25))
        b0 = bary(xs, 0)
        for j in picks:
            print(family, n, "bary", j, 0, mpmath.nstr(bary(xs, j) / b0, 25))
        for i, j in [(1, 0), (1, 1), (2, n // 2), (n // 3, 1), (n // 2, n // 2), (n - 2, n - 1), (n - 2, n // 3)]:
            print(family, n, "B", i, j, mpmath.nstr(integral(xs, rule, j, xs[i]), 25))
