"""Tests of the Python package dtg_synth against the command line (the same library: equal
results, number for number) and python-control (the exported systems).

Run from the repository root after installing the package (`.ci/run` does both):
    .venv/bin/python3 -m pytest python/tests
The command line is $DTG_SYNTH_BIN, else target/release/dtg-synth (`cargo build --release`);
without it the CLI comparisons are skipped, except under CI=true, where they fail.
"""

import json
import math
import os
import re
import shutil
import subprocess
import sys
from pathlib import Path

import numpy as np
import pytest
import yaml

import dtg_synth

ROOT = Path(__file__).resolve().parents[2]
SPECS = ["specs/mg4.yaml", "specs/mg4_comp.yaml", "specs/gvk16.yaml"]


@pytest.fixture(autouse=True)
def at_root(monkeypatch):
    """Relative spec paths, as the CLI is given them, from the repository root."""
    monkeypatch.chdir(ROOT)


def cli_bin():
    b = Path(os.environ.get("DTG_SYNTH_BIN", ROOT / "target/release/dtg-synth"))
    if not b.is_file():
        if os.environ.get("CI") == "true":
            pytest.fail(f"no dtg-synth binary at {b} (CI=true)")
        pytest.skip(f"no dtg-synth binary at {b}: cargo build --release")
    return b


def cli(*args, cwd=ROOT, ok=(0,)):
    r = subprocess.run([str(cli_bin()), *map(str, args)], cwd=cwd, capture_output=True,
                       text=True)
    assert r.returncode in ok, f"dtg-synth {args}: exit {r.returncode}\n{r.stderr}"
    return r


def cli_error(*args, cwd=ROOT):
    """The message of the CLI's `error: ...` line (exit 1)."""
    r = cli(*args, cwd=cwd, ok=(1,))
    lines = [l for l in r.stderr.splitlines() if l.startswith("error: ")]
    assert lines, r.stderr
    return lines[0][len("error: "):]


def load_yaml(p):
    with open(p, encoding="utf-8") as f:
        return yaml.safe_load(f)


# ---------------------------------------------------------------------------------------
# synthesize, write, verify, catalog: equal to the CLI's


@pytest.mark.parametrize("spec", SPECS)
def test_synthesize_and_write_equal_the_cli(spec, tmp_path):
    cli(spec, "--out", tmp_path / "cli")
    d = dtg_synth.synthesize(spec)
    written = d.write(tmp_path / "py")
    assert sorted(p.name for p in written) == sorted(os.listdir(tmp_path / "cli"))
    cli_design = load_yaml(tmp_path / "cli/design.yaml")
    # the same design file, every number equal (same library, deterministic)
    assert load_yaml(tmp_path / "py/design.yaml") == cli_design
    assert d.to_dict() == cli_design
    assert yaml.safe_load(d.to_yaml()) == cli_design
    assert d.status == cli_design["status"]
    assert d.objective == cli_design["objective"]["value"]
    assert d.objective_name == cli_design["objective"]["name"]
    # the report is generated from design.yaml alone: the same text
    for name in ["report.md", "report.html"]:
        assert (tmp_path / "py" / name).read_text() == (tmp_path / "cli" / name).read_text()


@pytest.mark.parametrize("spec", SPECS)
def test_verify_equals_the_cli(spec, tmp_path):
    cli(spec, "--out", tmp_path)
    want = json.loads(cli("verify", tmp_path / "design.yaml", "--json", ok=(0, 2)).stdout)
    d = dtg_synth.synthesize(spec)
    assert dtg_synth.verify(d) == want
    assert d.verify() == want
    assert dtg_synth.verify(tmp_path / "design.yaml") == want
    assert dtg_synth.verify(str(tmp_path / "design.yaml")) == want
    assert dtg_synth.verify((tmp_path / "design.yaml").read_text()) == want
    assert d.metrics == want["metrics"]
    assert list(d.metrics) == list(want["metrics"])
    assert want["status"] == ("met" if d.status == "met" else "not_met")


def test_spec_as_text_and_dict_equal_the_file():
    path = ROOT / "specs/mg4.yaml"
    a = dtg_synth.synthesize(path)
    b = dtg_synth.synthesize(path.read_text())
    c = dtg_synth.synthesize(load_yaml(path))
    for x in (b, c):
        assert x.status == a.status
        assert x.objective == a.objective
        assert x.to_dict()["loop"] == a.to_dict()["loop"]
        assert x.metrics == a.metrics
    assert c.to_dict()["generated_by"].endswith("from <dict>; regenerate with `dtg-synth <dict>`")


def test_infeasible_status():
    s = load_yaml(ROOT / "specs/mg4.yaml")
    s["requirements"]["cross_error_pct"] = 0.01
    d = dtg_synth.synthesize(s)
    assert d.status == "infeasible" and not d.met
    assert d.verify()["status"] == "not_met"
    assert d.to_dict()["status"] == "infeasible"


def test_catalog_equals_the_cli():
    assert dtg_synth.catalog() == json.loads(cli("catalog", "--json").stdout)


# ---------------------------------------------------------------------------------------
# main_cross against python-control


def resp(sys_, f_hz):
    """Frequency response of a SISO python-control system at f_hz (Hz)."""
    return np.array([complex(sys_(2j * math.pi * f)) for f in f_hz])


def rel(a, b):
    return float(np.max(np.abs(a - b) / np.abs(b)))


@pytest.mark.parametrize("spec", ["specs/mg4.yaml", "specs/mg4_comp.yaml"])
def test_main_cross_equals_the_exported_systems(spec):
    control = pytest.importorskip("control")
    d = dtg_synth.synthesize(spec)
    f = np.geomspace(0.1, 2000.0, 61)
    main, cross = dtg_synth.main_cross(d, f)
    assert main.shape == f.shape and main.dtype == complex
    s = d.to_python_control()
    # the exported realization (with the compensator when there is one); the compensated
    # cross channel (1e-3 of the main one and below) is a difference of terms of the main
    # one's size, in the 14-state realization too: its error is relative to |main|
    assert rel(resp(s.main, f), main) < 1e-9
    tol = 1e-9 * np.abs(main) if s.compensator is not None else 1e-9 * np.abs(cross)
    assert np.all(np.abs(resp(s.cross, f) - cross) < tol)
    if spec.endswith("mg4.yaml"):
        # python-control's own interconnection of the exported plant and controller:
        # u = -C y, w_x_meas = -M_y/H, w_y_meas = M_x/H (M the torquers' moments)
        H = d.design_file().export_json_ss()["parameters"]["H"]["value"]
        ctrl = control.ss(-s.controller, inputs=["alpha", "beta"], outputs=["M_x", "M_y"],
                          name="ctrl")
        meas = control.ss([], [], [], np.array([[0.0, -1.0], [1.0, 0.0]]) / H,
                          inputs=["M_x", "M_y"], outputs=["w_x_meas", "w_y_meas"], name="meas")
        cl = control.interconnect([s.plant, ctrl, meas], inplist=["w_x", "w_y"],
                                  outlist=["w_x_meas", "w_y_meas"])
        assert rel(resp(cl[0, 0], f), main) < 1e-8
        assert rel(resp(cl[1, 0], f), cross) < 1e-8
    # L_x: the loop-at-a-time loop from the 2x2 loop, channel y closed
    li = s.loop
    one = control.ss([], [], [], [[1.0]])
    lx = li[0, 0] - li[0, 1] * control.feedback(one, li[1, 1]) * li[1, 0]
    assert rel(resp(s.L_x, f), resp(lx, f)) < 1e-8
    # scalars and 2-D arrays keep their shape
    m1, c1 = dtg_synth.main_cross(d, 20.0)
    assert m1.shape == () and abs(c1) * 100 == pytest.approx(
        d.metrics["cross_error_pct"]["20"], rel=1e-12)
    m2, _ = dtg_synth.main_cross(d, f.reshape(1, -1))
    assert m2.shape == (1, f.size) and np.array_equal(m2.ravel(), main)


def test_main_cross_of_a_design_file_path(tmp_path):
    d = dtg_synth.synthesize("specs/mg4.yaml")
    d.write(tmp_path)
    f = [1.0, 20.0, 300.0]
    for x in (tmp_path / "design.yaml", dtg_synth.load_design(tmp_path / "design.yaml")):
        a, b = dtg_synth.main_cross(x, f)
        a0, b0 = d.main_cross(f)
        assert np.array_equal(a, a0) and np.array_equal(b, b0)


# ---------------------------------------------------------------------------------------
# errors: ValueError with the CLI's message


def test_bad_spec_file_names_file_field_and_line(tmp_path):
    text = (ROOT / "specs/mg4.yaml").read_text().replace("bandwidth_hz: 60 ", "bandwidth_hz: -5 ")
    bad = tmp_path / "bad.yaml"
    bad.write_text(text)
    want = cli_error(bad, "--out", tmp_path / "out")
    assert "bad.yaml:" in want and "requirements.bandwidth_hz" in want
    with pytest.raises(ValueError) as e:
        dtg_synth.synthesize(bad)
    assert str(e.value) == want
    with pytest.raises(ValueError) as e:
        dtg_synth.synthesize(text)
    assert str(e.value) == want.replace(str(bad), "<string>")


def test_bad_dict_names_the_field():
    s = load_yaml(ROOT / "specs/mg4.yaml")
    s["requirements"]["bandwidth_hz"] = -5
    with pytest.raises(ValueError, match=r"^<dict>: field `requirements\.bandwidth_hz`: "):
        dtg_synth.synthesize(s)
    s["requirements"]["bandwidth_hz"] = float("nan")
    with pytest.raises(ValueError, match=r"^<dict>: field `requirements\.bandwidth_hz`: .*finite"):
        dtg_synth.synthesize(s)
    s["requirements"]["bandwidth_hz"] = np.float64(60.0)
    assert dtg_synth.synthesize(s).status == "met"
    s["requirements"]["typo_hz"] = 1
    with pytest.raises(ValueError, match="typo_hz"):
        dtg_synth.synthesize(s)
    with pytest.raises(TypeError):
        dtg_synth.synthesize(42)
    with pytest.raises(TypeError):
        dtg_synth.synthesize({"name": object()})


def test_missing_file_and_spec_given_as_design(tmp_path):
    missing = tmp_path / "nope.yaml"
    with pytest.raises(ValueError) as e:
        dtg_synth.synthesize(missing)
    assert str(e.value) == cli_error(missing)
    with pytest.raises(ValueError) as e:
        dtg_synth.verify("specs/mg4.yaml")
    assert str(e.value) == cli_error("verify", "specs/mg4.yaml")
    assert "not a design file" in str(e.value)
    with pytest.raises(ValueError, match="not a finite frequency"):
        dtg_synth.main_cross(dtg_synth.synthesize("specs/mg4.yaml"), [1.0, float("inf")])


def test_write_never_overwrites_the_spec(tmp_path):
    spec = tmp_path / "design.yaml"
    shutil.copy(ROOT / "specs/mg4.yaml", spec)
    before = spec.read_bytes()
    d = dtg_synth.synthesize(spec)
    with pytest.raises(ValueError) as e:
        d.write(tmp_path)
    assert str(e.value) == cli_error(spec, "--out", tmp_path)
    assert spec.read_bytes() == before
    assert sorted(os.listdir(tmp_path)) == ["design.yaml"]


def test_a_panic_becomes_a_value_error():
    with pytest.raises(ValueError) as e:
        dtg_synth._native._panic_in_guard("x.yaml", "index out of bounds")
    assert str(e.value) == ("x.yaml: the design could not be evaluated (parameters out of "
                            "numerical range?): index out of bounds")


# ---------------------------------------------------------------------------------------
# sweep


def rows_of(x):
    return x.to_dict("records") if hasattr(x, "to_dict") else x


def test_sweep_rows_equal_the_cli(tmp_path):
    cli("sweep", "examples/sweep_small.yaml", "--out", tmp_path / "cli")
    rows = dtg_synth.sweep(ROOT / "examples/sweep_small.yaml", tmp_path / "py", jobs=2)
    with open(tmp_path / "cli/results.jsonl", encoding="utf-8") as f:
        want = [json.loads(l) for l in f]
    try:
        import pandas
        assert isinstance(rows, pandas.DataFrame)
        assert rows_of(rows) == rows_of(pandas.json_normalize(want))
    except ImportError:
        assert rows == want
    assert len(want) == 8
    assert (tmp_path / "py/results.jsonl").read_text() == (tmp_path / "cli/results.jsonl").read_text()
    # resumed: nothing to run, the same rows
    again = dtg_synth.sweep(ROOT / "examples/sweep_small.yaml", tmp_path / "py")
    assert rows_of(again) == rows_of(rows)


def test_sweep_errors(tmp_path):
    with pytest.raises(ValueError, match="at least 1"):
        dtg_synth.sweep(ROOT / "examples/sweep_small.yaml", tmp_path, jobs=0)
    bad = tmp_path / "bad.yaml"
    bad.write_text((ROOT / "examples/sweep_small.yaml").read_text().replace(
        "bandwidth_hz: [40, 80]", "bandwidth_hz: [40, -80]"))
    with pytest.raises(ValueError) as e:
        dtg_synth.sweep(bad, tmp_path / "out")
    assert str(e.value) == cli_error("sweep", bad, "--out", tmp_path / "out")
    # no output may be the sweep file itself
    own = tmp_path / "own"
    own.mkdir()
    shutil.copy(ROOT / "examples/sweep_small.yaml", own / "results.jsonl")
    with pytest.raises(ValueError) as e:
        dtg_synth.sweep(own / "results.jsonl", own)
    assert str(e.value) == cli_error("sweep", own / "results.jsonl", "--out", own)
    assert sorted(os.listdir(own)) == ["results.jsonl"]


# ---------------------------------------------------------------------------------------
# the documentation's examples run


def docs_workspace(tmp_path):
    for sub in ["specs", "examples"]:
        shutil.copytree(ROOT / sub, tmp_path / sub)
    return tmp_path


def test_docs_python_blocks_run(tmp_path, monkeypatch):
    text = (ROOT / "docs/python.md").read_text()
    blocks = re.findall(r"^```python\n(.*?)^```", text, flags=re.S | re.M)
    assert len(blocks) >= 3
    monkeypatch.chdir(docs_workspace(tmp_path))
    monkeypatch.setenv("MPLBACKEND", "Agg")
    ns = {}
    for b in blocks:
        exec(compile(b, "docs/python.md", "exec"), ns)


def test_notebook_example_runs(tmp_path):
    ws = docs_workspace(tmp_path)
    env = dict(os.environ, MPLBACKEND="Agg")
    r = subprocess.run([sys.executable, str(ROOT / "docs/python_example.py"), str(ws / "out")],
                       cwd=ws, env=env, capture_output=True, text=True)
    assert r.returncode == 0, r.stderr
    assert "MG-4: met" in r.stdout
    try:
        import matplotlib  # noqa: F401
        assert (ws / "out/mg4_vs_catalog_bode.png").stat().st_size > 10_000
    except ImportError:
        assert "matplotlib not installed" in r.stdout
