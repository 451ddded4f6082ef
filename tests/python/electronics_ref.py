#!/usr/bin/env python3
"""Independent reference for the rate noise of src/verify/electronics: python-control.

Used by tests/electronics_reference.rs. Reads JSON from stdin, a list of cases:

    {"id", "A", "H", "num", "den" (Q(s), descending), "rate_hz" (null: analog),
     "delay", "method": tustin | zoh, "pickoff_rad_per_rthz", "adc_bits",
     "adc_range_rad" (null: no ADC), "f_hz": [...], "band_hz": [lo, hi]}

For each: the gyro's two-axis plant (torques to angles) as a state space, on a sampled
loop discretized by control.sample_system(..., 'zoh') with Q(s) mapped by sample_system
('bilinear' or 'zoh') and the delay z^-d; the feedback K = k [[0, 1], [-1, 0]]; the
torques from angle-measurement noise U = -K S, S = (I + P K)^-1 (control.feedback); the
measured rates w_x = -M_y/H, w_y = M_x/H. Writes the noise power gain
|w_x/n_alpha|^2 + |w_x/n_beta|^2 at f_hz (and the same for w_y), the angle density
(pickoff, plus the ADC's q/sqrt(6 fs) on a sampled loop, q = 2 range / 2^bits), and the
rms rate noise over the band in deg/s by scipy.integrate.quad of the one-sided PSD in
ln f, with the closed-loop poles' frequencies as break points.
"""

import json
import sys

import numpy as np
import control
from scipy.integrate import quad


def case(c):
    a, h = c["A"], c["H"]
    F = [[0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, -h / a], [0, 0, h / a, 0]]
    G = [[0, 0], [0, 0], [1 / a, 0], [0, 1 / a]]
    C = [[1, 0, 0, 0], [0, 1, 0, 0]]
    P = control.ss(F, G, C, np.zeros((2, 2)))
    Q = control.tf(c["num"], c["den"])
    fs = c["rate_hz"]
    if fs is None:
        ts = 0
        k = control.ss(Q)
        Pk = P
    else:
        ts = 1.0 / fs
        Pk = control.sample_system(P, ts, method="zoh")
        method = "bilinear" if c["method"] == "tustin" else "zoh"
        Cd = control.sample_system(Q, ts, method=method)
        k = control.ss(Cd * control.tf([1.0], [1.0] + [0.0] * c["delay"], ts))
    perm = control.ss([], [], [], [[0.0, 1.0], [-1.0, 0.0]], ts) if ts else \
        control.ss([], [], [], [[0.0, 1.0], [-1.0, 0.0]])
    eye = control.ss([], [], [], np.eye(2), ts) if ts else control.ss([], [], [], np.eye(2))
    K = control.append(k, k) * perm
    S = control.feedback(eye, Pk * K)
    U = -1 * (K * S)
    cl_poles = S.poles()

    def point(f):
        w = 2 * np.pi * f
        x = np.exp(1j * w * ts) if ts else 1j * w
        u = np.asarray(U(x), complex).reshape(2, 2)
        gx = (abs(u[1, 0]) ** 2 + abs(u[1, 1]) ** 2) / h ** 2
        gy = (abs(u[0, 0]) ** 2 + abs(u[0, 1]) ** 2) / h ** 2
        return gx, gy

    dens = c["pickoff_rad_per_rthz"]
    adc = None
    if fs is not None and c["adc_range_rad"] is not None:
        q = 2.0 * c["adc_range_rad"] / 2.0 ** c["adc_bits"]
        adc = q / np.sqrt(6.0 * fs)
        dens = np.hypot(dens, adc)
    lo, hi = c["band_hz"]
    if ts:
        pf = np.abs(np.angle(cl_poles)) / (2 * np.pi * ts)
    else:
        pf = np.abs(np.imag(cl_poles)) / (2 * np.pi)
    brk = sorted({float(np.log(f)) for f in pf if lo < f < hi})
    integrand = lambda u: dens ** 2 * point(np.exp(u))[0] * np.exp(u)
    var, err = quad(integrand, np.log(lo), np.log(hi), points=brk or None,
                    limit=5000, epsabs=0, epsrel=1e-11)
    gains = [point(f) for f in c["f_hz"]]
    return {
        "id": c["id"],
        "gain_x": [g[0] for g in gains],
        "gain_y": [g[1] for g in gains],
        "angle_rad_per_rthz": float(dens),
        "adc_rad_per_rthz": adc,
        "rms_dps": float(np.degrees(np.sqrt(var))),
        "quad_err_rel": float(err / var),
    }


def main():
    cases = json.load(sys.stdin)
    json.dump([case(c) for c in cases], sys.stdout)


if __name__ == "__main__":
    main()
