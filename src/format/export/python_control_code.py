
def ss_of(d, name):
    """A python-control state-space system from one of the dicts above."""
    return control.ss(d["A"], d["B"], d["C"], d["D"], states=d["states"],
                      inputs=d["inputs"], outputs=d["outputs"], name=name)


def named(sys_, inputs, outputs, name):
    """sys_ with signal names (for control.interconnect)."""
    return control.ss(sys_.A, sys_.B, sys_.C, sys_.D, inputs=inputs, outputs=outputs,
                      name=name)


def build():
    """The plant, loop, controller, compensator, closed loops and L_x as python-control
    objects. The interconnection is python-control's own (interconnect, feedback); the
    dtg-synth realizations are kept beside it (*_rust) for comparison."""
    P = ss_of(PLANT, "P")  # inputs M_x, M_y (N*m), w_x, w_y (rad/s); outputs alpha, beta
    p_den = [A * A, 0.0, H * H, 0.0]
    P_tf = control.tf([[[A, 0.0], [-H]], [[H], [A, 0.0]]], [[p_den, p_den], [p_den, p_den]],
                      inputs=["M_x", "M_y"], outputs=["alpha", "beta"], name="P_tf")
    Q = control.tf(Q_NUM, Q_DEN, name="Q")
    Qs = control.ss(Q)
    J = control.ss([], [], [], [[0.0, 1.0], [-1.0, 0.0]])
    C = named(control.append(Qs, Qs) * J, ["alpha", "beta"], ["neg_M_x_tq", "neg_M_y_tq"], "C")
    # Torquers: M_tq = -C y.
    ctrl = named(-C, ["alpha", "beta"], ["M_x", "M_y"], "ctrl")
    # Measured rates: w_x_meas = -M_y_tq/H, w_y_meas = +M_x_tq/H.
    meas = control.ss([], [], [], np.array([[0.0, -1.0], [1.0, 0.0]]) / H,
                      inputs=["M_x", "M_y"], outputs=["w_x_meas", "w_y_meas"], name="meas")
    CL = control.interconnect([P, ctrl, meas], inplist=["w_x", "w_y"],
                              outlist=["w_x_meas", "w_y_meas"], name="CL")
    objs = dict(P=P, P_tf=P_tf, Q=Q, C=C, CL=CL, P_rust=P, C_rust=ss_of(CONTROLLER, "C_rust"),
                CL_rust=ss_of(CLOSED_LOOP, "CL_rust"), Comp=None, CLc=None, CLc_rust=None)
    if COMP_NUM is not None:
        Cc = control.ss(control.tf(COMP_NUM, COMP_DEN))
        I2 = control.ss([], [], [], np.eye(2))
        comp = named(I2 + control.append(Cc, Cc) * J, ["w_x_meas", "w_y_meas"],
                     ["w_x_c", "w_y_c"], "comp")
        objs["Cc"] = control.tf(COMP_NUM, COMP_DEN, name="Cc")
        objs["Comp"] = comp
        objs["CLc"] = control.interconnect([P, ctrl, meas, comp], inplist=["w_x", "w_y"],
                                           outlist=["w_x_c", "w_y_c"], name="CLc")
        objs["CLc_rust"] = ss_of(CLOSED_LOOP_COMP, "CLc_rust")
    # Loop-at-a-time: the loop at the plant's torque input is C P; break channel x there
    # and keep channel y closed: L_x = Li11 - Li12 (1 + Li22)^-1 Li21.
    Li = C * P[:, 0:2]
    one = control.ss([], [], [], [[1.0]])
    objs["Lx"] = Li[0, 0] - Li[0, 1] * control.feedback(one, Li[1, 1]) * Li[1, 0]
    objs["Lx_tf"] = control.tf(LX_NUM, LX_DEN, name="Lx_tf")
    objs["main_tf"] = control.tf(MAIN_NUM, MAIN_DEN, name="main_tf")
    objs["cross_tf"] = control.tf(CROSS_NUM, CROSS_DEN, name="cross_tf")
    return objs


def resp(sys_, w):
    """Frequency response at w rad/s, shape (outputs, inputs): num/den by numpy's polyval
    for a transfer function, C (jw I - A)^-1 B + D by numpy's solve for state space."""
    if isinstance(sys_, control.TransferFunction):
        num, den, z = sys_.num, sys_.den, 1j * w
        return np.array([[np.polyval(num[i][j], z) / np.polyval(den[i][j], z)
                          for j in range(sys_.ninputs)] for i in range(sys_.noutputs)])
    s = control.ss(sys_)
    n = s.A.shape[0]
    if n == 0:
        return s.D.astype(complex)
    return s.C @ np.linalg.solve(1j * w * np.eye(n) - s.A, s.B.astype(complex)) + s.D


def rel_dev(a, b, ws):
    """max over ws of max |a - b| / max |b| of two systems' responses."""
    return max(float(np.abs(resp(a, w) - resp(b, w)).max() / np.abs(resp(b, w)).max())
               for w in ws)


def wrap_deg(x):
    y = math.fmod(x, 360.0)
    if y <= -180.0:
        y += 360.0
    elif y > 180.0:
        y -= 360.0
    return y


def refine(f, w0):
    """A root of f near w0 (bracketed within a relative 1e-6 .. 1e-2), or None."""
    from scipy.optimize import brentq
    for d in (1e-6, 1e-5, 1e-4, 1e-3, 1e-2):
        lo, hi = w0 * (1 - d), w0 * (1 + d)
        if f(lo) * f(hi) < 0:
            return brentq(f, lo, hi, xtol=1e-15 * w0, rtol=1e-15, maxiter=200)
    return None


def margins(objs):
    """Loop-at-a-time margins: python-control's stability_margins on L_x (all crossings),
    each crossing refined on the response of the L_x python-control built from the 2x2
    loop. Gain margin: min |20 log10 |L_x|| over the phase crossings; phase margin: min
    |wrap(arg L_x + 180)| over all gain crossings (as `dtg-synth verify`)."""
    lx = lambda w: complex(resp(objs["Lx"], w)[0, 0])
    gm, pm, sm, wpc, wgc, wms = control.stability_margins(objs["Lx_tf"], returnall=True)
    pcs, gcs, dropped = [], [], []
    for w0 in np.atleast_1d(wpc):
        w = refine(lambda x: lx(x).imag, float(w0)) if w0 > 0 else None
        if w is None or lx(w).real >= 0:
            dropped.append(float(w0))
            continue
        pcs.append({"freq_hz": w / (2 * math.pi), "gain_margin_db": -20 * math.log10(abs(lx(w)))})
    for w0 in np.atleast_1d(wgc):
        w = refine(lambda x: math.log(abs(lx(x))), float(w0)) if w0 > 0 else None
        if w is None:
            dropped.append(float(w0))
            continue
        pm_deg = wrap_deg(math.degrees(np.angle(lx(w))) + 180.0)
        gcs.append({"freq_hz": w / (2 * math.pi), "phase_margin_deg": pm_deg})
    best_g = min(pcs, key=lambda c: abs(c["gain_margin_db"]), default=None)
    best_p = min(gcs, key=lambda c: abs(c["phase_margin_deg"]), default=None)
    return {
        "gain_margin_db": None if best_g is None else abs(best_g["gain_margin_db"]),
        "gain_margin_hz": None if best_g is None else best_g["freq_hz"],
        "phase_margin_deg": None if best_p is None else abs(best_p["phase_margin_deg"]),
        "phase_margin_hz": None if best_p is None else best_p["freq_hz"],
        "phase_crossings": pcs,
        "gain_crossings": gcs,
        "unconfirmed_rad_s": dropped,
    }


def bandwidth_hz(sys_):
    """Lowest frequency where |main| (output 1 from input w_x) falls below 1/sqrt(2)."""
    from scipy.optimize import brentq
    g = lambda w: abs(resp(sys_, w)[0, 0]) - math.sqrt(0.5)
    ws = 2 * math.pi * np.geomspace(1e-4, 1e6, 20001)
    prev = g(ws[0])
    for w0, w1 in zip(ws[:-1], ws[1:]):
        cur = g(w1)
        if prev >= 0 > cur:
            return brentq(g, w0, w1, xtol=1e-15 * w0, rtol=1e-15) / (2 * math.pi)
        prev = cur
    return None


def cross_pct(sys_):
    """|cross(j 2 pi f)| * 100 at CROSS_ERROR_AT_HZ, keyed like `verify --json`."""
    return {f"{f:g}": 100 * abs(resp(sys_, 2 * math.pi * f)[1, 0]) for f in CROSS_ERROR_AT_HZ}


def check(objs):
    """The figures `dtg-synth verify --json` reports, from python-control's objects."""
    CL = objs["CL"]
    poles = np.sort_complex(CL.poles())
    out_sys = objs["CLc"] if objs["CLc"] is not None else CL
    ws = 2 * math.pi * np.geomspace(0.1, 1e4, 41)
    main_cross = max(
        rel_dev(objs["main_tf"], CL[0, 0], ws), rel_dev(objs["cross_tf"], CL[1, 0], ws))
    dev = {
        "closed_loop_vs_rust": rel_dev(objs["CL_rust"], CL, ws),
        "controller_vs_rust": rel_dev(objs["C_rust"], objs["C"], ws),
        "lx_tf_vs_2x2": rel_dev(objs["Lx_tf"], objs["Lx"], ws),
        "main_cross_tf_vs_closed_loop": main_cross,
        "plant_tf_vs_ss": rel_dev(objs["P_tf"], objs["P"][:, 0:2], ws),
    }
    if objs["CLc"] is not None:
        dev["closed_loop_comp_vs_rust"] = rel_dev(objs["CLc_rust"], objs["CLc"], ws)
    return {
        "design": NAME,
        "versions": {"python-control": control.__version__, "numpy": np.__version__},
        "n_states": int(CL.nstates),
        "poles": [[float(p.real), float(p.imag)] for p in poles],
        "max_pole_re_per_s": float(poles.real.max()),
        "stable": bool(poles.real.max() < 0),
        "loop_at_a_time": margins(objs),
        "bandwidth_hz": bandwidth_hz(out_sys),
        "loop_bandwidth_hz": bandwidth_hz(CL),
        "cross_error_pct": cross_pct(out_sys),
        "loop_cross_error_pct": cross_pct(CL),
        "deviations_rel": dev,
    }


if __name__ == "__main__":
    objects = build()
    if "--check" in sys.argv[1:]:
        print(json.dumps(check(objects), indent=2))
