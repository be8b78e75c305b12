"""Batches and replays, and their outputs as numpy arrays (README, "Outputs").

Traces are read by column name, never by position: lc3sim adds columns over time.
"""
import csv as _csv
import json as _json
import os as _os
import warnings as _warnings

import numpy as _np

from . import _lc3sim
from ._lc3sim import InputError

_TEXT_COLUMNS = (".status",)


def run(paths, output_dir, jobs=0, trace=True, controllers=None, shard=None):
    """Runs scenario files or folders (`paths`, one or a list) into `output_dir`, as
    ``lc3sim run``; the GIL is released meanwhile. `controllers`: variant names or types to
    run (a list, or "lc3,dls" as ``--controllers``); `shard`: (i, n) or "i/n", shard i of n
    of the sorted run list, as ``--shard``. Returns a dict with ``run_ids``, ``failures``
    (run id → reason), ``summary_md`` and ``warnings`` (what ``lc3sim run`` prints as
    warnings and notes: the scenarios' warnings, limits files its folders skip, another
    batch's run folders in `output_dir`; each also issued as a UserWarning); raises
    InputError for a bad scenario or selection (nothing is run)."""
    if isinstance(paths, (str, _os.PathLike)):
        paths = [paths]
    if isinstance(controllers, str):
        controllers = [name for name in controllers.split(",") if name]
    if isinstance(shard, (tuple, list)):
        shard = f"{shard[0]}/{shard[1]}"
    result = _lc3sim._run([_os.fspath(p) for p in paths], _os.fspath(output_dir), jobs, trace,
                          list(controllers or []), shard or "")
    for warning in result["warnings"]:
        _warnings.warn(warning, stacklevel=2)
    return result


def replay(log, scenario, output_dir, jobs=0, trace=True, reference="scenario"):
    """Feeds the joint-state log `log` (CSV) open loop through each controller of
    `scenario`, as ``lc3sim replay``; `reference` "scenario" or "log" (its ref_* columns).
    Returns what :func:`run` returns, with "warnings" (also issued as UserWarning: a log
    whose rows are not the scenario's sim.dt apart or not evenly spaced, and the note that
    a log whose t does not start at 0 is replayed from 0); raises InputError (file, line,
    column) for a bad log."""
    result = _lc3sim._replay(_os.fspath(log), _os.fspath(scenario), _os.fspath(output_dir), jobs,
                             trace, reference)
    for warning in result["warnings"]:
        _warnings.warn(warning, stacklevel=2)
    return result


class Trace:
    """A run's trace.csv: ``trace["arm.q.elbow_joint"]`` is that column (steps), ``trace.t``
    the time [s], ``trace.joints("arm", "dq_cmd")`` a (steps × n) array in chain order."""

    def __init__(self, columns):
        self.columns = columns  # name → numpy array, in the file's order

    def __getitem__(self, name):
        return self.columns[name]

    def __contains__(self, name):
        return name in self.columns

    def __len__(self):
        return len(self.columns["t"]) if "t" in self.columns else 0

    def keys(self):
        """The column names, in the file's order."""
        return list(self.columns)

    def chains(self):
        """The chain names, in the file's order (the prefixes of the ``<chain>.q.*`` columns)."""
        names = []
        for name in self.columns:
            parts = name.split(".")
            if len(parts) == 3 and parts[1] == "q" and parts[0] not in names:
                names.append(parts[0])
        return names

    def __repr__(self):
        steps = len(self)
        span = f", t {self.t[0]:g}–{self.t[-1]:g} s" if steps else ""
        chains = ", ".join(f"{c} ({len(self.joint_names(c))} joints)" for c in self.chains())
        return f"Trace({steps} steps{span}; chains: {chains or 'none'}; {len(self.columns)} columns: .keys())"

    @property
    def t(self):
        return self.columns["t"]

    def joint_names(self, chain, field="q"):
        prefix = f"{chain}.{field}."
        return [name[len(prefix):] for name in self.columns if name.startswith(prefix)]

    def joints(self, chain, field):
        names = self.joint_names(chain, field)
        if not names:
            raise KeyError(f"no column {chain}.{field}.<joint> in the trace")
        return _np.column_stack([self.columns[f"{chain}.{field}.{j}"] for j in names])

    def to_pandas(self):
        import pandas  # optional

        return pandas.DataFrame(self.columns)


_REFERENCE_FIELDS = ("ref_x", "ref_y", "ref_z", "ref_qw", "ref_qx", "ref_qy", "ref_qz")


def _log_array(chain, key, value, shape):
    """`value` as a float array of `shape`, finite; ValueError naming chains[chain][key]."""
    array = _np.asarray(value, dtype=float)
    if array.ndim == 1 and shape[1] == 1:
        array = array.reshape(-1, 1)
    if array.shape != shape:
        raise ValueError(f"write_log: chains[{chain!r}][{key!r}]: expected {shape[0]} × "
                         f"{shape[1]} (rows of t × joints), got {' × '.join(map(str, array.shape))}")
    if not _np.isfinite(array).all():
        row, column = _np.argwhere(~_np.isfinite(array))[0]
        raise ValueError(f"write_log: chains[{chain!r}][{key!r}]: not finite at row {row}, "
                         f"column {column}: {array[row, column]}")
    return array


def _log_columns(t, chains):
    """The log's columns (names, N-value arrays) from write_log's arguments, checked."""
    names, columns = ["t"], [t]
    for chain, data in chains.items():
        joints = list(data.get("joints", ()))
        if not joints:
            raise ValueError(f"write_log: chains[{chain!r}]['joints']: the chain's joint names "
                             "are needed, in the order of the columns of q and dq")
        unknown = set(data) - {"joints", "q", "dq", "dq_cmd", "ref"}
        if unknown:
            raise ValueError(f"write_log: chains[{chain!r}]: unknown key {sorted(unknown)[0]!r} "
                             "(keys: joints, q, dq, dq_cmd, ref)")
        for kind, hint in (("q", ""), ("dq", " (positions only? numpy.gradient(q, t, axis=0) "
                                             "estimates the velocities)")):
            if kind not in data:
                raise ValueError(f"write_log: chains[{chain!r}]: {kind!r} is required{hint}")
        for kind in ("q", "dq", "dq_cmd"):
            if kind not in data:
                continue  # dq_cmd, the optional one
            values = _log_array(chain, kind, data[kind], (len(t), len(joints)))
            names += [f"{chain}.{kind}.{joint}" for joint in joints]
            columns += list(values.T)
        if "ref" in data:
            values = _log_array(chain, "ref", data["ref"], (len(t), 7))
            names += [f"{chain}.{field}" for field in _REFERENCE_FIELDS]
            columns += list(values.T)
    return names, columns


def write_log(path, t, chains):
    """Writes a joint-state log for :func:`replay` and ``lc3sim replay`` (README,
    "Replaying a robot log") from arrays, e.g. a robot's recorded joint states: `t` the
    time of each row [s] (strictly increasing; time stamps are fine, the replay counts from
    the first), `chains` {chain name: {"joints": [names], "q": rows × joints [rad],
    "dq": rows × joints [rad/s], optional "dq_cmd": the commands sent, rows × joints,
    optional "ref": the reference pose, rows × 7 (x, y, z [m], qw, qx, qy, qz)}}. Numbers
    are written in the shortest form that reads back as the same double. A wrong shape, a
    value that is not finite, or a t that does not increase is a ValueError naming it, and
    nothing is written; the file is written whole or not at all."""
    t = _np.asarray(t, dtype=float)
    if t.ndim != 1 or len(t) == 0:
        raise ValueError(f"write_log: t: expected a 1-D array of at least one time, got shape {t.shape}")
    if not _np.isfinite(t).all():
        raise ValueError(f"write_log: t: not finite at row {int(_np.argmin(_np.isfinite(t)))}")
    steps = _np.diff(t)
    if (steps <= 0).any():
        row = int(_np.argmax(steps <= 0)) + 1
        raise ValueError(f"write_log: t: does not increase at row {row}: {t[row]!r} after {t[row - 1]!r}")
    if not isinstance(chains, dict) or not chains:
        raise ValueError("write_log: chains: expected {chain name: {'joints': [...], 'q': ..., "
                         f"'dq': ...}} with at least one chain, got {type(chains).__name__}")
    names, columns = _log_columns(t, chains)
    path = _os.fspath(path)
    temporary = f"{path}.part"
    try:
        with open(temporary, "w", newline="") as file:
            file.write(",".join(names) + "\n")
            for row in zip(*(column.tolist() for column in columns)):
                file.write(",".join(map(repr, row)) + "\n")
        _os.replace(temporary, path)
    except BaseException:  # a full disk, an interrupt: no partial log is left behind
        if _os.path.exists(temporary):
            _os.remove(temporary)
        raise


def _run_file(path, name):
    """`name` (trace.csv, metrics.json) of a run folder, or `path` itself when it is a file.
    A batch folder (summary.csv, batch.json and one folder per run) is named as such, with
    its runs, instead of a bare "no such file"."""
    path = _os.fspath(path)
    if not _os.path.isdir(path):
        return path
    file = _os.path.join(path, name)
    if _os.path.exists(file):
        return file
    runs = sorted(entry for entry in _os.listdir(path)
                  if _os.path.isfile(_os.path.join(path, entry, "metrics.json")))
    if runs:
        shown = ", ".join(runs[:5]) + (", …" if len(runs) > 5 else "")
        raise FileNotFoundError(
            f"{path}: a batch folder, not a run: pass one of its {len(runs)} run folders "
            f"({shown})")
    hint = " (the run was made with --no-trace)" if name == "trace.csv" and _os.path.exists(
        _os.path.join(path, "metrics.json")) else ""
    raise FileNotFoundError(f"{path}: no {name} in this folder{hint}")


def _read_csv(file):
    """The header and rows of a CSV file lc3sim wrote; an empty file or a row of another
    length than the header (a file cut off mid-line) is an InputError with its line."""
    with open(file, newline="") as f:
        reader = _csv.reader(f)
        header = next(reader, None)
        if header is None:
            raise InputError(f"{file}:1: empty file, expected a header row")
        rows = list(reader)
    for line, row in enumerate(rows, start=2):
        if len(row) != len(header):
            raise InputError(f"{file}:{line}: {len(row)} fields, the header has {len(header)}")
    return header, rows


def load_trace(path, pandas=False):
    """The trace of a run folder (or a trace.csv path): a :class:`Trace` of numpy arrays
    (``status`` columns as strings), or a pandas DataFrame with ``pandas=True``. A row of
    the wrong length or a number that does not parse is an :class:`InputError` naming the
    file, line and column."""
    file = _run_file(path, "trace.csv")
    header, rows = _read_csv(file)
    columns = {}
    values = list(zip(*rows)) if rows else [()] * len(header)
    for index, (name, column) in enumerate(zip(header, values)):
        if name.endswith(_TEXT_COLUMNS):
            columns[name] = _np.array(column, dtype=str)
            continue
        try:
            columns[name] = _np.array([float(v) for v in column], dtype=float)
        except ValueError:
            line = next(k for k, v in enumerate(column, start=2) if not _is_number(v))
            raise InputError(f"{file}:{line}: {name}: not a number: '{rows[line - 2][index]}'") \
                from None
    trace = Trace(columns)
    return trace.to_pandas() if pandas else trace


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def _arrays(value):
    if isinstance(value, dict):
        return {k: _arrays(v) for k, v in value.items()}
    if isinstance(value, list) and all(isinstance(v, (int, float)) for v in value):
        return _np.array(value, dtype=float)
    if isinstance(value, list):
        return [_arrays(v) for v in value]
    return value


def load_metrics(path):
    """A run's metrics.json (a run folder or the file) as a dict; number lists as arrays."""
    file = _run_file(path, "metrics.json")
    with open(file) as f:
        try:
            return _arrays(_json.load(f))
        except _json.JSONDecodeError as error:
            raise InputError(f"{file}:{error.lineno}: not JSON: {error.msg}") from None


def load_summary(batch_dir, pandas=False):
    """A batch's summary.csv: column name → numpy array (numbers as float, the rest as
    strings), or a pandas DataFrame with ``pandas=True``."""
    file = _os.path.join(_os.fspath(batch_dir), "summary.csv")
    if not _os.path.exists(file) and _os.path.exists(_os.path.join(_os.fspath(batch_dir),
                                                                   "metrics.json")):
        raise FileNotFoundError(f"{_os.fspath(batch_dir)}: a run folder, not a batch: pass the "
                                "folder above it (its summary.csv)")
    header, rows = _read_csv(file)
    columns = {}
    for i, name in enumerate(header):
        column = [row[i] for row in rows]
        try:
            columns[name] = _np.array([float(v) if v != "" else _np.nan for v in column])
        except ValueError:
            columns[name] = _np.array(column, dtype=str)
    if pandas:
        import pandas as _pandas  # optional

        return _pandas.DataFrame(columns)
    return columns
