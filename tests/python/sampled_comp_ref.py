#!/usr/bin/env python3
"""Independent reference for the compensated sampled loop, the band cross error and the
settling to any band (src/verify/sampled: compensator, outputs, step): python-control.

Used by tests/sampled_compensated.rs. Reads JSON from stdin, a list of cases:

    {"id", "A", "H", "num", "den" (Q(s), descending), "rate_hz", "delay",
     "method": tustin | tustin_prewarp | zoh | matched, "prewarp_hz",
     "comp_num", "comp_den" (C(s), descending; null: no compensator),
     "at_hz": [Hz ...], "band_hz": [lo, hi], "step_count": n, "bands_pct": [% ...]}

For each: the sampled loop as tests/python/sampled_ref.py builds it (the plant's ZOH
by control.sample_system, Q mapped to z, the delay z^-d, the 2x2 loop closed by
control.feedback); the compensator mapped to z by the same method (sample_system, or the
matched map of sampled_ref.py); the outputs x = -M_y/H, y = M_x/H of a rate on x and
the compensated x_c = x + C y, y_c = y - C x at z = e^(j w Ts). Writes C(z), the
closed-loop poles, the loop-at-a-time margins (sampled_ref.margins), the compensated main
and cross at `at_hz`, the worst |y_c| over the band (a dense log grid of 4001 points,
each local maximum refined by scipy's bounded Brent), the compensated main output's
step (control.forced_response of the system from the angle disturbance to x_c, driven
by the samples of the ramp of the case angle) and, from those samples, the settling
time to each band: the first sample after the last one outside it.
"""

import json
import sys

import numpy as np
import control
from scipy.optimize import minimize_scalar

from sampled_ref import cplx, margins, matched


def to_z(num, den, ts, c):
    m = c["method"]
    tf = control.tf(num, den)
    if m == "tustin":
        d = control.sample_system(tf, ts, method="bilinear")
    elif m == "tustin_prewarp":
        d = control.sample_system(
            tf, ts, method="bilinear", prewarp_frequency=2 * np.pi * c["prewarp_hz"])
    elif m == "zoh":
        d = control.sample_system(tf, ts, method="zoh")
    else:
        n, dd = matched(np.array(num, float), np.array(den, float), ts)
        d = control.tf(n, dd, ts)
    n, dd = np.array(d.num[0][0], float), np.array(d.den[0][0], float)
    return n / dd[0], dd / dd[0]


def case(c):
    a, h, ts = c["A"], c["H"], 1.0 / c["rate_hz"]
    F = [[0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, -h / a], [0, 0, h / a, 0]]
    G = [[0, 0], [0, 0], [1 / a, 0], [0, 1 / a]]
    C = [[1, 0, 0, 0], [0, 1, 0, 0]]
    Pd = control.sample_system(control.ss(F, G, C, np.zeros((2, 2))), ts, method="zoh")
    cn, cd = to_z(c["num"], c["den"], ts, c)
    k = control.tf(cn, cd, ts) * control.tf([1.0], [1.0] + [0.0] * c["delay"], ts)
    ks = control.ss(k)
    perm = control.ss([], [], [], [[0.0, 1.0], [-1.0, 0.0]], ts)
    K = control.append(ks, ks) * perm
    I2 = control.ss([], [], [], np.eye(2), ts)
    cl = control.feedback(Pd, K)
    Li = K * Pd
    Ly = control.feedback(Li, control.ss([], [], [], [[0.0, 0.0], [0.0, 1.0]], ts))
    Lx = control.ss(Ly.A, Ly.B[:, :1], Ly.C[:1, :], Ly.D[:1, :1], ts)
    wn = np.pi / ts
    nut = h / a
    grid = np.geomspace(1e-5 * wn, wn, 4000)
    if nut < wn:
        grid = np.concatenate(
            [grid, np.linspace(nut * (1 - 1e-3), min(nut * (1 + 1e-3), wn), 20001)])
    grid = np.unique(grid[grid <= wn])
    gms, pms = margins(Lx, grid, ts)
    S = control.feedback(I2, Pd * K)
    U = -1 * (K * S)
    if c["comp_num"] is not None:
        qn, qd = to_z(c["comp_num"], c["comp_den"], ts, c)
    else:
        qn, qd = np.array([0.0]), np.array([1.0])
    Cz = control.tf(qn, qd, ts)

    def outputs(w):
        z = np.exp(1j * w * ts)
        u = np.asarray(U(z), complex).reshape(2, 2)
        d0 = -1.0 / (1j * w)
        x, y = -u[1, 0] * d0 / h, u[0, 0] * d0 / h
        cz = complex(Cz(z))
        return x + cz * y, y - cz * x

    at = [outputs(2 * np.pi * f) for f in c["at_hz"]]
    lo, hi = c["band_hz"]
    bg = np.geomspace(2 * np.pi * lo, 2 * np.pi * hi, 4001)
    vals = np.array([abs(outputs(w)[1]) for w in bg])
    best_w, best = bg[int(np.argmax(vals))], float(np.max(vals))
    for i in range(1, len(bg) - 1):
        if vals[i] >= vals[i - 1] and vals[i] >= vals[i + 1]:
            r = minimize_scalar(lambda w: -abs(outputs(w)[1]), bounds=(bg[i - 1], bg[i + 1]),
                                method="bounded", options={"xatol": 1e-12 * bg[i]})
            if -r.fun > best:
                best, best_w = -r.fun, r.x
    # The compensated main output: x_c = (-M_y + C M_x)/H for the disturbance on alpha.
    U0 = control.ss(U.A, U.B[:, :1], U.C, U.D[:, :1], ts)
    mx = control.ss(U0.A, U0.B, U0.C[:1, :], U0.D[:1, :], ts)
    my = control.ss(U0.A, U0.B, U0.C[1:, :], U0.D[1:, :], ts)
    xc = (-1.0 / h) * my + (1.0 / h) * (control.ss(Cz) * mx)
    n = c["step_count"]
    t = np.arange(n) * ts
    resp = control.forced_response(xc, T=t, U=-t)
    y = np.asarray(resp.outputs).ravel()
    # The final value: x_c at 1 mHz, where it is DC's to 1e-10 and the state-space
    # evaluation near z = 1 still keeps its digits.
    final = float(np.real(outputs(2 * np.pi * 1e-3)[0]))
    settle = []
    for b in c["bands_pct"]:
        out = np.nonzero(np.abs(y - final) > b / 100.0 * abs(final))[0]
        if len(out) == 0:
            settle.append(0.0)
        elif out[-1] + 1 < n:
            settle.append(float((out[-1] + 1) * ts))
        else:
            settle.append(None)
    return {
        "id": c["id"],
        "comp_num": qn.tolist(),
        "comp_den": qd.tolist(),
        "poles": cplx(cl.poles()),
        "gm_db": min(gms) if gms else None,
        "pm_deg": min(pms) if pms else None,
        "at": cplx([m for m, _ in at]) + cplx([x for _, x in at]),
        "band_worst": best,
        "band_at_hz": float(best_w / (2 * np.pi)),
        "step": y.tolist(),
        "final": final,
        "settle": settle,
    }


def main():
    cases = json.load(sys.stdin)
    json.dump([case(c) for c in cases], sys.stdout)


if __name__ == "__main__":
    main()
