

# ----------------------------------------------------------------------------------------
# The sampled loop (the design's `sampling:`), as `dtg-synth verify` judges it.


def build_sampled(objs):
    """The sampled loop as python-control objects: the plant's torque-to-angle part (the
    first two inputs of P) discretized by python-control's zero-order hold
    (sample_system), the exported C(z) times z^-DELAY_SAMPLES, the feedback u = -K y with
    K = k [[0, 1], [-1, 0]]; the closed loop (control.feedback), the loop broken at the
    torquers K Pd, the loop-at-a-time L_x (channel x broken, channel y closed),
    U = -K S (S = (I + Pd K)^-1): the torques for a disturbance on the sampled angles, and
    the measured rates W = M U (w_x_meas = -M_y/H, w_y_meas = +M_x/H). With a compensator,
    its C(z) (COMPENSATOR_Z_NUM/DEN) on the measured-rate samples, x_c = x + Cc y,
    y_c = y - Cc x: the compensated rates Wc, outside the loop."""
    ts = 1.0 / RATE_HZ
    P = objs["P"]
    Pt = control.ss(P.A, P.B[:, 0:2], P.C, P.D[:, 0:2], inputs=["M_x", "M_y"],
                    outputs=["alpha", "beta"], name="P_torques")
    Pd = control.sample_system(Pt, ts, method="zoh", name="Pd")
    Cz = control.tf(CONTROLLER_Z_NUM, CONTROLLER_Z_DEN, ts, name="Cz")
    delay = control.tf([1.0], [1.0] + [0.0] * DELAY_SAMPLES, ts)
    k = control.ss(Cz * delay)
    J = control.ss([], [], [], [[0.0, 1.0], [-1.0, 0.0]], ts)
    Kd = control.append(k, k) * J
    one = control.ss([], [], [], [[1.0]], ts)
    Lid = Kd * Pd
    Lxd = Lid[0, 0] - Lid[0, 1] * control.feedback(one, Lid[1, 1]) * Lid[1, 0]
    # U = -K S = (I + K Pd)^-1 (-K): u = -K (Pd u + d), closed by positive feedback so that
    # its states are the closed loop's (-K times S would keep the controller's integrator
    # at z = 1, unobservable, and lose the precision of the response next to z = 1).
    Ud = control.feedback(-1.0 * Kd, Pd, sign=1)
    Wd = control.ss([], [], [], np.array([[0.0, -1.0], [1.0, 0.0]]) / H, ts) * Ud
    out = dict(Pd=Pd, Cz=Cz, Kd=Kd, CLd=control.feedback(Pd, Kd), Lid=Lid, Lxd=Lxd, Ud=Ud,
               Wd=Wd, Ccz=None, Wcd=None)
    if COMPENSATOR_Z_NUM is not None:
        Ccz = control.tf(COMPENSATOR_Z_NUM, COMPENSATOR_Z_DEN, ts, name="Ccz")
        cz = control.ss(Ccz)
        comp = control.ss([], [], [], np.eye(2), ts) + control.append(cz, cz) * J
        out.update(Ccz=Ccz, Wcd=comp * Wd)
    return out


def zval(sys_, w):
    """The response of a discrete system at z = e^(j w Ts), shape (outputs, inputs)."""
    z = np.exp(1j * w / RATE_HZ)
    return np.asarray(sys_(z, squeeze=False), dtype=complex).reshape(sys_.noutputs,
                                                                      sys_.ninputs)


def on_grid(sys_, grid, i, j):
    """Entry (i, j) of the response of a discrete system on the grid (python-control's
    frequency_response below Nyquist, zval at Nyquist itself, where w Ts may round above
    pi)."""
    fr = np.asarray(sys_.frequency_response(grid[:-1]).complex)
    fr = fr.reshape(sys_.noutputs, sys_.ninputs, len(grid) - 1)[i, j, :]
    return np.append(fr, zval(sys_, grid[-1])[i, j])


def sampled_grid():
    """Frequencies up to Nyquist, rad/s: log-spaced from 1e-6 of Nyquist, and linear and
    dense within 0.1 % of the nutation frequency H/A (aliased below Nyquist), where a
    lightly damped pair of gain crossings can lie a few hundredths of a hertz apart."""
    wn = math.pi * RATE_HZ
    th = math.fmod(H / A / RATE_HZ, 2 * math.pi)
    nut = (2 * math.pi - th if th > math.pi else th) * RATE_HZ
    g = np.geomspace(1e-6 * wn, wn, 8001)
    if 0 < nut < wn:
        g = np.concatenate([g, np.linspace(nut * (1 - 1e-3), min(nut * (1 + 1e-3), wn), 20001)])
    g = np.unique(g[g <= wn])
    g[-1] = wn
    return g


# |L_x| below which python-control's value of it is rounding (a gain margin of 180 dB).
NOISE_FLOOR = 1e-9


def lx_of(li):
    """L_x = Li11 - Li12 Li21/(1 + Li22) from the loop broken at the torquers (2x2, at one
    point or along the last axis). At the values rather than from the state space of L_x:
    there the plant's undamped nutation poles cancel only to rounding and leave a spike
    microhertz wide, with gain crossings of its own."""
    return li[0][0] - li[0][1] * li[1][0] / (1.0 + li[1][1])


def sampled_margins(Lid, grid):
    """Loop-at-a-time margins of the sampled L_x on the unit circle, 0 < w <= Nyquist:
    every sign change of |L| - 1 and of Im L (with Re L < 0) on L_x of python-control's
    frequency response of Lid over the grid, each refined by brentq on L(e^(j w Ts)); a real
    negative L at Nyquist is a phase crossing too. Where |L| < NOISE_FLOOR (next to the
    zero of the hold at z = -1) its sign is rounding: no crossing there. Gain margin:
    min |20 log10 |L|| over the phase crossings; phase margin: min |wrap(arg L + 180)|
    over the gain crossings."""
    from scipy.optimize import brentq
    f = lambda w: lx_of(zval(Lid, w))
    v = lx_of(np.array([[on_grid(Lid, grid, i, j) for j in (0, 1)] for i in (0, 1)]))
    pcs, gcs = [], []
    for i in range(len(grid) - 1):
        a, b = grid[i], grid[i + 1]
        if (abs(v[i]) - 1) * (abs(v[i + 1]) - 1) < 0:
            w = brentq(lambda x: abs(f(x)) - 1, a, b, xtol=1e-15 * b, rtol=1e-15)
            # |L| = 1 there, not a jump of |L| across the plant's nutation pole
            if abs(abs(f(w)) - 1) < 1e-6:
                pm = wrap_deg(math.degrees(np.angle(f(w))) + 180.0)
                gcs.append({"freq_hz": w / (2 * math.pi), "phase_margin_deg": pm})
        if v[i].imag * v[i + 1].imag < 0 and (v[i].real < 0 or v[i + 1].real < 0):
            w = brentq(lambda x: f(x).imag, a, b, xtol=1e-15 * b, rtol=1e-15)
            z = f(w)
            # a real negative value, not a sign change of Im through a pole
            if z.real < 0 and abs(z.imag) <= 1e-6 * abs(z) and abs(z) >= NOISE_FLOOR:
                pcs.append({"freq_hz": w / (2 * math.pi),
                            "gain_margin_db": -20 * math.log10(abs(z))})
    end = f(grid[-1])
    at_end = any(abs(c["freq_hz"] * 2 * math.pi - grid[-1]) <= 1e-9 * grid[-1] for c in pcs)
    real_neg = end.real < 0 and abs(end.imag) <= 1e-9 * abs(end)
    if real_neg and abs(end) >= NOISE_FLOOR and not at_end:
        pcs.append({"freq_hz": grid[-1] / (2 * math.pi),
                    "gain_margin_db": -20 * math.log10(abs(end))})
    bg = min(pcs, key=lambda c: abs(c["gain_margin_db"]), default=None)
    bp = min(gcs, key=lambda c: abs(c["phase_margin_deg"]), default=None)
    return {
        "gain_margin_db": None if bg is None else abs(bg["gain_margin_db"]),
        "gain_margin_hz": None if bg is None else bg["freq_hz"],
        "phase_margin_deg": None if bp is None else abs(bp["phase_margin_deg"]),
        "phase_margin_hz": None if bp is None else bp["freq_hz"],
        "phase_crossings": pcs,
        "gain_crossings": gcs,
    }


def sampled_channels(W, grid):
    """Main and cross channel of measured rates W (the loop's Wd or the compensated Wcd)
    for a body rate on x: its angle is -1/(j w) per unit rate, a disturbance on the
    sampled angles. The main channel's -3 dB bandwidth (the lowest fall below 1/sqrt(2)
    on the grid, refined by brentq; None: not below Nyquist) and the cross error at
    CROSS_ERROR_AT_HZ, keyed like `verify --json`."""
    from scipy.optimize import brentq
    main = lambda w: abs(zval(W, w)[0, 0]) / w
    mv = np.abs(on_grid(W, grid, 0, 0)) / grid
    target = math.sqrt(0.5)
    bw = None
    for i in range(1, len(grid)):
        if mv[i - 1] >= target > mv[i]:
            bw = brentq(lambda w: main(w) - target, grid[i - 1], grid[i],
                        xtol=1e-15 * grid[i], rtol=1e-15) / (2 * math.pi)
            break
    cross = {f"{f:g}": 100 * float(abs(zval(W, 2 * math.pi * f)[1, 0])) / (2 * math.pi * f)
             for f in CROSS_ERROR_AT_HZ}
    return bw, cross


def sample_system_of(num, den):
    """python-control's own map of num/den (descending powers of s) to z as DISCRETIZATION
    maps it (sample_system: bilinear, with prewarp, or zoh; C(z) itself, `direct`, maps a
    compensator by bilinear), den monic; None where python-control has no such map."""
    ts = 1.0 / RATE_HZ
    G = control.tf(num, den)
    if DISCRETIZATION in ("tustin", "direct"):
        Gz = control.sample_system(G, ts, method="bilinear")
    elif DISCRETIZATION == "tustin_prewarp":
        Gz = control.sample_system(G, ts, method="bilinear",
                                   prewarp_frequency=2 * math.pi * PREWARP_HZ)
    elif DISCRETIZATION == "zoh":
        Gz = control.sample_system(G, ts, method="zoh")
    else:
        return None
    pn, pd = np.asarray(Gz.num[0][0], float), np.asarray(Gz.den[0][0], float)
    return pn / pd[0], pd / pd[0]


def coefficient_dev(num, den, mapped):
    """The largest difference of the coefficients of num/den and mapped (both padded to
    one length) over the largest coefficient of mapped, of num and of den; None: no map."""
    if mapped is None:
        return None

    def dev(a, b):
        a, b = np.trim_zeros(np.asarray(a, float), "f"), np.trim_zeros(b, "f")
        n = max(len(a), len(b))
        a, b = np.pad(a, (n - len(a), 0)), np.pad(b, (n - len(b), 0))
        return float(np.abs(a - b).max() / np.abs(b).max())

    return max(dev(num, mapped[0]), dev(den, mapped[1]))


def controller_z_check():
    """How far the exported C(z) is from python-control's own map of Q(s)
    (sample_system_of); None for `matched` (python-control has no such map) and for C(z)
    itself (`direct`: no Q(s))."""
    if DISCRETIZATION == "direct":
        return None
    return coefficient_dev(CONTROLLER_Z_NUM, CONTROLLER_Z_DEN, sample_system_of(Q_NUM, Q_DEN))


def compensator_z_check():
    """How far the exported compensator C(z) is from python-control's own map of Cc(s),
    COMP_NUM/DEN (sample_system_of); None without a compensator or a map."""
    if COMPENSATOR_Z_NUM is None:
        return None
    mapped = sample_system_of(COMP_NUM, COMP_DEN)
    return coefficient_dev(COMPENSATOR_Z_NUM, COMPENSATOR_Z_DEN, mapped)


def sampled_check(objs):
    """The sampled loop's figures `dtg-synth verify --json` reports for the design, from
    python-control's objects: closed-loop z-poles and stability (every |z| < 1), the
    loop-at-a-time margins on the unit circle up to Nyquist, the main channel's
    bandwidth and the cross error; with a compensator those two of the compensated
    outputs, and the loop's under loop_bandwidth_hz, loop_cross_error_pct (as `verify`)."""
    grid = sampled_grid()
    CLd = objs["CLd"]
    zp = np.sort_complex(CLd.poles())
    mags = np.abs(zp)
    bw, cross = sampled_channels(objs["Wd"], grid)
    out = {
        "rate_hz": RATE_HZ,
        "delay_samples": DELAY_SAMPLES,
        "discretization": DISCRETIZATION,
        "nyquist_hz": RATE_HZ / 2,
        "n_states": int(CLd.nstates),
        "z_poles": [[float(p.real), float(p.imag)] for p in zp],
        "max_abs_z": float(mags.max()),
        "stable": bool(mags.max() < 1.0),
        "loop_at_a_time": sampled_margins(objs["Lid"], grid),
        "bandwidth_hz": bw,
        "cross_error_pct": cross,
        "deviations_rel": {"controller_z_vs_sample_system": controller_z_check(),
                           "compensator_z_vs_sample_system": compensator_z_check()},
    }
    if objs["Wcd"] is not None:
        out["loop_bandwidth_hz"], out["loop_cross_error_pct"] = bw, cross
        out["bandwidth_hz"], out["cross_error_pct"] = sampled_channels(objs["Wcd"], grid)
    return out
