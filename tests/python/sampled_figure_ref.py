#!/usr/bin/env python3
"""Independent reference for the figure sampled.svg (src/report/figures/sampled.rs):
the loop-at-a-time loop L_x of the analog loop and of the sampled loop, python-control.

Used by tests/sampled_report.rs. Reads JSON from stdin, a list of cases:

    {"id", "A", "H", "num", "den" (Q(s), descending), "rate_hz", "delay",
     "method": tustin | zoh, "f_hz": [Hz ...] (0 < f <= Nyquist)}

For each: the 2x2 plant (torques to angles) continuous and through a zero-order hold
(control.sample_system 'zoh'), the controller Q(s) and its map to z
(control.sample_system 'bilinear' or 'zoh') times z^-delay, the loop u = -K y with
K = k [[0, 1], [-1, 0]]; channel x broken at the torquer with channel y closed; writes
L_x(jw) and L_x(e^(jwTs)) at f_hz, from the plant's and the controller's responses at
the point as python-control evaluates them.
"""

import json
import sys

import numpy as np
import control


def cplx(z):
    return [[float(np.real(x)), float(np.imag(x))] for x in np.ravel(z)]


def lx_at(P, k, x):
    """L_x at the point x (s or z) of the 2x2 plant P closed by u = -K y,
    K = k [[0, 1], [-1, 0]]: channel x broken at the torquer, channel y closed,
    L_i = K P, L_x = L_i00 - L_i01 L_i10 / (1 + L_i11). P and k are evaluated by
    python-control at the point (C (xI - A)^-1 B + D, num/den): the composite
    realization of control.feedback loses digits next to z = 1 at high rates."""
    p = np.asarray(P(x), complex).reshape(2, 2)
    kx = complex(k(x))
    li = np.array([[0, kx], [-kx, 0]]) @ p
    return li[0, 0] - li[0, 1] * li[1, 0] / (1 + li[1, 1])


def case(c):
    a, h, ts = c["A"], c["H"], 1.0 / c["rate_hz"]
    F = [[0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, -h / a], [0, 0, h / a, 0]]
    G = [[0, 0], [0, 0], [1 / a, 0], [0, 1 / a]]
    C = [[1, 0, 0, 0], [0, 1, 0, 0]]
    P = control.ss(F, G, C, np.zeros((2, 2)))
    Pd = control.sample_system(P, ts, method="zoh")
    Q = control.tf(c["num"], c["den"])
    method = {"tustin": "bilinear", "zoh": "zoh"}[c["method"]]
    Cd = control.sample_system(Q, ts, method=method)
    kd = Cd * control.tf([1.0], [1.0] + [0.0] * c["delay"], ts)
    w = 2 * np.pi * np.array(c["f_hz"], float)
    analog = [lx_at(P, Q, 1j * x) for x in w]
    sampled = [lx_at(Pd, kd, np.exp(1j * x * ts)) for x in w]
    return {"id": c["id"], "analog": cplx(analog), "sampled": cplx(sampled)}


def main():
    cases = json.load(sys.stdin)
    json.dump([case(c) for c in cases], sys.stdout)


if __name__ == "__main__":
    main()
