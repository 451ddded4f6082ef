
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
    objs["Li"] = Li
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


def local_extrema(vals, k=3, largest=True):
    """Indices of the k most extreme interior local maxima (minima) of a sampled curve,
    the grid's ends included as candidates."""
    v = np.asarray(vals) if largest else -np.asarray(vals)
    idx = [i for i in range(len(v))
           if (i == 0 or v[i] >= v[i - 1]) and (i == len(v) - 1 or v[i] >= v[i + 1])]
    return sorted(idx, key=lambda i: -v[i])[:k]


def refine_max(f, ws, vals, k=3):
    """max of f over w: the k best local maxima of the samples vals = f(ws), each refined
    by scipy's bounded Brent between its neighbours. Returns (w, f(w))."""
    from scipy.optimize import minimize_scalar
    best = None
    for i in local_extrema(vals, k):
        lo, hi = ws[max(i - 1, 0)], ws[min(i + 1, len(ws) - 1)]
        r = minimize_scalar(lambda x: -f(x), bounds=(lo, hi), method="bounded",
                            options={"xatol": 1e-13 * ws[i], "maxiter": 500})
        cand = (float(r.x), float(-r.fun)) if -r.fun >= vals[i] else (float(ws[i]), float(vals[i]))
        if best is None or cand[1] > best[1]:
            best = cand
    return best


def grid_w():
    """The frequency grid of the peak searches, rad/s (1e-4 Hz to 1e6 Hz)."""
    return 2 * math.pi * np.geomspace(1e-4, 1e6, 40001)


def main_peak(sys_):
    """Peak of |main| (output 1 from w_x) over frequency: (dB, Hz)."""
    ws = grid_w()
    mag = lambda w: abs(resp(sys_, w)[0, 0])
    fr = sys_[0, 0].frequency_response(ws)
    w, m = refine_max(mag, ws, np.abs(np.squeeze(fr.complex)))
    return 20 * math.log10(m), w / (2 * math.pi)


def sigma_peaks(objs):
    """Peaks of sigma_max of S = (I + L)^-1 and T = L (I + L)^-1 of the 2x2 loop L = C P
    (python-control's feedback), dB and Hz: {'S': (db, hz), 'T': (db, hz)}."""
    Li = objs["Li"]
    I2 = control.ss([], [], [], np.eye(2))
    out = {}
    ws = grid_w()
    for key, sys_ in (("S", control.feedback(I2, Li)), ("T", control.feedback(Li, I2))):
        fr = np.asarray(sys_.frequency_response(ws).complex)  # (2, 2, n)
        sig = np.linalg.svd(np.moveaxis(fr, 2, 0), compute_uv=False)[:, 0]
        f = lambda w, s=sys_: float(np.linalg.svd(resp(s, w), compute_uv=False)[0])
        w, m = refine_max(f, ws, sig)
        out[key] = (20 * math.log10(m), w / (2 * math.pi))
    return out


def disk_margin(objs):
    """Balanced (skew 0) disk margin of the 2x2 loop L = C P by python-control's
    disk_margins (slycot's mu upper bound per frequency): its minimum over a grid, each
    of the three smallest local minima refined by bounded Brent. alpha, gain margin
    (dB), phase margin (deg) as disk_margins gives them, and the frequency (Hz)."""
    Li = objs["Li"]
    ws = 2 * math.pi * np.geomspace(1e-4, 1e6, 4001)
    dm, _, _ = control.disk_margins(Li, ws, skew=0.0, returnall=True)
    one = lambda w: control.disk_margins(Li, np.array([w]), skew=0.0, returnall=True)
    w, neg = refine_max(lambda w: -float(one(w)[0][0]), ws, -np.asarray(dm))
    a, g, p = (float(x[0]) for x in one(w))
    return {"alpha": a, "gain_margin_db": g, "phase_margin_deg": p, "hz": w / (2 * math.pi)}


def simultaneous_margins(objs):
    """Margins for the same gain (phase) change in both channels: classical margins of the
    eigenvalue loci of the 2x2 loop L = C P (python-control's responses). With identical
    channels L(jw) = [[a, b], [-b, a]] (checked in deviations_rel), so its eigenvalues are
    a + j b and a - j b, each continuous in w. Crossings found on a grid and refined by
    brentq; frequencies as |Hz|."""
    Li = objs["Li"]
    ws = grid_w()
    fr = np.asarray(Li.frequency_response(ws).complex)
    lam = [fr[0, 0] + 1j * fr[0, 1], fr[0, 0] - 1j * fr[0, 1]]
    at = lambda w, k: (lambda M: M[0, 0] + (1j if k == 0 else -1j) * M[0, 1])(resp(Li, w))
    from scipy.optimize import brentq
    def root(f, i):
        """The root of f in the grid step i (or, where the per-point response does not
        change sign there, the steps beside it), or None. A sign change across a pole of
        the loop (the nutation pole at +jH/A) is no crossing: None."""
        for lo, hi in ((i, i + 1), (max(i - 1, 0), min(i + 2, len(ws) - 1))):
            if f(ws[lo]) * f(ws[hi]) < 0:
                try:
                    w = brentq(f, ws[lo], ws[hi], xtol=1e-15 * ws[lo], rtol=1e-15)
                    v = f(w)
                except (np.linalg.LinAlgError, ZeroDivisionError, ValueError):
                    return None
                return w if math.isfinite(v) and abs(v) < 1e-6 else None
        return None

    pcs, gcs = [], []
    for k in (0, 1):
        lg, im = np.log(np.abs(lam[k])), lam[k].imag
        for i in range(len(ws) - 1):
            if lg[i] * lg[i + 1] < 0:
                w = root(lambda x: math.log(abs(at(x, k))), i)
                if w is not None:
                    pm = wrap_deg(math.degrees(np.angle(at(w, k))) + 180.0)
                    gcs.append({"freq_hz": w / (2 * math.pi), "phase_margin_deg": pm})
            if im[i] * im[i + 1] < 0:
                w = root(lambda x: at(x, k).imag, i)
                if w is None:
                    continue
                z = at(w, k)
                # a real negative value, not a sign change of Im through a pole
                if z.real < 0 and abs(z.imag) <= 1e-6 * abs(z):
                    pcs.append({"freq_hz": w / (2 * math.pi),
                                "gain_margin_db": -20 * math.log10(abs(z))})
    bg = min(pcs, key=lambda c: abs(c["gain_margin_db"]), default=None)
    bp = min(gcs, key=lambda c: abs(c["phase_margin_deg"]), default=None)
    return {
        "gain_margin_db": None if bg is None else abs(bg["gain_margin_db"]),
        "gain_margin_hz": None if bg is None else bg["freq_hz"],
        "phase_margin_deg": None if bp is None else abs(bp["phase_margin_deg"]),
        "phase_margin_hz": None if bp is None else bp["freq_hz"],
        "phase_crossings": sorted(pcs, key=lambda c: c["freq_hz"]),
        "gain_crossings": sorted(gcs, key=lambda c: c["freq_hz"]),
    }


def step_figures(sys_):
    """Unit step of w_x, main channel: overshoot (%), peak time (s) and settling times (s,
    the last time outside +-2 % and +-0.1 % of the final value). python-control's
    step_response on a grid to ten time constants of the slowest pole, then the peak
    (bounded Brent) and the last band crossings (brentq) refined on the exact response
    C A^-1 (e^(A t) - I) B + D (scipy's expm). Every figure None for an unstable loop
    (no final value to settle to)."""
    from scipy.linalg import expm
    from scipy.optimize import brentq, minimize_scalar
    s = control.ss(sys_[0, 0])
    A, B, C, D = s.A, s.B[:, 0], s.C[0, :], float(s.D[0, 0])
    p = np.linalg.eigvals(A)
    if p.real.max() >= 0:
        return {"overshoot_pct": None, "peak_time_s": None, "settling_time_s": None,
                "settling_time_0p1_pct_s": None}
    Ainv_B = np.linalg.solve(A, B)
    y = lambda t: float(C @ (expm(A * t) @ Ainv_B - Ainv_B)) + D
    yf = D - float(C @ Ainv_B)
    t_end = 10.0 / float(-p.real.max())
    dt = min(t_end / 40000, 1.0 / (8 * float(np.abs(p).max())))
    T = np.arange(0.0, t_end + dt / 2, dt)
    ys = np.asarray(control.step_response(s, T).outputs).reshape(-1)
    i = int(np.argmax(ys))
    lo, hi = T[max(i - 1, 0)], T[min(i + 1, len(T) - 1)]
    r = minimize_scalar(lambda t: -y(t), bounds=(lo, hi), method="bounded",
                        options={"xatol": 1e-14, "maxiter": 500})
    t_pk, y_pk = (float(r.x), -float(r.fun)) if -r.fun >= ys[i] else (float(T[i]), float(ys[i]))

    def settling(fraction):
        band = fraction * abs(yf)
        out = np.abs(ys - yf) > band
        last = int(np.nonzero(out)[0].max()) if out.any() else None
        if last is None:
            return 0.0
        if last + 1 < len(T):
            return brentq(lambda t: abs(y(t) - yf) - band, T[last], T[last + 1], xtol=1e-15)
        return None

    return {"overshoot_pct": 100 * (y_pk - yf) / yf, "peak_time_s": t_pk,
            "settling_time_s": settling(0.02), "settling_time_0p1_pct_s": settling(0.001)}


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
    # L = C P has the structure [[a, b], [-b, a]] of identical channels.
    Mw = [resp(objs["Li"], w) for w in ws]
    dev["loop_2x2_structure"] = max(
        float(max(abs(M[0, 0] - M[1, 1]), abs(M[0, 1] + M[1, 0])) / np.abs(M).max())
        for M in Mw)
    wn, zeta, _ = CL.damp()
    peak_db, peak_hz = main_peak(out_sys)
    loop_peak_db, loop_peak_hz = main_peak(CL)
    sig = sigma_peaks(objs)
    dm = disk_margin(objs)
    step = step_figures(out_sys)
    loop_step = step_figures(CL)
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
        "peak_db": peak_db,
        "peak_hz": peak_hz,
        "loop_peak_db": loop_peak_db,
        "loop_peak_hz": loop_peak_hz,
        "simultaneous": simultaneous_margins(objs),
        "disk_margin_alpha": dm["alpha"],
        "disk_margin_db": dm["gain_margin_db"],
        "disk_margin_deg": dm["phase_margin_deg"],
        "disk_margin_hz": dm["hz"],
        "sensitivity_peak_db": sig["S"][0],
        "sensitivity_peak_hz": sig["S"][1],
        "complementary_peak_db": sig["T"][0],
        "complementary_peak_hz": sig["T"][1],
        "min_damping": float(np.min(zeta)),
        "min_decay_rate_per_s": float(-poles.real.max()),
        "overshoot_pct": step["overshoot_pct"],
        "peak_time_s": step["peak_time_s"],
        "settling_time_s": step["settling_time_s"],
        "settling_time_0p1_pct_s": step["settling_time_0p1_pct_s"],
        "loop_overshoot_pct": loop_step["overshoot_pct"],
        "loop_peak_time_s": loop_step["peak_time_s"],
        "loop_settling_time_s": loop_step["settling_time_s"],
        "loop_settling_time_0p1_pct_s": loop_step["settling_time_0p1_pct_s"],
        "deviations_rel": dev,
    }

