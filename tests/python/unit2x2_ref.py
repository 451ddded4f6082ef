#!/usr/bin/env python3
"""Independent reference for the asymmetric 2x2 model of a unit (issue 15, part 6).

Used by tests/unit_model.rs. Reads JSON from stdin:

    [{"id": "...", "A": ..., "H": ..., "Kx": ..., "Ky": ..., "ktq_x": ..., "ktq_y": ...,
      "T1": ..., "T2": ..., "f_hz": [...]}, ...]

and builds, with python-control, the REAL 2x2 loop of eqs. (1)-(2) with per-channel gains:

    P: inputs (M_x, M_y, w_x, w_y) -> outputs (alpha, beta), from eq. 1 with the absolute
       rotor rates p = alpha' + w_x, q = beta' + w_y as states:
       A p' = -H q + M_x,  A q' = H p + M_y,  alpha' = p - w_x,  beta' = q - w_y;
    C = diag(Q_x, Q_y) on e = (beta, alpha), Q_i = K_i (T1 s + 1)/(T1 s (T2 s + 1)^2),
       M_x = -Q_x beta, M_y = +Q_y alpha (eq. 1's torquer moments);
    closed loop by control.interconnect (10 states; outputs the controller's moments),
    outputs w_x_meas = -M_y/H, w_y_meas = M_x/H (eq. 4), J_x = M_x/ktq_x, J_y = M_y/ktq_y.

Nothing here uses the paper's closed forms (eq. 3-4) or the complex loop. Frequencies are
scaled by c = H/A (the loop built in sigma = s/c, torques in units of H c) so that the
state matrices are O(1), as tests/python/robustness_ref.py does.

Writes JSON: {"versions", "units": [{"id", "resp": [[[re, im] x 2 inputs] x 4 outputs]
per frequency], "poles": [[re, im], ...] (rad/s)}]}.
"""

import json
import sys

try:
    import numpy as np
    import control
except Exception as e:  # pragma: no cover
    print(f"unit2x2_ref.py: cannot import python-control/numpy ({e}); run .ci/run",
          file=sys.stderr)
    sys.exit(3)


def build(u):
    """The closed loop from (w_x, w_y) to the moments (M_x, M_y) (scaled units), the
    10-state closed loop to the controller outputs (for its poles), the frequency scale c
    and the torque unit tu."""
    A, H = u["A"], u["H"]
    c = H / A
    tu = H * c  # torque unit
    a2, h1 = A * c * c / tu, H * c / tu
    # states p, q, alpha, beta (time in 1/c, rates in units of c, moments in tu)
    Ap = np.array([[0, -h1 / a2, 0, 0],
                   [h1 / a2, 0, 0, 0],
                   [1, 0, 0, 0],
                   [0, 1, 0, 0]], dtype=float)
    Bp = np.array([[1 / a2, 0, 0, 0],
                   [0, 1 / a2, 0, 0],
                   [0, 0, -1, 0],
                   [0, 0, 0, -1]], dtype=float)  # inputs M_x, M_y, w_x, w_y
    Cp = np.array([[0, 0, 0, 1], [0, 0, 1, 0]], dtype=float)  # e = (beta, alpha)
    P = control.ss(Ap, Bp, Cp, np.zeros((2, 4)), inputs=["Mx", "My", "wx", "wy"],
                   outputs=["eb", "ea"], name="P")
    t1, t2 = u["T1"] * c, u["T2"] * c
    den = np.polymul([t1, 0], np.polymul([t2, 1], [t2, 1]))
    Qx = control.ss(control.tf([u["Kx"] / tu * t1, u["Kx"] / tu], den))
    Qy = control.ss(control.tf([u["Ky"] / tu * t1, u["Ky"] / tu], den))
    # controller outputs k = diag(1, -1) (Q_x beta, Q_y alpha); M = -k, i.e.
    # M_x = -Q_x beta, M_y = +Q_y alpha
    K = control.ss([], [], [], np.diag([1.0, -1.0])) * control.append(Qx, Qy)
    K = control.ss(K.A, K.B, K.C, K.D, inputs=["eb", "ea"], outputs=["kx", "ky"], name="K")
    # the closed loop (10 states) with the moments as outputs
    cl = control.interconnect(
        [P, K],
        connections=[["P.Mx", "-K.kx"], ["P.My", "-K.ky"], ["K.eb", "P.eb"], ["K.ea", "P.ea"]],
        inplist=["P.wx", "P.wy"],
        outlist=["K.kx", "K.ky"],
    )
    return -1.0 * cl, cl, c, tu


def main():
    items = json.load(sys.stdin)
    units = []
    for u in items:
        M_w, cl, c, tu = build(u)
        H = u["H"]
        rows = []
        for f in u["f_hz"]:
            ws = 2 * np.pi * f / c
            # three frequencies: python-control reads a pair as omega_limits
            r = control.frequency_response(M_w, [ws, 2 * ws, 3 * ws])
            m = np.asarray(r.complex)[:, :, 0] * tu / c  # N m per rad/s, [M_i][w_j]
            outs = [-m[1] / H, m[0] / H, m[0] / u["ktq_x"], m[1] / u["ktq_y"]]
            rows.append([[[float(z.real), float(z.imag)] for z in o] for o in outs])
        poles = [[float(p.real * c), float(p.imag * c)] for p in cl.poles()]
        units.append({"id": u["id"], "resp": rows, "poles": poles})
    json.dump({"versions": {"control": control.__version__, "numpy": np.__version__},
               "units": units}, sys.stdout)


if __name__ == "__main__":
    main()
