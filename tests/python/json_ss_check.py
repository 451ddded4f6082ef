#!/usr/bin/env python3
"""A consumer of `dtg-synth export --to json-ss` (used by tests/export.rs).

    python3 json_ss_check.py FILE.json

Loads the JSON state space with numpy, builds python-control systems from its matrices
and prints JSON: the closed loop's poles (numpy eigenvalues of A), the cross error
100 |cross(j 2 pi f)| at the file's cross_error_at_hz (loop outputs, and compensated when
the file has a compensator), and the loop-at-a-time margins by python-control's
stability_margins on the file's L_x transfer function (min |gain margin dB| over the phase
crossings, min |phase margin| over the gain crossings).
"""

import json
import math
import sys

try:
    import numpy as np
    import control
except ImportError as e:  # the Rust test turns this into "run .ci/run"
    sys.stderr.write(f"json_ss_check.py: cannot import python-control/numpy ({e}); run .ci/run\n")
    sys.exit(2)


def system(d):
    return control.ss(np.array(d["A"], dtype=float).reshape(len(d["states"]), len(d["states"])),
                      np.array(d["B"], dtype=float).reshape(len(d["states"]), len(d["inputs"])),
                      np.array(d["C"], dtype=float).reshape(len(d["outputs"]), len(d["states"])),
                      np.array(d["D"], dtype=float).reshape(len(d["outputs"]), len(d["inputs"])))


def resp(s, w):
    n = s.A.shape[0]
    return s.C @ np.linalg.solve(1j * w * np.eye(n) - s.A, s.B.astype(complex)) + s.D


def main():
    doc = json.load(open(sys.argv[1]))
    if doc.get("format") != "dtg-synth-ss" or doc.get("version") != 1:
        sys.stderr.write("not a dtg-synth-ss version 1 file\n")
        sys.exit(2)
    cl = system(doc["ss"]["closed_loop"])
    poles = np.linalg.eigvals(cl.A)
    out = {"poles": [[float(p.real), float(p.imag)] for p in poles]}
    freqs = doc["cross_error_at_hz"]
    pct = lambda s: {f"{f:g}": 100 * abs(resp(s, 2 * math.pi * f)[1, 0]) for f in freqs}
    out["loop_cross_error_pct"] = pct(cl)
    if doc["ss"]["closed_loop_compensated"] is not None:
        out["cross_error_pct"] = pct(system(doc["ss"]["closed_loop_compensated"]))
    else:
        out["cross_error_pct"] = out["loop_cross_error_pct"]
    lx = control.tf(doc["tf"]["L_x"]["num"], doc["tf"]["L_x"]["den"])
    gm, pm, _, wpc, wgc, _ = control.stability_margins(lx, returnall=True)
    gm_db = [abs(20 * math.log10(g)) for g, w in zip(np.atleast_1d(gm), np.atleast_1d(wpc)) if w > 0]
    out["gain_margin_db"] = min(gm_db) if gm_db else None
    out["phase_margin_deg"] = float(min(abs(np.atleast_1d(pm)))) if np.size(pm) else None
    print(json.dumps(out))


if __name__ == "__main__":
    main()
