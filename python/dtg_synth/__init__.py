"""dtg_synth: synthesis and verification of the rebalance loops of dynamically tuned
gyroscopes (DTG) in rate mode, from Python.

The Rust library of the ``dtg-synth`` command line, called as the command line calls it:
the same spec gives the same loop, metrics and files, number for number. See
docs/python.md.

- :func:`synthesize` a spec (a path, YAML text or a dict) into a :class:`Design`;
- :func:`verify` a design (``dtg-synth verify --json``);
- :func:`main_cross`: the main and cross channel at given frequencies (numpy arrays);
- :meth:`Design.to_python_control`: the plant, the 2x2 loop, L_x and the closed loops as
  python-control systems;
- :func:`catalog`: the catalog gyros and their loops (``dtg-synth catalog --json``);
- :func:`sweep`: a design-space sweep (``dtg-synth sweep``), its rows.

Bad input raises ``ValueError`` with the command line's message (file, field, line); a
numerical failure of the library raises ``ValueError`` too, never crashes the
interpreter. Every call releases the GIL while the library works.
"""

from __future__ import annotations

import json
import math
import os
import warnings
from dataclasses import dataclass
from pathlib import Path
from typing import Any, Dict, List, Optional, Tuple, Union

import numpy as np

from . import _native

__version__: str = _native.__version__

__all__ = [
    "Design",
    "DesignFile",
    "ControlSystems",
    "synthesize",
    "load_design",
    "verify",
    "main_cross",
    "catalog",
    "sweep",
    "__version__",
]

SpecLike = Union[str, "os.PathLike[str]", Dict[str, Any]]
DesignLike = Union["Design", "DesignFile", str, "os.PathLike[str]", Dict[str, Any]]


def _finite_or_fail(x: Any, path: str) -> None:
    """ValueError naming the field (dotted path) of a number that is not finite."""
    if isinstance(x, float) and not math.isfinite(x):
        raise ValueError(f"<dict>: field `{path}`: must be a finite number, found {x}")
    if isinstance(x, dict):
        for k, v in x.items():
            _finite_or_fail(v, f"{path}.{k}" if path else str(k))
    elif isinstance(x, (list, tuple)):
        for i, v in enumerate(x):
            _finite_or_fail(v, f"{path}[{i}]")


def _plain(x: Any) -> Any:
    """numpy scalars and arrays as Python numbers and lists (for ``json.dumps``)."""
    if isinstance(x, np.generic):
        return x.item()
    if isinstance(x, np.ndarray):
        return x.tolist()
    raise TypeError(f"{type(x).__name__} is not a YAML value (a number, string, list or dict)")


def _source(x: Any, what: str) -> Tuple[str, str]:
    """(kind, text) of an input for ``_native``: a path; YAML text (a str with a newline,
    or one that starts with ``{``); or a dict, as JSON."""
    if isinstance(x, os.PathLike):
        return "path", os.fspath(x)
    if isinstance(x, str):
        if "\n" in x or x.lstrip().startswith("{"):
            return "yaml", x
        return "path", x
    if isinstance(x, dict):
        _finite_or_fail(x, "")
        return "json", json.dumps(x, default=_plain)
    raise TypeError(f"{what} must be a path, YAML text or a dict, not {type(x).__name__}")


def _freqs(f_hz: Any) -> Tuple[List[float], Tuple[int, ...]]:
    a = np.asarray(f_hz, dtype=float)
    return a.ravel().tolist(), a.shape


class DesignFile:
    """A design file (the loop, gyro, compensator and requirements), as ``dtg-synth
    verify``, ``report`` and ``export`` read it: :func:`load_design`, or
    :meth:`Design.design_file`."""

    __slots__ = ("_d",)

    def __init__(self, native: "_native.NativeDesignFile") -> None:
        self._d = native

    @property
    def name(self) -> str:
        """The design's name."""
        return self._d.name

    def verify(self) -> Dict[str, Any]:
        """``dtg-synth verify FILE --json``: name, gyro, controller, loop, compensator,
        metrics, checks and status ('met' or 'not_met')."""
        return json.loads(self._d.verify_json())

    def main_cross(self, f_hz: Any) -> Tuple[np.ndarray, np.ndarray]:
        """See :func:`main_cross`."""
        flat, shape = _freqs(f_hz)
        main, cross = self._d.main_cross(flat)
        return (np.asarray(main, dtype=complex).reshape(shape),
                np.asarray(cross, dtype=complex).reshape(shape))

    def export_json_ss(self) -> Dict[str, Any]:
        """``dtg-synth export FILE --to json-ss``: the state-space matrices and transfer
        functions (format ``dtg-synth-ss``, version 1), as a dict."""
        return json.loads(self._d.export_json_ss())

    def to_python_control(self) -> "ControlSystems":
        """The design as python-control systems (see :class:`ControlSystems`)."""
        return ControlSystems._of(self.export_json_ss())

    def __repr__(self) -> str:
        return f"DesignFile({self.name!r}, file={self._d.file!r})"


@dataclass(frozen=True)
class ControlSystems:
    """A design as python-control systems, built from the realizations of ``dtg-synth
    export --to json-ss`` (docs/export-and-interop.md has the conventions: u = -C y,
    C(s) = Q(s) [[0, 1], [-1, 0]]).

    Attributes:
        plant: the 2x2 gyro (eqs. 1-2), inputs M_x, M_y (N*m), w_x, w_y (rad/s), outputs
            alpha, beta (rad).
        Q: the loop's Q(s), N*m/rad (transfer function).
        controller: C(s), inputs alpha, beta, outputs neg_M_x_tq, neg_M_y_tq.
        loop: the 2x2 loop at the plant's torque input, L = C P (negative feedback).
        L_x: the loop-at-a-time loop, channel x broken at the torquer, channel y closed
            (transfer function).
        closed_loop: from the case rates w_x, w_y to the measured rates (followed by the
            compensator when the design has one).
        main: w_x_meas/w_x (output 1 / input 1 of ``closed_loop``).
        cross: w_y_meas/w_x (output 2 / input 1 of ``closed_loop``).
        compensator: the decoupling compensator (2x2), or None.
    """

    plant: Any
    Q: Any
    controller: Any
    loop: Any
    L_x: Any
    closed_loop: Any
    main: Any
    cross: Any
    compensator: Any

    @staticmethod
    def _of(doc: Dict[str, Any]) -> "ControlSystems":
        try:
            import control
        except ImportError as e:
            raise ImportError("to_python_control() needs python-control: pip install control") from e

        def ss(d: Optional[Dict[str, Any]], name: str) -> Any:
            if d is None:
                return None
            return control.ss(d["A"], d["B"], d["C"], d["D"], states=d["states"],
                              inputs=d["inputs"], outputs=d["outputs"], name=name)

        def tf(d: Dict[str, Any], name: str) -> Any:
            return control.tf(d["num"], d["den"], name=name)

        s, t = doc["ss"], doc["tf"]
        plant = ss(s["plant"], "plant")
        controller = ss(s["controller"], "controller")
        comp = ss(s.get("compensator"), "compensator")
        cl = ss(s.get("closed_loop_compensated") or s["closed_loop"], "closed_loop")
        loop = control.ss(controller * plant[:, 0:2], inputs=["M_x", "M_y"],
                          outputs=["neg_M_x_tq", "neg_M_y_tq"], name="loop")
        return ControlSystems(
            plant=plant,
            Q=tf(t["Q"], "Q"),
            controller=controller,
            loop=loop,
            L_x=tf(t["L_x"], "L_x"),
            closed_loop=cl,
            main=cl[0, 0],
            cross=cl[1, 0],
            compensator=comp,
        )


class Design:
    """A synthesized design: what ``dtg-synth SPEC`` finds, before it writes its files.

    Attributes:
        name: the spec's name.
        status: ``design.yaml``'s status: 'met' (every requirement met) or 'infeasible'
            (the synthesis found no loop that meets them all; the design is the best it
            found). :meth:`verify` says 'met' or 'not_met' of the design file.
        objective: the objective's value (percent, degrees or K, as ``objective_name``).
        metrics: the metrics of ``dtg-synth verify --json`` (its ``metrics`` section).
    """

    __slots__ = ("_s", "_verified")

    def __init__(self, native: "_native.Synthesized") -> None:
        self._s = native
        self._verified: Optional[Dict[str, Any]] = None

    @property
    def name(self) -> str:
        return self._s.name

    @property
    def status(self) -> str:
        return self._s.status

    @property
    def met(self) -> bool:
        """Whether every requirement is met (``status == 'met'``)."""
        return self._s.status == "met"

    @property
    def objective(self) -> float:
        return self._s.objective

    @property
    def objective_name(self) -> str:
        """The spec's objective (min_cross_error, max_phase_margin, ...)."""
        return self._s.objective_name

    @property
    def metrics(self) -> Dict[str, Any]:
        return self.verify()["metrics"]

    def verify(self) -> Dict[str, Any]:
        """``dtg-synth verify design.yaml --json`` of this design (computed once)."""
        if self._verified is None:
            self._verified = self.design_file().verify()
        return json.loads(json.dumps(self._verified))

    def design_file(self) -> DesignFile:
        """The design file the synthesis writes, as ``verify`` reads it back."""
        return DesignFile(self._s.design_file())

    def to_dict(self) -> Dict[str, Any]:
        """The content of ``design.yaml`` (loop, gyro, requirements, checks, metrics, the
        catalog loop's metrics, ...)."""
        return json.loads(self._s.design_json())

    def to_yaml(self) -> str:
        """The text of ``design.yaml``."""
        return self._s.design_yaml()

    def write(self, dir: Union[str, "os.PathLike[str]"]) -> List[Path]:
        """Write ``design.yaml`` and the report (``report.md``, ``report.html``, the
        figures) into ``dir``, as ``dtg-synth SPEC --out DIR`` does: the same bytes, every
        file replaced at once or none. The spec file is never overwritten. Returns the
        paths written."""
        return [Path(p) for p in self._s.write(os.fspath(dir))]

    def main_cross(self, f_hz: Any) -> Tuple[np.ndarray, np.ndarray]:
        """See :func:`main_cross`."""
        return self.design_file().main_cross(f_hz)

    def to_python_control(self) -> ControlSystems:
        """The design as python-control systems: the plant, the 2x2 loop, L_x and the main
        and cross closed loops (see :class:`ControlSystems`). Needs python-control."""
        return self.design_file().to_python_control()

    def __repr__(self) -> str:
        return (f"Design({self.name!r}, status={self.status!r}, "
                f"{self.objective_name}={self.objective:.6g})")


def synthesize(spec: SpecLike) -> Design:
    """Synthesize the loop for a spec, as ``dtg-synth SPEC`` does (nothing is written:
    see :meth:`Design.write`).

    ``spec`` is a path (str or ``os.PathLike``), the YAML text of a spec (a str with a
    newline, or starting with ``{``), or a dict of the spec's content (as the YAML file
    would load). Errors name the file (``<string>``, ``<dict>``), field and line as the
    command line does, raised as ``ValueError``.
    """
    kind, text = _source(spec, "spec")
    return Design(_native.synthesize(kind, text))


def load_design(design: Union[str, "os.PathLike[str]", Dict[str, Any]]) -> DesignFile:
    """Read a design file (a path, YAML text or a dict), as ``dtg-synth verify`` does."""
    kind, text = _source(design, "design")
    return DesignFile(_native.design_file(kind, text))


def _design_file(design: DesignLike) -> DesignFile:
    if isinstance(design, Design):
        return design.design_file()
    if isinstance(design, DesignFile):
        return design
    return load_design(design)


def verify(design: DesignLike) -> Dict[str, Any]:
    """``dtg-synth verify FILE --json`` of a design: a :class:`Design`, a
    :class:`DesignFile`, or a design file's path, YAML text or dict."""
    return _design_file(design).verify()


def main_cross(design: DesignLike, f_hz: Any) -> Tuple[np.ndarray, np.ndarray]:
    """The main channel w_x_meas/w_x and the cross channel w_y_meas/w_x of a design (with
    its compensator, if any) at the frequencies ``f_hz`` (Hz; a number or array): two
    complex numpy arrays of the shape of ``f_hz``, as ``verify`` evaluates them."""
    return _design_file(design).main_cross(f_hz)


def catalog() -> Dict[str, Any]:
    """``dtg-synth catalog --json``: the catalog gyros (the paper's Table 1), their loops
    and the loops' metrics."""
    return json.loads(_native.catalog_json())


def sweep(sweep_file: Union[str, "os.PathLike[str]"],
          out: Optional[Union[str, "os.PathLike[str]"]] = None,
          jobs: Optional[int] = None) -> Any:
    """Run (or resume) a design-space sweep, as ``dtg-synth sweep FILE --out OUT
    [--jobs N]`` does, and return its rows: the lines of ``OUT/results.jsonl`` (one dict
    per spec: id, gyro, inputs, status, loop, metrics), as a pandas DataFrame (nested keys
    flattened, ``pandas.json_normalize``) when pandas is installed, else a list of dicts.

    ``out`` defaults to ``results/sweeps/<name>`` as on the command line; ``jobs`` (worker
    threads, default one per core) is capped as there. Ctrl-C stops the taking of new
    specs, lets those in flight finish, writes the summary and raises
    ``KeyboardInterrupt``; calling again resumes.
    """
    if jobs is not None:
        if isinstance(jobs, bool) or not isinstance(jobs, int):
            raise TypeError(f"jobs must be an int, not {type(jobs).__name__}")
        if jobs < 1:
            raise ValueError("jobs must be at least 1")
        cap = _native.max_jobs()
        if jobs > cap:
            warnings.warn(f"jobs={jobs} capped at {cap} worker threads", stacklevel=2)
            jobs = cap
    report = json.loads(_native.run_sweep(os.fspath(sweep_file),
                                          None if out is None else os.fspath(out), jobs))
    with open(Path(report["out"]) / "results.jsonl", encoding="utf-8") as f:
        rows = [json.loads(line) for line in f if line.strip()]
    try:
        import pandas
    except ImportError:
        return rows
    return pandas.json_normalize(rows)
