"""rebdyn from Python: cases, the quasi-static solution, dynamic runs and traction calibration.

    import rebdyn
    case = rebdyn.Case.from_file("data/cases/engine_100mm.yaml")
    case["operating.inner_speed_rpm"] = 15000
    qs = rebdyn.quasistatic(case)            # the report's values, per-ball NumPy arrays
    k = rebdyn.stiffness(case, speeds=[10000, 20000])  # k["matrices"][i] the 5 x 5 at speed i
    run = rebdyn.run(case, formulation="dae", revs=1.0)
    run.summary["mean_cage_speed_rpm"], run.series["cage/position_y"]

The C++ library does the work (rebdyn._rebdyn, the calls the CLI makes); errors are the CLI's:
rebdyn.InputError (a ValueError, .problems = the CLI's messages) and rebdyn.SolverError (a
RuntimeError). python/README.md lists every function and key.
"""

import copy
import json
import os
import tempfile

import numpy as np

from . import _rebdyn
from ._rebdyn import InputError, SolverError

__version__ = _rebdyn.version()

__all__ = ["Case", "InputError", "SolverError", "Run", "quasistatic", "run", "read_run",
           "calibrate", "__version__"]


def _split(key):
    if not isinstance(key, str) or not key:
        raise KeyError(key)
    return key.split(".")


class Case:
    """A case: the tree of a case file (dicts, lists, numbers, strings) and the folder its
    `lubricant:` name is looked up from. Edit it with dotted keys (case["bearing.ball_count"])
    or through to_dict() and from_dict(). Nothing is checked until validate(), quasistatic() or
    run(), which read it as the CLI reads a file (rebdyn.InputError with the CLI's messages)."""

    def __init__(self, tree, folder=".", path=None):
        if not isinstance(tree, dict):
            raise TypeError("a case is a dict of the case file's sections, not a "
                            + type(tree).__name__)
        self._tree = tree
        self.folder = os.path.abspath(folder)
        # The file the case was read from, and its tree as read: while the case is unchanged it
        # is read as that file (the CLI's messages and line numbers).
        self._path = path
        self._original = copy.deepcopy(tree) if path is not None else None

    @classmethod
    def from_file(cls, path):
        """The case file at `path` (its lubricant looked up from its folder). Messages name the
        path as given, as the CLI's do."""
        path = os.fspath(path)
        tree = _rebdyn.read_yaml_file(path)
        if not isinstance(tree, dict):
            _rebdyn.check_case(path)  # the CLI's message for a file that is not a mapping
            error = InputError(path + ": a case file is a mapping of sections")
            error.problems = [str(error)]
            raise error
        return cls(tree, os.path.dirname(os.path.abspath(path)), path)

    @classmethod
    def from_dict(cls, tree, folder="."):
        """A case from a dict of the case file's sections (deep-copied); `folder` is where a
        `lubricant:` name or relative path is looked up, as for a file in that folder."""
        return cls(copy.deepcopy(tree), folder)

    def to_dict(self):
        """A deep copy of the case's tree."""
        return copy.deepcopy(self._tree)

    def copy(self):
        c = Case(copy.deepcopy(self._tree), self.folder, self._path)
        c._original = copy.deepcopy(self._original)
        return c

    @property
    def _unchanged_file(self):
        return self._path is not None and self._tree == self._original

    @property
    def name(self):
        """What messages call the case: its file, "<file> (edited)" once changed, or
        "<folder>/<dict>"; line:column in messages then count in case.yaml()."""
        if self._unchanged_file:
            return self._path
        if self._path is not None:
            return self._path + " (edited)"
        return os.path.join(self.folder, "<dict>")

    def _parent(self, key, create=False):
        parts = _split(key)
        node = self._tree
        for i, p in enumerate(parts[:-1]):
            if not isinstance(node, dict) or p not in node:
                raise KeyError("case has no key '" + ".".join(parts[:i + 1]) + "' (of '" + key
                               + "')")
            node = node[p]
        if not isinstance(node, dict):
            raise KeyError("case key '" + ".".join(parts[:-1]) + "' is not a section (of '"
                           + key + "')")
        return node, parts[-1]

    def __getitem__(self, key):
        node, last = self._parent(key)
        if last not in node:
            raise KeyError("case has no key '" + key + "'")
        return node[last]

    def __setitem__(self, key, value):
        """Sets a key; its section must exist (a new key in it is checked by validate())."""
        node, last = self._parent(key)
        node[last] = value

    def __delitem__(self, key):
        node, last = self._parent(key)
        if last not in node:
            raise KeyError("case has no key '" + key + "'")
        del node[last]

    def __contains__(self, key):
        try:
            self[key]
        except KeyError:
            return False
        return True

    def get(self, key, default=None):
        return self[key] if key in self else default

    def yaml(self):
        """The case as the YAML text that validate(), quasistatic() and run() read."""
        return _rebdyn.to_yaml(self._tree)

    def _source(self):
        """(path, text) for the C++ reader: the unchanged file itself, else this YAML text."""
        if self._unchanged_file:
            return self._path, None
        return self.name, self.yaml()

    def validate(self):
        """Reads the case as `rebdyn check` does; raises InputError listing every problem."""
        _rebdyn.check_case(*self._source())
        return self

    def __repr__(self):
        return "rebdyn.Case(" + repr(self.name) + ")"


def _as_case(case):
    if isinstance(case, Case):
        return case
    if isinstance(case, dict):
        return Case.from_dict(case)
    return Case.from_file(case)


def _columns(records):
    """A list of equal-keyed dicts (the report's balls) as a dict of NumPy arrays, nested dicts
    as nested dicts: balls["inner"]["load_N"][j] is ball j's."""
    first = records[0]
    out = {}
    for key, value in first.items():
        if isinstance(value, dict):
            out[key] = _columns([r[key] for r in records])
        elif isinstance(value, str):
            out[key] = [r[key] for r in records]
        else:
            out[key] = np.array([r[key] for r in records], dtype=float)
    return out


def quasistatic(case, speeds="traction"):
    """The quasi-static solution of `rebdyn quasistatic` (Jones–Harris equilibrium, life, fits):
    the dict of its --json output (DESIGN.md §6 keys: cage_speed_rpm, inner_ring_displacement,
    life_L10_h, power_loss_W, ...), with "balls" a dict of per-ball NumPy arrays
    (balls["azimuth_deg"], balls["inner"]["load_N"], balls["angular_velocity_rpm"] [Z × 3]).
    speeds: "traction" (traction balance), "outer" or "inner" (race control). A case may be a
    Case, a dict or a file path."""
    path, text = _as_case(case)._source()
    report = _rebdyn.quasistatic(path, text, speeds)
    if report.get("balls"):
        report["balls"] = _columns(report["balls"])
    return report


def stiffness(case, speeds=None, hypothesis="traction"):
    """The bearing stiffness of `rebdyn stiffness` (5 x 5 inner-ring stiffness at the
    quasi-static equilibrium, docs/physics.md §12): the dict of its --json output with
    "matrices" a NumPy array [speeds x 5 x 5] (SI: N/m, N/rad, N, N m/rad; rows F_x, F_y, F_z,
    M_y, M_z of the balls on the inner ring, columns its x, y, z, tilt_y, tilt_z), "speeds_rpm"
    [speeds], and "ross_bearing_element" the keyword arguments of ROSS's BearingElement as NumPy
    arrays (rs.BearingElement(n=0, **table)). speeds: inner-ring speeds in rpm (None: the
    case's); hypothesis: "traction", "outer" or "inner" (race control)."""
    path, text = _as_case(case)._source()
    report = _rebdyn.stiffness(path, text, [] if speeds is None else [float(s) for s in speeds],
                               hypothesis)
    report["matrices"] = np.array([p["matrix"] for p in report["stiffness"]], dtype=float)
    report["speeds_rpm"] = np.array([p["inner_speed_rpm"] for p in report["stiffness"]],
                                    dtype=float)
    report["ross_bearing_element"] = {k: np.array(v, dtype=float)
                                      for k, v in report["ross_bearing_element"].items()}
    return report


class Run:
    """A run's folder read back: summary (summary.json as a dict), time [s], series (channel
    name → NumPy array: [rows] for a scalar channel, [rows × columns] otherwise), units,
    columns (labels, empty for a scalar channel), descriptions, attributes (the file's)."""

    def __init__(self, folder):
        self.folder = os.path.abspath(os.fspath(folder))
        summary_path = os.path.join(self.folder, "summary.json")
        self.summary = None
        if os.path.exists(summary_path):
            with open(summary_path) as f:
                self.summary = json.load(f)
        series_path = os.path.join(self.folder, "timeseries.h5")
        if not os.path.exists(series_path):
            raise FileNotFoundError(series_path + ": no time series (not a run folder)")
        data = _rebdyn.read_time_series(series_path)
        self.time = data["time"]
        self.series = {c["name"]: c["values"] for c in data["channels"]}
        self.units = {c["name"]: c["unit"] for c in data["channels"]}
        self.columns = {c["name"]: list(c["columns"]) for c in data["channels"]}
        self.descriptions = {c["name"]: c["description"] for c in data["channels"]}
        self.attributes = dict(data["attributes"])

    @property
    def rows(self):
        return len(self.time)

    def __repr__(self):
        return "rebdyn.Run(" + repr(self.folder) + ", " + str(self.rows) + " rows)"


def read_run(folder):
    """The run in `folder` (summary.json, timeseries.h5), e.g. one written by `rebdyn run`."""
    return Run(folder)


def run(case, formulation="dae", revs=1.0, out=None, *, t_end=None, integrator=None,
        rtol=None, threads=None, output_interval=None, overwrite=True, csv=False,
        checkpoint_every=0, resume=False, output_digits=4):
    """A dynamic run (`rebdyn run`) from the quasi-static start: `revs` shaft revolutions (or
    `t_end` [s]) with formulation auto|dae|constrained|full (None: the case's), into the folder
    `out` (None: a new temporary folder); returns its Run. integrator, rtol, threads,
    output_interval [s] default to the case's (as the CLI's options do); output_digits:
    significant digits stored per value (2..16, as --output-digits). overwrite=True
    replaces a previous run's files in `out` (not with resume). Raises InputError for bad
    input, SolverError when the solver fails (the outputs so far stay in `out`),
    KeyboardInterrupt on Ctrl-C (after the current output row, with a checkpoint:
    resume=True continues it)."""
    path, text = _as_case(case)._source()
    if out is None:
        out = tempfile.mkdtemp(prefix="rebdyn-run-")
    out = os.path.abspath(os.fspath(out))
    if t_end is not None:
        revs = 0.0
    code = _rebdyn.run(path, text, formulation=formulation or "", integrator=integrator or "",
                       revolutions=float(revs or 0.0), end_time=float(t_end or 0.0),
                       rtol=float(rtol or 0.0), threads=int(threads or 0),
                       output_interval=float(output_interval or 0.0), output_dir=out,
                       overwrite=bool(overwrite) and not resume, resume=bool(resume),
                       csv=bool(csv), checkpoint_every=int(checkpoint_every),
                       output_digits=int(output_digits))
    if code in (130, 143):
        raise KeyboardInterrupt("run interrupted; the checkpoint is in " + out)
    if code != 0:
        summary = os.path.join(out, "summary.json")
        message = ""
        if os.path.exists(summary):
            with open(summary) as f:
                message = json.load(f).get("message", "")
        raise SolverError("run failed (exit code " + str(code) + "): " + message
                          + "; outputs so far in " + out)
    return Run(out)


def calibrate(data, model="gupta", out=None, *, validation=True, **options):
    """Fits a traction model to measured traction curves (`rebdyn calibrate DATA.csv --model
    ...`): returns a dict with parameters, standard_errors, units, at_bound, determined (by
    parameter name), statistics (points, parameters, rms, r_squared, aic, bic, noise_scale, loss_scale,
    flagged), correlation, predictions and films (per data point), conditions (Gupta: each
    condition's fit and curve features), validation, notes and the CLI's text report. `out`
    writes the lubricant file the simulator reads (read back and checked, as --out). Other
    options, with the CLI's defaults: loss, loss_scale, skip_bad, lubricant, rx, ry,
    reduced_modulus, film, contact_average, averaging_nodes, reference_speed, condition,
    starts, folds. model="auto" fits every model and returns the chosen one (the comparison
    table is in the report)."""
    settings = dict(_rebdyn.calibrate_defaults)
    settings["skip_bad"] = False
    unknown = set(options) - set(settings)
    if unknown:
        raise TypeError("calibrate() got unknown options: " + ", ".join(sorted(unknown)))
    settings.update(options)
    return _rebdyn.calibrate(os.fspath(data), model, os.fspath(out) if out else "",
                             validation=bool(validation), **settings)
