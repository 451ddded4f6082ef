#!/usr/bin/env python3
"""Independent reference for the sampled loop (src/verify/sampled): python-control.

Used by tests/sampled_reference.rs. Reads JSON from stdin, a list of cases:

    {"id", "A", "H", "num", "den" (Q(s), descending; C(z) with direct), "rate_hz",
     "delay", "method": tustin | tustin_prewarp | zoh | matched | direct, "prewarp_hz",
     "w": [rad/s ...] (0 < w <= Nyquist), "dense": n, "step_count": n}

For each: the plant's ZOH discretization (control.sample_system), the controller mapped
to z (sample_system 'bilinear' with or without prewarp_frequency, 'zoh'; matched by hand:
python-control's has no integrator rule; direct: num/den are C(z)), the delay z^-d, the 2x2 loop u = -K y with
K = k [[0, 1], [-1, 0]] closed by control.feedback; writes the controller's num/den, the
closed-loop poles, the loop-at-a-time margins (control.stability_margins of channel x
with channel y closed by control.feedback), main and cross at w, and the peaks of
sigma_max of S, T, (S - T)/2 (numpy SVD) on a dense grid up to Nyquist, and the step of
w_x (control.forced_response of the samples of the ramp of the case angle). The grid is
log-spaced up to Nyquist, linear and dense next to the nutation frequency.
"""

import json
import sys

import numpy as np
import control


def cplx(z):
    return [[float(np.real(x)), float(np.imag(x))] for x in np.atleast_1d(z)]


def matched(num, den, ts):
    z = np.roots(num) if len(np.trim_zeros(num, 'f')) > 1 else np.array([])
    p = np.roots(den)
    gain = np.trim_zeros(num, 'f')[0] / np.trim_zeros(den, 'f')[0]
    zz, zp = np.exp(z * ts), np.exp(p * ts)
    inf = len(p) - len(z)
    nz = np.poly(zz) if len(zz) else np.array([1.0])
    for _ in range(inf):
        nz = np.polymul(nz, [1.0, 1.0])
    dz = np.poly(zp)
    o = lambda r: np.abs(r) == 0
    cont = gain * np.prod(-z[~o(z)]) / np.prod(-p[~o(p)])
    disc = np.prod(1 - zz[~o(z)]) * 2.0 ** inf / np.prod(1 - zp[~o(p)])
    m = np.sum(o(p)) - np.sum(o(z))
    k = np.real(cont / disc) * ts ** m
    return np.real(nz) * k, np.real(dz)


def margins(L, grid, ts):
    """Loop-at-a-time margins of a discrete SISO L from its response on the unit circle:
    every sign change of |L| - 1 and of Im L (with Re L < 0) on the grid, refined by
    brentq on L(e^(j w Ts)); a real negative L at Nyquist is a phase crossing too."""
    from scipy.optimize import brentq
    f = lambda w: complex(L(np.exp(1j * w * ts)))
    v = np.asarray(control.frequency_response(L, grid).complex).ravel()
    gms, pms = [], []
    for i in range(len(grid) - 1):
        a, b = grid[i], grid[i + 1]
        if (abs(v[i]) - 1) * (abs(v[i + 1]) - 1) < 0:
            w = brentq(lambda x: abs(f(x)) - 1, a, b, xtol=1e-14 * b)
            pms.append(abs(np.degrees(np.angle(-f(w)))))
        if v[i].imag * v[i + 1].imag < 0 and (v[i].real < 0 or v[i + 1].real < 0):
            w = brentq(lambda x: f(x).imag, a, b, xtol=1e-14 * b)
            if f(w).real < 0:
                gms.append(abs(20 * np.log10(abs(f(w)))))
    end = f(grid[-1])
    if end.real < 0 and abs(end.imag) <= 1e-9 * abs(end):
        gms.append(abs(20 * np.log10(abs(end))))
    return gms, pms


def case(c):
    a, h, ts = c["A"], c["H"], 1.0 / c["rate_hz"]
    F = [[0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, -h / a], [0, 0, h / a, 0]]
    G = [[0, 0], [0, 0], [1 / a, 0], [0, 1 / a]]
    C = [[1, 0, 0, 0], [0, 1, 0, 0]]
    P = control.ss(F, G, C, np.zeros((2, 2)))
    Pd = control.sample_system(P, ts, method="zoh")
    Q = control.tf(c["num"], c["den"])
    m = c["method"]
    if m == "tustin":
        Cd = control.sample_system(Q, ts, method="bilinear")
    elif m == "tustin_prewarp":
        Cd = control.sample_system(
            Q, ts, method="bilinear", prewarp_frequency=2 * np.pi * c["prewarp_hz"])
    elif m == "zoh":
        Cd = control.sample_system(Q, ts, method="zoh")
    elif m == "direct":
        # num/den are C(z) itself (a direct design's controller_z).
        Cd = control.tf(c["num"], c["den"], ts)
    else:
        n, d = matched(np.array(c["num"], float), np.array(c["den"], float), ts)
        Cd = control.tf(n, d, ts)
    cn, cd = np.array(Cd.num[0][0], float), np.array(Cd.den[0][0], float)
    cn, cd = cn / cd[0], cd / cd[0]
    k = control.tf(cn, cd, ts) * control.tf([1.0], [1.0] + [0.0] * c["delay"], ts)
    ks = control.ss(k)
    perm = control.ss([], [], [], [[0.0, 1.0], [-1.0, 0.0]], ts)
    K = control.append(ks, ks) * perm
    I2 = control.ss([], [], [], np.eye(2), ts)
    cl = control.feedback(Pd, K)
    # Channel x broken at the torquer: L_i = K Pd, channel y closed (diag(0, 1)).
    Li = K * Pd
    Ly = control.feedback(Li, control.ss([], [], [], [[0.0, 0.0], [0.0, 1.0]], ts))
    Lx = control.ss(Ly.A, Ly.B[:, :1], Ly.C[:1, :], Ly.D[:1, :1], ts)
    wn = np.pi / ts
    # Log-spaced, and linear within 0.1 % of the nutation frequency H/A, where a
    # lightly damped pair of gain crossings can lie a few hundredths of a hertz apart.
    nut = h / a
    grid = np.geomspace(1e-5 * wn, wn, c["dense"])
    if nut < wn:
        grid = np.concatenate([grid, np.linspace(nut * (1 - 1e-3), min(nut * (1 + 1e-3), wn), 20001)])
    grid = np.unique(grid[grid <= wn])
    gms, pms = margins(Lx, grid, ts)
    # Output sensitivity S = (I + Pd K)^-1; torques U = -K S for a disturbance on the angles.
    S = control.feedback(I2, Pd * K)
    U = -1 * (K * S)
    w = np.array(c["w"], float)
    zs = np.exp(1j * w * ts)
    d0 = -1.0 / (1j * w)
    main = np.array([-U(z)[1, 0] for z in zs]) * d0 / h
    cross = np.array([U(z)[0, 0] for z in zs]) * d0 / h
    lx = np.array([Lx(z) for z in zs])
    sr = np.moveaxis(np.asarray(control.frequency_response(S, grid).complex), -1, 0)
    tr = np.eye(2)[None, :, :] - sr
    sv = lambda m: np.linalg.svd(m, compute_uv=False)[:, 0]
    peaks = [float(np.max(sv(x))) for x in [sr, tr, (sr - tr) / 2]]
    sig = []
    for z in zs:
        s = np.asarray(S(z), complex).reshape(2, 2)
        t = np.eye(2) - s
        sig.append([float(np.linalg.svd(x, compute_uv=False)[0]) for x in [s, t, (s - t) / 2]])
    n = c["step_count"]
    U0 = control.ss(U.A, U.B[:, :1], U.C[1:, :], U.D[1:, :1], ts)
    dist = -np.arange(n) * ts
    resp = control.forced_response(U0, T=np.arange(n) * ts, U=dist)
    step = (-np.asarray(resp.outputs).ravel() / h).tolist()
    return {
        "id": c["id"],
        "ctrl_num": cn.tolist(),
        "ctrl_den": cd.tolist(),
        "poles": cplx(cl.poles()),
        "gm_db": min(gms) if gms else None,
        "pm_deg": min(pms) if pms else None,
        "main": cplx(main),
        "cross": cplx(cross),
        "lx": cplx(lx),
        "sigma_at_w": sig,
        "dense_peaks": peaks,
        "step": step,
    }


def main():
    cases = json.load(sys.stdin)
    json.dump([case(c) for c in cases], sys.stdout)


if __name__ == "__main__":
    main()
