# Independent reference for tests/suite/explicit_shooting.rs
# (halving_the_step_divides_the_error_by_two_to_the_order): each Butcher tableau applied
# by hand to x' = x cos t, x(0) = 1, over [0, 2] (exact exp(sin 2)), with 40 and 80 steps.
# Prints x(2) and the observed order log2(e_40 / e_80). Run: python3 explicit_shooting_order.py
import math

TABLEAUS = {
    "euler": ([[]], [1], [0]),
    "midpoint": ([[], [0.5]], [0, 1], [0, 0.5]),
    "ralston": ([[], [2 / 3]], [0.25, 0.75], [0, 2 / 3]),
    "rk3": ([[], [0.5], [-1, 2]], [1 / 6, 2 / 3, 1 / 6], [0, 0.5, 1]),
    "rk4": ([[], [0.5], [0, 0.5], [0, 0, 1]], [1 / 6, 1 / 3, 1 / 3, 1 / 6], [0, 0.5, 0.5, 1]),
}


def f(t, x):
    return x * math.cos(t)


exact = math.exp(math.sin(2))
for name, (a, b, c) in TABLEAUS.items():
    ends = []
    for n in (40, 80):
        h, x, t = 2 / n, 1.0, 0.0
        for j in range(n):
            k = []
            for i in range(len(b)):
                xi = x + h * sum(a[i][l] * k[l] for l in range(i))
                k.append(f(t + c[i] * h, xi))
            x += h * sum(b[i] * k[i] for i in range(len(b)))
            t = (j + 1) * h
        ends.append(x)
    order = math.log2(abs(ends[0] - exact) / abs(ends[1] - exact))
    print(name, [repr(e) for e in ends], order)
# euler ['2.520036896461684', '2.5013358349575188'] 0.9978
# midpoint ['2.4827533292372976', '2.4826240314128825'] 1.9231
# ralston ['2.4823047744375177', '2.4825118514482685'] 2.0508
# rk3 ['2.48258521064218', '2.4825786780968393'] 2.9774
# rk4 ['2.4825776629119263', '2.4825777239807665'] 4.0124
