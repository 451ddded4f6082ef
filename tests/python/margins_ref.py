#!/usr/bin/env python3
"""Independent reference for loop-at-a-time margins: python-control's stability_margins.

Used by tests/python_reference.rs (installed by .ci/run). Reads JSON from stdin:

    [{"id": "...", "num": [...], "den": [...]}, ...]

num/den are the coefficients of L_x(s) in descending powers of s. Writes JSON to stdout:

    {"versions": {...}, "loops": [{"id", "scale", "gm", "pm", "wpc", "wgc",
                                   "excluded", "cl_max_re", "cl_max_re_rel", "stable"}]}

gm: gain margins as gain factors (1/|L| at each phase crossing), pm: phase margins in
degrees (python-control's convention, mod(arg L, 360) - 180), wpc/wgc: phase/gain crossing
frequencies in rad/s of the ORIGINAL (unscaled) loop, every crossing python-control returns
with returnall=True, in its order (sorted by frequency).

python-control semantics (control/margins.py, 'poly' method for continuous-time tf):
  * phase crossings are the real roots w >= 0 of Im(num(jw) conj(den(jw))) (np.roots; a
    root counts only if numpy returns it with an imaginary part exactly 0), kept where
    L(jw) <= 0 in numpy's complex ordering, i.e. Re L < 0: crossings of the positive real
    axis (arg L = 0) are dropped;
  * gain crossings are the real roots w > 0 of |num(jw)|^2 - |den(jw)|^2;
  * every crossing is returned (no de-duplication), so the several gain crossings near
    the nutation frequency all appear.
  * w = 0: L_x has a double pole at s = 0 (L_x ~ K/(T1 H s^2), phase -> -180 deg as
    w -> 0), so w = 0 is a (double) root of the phase-crossing polynomial. python-control
    evaluates L(0) = inf + nan j there and the `<= 0` test is False for nan, so the w -> 0
    asymptote is NOT reported. We keep a guard anyway: any crossing at w <= 0 or with a
    non-finite response is moved to "excluded" with the reason (degenerate: the w = 0
    asymptote or |L| = 0 at w -> inf), never compared.

Frequency scaling. The coefficients of L_x span ~20 decades (A^2 T1^2 T2^4 s^10 ... T1 H K s^2)
and python-control squares them again (degree-20 polynomial for |L| = 1), so np.roots is
fed a polynomial whose coefficients span ~40 decades. We therefore hand python-control
L(c sigma) with c chosen from the data alone: the geometric mean of the magnitudes of the
nonzero roots of den, (|lowest nonzero coeff| / |leading coeff|)^(1/(#nonzero roots)).
In sigma the roots are O(1) and the coefficients well balanced. Gain and phase of
L(c sigma) at sigma = w/c equal those of L at w, so the margins (dB, deg) are unchanged
and the crossing frequencies are multiplied back by c. python-control remains the
reference: it still finds every crossing by its own polynomial method. Pass --no-scale
to feed the raw coefficients instead (diagnostics; see tests/python_reference.rs).
"""

import json
import math
import sys
import warnings


def fail(msg):
    sys.stderr.write(msg + "\n")
    sys.exit(2)


try:
    import numpy as np
    import scipy
    import control
except ImportError as e:  # the Rust test turns this into "run .ci/run"
    fail(f"margins_ref.py: cannot import python-control/numpy/scipy ({e}); run .ci/run")


def trim(c):
    """Drop leading zeros of a descending coefficient list."""
    c = np.asarray(c, dtype=float)
    nz = np.nonzero(c)[0]
    return c[nz[0]:] if len(nz) else np.zeros(1)


def scale_from_den(den):
    """Geometric mean of the nonzero root magnitudes of den (descending coefficients)."""
    nz = np.nonzero(den)[0]
    lead, low = nz[0], nz[-1]
    n_roots = low - lead  # roots other than the ones at s = 0
    if n_roots <= 0:
        return 1.0
    return (abs(den[low]) / abs(den[lead])) ** (1.0 / n_roots)


def scaled(c, scale):
    """Coefficients of p(scale * sigma), descending."""
    n = len(c) - 1
    return np.array([a * scale ** (n - i) for i, a in enumerate(c)])


def one_loop(item, use_scale):
    num, den = trim(item["num"]), trim(item["den"])
    c = scale_from_den(den) if use_scale else 1.0
    ns, ds = scaled(num, c), scaled(den, c)
    # One common factor for num and den (L is unchanged): largest coefficient = 1.
    k = max(np.max(np.abs(ns)), np.max(np.abs(ds)))
    ns, ds = ns / k, ds / k
    L = control.tf(ns, ds)
    with warnings.catch_warnings():
        warnings.simplefilter("ignore")
        gm, pm, _sm, wpc, wgc, _wms = control.stability_margins(L, returnall=True)
    gm, pm = np.atleast_1d(gm), np.atleast_1d(pm)
    wpc, wgc = np.atleast_1d(wpc) * c, np.atleast_1d(wgc) * c
    out = {"id": item["id"], "scale": c, "gm": [], "wpc": [], "pm": [], "wgc": [],
           "excluded": []}
    for g, w in zip(gm, wpc):
        if w > 0 and math.isfinite(g) and g > 0:
            out["gm"].append(float(g))
            out["wpc"].append(float(w))
        else:
            out["excluded"].append(f"phase crossing at w={w!r} gm={g!r}: degenerate")
    for p, w in zip(pm, wgc):
        if w > 0 and math.isfinite(p):
            out["pm"].append(float(p))
            out["wgc"].append(float(w))
        else:
            out["excluded"].append(f"gain crossing at w={w!r} pm={p!r}: degenerate")
    # Closed loop of the two-channel system: den + num of L_x = A^2 s^4 D^2 + (H s D + N)^2
    # (L_x = N (N + HsD) / (A^2 s^4 D^2 + HsD (N + HsD)), so den + num = A^2 s^4 D^2 +
    # (N + HsD)^2). Roots by numpy, on the same scaled polynomial (roots scale by c).
    char = np.polyadd(ns, ds)
    roots = np.roots(char) * c
    re = roots.real
    i = int(np.argmax(re))
    out["cl_max_re"] = float(re[i])
    out["cl_max_re_rel"] = float(re[i] / abs(roots[i])) if abs(roots[i]) > 0 else 0.0
    out["stable"] = bool(np.all(re < 0))
    return out


def main():
    use_scale = "--no-scale" not in sys.argv[1:]
    loops = json.load(sys.stdin)
    res = {
        "versions": {"control": control.__version__, "numpy": np.__version__,
                     "scipy": scipy.__version__, "python": sys.version.split()[0]},
        "scaled": use_scale,
        "loops": [one_loop(item, use_scale) for item in loops],
    }
    json.dump(res, sys.stdout, allow_nan=False)


if __name__ == "__main__":
    main()
