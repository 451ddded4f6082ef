# %% [markdown]
# # MG-4: synthesized loop vs the catalog loop, and a bandwidth sweep
#
# A notebook in percent format (`# %%` cells: VS Code, JupyterLab with jupytext, Spyder),
# also a plain script: `python3 docs/python_example.py [OUT_DIR]` from the repository root
# (OUT_DIR defaults to /tmp/dtg_synth_example). Needs the `dtg_synth` package
# (docs/python.md); the Bode plot needs matplotlib and is skipped, saying so, without it.

# %%
import math
import sys
from pathlib import Path

import numpy as np

import dtg_synth

out = Path(sys.argv[1] if len(sys.argv) > 1 else "/tmp/dtg_synth_example")
out.mkdir(parents=True, exist_ok=True)

# %% [markdown]
# ## Design MG-4
# specs/mg4.yaml: bandwidth >= 60 Hz, classical and coupled-loop margins, cross error at
# 20 Hz minimized.

# %%
design = dtg_synth.synthesize("specs/mg4.yaml")
print(f"MG-4: {design.status}, {design.objective_name} = {design.objective:.4g} %")
m = design.metrics
print(f"  bandwidth {m['bandwidth_hz']:.2f} Hz, gain margin {m['gain_margin_db']:.2f} dB, "
      f"phase margin {m['phase_margin_deg']:.2f} deg, disk margin {m['disk_margin_deg']:.2f} deg")

# %% [markdown]
# ## The catalog loop of the same gyro
# `dtg_synth.catalog()` gives the paper's Table 1 loops; one becomes a design file (a dict)
# checked against the same requirements.

# %%
entry = next(e for e in dtg_synth.catalog() if e["gyro"]["name"] == "MG-4")
lp = entry["loop"]
catalog_design = dtg_synth.load_design({
    "name": "mg4-catalog",
    "gyro": "MG-4",
    "loop": {"K": lp["K"], "T1": lp["T1"], "T2": lp["T2"]},
    "requirements": design.to_dict()["requirements"],
})
cat = dtg_synth.verify(catalog_design)
print(f"catalog loop: {cat['status']}, cross error at 20 Hz "
      f"{cat['metrics']['cross_error_pct']['20']:.3g} % (synthesized: {design.objective:.3g} %)")
for c in cat["checks"]:
    if not c["met"]:
        print(f"  fails {c['requirement']}: {c['value']:.4g} vs limit {c['limit']:.4g}")

# %% [markdown]
# ## Bode plot: main and cross channel, both loops

# %%
f_hz = np.geomspace(1.0, 2000.0, 400)
curves = {"synthesized": design.main_cross(f_hz), "catalog": catalog_design.main_cross(f_hz)}
try:
    import matplotlib.pyplot as plt
except ImportError:
    plt = None
    print("matplotlib not installed: no Bode plot (pip install matplotlib)")
if plt is not None:
    fig, (ax_mag, ax_ph) = plt.subplots(2, 1, sharex=True, figsize=(7, 6))
    for label, (main, cross) in curves.items():
        line, = ax_mag.semilogx(f_hz, 20 * np.log10(np.abs(main)), label=f"{label}: main")
        ax_mag.semilogx(f_hz, 20 * np.log10(np.abs(cross)), "--", color=line.get_color(),
                        label=f"{label}: cross")
        ax_ph.semilogx(f_hz, np.degrees(np.unwrap(np.angle(main))), color=line.get_color())
    ax_mag.axhline(-3, color="grey", lw=0.5)
    ax_mag.set_ylabel("|G| [dB]")
    ax_mag.set_ylim(-60, 10)
    ax_mag.legend(fontsize="small")
    ax_ph.set_ylabel("main phase [deg]")
    ax_ph.set_xlabel("frequency [Hz]")
    fig.suptitle("MG-4 rebalance loop: synthesized vs catalog")
    fig.savefig(out / "mg4_vs_catalog_bode.png", dpi=120)
    print(f"wrote {out / 'mg4_vs_catalog_bode.png'}")

# %% [markdown]
# ## The same responses from python-control (needs python-control)

# %%
try:
    systems = design.to_python_control()
except ImportError:
    systems = None
if systems is not None:
    s = 2j * math.pi * 20.0
    main20, cross20 = design.main_cross(20.0)
    print(f"at 20 Hz: dtg_synth cross {abs(cross20):.6g}, python-control {abs(systems.cross(s)):.6g}")

# %% [markdown]
# ## Bandwidth sweep
# MG-4 from 30 to 120 Hz minimum bandwidth (10 specs), the other requirements of
# specs/mg4_classic.yaml: where the cross error goes, and where the margins stop it.

# %%
sweep_file = out / "mg4_bandwidth.yaml"
sweep_file.write_text("""\
name: mg4-bandwidth
gyros: [MG-4]
requirements:
  bandwidth_hz: {from: 30, to: 120, steps: 10}
  gain_margin_db: 10
  phase_margin_deg: 45
  cross_error_at_hz: 20
  peak_db: 3
""")
rows = dtg_synth.sweep(sweep_file, out / "sweep")
records = rows.to_dict("records") if hasattr(rows, "to_dict") else rows


def get(r, key):
    """A row's value by dotted key (a DataFrame's rows are flattened, a list's nested)."""
    if key in r:
        return r[key]
    for part in key.split("."):
        r = r[part]
    return r


print("bandwidth_hz  status      cross error at 20 Hz [%]  K [N*m/rad]")
for r in sorted(records, key=lambda r: get(r, "inputs.requirements.bandwidth_hz")):
    print(f"{get(r, 'inputs.requirements.bandwidth_hz'):12.0f}  {get(r, 'status'):10}  "
          f"{get(r, 'metrics.cross_error_20hz_pct'):24.3f}  {get(r, 'loop.K'):.4g}")
