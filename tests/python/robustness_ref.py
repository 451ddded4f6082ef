#!/usr/bin/env python3
"""Independent reference for the robustness metrics of the coupled 2x2 loop (issue 10).

Used by tests/python_reference.rs (installed by .ci/run). Reads JSON from stdin:

    [{"id": "...", "A": ..., "H": ..., "K": ..., "T1": ..., "T2": ...,
      "hints_rad_s": [...]}, ...]

and builds, with python-control, the REAL 2x2 MIMO loop of eqs. (1)-(4) with w = 0:

    P: torques (M_x, M_y) -> angles (alpha, beta), from
       A alpha'' + H beta' = M_x,  A beta'' - H alpha' = M_y
       (state space, states alpha, beta, alpha', beta');
    C = Q(s) [[0, 1], [-1, 0]], Q = K (T1 s + 1) / (T1 s (T2 s + 1)^2)
       (M_x_tq = -Q beta, M_y_tq = +Q alpha, negative feedback u = -C y);
    L = P C,  S = feedback(I, L) = (I + L)^-1,  T = feedback(L, I) = L (I + L)^-1.

Nothing here uses the complex-loop identity of the Rust side: every figure comes from the
real 2x2 matrices (numpy SVD, numpy eigenvalues, python-control feedback/poles).

Writes JSON to stdout: {"versions", "scaled", "slycot", "loops": [...]}, per loop
(frequencies in rad/s of the ORIGINAL loop, always >= 0: sigma_max of the real 2x2 at +w
covers both halves of the complex loop, so our peak frequency is |Rust's|):

  sens / comp / disk: {"peak": max_w sigma_max (linear), "w": where, "at_hints": sigma_max
      at each hint frequency} for S, T and (S - T)/2. The peak: sigma_max on a dense
      grid (log grid over a range from the loop's own poles, clusters around every closed-loop
      pole and around the hints), then every leading local maximum refined by scipy's
      bounded scalar minimisation of -sigma_max(ln w) (the 2x2 SVD itself) to 1e-13 in ln w.
  disk_alpha, disk_gm_db, disk_pm_deg: alpha = 1/peak of (S - T)/2, and the disk gain and
      phase margins from alpha by python-control's disk_margins formulas (the real-axis
      intercepts gamma_min/max of the disk, DPM = arccos((1 + gmin gmax)/(gmin + gmax))).
  disk_margins: python-control's own control.disk_margins(L, omega) where it applies: for a
      MIMO L it needs slycot (ab13md, the mu upper bound for independent complex
      perturbations of both channels). For this loop mu equals sigma_max (L is normal:
      rho <= mu <= sigma_max and rho = sigma_max), so it is the same alpha. null when slycot
      is not importable.
  poles: closed-loop poles = eigenvalues of feedback(L, I) (state space, 10 states);
      min_damping = min -Re p/|p|, max_re = max Re p, stable.
  sim: simultaneous margins of the 2x2 loop from the definition: the same real gain k (or
      phase e^{-j phi}) in both channels puts a closed-loop pole on the imaginary axis iff
      -1/k (or -e^{j phi}) is an eigenvalue of L(jw). The eigenvalues of L(jw) (numpy, on a
      dense grid: 20000 log points, 1e-5-relative spacing within 5 % of the open-loop
      nutation poles, clusters at closed-loop poles) are tracked along w by their
      eigenvectors; sign changes of Im lambda (with Re lambda < 0) and of ln|lambda| are
      refined by scipy's brentq. gm_db = -20 log10|lambda| at phase crossings, pm_deg =
      wrap(arg lambda + 180) at gain crossings; aggregated as min |.|.
  bisect (stable loops only, else null): the same margins from closed-loop poles alone:
      the smallest gain change k (up and down) and rotation R(phi) of the 2-vector of inputs
      (e^{-+j phi} on the two eigen-directions, both signs) for which the state-space closed
      loop A_L - B_L K C_L becomes unstable, by a 0.02 dB / 0.02 deg scan
      (0.2 beyond 60 dB / 60 deg) then bisection.

Frequency scaling: the loop is built in sigma = s/c with c = H/A (nutation) and the
torques in units of H c, so P = [[sigma^2, sigma], [-sigma, sigma^2]]^-1 exactly and the
matrices are O(1); frequencies are multiplied back by c. Gains and phases are unchanged.
Pass --no-scale to build the raw loop (diagnostics).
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
    from scipy.optimize import brentq, minimize_scalar
    import control
except ImportError as e:  # the Rust test turns this into "run .ci/run"
    fail(f"robustness_ref.py: cannot import python-control/numpy/scipy ({e}); run .ci/run")

try:
    import slycot  # noqa: F401  (python-control's MIMO disk_margins needs it)
    HAVE_SLYCOT = True
except ImportError:
    HAVE_SLYCOT = False


def build(item, use_scale):
    """L, S, T, (S-T)/2 as python-control state-space systems, and the scale c."""
    A, H, K, T1, T2 = (item[k] for k in ("A", "H", "K", "T1", "T2"))
    c = H / A if use_scale else 1.0
    u = H * c if use_scale else 1.0  # torque unit
    # P in sigma: (A c^2/u) sigma^2 alpha + (H c/u) sigma beta = M/u, etc.
    a2, h1 = A * c * c / u, H * c / u
    Ap = np.array([[0, 0, 1, 0], [0, 0, 0, 1], [0, 0, 0, -h1 / a2], [0, 0, h1 / a2, 0]])
    Bp = np.array([[0, 0], [0, 0], [1 / a2, 0], [0, 1 / a2]])
    Cp = np.array([[1, 0, 0, 0], [0, 1, 0, 0]])
    P = control.ss(Ap, Bp, Cp, np.zeros((2, 2)))
    # Q(c sigma)/u = (K/u) (T1 c sigma + 1) / (T1 c sigma (T2 c sigma + 1)^2)
    t1, t2 = T1 * c, T2 * c
    Q = control.tf([K / u * t1, K / u], np.polymul([t1, 0], np.polymul([t2, 1], [t2, 1])))
    Qs = control.ss(Q)
    Cc = control.append(Qs, Qs) * control.ss([], [], [], [[0, 1], [-1, 0]])
    L = P * Cc
    I2 = control.ss([], [], [], np.eye(2))
    S = control.feedback(I2, L)
    T = control.feedback(L, I2)
    D = 0.5 * (S - T)
    return L, S, T, D, c


def resp(sys_, w):
    """Complex frequency response C (jw I - A)^-1 B + D, shape (N, 2, 2), at scaled
    frequencies w: numpy's batched solve on the state-space matrices python-control built
    (its own frequency_response solves frequency by frequency, ~100x slower; the two are
    checked against each other in one_loop)."""
    w = np.atleast_1d(np.asarray(w, dtype=float))
    A, B, C, D = sys_.A, sys_.B, sys_.C, sys_.D
    n = A.shape[0]
    if n == 0:
        return np.broadcast_to(D.astype(complex), (len(w),) + D.shape).copy()
    M = 1j * w[:, None, None] * np.eye(n) - A[None, :, :]
    X = np.linalg.solve(M, np.broadcast_to(B.astype(complex), (len(w),) + B.shape))
    return C[None, :, :] @ X + D[None, :, :]


def resp_control(sys_, w):
    """python-control's own frequency_response, shape (N, 2, 2) (for the cross-check)."""
    w = np.asarray(w, dtype=float)
    assert len(w) != 2  # python-control would read two frequencies as omega_limits
    r = control.frequency_response(sys_, w)
    return np.transpose(np.asarray(r.complex), (2, 0, 1))


def smax(M):
    """sigma_max of each 2x2 in a stack, numpy SVD."""
    return np.linalg.svd(M, compute_uv=False)[..., 0]


def clusters(poles, lo, hi):
    """Points around |Im p| of every closed-loop pole, spaced by a fraction of |Re p|."""
    pts = []
    for p in poles:
        wd, half = abs(p.imag), max(abs(p.real), 1e-9 * abs(p))
        if wd <= 0 or abs(p.real) > 0.5 * abs(p):
            continue
        pts.extend(wd + half * np.arange(-200, 201) * 0.05)
        pts.extend(wd * (1 + np.geomspace(1e-6, 1e-1, 200)))
        pts.extend(wd * (1 - np.geomspace(1e-6, 1e-1, 200)))
    pts = np.asarray(pts)
    return pts[(pts > lo) & (pts < hi)]


def peak(sys_, grid, hints):
    """max over w of sigma_max(sys(jw)): dense grid, then each leading local maximum refined."""
    v = smax(resp(sys_, grid))
    f = lambda x: -float(smax(resp(sys_, [math.exp(x)]))[0])
    idx = [i for i in range(len(v))
           if (i == 0 or v[i] >= v[i - 1]) and (i == len(v) - 1 or v[i] >= v[i + 1])]
    idx = sorted(idx, key=lambda i: -v[i])[:8]
    best = (float(v[idx[0]]), float(grid[idx[0]]))
    for i in idx:
        a, b = math.log(grid[max(i - 1, 0)]), math.log(grid[min(i + 1, len(grid) - 1)])
        if b > a:
            r = minimize_scalar(f, bounds=(a, b), method="bounded",
                                options={"xatol": 1e-13, "maxiter": 500})
            cand = (-float(r.fun), math.exp(r.x))
        else:
            cand = (float(v[i]), float(grid[i]))
        if cand[0] > best[0]:
            best = cand
    at = [float(x) for x in smax(resp(sys_, hints))] if len(hints) else []
    return best, at


def wrap_deg(x):
    y = math.fmod(x, 360.0)
    if y <= -180.0:
        y += 360.0
    elif y > 180.0:
        y -= 360.0
    return y


def eig_branch(L, w, vref):
    """The eigenvalue of L(jw) whose eigenvector is closest to vref, and that eigenvector."""
    lam, vec = np.linalg.eig(resp(L, [w])[0])
    k = int(np.argmax(np.abs(vec.conj().T @ vref)))
    return lam[k], vec[:, k]


def simultaneous(L, grid):
    """Phase and gain crossings of the eigenvalues of L(jw) over the grid (scaled w)."""
    M = resp(L, grid)
    lam, vec = np.linalg.eig(M)
    # Track the two branches by eigenvector continuity: swap where the eigenvectors of
    # consecutive points match crosswise better (decided on the raw eig output; the
    # relabelling of point i is the parity of the swaps up to i).
    ov = np.abs(np.einsum("nji,njk->nik", vec[:-1].conj(), vec[1:]))
    swap = ov[:, 0, 1] + ov[:, 1, 0] > ov[:, 0, 0] + ov[:, 1, 1]
    par = np.concatenate([[False], np.logical_xor.accumulate(swap)])
    lam[par] = lam[par][:, ::-1]
    vec[par] = vec[par][:, :, ::-1]
    pcs, gcs = [], []
    fin = np.isfinite(lam[:-1]) & np.isfinite(lam[1:])
    im_change = (np.sign(lam[:-1].imag) != np.sign(lam[1:].imag)) & (
        (lam[:-1].real < 0) | (lam[1:].real < 0))
    lg = np.log(np.abs(lam))
    gain_change = np.sign(lg[:-1]) != np.sign(lg[1:])
    for i, b in zip(*np.nonzero(fin & im_change)):
        vref, w0, w1 = vec[i][:, b], grid[i], grid[i + 1]
        # A sign change through the undamped open-loop pole (|lambda| -> inf, the matrix
        # jwI - A singular at the pole itself) is no crossing.
        try:
            w = brentq(lambda x: eig_branch(L, x, vref)[0].imag, w0, w1,
                       xtol=1e-15 * w0, rtol=1e-15, maxiter=200)
            lw = eig_branch(L, w, vref)[0]
        except np.linalg.LinAlgError:
            continue
        if lw.real < 0 and abs(lw.imag) / abs(lw) < 1e-6 and np.isfinite(abs(lw)):
            pcs.append([w, -20 * math.log10(abs(lw))])
    for i, b in zip(*np.nonzero(fin & gain_change)):
        vref, w0, w1 = vec[i][:, b], grid[i], grid[i + 1]
        w = brentq(lambda x: math.log(abs(eig_branch(L, x, vref)[0])), w0, w1,
                   xtol=1e-15 * w0, rtol=1e-15, maxiter=200)
        lw = eig_branch(L, w, vref)[0]
        if abs(abs(lw) - 1) < 1e-6:
            gcs.append([w, wrap_deg(math.degrees(np.angle(lw)) + 180)])
    pcs.sort()
    gcs.sort()
    return pcs, gcs


def first_unstable(Acl, params):
    """Index of the first parameter whose closed loop A_cl(param) is unstable (None)."""
    mats = np.stack([Acl(p) for p in params])
    re = np.linalg.eigvals(mats).real.max(axis=1)
    bad = np.nonzero(re >= 0)[0]
    return int(bad[0]) if len(bad) else None


def bisect_margin(Acl, step, limit):
    """Smallest x in (0, limit] with A_cl(x) unstable (A_cl(0) stable): a scan in steps of
    `step` up to 60 (dB or deg), 10 x coarser beyond, then bisection."""
    xs = np.concatenate([np.arange(1, int(60 / step) + 1) * step,
                         np.arange(60 + 10 * step, limit + 1e-9, 10 * step)])
    i = first_unstable(Acl, xs)
    if i is None:
        return None
    lo, hi = (xs[i - 1] if i > 0 else 0.0), xs[i]
    for _ in range(80):
        mid = 0.5 * (lo + hi)
        if np.linalg.eigvals(Acl(mid)).real.max() >= 0:
            hi = mid
        else:
            lo = mid
    return 0.5 * (lo + hi)


def bisect_all(L):
    Lss = control.ss(L)
    A, B, C = Lss.A, Lss.B, Lss.C
    gain = lambda sgn: (lambda db: A - 10 ** (sgn * db / 20) * B @ C)
    rot = lambda sgn: (lambda deg: A - B @ np.array(
        [[math.cos(math.radians(deg)), sgn * math.sin(math.radians(deg))],
         [-sgn * math.sin(math.radians(deg)), math.cos(math.radians(deg))]]) @ C)
    return {
        "gm_up_db": bisect_margin(gain(1), 0.02, 200.0),
        "gm_down_db": bisect_margin(gain(-1), 0.02, 200.0),
        "pm_pos_deg": bisect_margin(rot(1), 0.02, 180.0),
        "pm_neg_deg": bisect_margin(rot(-1), 0.02, 180.0),
    }


def disk_from_alpha(alpha):
    """python-control's disk_margins formulas (skew 0) for one alpha."""
    with np.errstate(divide="ignore", invalid="ignore"):
        gmin = (1 - 0.5 * alpha) / (1 + 0.5 * alpha)
        gmax = (1 + 0.5 * alpha) / (1 - 0.5 * alpha)
        gm = 20 * np.log10(np.minimum(1 / gmin, gmax))
        x = (1 + gmin * gmax) / (gmin + gmax)
    gm = None if (np.isnan(gm) or np.isinf(gm) or gmax <= 0) else float(gm)
    pm = 90.0 if np.isinf(gmax) else float(np.degrees(np.arccos(x)))
    return gm, pm


def one_loop(item, use_scale):
    L, S, T, D, c = build(item, use_scale)
    poles = control.feedback(L, control.ss([], [], [], np.eye(2))).poles()
    ol = L.poles()
    # The range: a decade beyond the verifier's on each side, from the loop's own poles:
    # 1e-4 x the smallest and 1e4 x the largest nonzero pole magnitude, open and closed
    # loop (the open loop's poles at s = 0 come out of the eigenvalue solver as ~1e-16,
    # hence the relative floor). Below, |L| ~ 1/w^2 grows past 1e20 and the phase of L(jw)
    # is rounding noise; L tends to -K/(T1 H w^2) there, no crossing.
    mags = np.abs(np.concatenate([poles, ol]))
    mags = mags[mags > 1e-8 * mags.max()]
    lo, hi = mags.min() * 1e-4, mags.max() * 1e4
    hints = np.array([h / c for h in item.get("hints_rad_s", []) if h > 0])
    base = np.geomspace(lo, hi, 4000)
    fine = [base, clusters(poles, lo, hi)]
    for h in hints:
        fine.append(h * (1 + np.linspace(-1e-2, 1e-2, 201)))
    grid = np.unique(np.concatenate(fine))
    out = {"id": item["id"], "scale": c, "n_poles": len(poles)}
    # The batched evaluation against python-control's frequency_response, per frequency
    # relative to the largest entry, over the span of the pole magnitudes (with slycot,
    # python-control evaluates by tb05ad, whose relative error grows to 1e-6 .. 1 far below
    # and above it, where the entries of L span 20 decades; numpy's solve stays at 1e-15
    # against the closed-form 2x2 inverse there).
    chk = np.geomspace(mags.min(), mags.max(), 61) * (1 + 1e-7)
    dev = 0.0
    for sys_ in (L, S, T, D):
        a, b = resp(sys_, chk), resp_control(sys_, chk)
        rel = np.abs(a - b).max(axis=(1, 2)) / np.abs(b).max(axis=(1, 2))
        dev = max(dev, float(rel.max()))
    if dev > 1e-6:
        fail(f"{item['id']}: batched response differs from control.frequency_response: {dev:e}")
    out["resp_check_rel"] = dev
    for name, sys_ in (("sens", S), ("comp", T), ("disk", D)):
        (v, w), at = peak(sys_, grid, hints)
        out[name] = {"peak": v, "w": w * c, "at_hints": at}
    re = poles.real
    stable = bool(np.all(re < 0))
    out["poles"] = {
        "min_damping": float(np.min(-re / np.abs(poles))),
        "max_re": float(re.max() * c),
        "stable": stable,
    }
    alpha = 1.0 / out["disk"]["peak"]
    out["disk_alpha"] = alpha
    out["disk_gm_db"], out["disk_pm_deg"] = disk_from_alpha(alpha)
    out["disk_margins"] = None
    if HAVE_SLYCOT and stable:
        wp = out["disk"]["w"] / c
        om = wp * (1 + np.linspace(-1e-4, 1e-4, 21))
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            dm, dgm, dpm = control.disk_margins(L, om, skew=0.0)
        out["disk_margins"] = {"alpha": float(dm), "gm_db": float(dgm), "pm_deg": float(dpm)}
    # Simultaneous margins: eigenvalues of L(jw) on a dense grid.
    nut = np.abs(ol.imag).max()  # the undamped open-loop pair +-j (scaled H/A)
    sgrid = [np.geomspace(lo, hi, 20000), clusters(poles, lo, hi)]
    sgrid.append(nut * (1 + np.arange(-5000, 5001) * 1e-5))
    sgrid = np.unique(np.concatenate(sgrid))
    sgrid = sgrid[np.abs(sgrid - nut) > 1e-12 * nut]
    pcs, gcs = simultaneous(L, sgrid)
    out["sim"] = {
        "phase_crossings": [[w * c, g] for w, g in pcs],
        "gain_crossings": [[w * c, p] for w, p in gcs],
        "gm_db": min((abs(g) for _, g in pcs), default=None),
        "pm_deg": min((abs(p) for _, p in gcs), default=None),
    }
    out["bisect"] = bisect_all(L) if stable else None
    return out


def main():
    use_scale = "--no-scale" not in sys.argv[1:]
    loops = json.load(sys.stdin)
    res = {
        "versions": {"control": control.__version__, "numpy": np.__version__,
                     "scipy": scipy.__version__, "python": sys.version.split()[0],
                     "slycot": slycot.__version__ if HAVE_SLYCOT else None},
        "scaled": use_scale,
        "slycot": HAVE_SLYCOT,
        "loops": [one_loop(item, use_scale) for item in loops],
    }
    json.dump(res, sys.stdout, allow_nan=False)


if __name__ == "__main__":
    main()
