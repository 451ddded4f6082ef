#!/usr/bin/env python3
"""Independent reference for the LTI core (src/model/lti): python-control.

Used by tests/lti_reference.rs. Reads JSON from stdin:

    [{"id", "num", "den", "ts": null | Ts, "zoh_ts": null | Ts, "w": [rad/s ...],
      "t_end": s, "steps": n, "feedback": [num, den] | null}, ...]

num/den in descending powers (of s, or of z where ts is given). For each system writes the
frequency response at w (control's frequency_response, rad/s), the poles, the unit-step
response on the uniform grid t = linspace(0, t_end, steps + 1) (continuous) or at the
samples k = 0..steps (discrete), the ZOH discretization's frequency response when zoh_ts is
given (control.sample_system(method='zoh')), and the feedback loop G/(1 + G K)'s
denominator when feedback is given.
"""

import json
import sys

import numpy as np
import control


def cplx(z):
    return [[float(np.real(x)), float(np.imag(x))] for x in np.atleast_1d(z)]


def main():
    cases = json.load(sys.stdin)
    out = []
    for c in cases:
        ts = c.get("ts")
        sys_ = control.tf(c["num"], c["den"], ts) if ts else control.tf(c["num"], c["den"])
        w = np.array(c["w"], dtype=float)
        resp = sys_(1j * w) if not ts else sys_(np.exp(1j * w * ts))
        r = {"id": c["id"], "freq": cplx(resp), "poles": cplx(control.poles(sys_))}
        if ts:
            t = np.arange(c["steps"] + 1) * ts
        else:
            t = np.linspace(0.0, c["t_end"], c["steps"] + 1)
        _, y = control.step_response(sys_, T=t)
        r["step"] = [float(v) for v in np.atleast_1d(y)]
        if c.get("zoh_ts"):
            d = control.sample_system(sys_, c["zoh_ts"], method="zoh")
            r["zoh_freq"] = cplx(d(np.exp(1j * w * c["zoh_ts"])))
        if c.get("feedback"):
            k = control.tf(*c["feedback"], ts) if ts else control.tf(*c["feedback"])
            cl = control.feedback(sys_, k)
            r["feedback_den"] = [float(x) for x in np.atleast_1d(cl.den[0][0])]
            r["feedback_num"] = [float(x) for x in np.atleast_1d(cl.num[0][0])]
        out.append(r)
    json.dump({"versions": {"control": control.__version__, "numpy": np.__version__},
               "systems": out}, sys.stdout)


if __name__ == "__main__":
    main()
