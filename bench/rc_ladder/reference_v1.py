#!/usr/bin/env python3
"""Reference value of v_1(10 ms) for the RC ladder, independent of IDA and SPICE.

At t = 10 ms = 10 RC the charge has spread over ~10 cells (v_60 ~ 1e-31), so a
100-cell ladder stands for every N >= 100. Integrates dv/dt (time in units of
RC) with classical RK4 at h = 0.002 RC, where the result no longer changes in
the 12th digit when h is halved. Prints 0.822713465932.
"""
CELLS = 100
STEP = 0.002
END = 10.0


def derivative(v):
    d = [0.0] * len(v)
    for k in range(len(v)):
        left = 1.0 if k == 0 else v[k - 1]
        right = v[k] - v[k + 1] if k + 1 < len(v) else 0.0
        d[k] = (left - v[k]) - right
    return d


def axpy(v, h, d):
    return [a + h * b for a, b in zip(v, d)]


v = [0.0] * CELLS
for _ in range(round(END / STEP)):
    k1 = derivative(v)
    k2 = derivative(axpy(v, STEP / 2, k1))
    k3 = derivative(axpy(v, STEP / 2, k2))
    k4 = derivative(axpy(v, STEP, k3))
    v = [a + STEP / 6 * (b + 2 * c + 2 * d + e)
         for a, b, c, d, e in zip(v, k1, k2, k3, k4)]
print(f"{v[0]:.12f}")
