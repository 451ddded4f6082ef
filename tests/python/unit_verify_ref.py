#!/usr/bin/env python3
"""Independent reference for the 2x2 verifier of a unit (verify::unit, issue 15 point 6).

Used by tests/unit_verify_python.rs. Reads JSON from stdin:

    [{"id", "A", "H", "Kx", "Ky", "T1", "T2", "comp": null | {"num": [...], "den": [...]},
      "cross_at_hz": [...], "band_hz": [lo, hi], "range_rad_s": [lo, hi]}, ...]

and builds with python-control, from the parameters only (not from dtg-synth's state
space), the REAL 2x2 loop of eqs. (1)-(2) with per-channel gains:

    P: inputs (M_x, M_y, w_x, w_y) -> outputs (beta, alpha), states the absolute rotor rates
       p = alpha' + w_x, q = beta' + w_y and the angles:
       A p' = -H q + M_x,  A q' = H p + M_y,  alpha' = p - w_x,  beta' = q - w_y;
    Q_i = K_i (T1 s + 1)/(T1 s (T2 s + 1)^2) as separate SISO systems;
    M_x = -Q_x beta, M_y = +Q_y alpha (eq. 1's torquer moments).

Frequencies are scaled by c = H/A and moments by H c, so the matrices are O(1).

* poles: control.poles of the closed loop made by control.interconnect;
* loop-at-a-time margins: the SISO loop broken at M_x (resp. M_y) with the other channel
  closed, built by control.interconnect, then control.stability_margins(returnall=True):
  every crossing; gm_db = min |20 log10 gm|, pm = min |wrap(pm)|;
* sigma_max of S = (I + L)^-1, T = L S and (S - T)/2 with L = P_M diag(Q_x, -Q_y) (the
  loop broken at the angle sensors), numpy SVD on a dense log grid over range_rad_s, the
  largest value refined by scipy's bounded scalar minimisation;
* simultaneous margins: the eigenvalues of L(jw) by numpy (sorted by modulus) on the grid,
  sign changes of log|lambda| and of Im lambda (Re < 0) refined by brentq;
* per input axis, from the closed loop's frequency response (w_x_meas = -M_y/H,
  w_y_meas = M_x/H, compensated W_c = [[1, C], [-C, 1]] W if comp): -3 dB bandwidth
  (first fall below 1/sqrt 2 on the grid, brentq), peak of |main| (grid + refinement), cross
  error at each frequency and the worst over band_hz (grid + refinement);
* per input axis, the unit step of that rate: control.step_response of the same closed
  loop (measured rates, times [[1, C], [-C, 1]] if comp, as a python-control MIMO system)
  on a uniform grid of N_STEP points over ten time constants of the slowest pole; overshoot
  and peak time from the largest sample with a parabola through its neighbours, 2 %
  settling time by linear interpolation at the last exit from the band.

Writes JSON {"versions", "units": [{"id", "poles", "margins": [x, y], "sigma": {...},
"axes": [x, y]}]}.
"""

import json
import math
import sys
import warnings

try:
    import numpy as np
    import scipy
    from scipy.optimize import brentq, minimize_scalar
    import control
except Exception as e:  # pragma: no cover
    print(f"unit_verify_ref.py: cannot import python-control/numpy/scipy ({e}); run .ci/run",
          file=sys.stderr)
    sys.exit(3)


def parts(u):
    """P, Q_x, Q_y as named python-control systems, in scaled units; c and the torque unit."""
    A, H = u["A"], u["H"]
    c = H / A
    tu = H * c
    a2, h1 = A * c * c / tu, H * c / tu
    Ap = np.array([[0, -h1 / a2, 0, 0], [h1 / a2, 0, 0, 0], [1, 0, 0, 0], [0, 1, 0, 0]], float)
    Bp = np.array([[1 / a2, 0, 0, 0], [0, 1 / a2, 0, 0], [0, 0, -1, 0], [0, 0, 0, -1]], float)
    Cp = np.array([[0, 0, 0, 1], [0, 0, 1, 0]], float)
    P = control.ss(Ap, Bp, Cp, np.zeros((2, 4)), inputs=["Mx", "My", "wx", "wy"],
                   outputs=["eb", "ea"], name="P")
    t1, t2 = u["T1"] * c, u["T2"] * c
    den = np.polymul([t1, 0], np.polymul([t2, 1], [t2, 1]))

    def q(k, name):
        g = control.ss(control.tf([k / tu * t1, k / tu], den))
        return control.ss(g.A, g.B, g.C, g.D, inputs=["e"], outputs=["m"], name=name)

    return P, q(u["Kx"], "Qx"), q(u["Ky"], "Qy"), c, tu


def closed_loop(P, Qx, Qy):
    """(w_x, w_y) -> (M_x, M_y), both loops closed."""
    neg = control.ss([], [], [], [[-1.0]], inputs=["u"], outputs=["y"], name="neg")
    return control.interconnect(
        [P, Qx, Qy, neg],
        connections=[["Qx.e", "P.eb"], ["neg.u", "Qx.m"], ["P.Mx", "neg.y"],
                     ["Qy.e", "P.ea"], ["P.My", "Qy.m"]],
        inplist=["P.wx", "P.wy"], outlist=["P.Mx", "P.My"])


def broken(P, Qx, Qy, ch):
    """The SISO loop broken at the torquer input of channel ch, the other closed:
    L = -(returned moment)/(injected moment)."""
    neg = control.ss([], [], [], [[-1.0]], inputs=["u"], outputs=["y"], name="neg")
    if ch == 0:  # inject M_x; y closed: M_y = +Q_y alpha; returned M_x = -Q_x beta
        return control.interconnect(
            [P, Qx, Qy], connections=[["Qx.e", "P.eb"], ["Qy.e", "P.ea"], ["P.My", "Qy.m"]],
            inplist=["P.Mx"], outlist=["Qx.m"])
    # inject M_y; x closed: M_x = -Q_x beta; returned M_y = +Q_y alpha, L = -Q_y alpha/M_y
    g = control.interconnect(
        [P, Qx, Qy, neg],
        connections=[["Qx.e", "P.eb"], ["neg.u", "Qx.m"], ["P.Mx", "neg.y"], ["Qy.e", "P.ea"]],
        inplist=["P.My"], outlist=["Qy.m"])
    return -1.0 * g


def wrap(p):
    """An angle in degrees into (-180, 180]."""
    y = math.fmod(p, 360.0)
    return y + 360.0 if y <= -180.0 else (y - 360.0 if y > 180.0 else y)


def margins(L, c):
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gm, pm, _sm, wpc, wgc, _wms = control.stability_margins(L, returnall=True)
    gm, pm = np.atleast_1d(gm), np.atleast_1d(pm)
    wpc, wgc = np.atleast_1d(wpc), np.atleast_1d(wgc)
    g = [(float(w * c / (2 * math.pi)), float(20 * math.log10(x)))
         for x, w in zip(gm, wpc) if w > 0 and math.isfinite(x) and x > 0]
    p = [(float(w * c / (2 * math.pi)), float(abs(wrap(y))))
         for y, w in zip(pm, wgc) if w > 0 and math.isfinite(y)]
    out = {"phase_crossings_hz": sorted(f for f, _ in g), "gain_crossings_hz": sorted(f for f, _ in p)}
    if g:
        f, v = min(g, key=lambda t: abs(t[1]))
        out["gm_db"], out["gm_hz"] = abs(v), f
    if p:
        f, v = min(p, key=lambda t: t[1])
        out["pm_deg"], out["pm_hz"] = v, f
    return out


def refine_max(f, xs, vals):
    """Largest of vals, refined on its two neighbours by bounded scalar minimisation."""
    i = int(np.argmax(vals))
    a, b = xs[max(i - 1, 0)], xs[min(i + 1, len(xs) - 1)]
    r = minimize_scalar(lambda x: -f(x), bounds=(a, b), method="bounded",
                        options={"xatol": 1e-12 * b, "maxiter": 500})
    return (float(r.x), float(-r.fun)) if -r.fun >= vals[i] else (float(xs[i]), float(vals[i]))


def simultaneous_margins(eig_sorted, ws):
    """Crossings of the two eigenloci of L(jw) (numpy eigvals, branches by modulus) on the
    grid ws (rad/s), refined by brentq: gain crossings |lambda| = 1, phase crossings lambda
    real negative (Im lambda = 0 with Re lambda < 0, checked at the root)."""
    e = eig_sorted(ws)
    gains, phases = [], []
    for b in (0, 1):
        lam = lambda w: eig_sorted(w)[0, b]
        lm = np.log(np.abs(e[:, b]))
        for k in np.nonzero(np.sign(lm[:-1]) != np.sign(lm[1:]))[0]:
            w = brentq(lambda x: math.log(abs(lam(x))), ws[k], ws[k + 1], xtol=1e-15 * ws[k])
            v = lam(w)
            if abs(abs(v) - 1) < 1e-6:
                gains.append((w / (2 * math.pi), abs(wrap(math.degrees(np.angle(v)) + 180.0))))
        si = e[:, b].imag / np.abs(e[:, b])
        for k in np.nonzero(np.sign(si[:-1]) != np.sign(si[1:]))[0]:
            if not (e[k, b].real < 0 or e[k + 1, b].real < 0):
                continue
            w = brentq(lambda x: lam(x).imag / abs(lam(x)), ws[k], ws[k + 1],
                       xtol=1e-15 * ws[k])
            v = lam(w)
            if v.real < 0 and abs(v.imag / abs(v)) < 1e-6:
                phases.append((w / (2 * math.pi), -20 * math.log10(abs(v))))
    out = {"gain_crossings_hz": sorted(f for f, _ in gains),
           "phase_crossings_hz": sorted(f for f, _ in phases)}
    if gains:
        out["pm_deg"] = min(p for _, p in gains)
    if phases:
        out["gm_db"] = min(abs(g) for _, g in phases)
    return out


N_STEP = 200001


def step_metrics(cl, u, c, tu):
    """Step metrics of both axes' main outputs, in seconds (the model runs in scaled time
    t c)."""
    H = u["H"]
    g = tu / (c * H)
    meas = control.ss([], [], [], [[0.0, -g], [g, 0.0]])  # (M_x, M_y) -> (w_x_meas, w_y_meas)
    sysm = meas * cl
    if u["comp"] is not None:
        # C(s) in scaled time: the coefficient of s^k times c^k
        num, den = np.asarray(u["comp"]["num"], float), np.asarray(u["comp"]["den"], float)
        ns = num * c ** np.arange(len(num) - 1, -1, -1)
        ds = den * c ** np.arange(len(den) - 1, -1, -1)
        wc = control.tf([[[1.0], list(ns)], [list(-ns), [1.0]]],
                        [[[1.0], list(ds)], [list(ds), [1.0]]])
        sysm = control.ss(wc) * sysm
    sigma = min(-p.real for p in control.poles(sysm))
    t = np.linspace(0.0, 10.0 / sigma, N_STEP)  # scaled time
    dt = (t[1] - t[0]) / c
    out = []
    for i in (0, 1):
        y = np.asarray(control.step_response(sysm, T=t, input=i, output=i).outputs).reshape(-1)
        fv = float(control.dcgain(sysm)[i, i])
        k = int(np.argmax(y))
        a, b, cc = y[k - 1], y[k], y[k + 1]
        off = 0.5 * (a - cc) / (a - 2 * b + cc)
        tp, yp = (k + off) * dt, b - 0.25 * (a - cc) * off
        band = 0.02 * abs(fv)
        outside = np.nonzero(np.abs(y - fv) > band)[0]
        j = int(outside[-1])
        e0, e1 = abs(y[j] - fv) - band, abs(y[j + 1] - fv) - band
        out.append({"overshoot_pct": max(0.0, (yp - fv) / fv * 100), "peak_time_s": tp,
                    "settling_time_s": (j + e0 / (e0 - e1)) * dt, "final_value": fv,
                    "dt_s": dt})
    return out


def one(u):
    P, Qx, Qy, c, tu = parts(u)
    H = u["H"]
    cl = closed_loop(P, Qx, Qy)
    poles = [[float(p.real * c), float(p.imag * c)] for p in control.poles(cl)]
    mg = [margins(broken(P, Qx, Qy, ch), c) for ch in (0, 1)]
    PM = control.ss(P.A, P.B[:, :2], P.C, np.zeros((2, 2)))
    lo, hi = u["range_rad_s"]
    ws = np.geomspace(lo, hi, 30001)  # rad/s

    def loop(w):  # 2x2 L(jw) per frequency array, (n, 2, 2)
        s = 1j * np.atleast_1d(w) / c
        pm = np.asarray(PM.frequency_response(np.atleast_1d(w) / c).complex)  # (2, 2, n)
        qx = np.asarray(Qx(s)).reshape(-1)
        qy = np.asarray(Qy(s)).reshape(-1)
        k = np.zeros((len(s), 2, 2), complex)
        k[:, 0, 0], k[:, 1, 1] = qx, -qy
        return np.einsum("ijn,njk->nik", pm, k)

    eye = np.eye(2)

    def sig(kind, w):
        L = loop(w)
        S = np.linalg.inv(eye + L)
        M = {"S": S, "T": L @ S, "D": 0.5 * (S - L @ S)}[kind]
        return np.linalg.svd(M, compute_uv=False)[:, 0]

    sigma = {}
    for kind in ("S", "T", "D"):
        w, v = refine_max(lambda x: sig(kind, x)[0], ws, sig(kind, ws))
        sigma[kind] = {"peak": v, "hz": w / (2 * math.pi)}

    def eig_sorted(w):  # (n, 2) eigenvalues of L(jw), sorted by modulus, largest first
        e = np.linalg.eigvals(loop(w))
        idx = np.argsort(-np.abs(e), axis=1)
        return np.take_along_axis(e, idx, axis=1)

    simultaneous = simultaneous_margins(eig_sorted, ws)

    def wmeas(w):  # (n, 2, 2) measured rates per unit input, [meas][input]
        r = np.asarray(cl.frequency_response(np.atleast_1d(w) / c).complex) * tu / c
        g = np.zeros((r.shape[2], 2, 2), complex)
        g[:, 0, :] = -r[1].T / H
        g[:, 1, :] = r[0].T / H
        if u["comp"] is not None:
            cs = (np.polyval(u["comp"]["num"], 1j * np.atleast_1d(w))
                  / np.polyval(u["comp"]["den"], 1j * np.atleast_1d(w)))
            x, y = g[:, 0, :].copy(), g[:, 1, :].copy()
            g[:, 0, :] = x + cs[:, None] * y
            g[:, 1, :] = y - cs[:, None] * x
        return g

    steps = step_metrics(cl, u, c, tu)
    axes = []
    for i in (0, 1):
        main = lambda w: np.abs(wmeas(w)[:, i, i])
        cross = lambda w: np.abs(wmeas(w)[:, 1 - i, i])
        mv = main(ws)
        below = np.nonzero(mv < 1 / math.sqrt(2))[0]
        bw = None
        if len(below) and below[0] > 0:
            k = below[0]
            bw = brentq(lambda w: main(w)[0] - 1 / math.sqrt(2), ws[k - 1], ws[k],
                        xtol=1e-14 * ws[k], rtol=1e-15) / (2 * math.pi)
        pw, pv = refine_max(lambda w: main(w)[0], ws, mv)
        b0, b1 = u["band_hz"]
        fb = np.geomspace(max(b0, 1e-6 * b1), b1, 4001)
        cw, cv = refine_max(lambda f: cross(2 * math.pi * f)[0], fb, cross(2 * math.pi * fb))
        axes.append({
            "bandwidth_hz": bw,
            "peak_db": 20 * math.log10(max(pv, 1.0)), "peak_hz": pw / (2 * math.pi),
            "cross_pct": [100 * float(cross(2 * math.pi * f)[0]) for f in u["cross_at_hz"]],
            "worst_cross_pct": 100 * cv, "worst_cross_hz": cw, "step": steps[i],
        })
    return {"id": u["id"], "poles": poles, "margins": mg, "sigma": sigma, "axes": axes,
            "simultaneous": simultaneous}


def main():
    items = json.load(sys.stdin)
    json.dump({"versions": {"control": control.__version__, "numpy": np.__version__,
                            "scipy": scipy.__version__},
               "units": [one(u) for u in items]}, sys.stdout)


if __name__ == "__main__":
    main()
