"""Batches and replays, and their outputs as numpy arrays (README, "Outputs").

Traces are read by column name, never by position: lc3sim adds columns over time.
"""
import csv as _csv
import json as _json
import numbers as _numbers
import os as _os
import warnings as _warnings

import numpy as _np

from . import _lc3sim
from ._lc3sim import InputError

_MAX_JOBS = 1024  # as `lc3sim run --jobs`


def _path(value, where):
    """`value` as a str path: str, bytes (decoded as the file system does) or os.PathLike;
    TypeError naming `where` for anything else, instead of a misleading error further on
    (bytes iterated as ints, "b'…'.part")."""
    if isinstance(value, (str, bytes, _os.PathLike)):
        return _os.fsdecode(value)
    raise TypeError(f"{where}: expected a path (str, bytes or os.PathLike), got "
                    f"{type(value).__name__}")


def _paths(paths):
    """run's `paths`: one path or a list of them, as str."""
    if isinstance(paths, (str, bytes, _os.PathLike)):
        return [_path(paths, "run: paths")]
    try:
        paths = list(paths)
    except TypeError:
        raise TypeError("run: paths: expected a path (str, bytes or os.PathLike) or a list of "
                        f"them, got {type(paths).__name__}") from None
    return [_path(path, f"run: paths[{index}]") for index, path in enumerate(paths)]


def _jobs(jobs, where):
    """`jobs` as ``--jobs`` takes it (1 to 1024), or 0: all cores; ValueError otherwise (a
    bool is no count)."""
    if (isinstance(jobs, (bool, _np.bool_)) or not isinstance(jobs, _numbers.Integral)
            or not 0 <= jobs <= _MAX_JOBS):
        raise ValueError(f"{where}: jobs: expected a whole number from 1 to {_MAX_JOBS} "
                         f"(0: all cores), got {jobs!r}")
    return int(jobs)


def run(paths, output_dir, jobs=0, trace=True, controllers=None, shard=None):
    """Runs scenario files or folders (`paths`, one or a list) into `output_dir`, as
    ``lc3sim run``; the GIL is released meanwhile. `controllers`: variant names or types to
    run (a list, or "lc3,dls" as ``--controllers``); `shard`: (i, n) or "i/n", shard i of n
    of the sorted run list, as ``--shard``. Returns a dict with ``run_ids``, ``failures``
    (run id → reason), ``summary_md`` and ``warnings`` (what ``lc3sim run`` prints as
    warnings and notes: the scenarios' warnings, limits files its folders skip, another
    batch's run folders in `output_dir`; each also issued as a UserWarning); raises
    InputError for a bad scenario or selection (nothing is run). Paths are str, bytes or
    os.PathLike (else a TypeError naming the argument); `jobs` 1 to 1024 as ``--jobs``, or
    0 for all cores (else a ValueError)."""
    paths, output_dir = _paths(paths), _path(output_dir, "run: output_dir")
    jobs = _jobs(jobs, "run")
    if isinstance(controllers, str):
        controllers = [name for name in controllers.split(",") if name]
    if isinstance(shard, (tuple, list)):
        shard = f"{shard[0]}/{shard[1]}"
    result = _lc3sim._run(paths, output_dir, jobs, trace, list(controllers or []), shard or "")
    for warning in result["warnings"]:
        _warnings.warn(warning, stacklevel=2)
    return result


def replay(log, scenario, output_dir, jobs=0, trace=True, reference="scenario"):
    """Feeds the joint-state log `log` (CSV) open loop through each controller of
    `scenario`, as ``lc3sim replay``; `reference` "scenario" or "log" (its ref_* columns).
    Returns what :func:`run` returns, with "warnings" (also issued as UserWarning: a log
    whose rows are not the scenario's sim.dt apart or not evenly spaced, and the note that
    a log whose t does not start at 0 is replayed from 0); raises InputError (file, line,
    column) for a bad log. Paths and `jobs` as for :func:`run`."""
    log, scenario = _path(log, "replay: log"), _path(scenario, "replay: scenario")
    output_dir = _path(output_dir, "replay: output_dir")
    result = _lc3sim._replay(log, scenario, output_dir, _jobs(jobs, "replay"), trace, reference)
    for warning in result["warnings"]:
        _warnings.warn(warning, stacklevel=2)
    return result


class Trace:
    """A run's trace.csv: ``trace["arm.q.elbow_joint"]`` is that column (steps), ``trace.t``
    the time [s], ``trace.joints("arm", "dq_cmd")`` a (steps × n) array in chain order.

    Chain and joint names may hold '.' (``right.arm.q.shoulder.pan``), so a column name is
    not split at its dots. The chains are `chains` when given (load_trace: the run's
    metrics.json), else found from the joint columns: a chain is the P of a column P.q.J
    with a column P.dq.J beside it (every trace and log has both), the first such split
    where a name splits more than one way. A column belongs to the longest chain name it
    starts with (and '.'), so chain ``right``'s joints are not ``right.arm``'s."""

    def __init__(self, columns, chains=None):
        self.columns = columns  # name → numpy array, in the file's order
        self._chains = list(chains) if chains is not None else _chains_of(columns)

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
        """The chain names, in the file's order (the class's docstring says how they are
        found)."""
        return list(self._chains)

    def __repr__(self):
        steps = len(self)
        span = f", t {self.t[0]:g}–{self.t[-1]:g} s" if steps else ""
        chains = ", ".join(f"{c} ({len(self.joint_names(c))} joints)" for c in self.chains())
        return f"Trace({steps} steps{span}; chains: {chains or 'none'}; {len(self.columns)} columns: .keys())"

    @property
    def t(self):
        return self.columns["t"]

    def joint_names(self, chain, field="q"):
        """The joints of `chain` that have a ``<chain>.<field>.<joint>`` column, in the file's
        order; not those of a longer chain that starts with `chain` and '.'."""
        prefix = f"{chain}.{field}."
        return [name[len(prefix):] for name in self.columns
                if name.startswith(prefix) and _owner(name, self._chains) in (chain, None)]

    def joints(self, chain, field):
        names = self.joint_names(chain, field)
        if not names:
            raise KeyError(f"no column {chain}.{field}.<joint> in the trace")
        return _np.column_stack([self.columns[f"{chain}.{field}.{j}"] for j in names])

    def to_pandas(self):
        import pandas  # optional

        return pandas.DataFrame(self.columns)


def _q_split(name, columns):
    """The chain of joint column `name` (P.q.J): the first split with a P.dq.J in
    `columns`, or None. A split without one is no joint column: right.arm.dq.q.elbow is
    chain right.arm's dq of joint q.elbow."""
    start = name.find(".q.", 1)
    while start > 0:
        if start + 3 < len(name) and f"{name[:start]}.dq.{name[start + 3:]}" in columns:
            return name[:start]
        start = name.find(".q.", start + 1)
    return None


def _chains_of(columns):
    """The chain names of trace or log columns (Trace's docstring), in the file's order."""
    names = []
    for name in columns:
        chain = _q_split(name, columns)
        if chain is not None and chain not in names:
            names.append(chain)
    return names


def _owner(name, chains):
    """The longest of `chains` that column `name` starts with (and '.'), or None."""
    return max((chain for chain in chains if name.startswith(f"{chain}.")), key=len, default=None)


_REFERENCE_FIELDS = ("ref_x", "ref_y", "ref_z", "ref_qw", "ref_qx", "ref_qy", "ref_qz")




def _log_array(chain, key, value, shape):
    """`value` as a float array of `shape`, finite; ValueError naming chains[chain][key]."""
    try:
        array = _np.asarray(value, dtype=float)
    except (TypeError, ValueError) as error:
        raise ValueError(f"write_log: chains[{chain!r}][{key!r}]: expected numbers, rows of t × "
                         f"joints: {error}") from None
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


def _log_chain_name(chain):
    """`chain` as a scenario's chain name, which the replay matches the columns with (so a
    name a scenario refuses could never be replayed)."""
    if not isinstance(chain, str):
        raise TypeError(f"write_log: chains: chain names are strings, got {chain!r} "
                        f"({type(chain).__name__})")
    if not _lc3sim._is_safe_name(chain):  # the scenario files' own rule (safe_name.h)
        raise ValueError(f"write_log: chains[{chain!r}]: chain names (as a scenario's) hold "
                         "letters, digits, '_', '-', '.', do not start with '.' and have at "
                         "most 100 characters")


def _joint_name_problem(joint):
    """Why `joint` cannot be part of a column name of the log's header, or "": the replay
    splits the header at commas, strips the spaces and one pair of double quotes around
    each name, and reads one line per row."""
    if not joint:
        return "an empty name"
    bad = next((c for c in joint if c in ',"' or not c.isprintable()), None)
    if bad is not None:
        return f"holds {bad!r}, which a column name of the CSV header cannot"
    if joint != joint.strip():
        return "leading or trailing spaces, which the replay strips from a column name"
    return ""


def _log_joints(chain, joints):
    """chains[chain]['joints'] as a list of distinct joint names, each one a CSV header can
    carry; TypeError for a value that is not a list of strings."""
    where = f"write_log: chains[{chain!r}]['joints']"
    if isinstance(joints, (str, bytes)) or not hasattr(joints, "__iter__"):
        raise TypeError(f"{where}: expected a list of joint names, got {type(joints).__name__}")
    joints, seen = list(joints), {}
    if not joints:
        raise ValueError(f"{where}: the chain's joint names are needed, in the order of the "
                         "columns of q and dq")
    for index, joint in enumerate(joints):
        if not isinstance(joint, str):
            raise TypeError(f"{where}[{index}]: expected a joint name (a string), got {joint!r}")
        problem = _joint_name_problem(joint)
        if problem:
            raise ValueError(f"{where}[{index}]: {problem}, got {joint!r}")
        if joint in seen:
            raise ValueError(f"{where}[{index}]: {joint!r} appears twice (also [{seen[joint]}])")
        seen[joint] = index
    return joints


def _log_chain(chain, data):
    """The checked joint names of chains[chain], whose keys are checked too."""
    _log_chain_name(chain)
    if not isinstance(data, dict):
        raise TypeError(f"write_log: chains[{chain!r}]: expected {{'joints': [...], 'q': ..., "
                        f"'dq': ...}}, got {type(data).__name__}")
    joints = _log_joints(chain, data.get("joints", ()))
    unknown = set(data) - {"joints", "q", "dq", "dq_cmd", "ref"}
    if unknown:
        raise ValueError(f"write_log: chains[{chain!r}]: unknown key "
                         f"{sorted(unknown, key=str)[0]!r} (keys: joints, q, dq, dq_cmd, ref)")
    for kind, hint in (("q", ""), ("dq", " (positions only? numpy.gradient(q, t, axis=0) "
                                         "estimates the velocities)")):
        if kind not in data:
            raise ValueError(f"write_log: chains[{chain!r}]: {kind!r} is required{hint}")
    return joints


def _log_columns(t, chains):
    """The log's columns (names, N-value arrays) from write_log's arguments, checked."""
    names, columns = ["t"], [t]
    for chain, data in chains.items():
        joints = _log_chain(chain, data)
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
    _log_distinct(names)
    return names, columns


def _first_repeat(names):
    """(earlier index, index, name) of the first name that appears twice, or None."""
    first = {}
    for index, name in enumerate(names):
        if name in first:
            return first[name], index, name
        first[name] = index
    return None


def _log_distinct(names):
    """Two chains whose names run into each other (chain 'a' with joint 'q.b', chain 'a.q'
    with joint 'b') would give one column twice, which the replay refuses."""
    repeat = _first_repeat(names)
    if repeat:
        earlier, index, name = repeat
        raise ValueError(f"write_log: chains: the column {name!r} would appear twice (columns "
                         f"{earlier + 1} and {index + 1}): rename a chain or a joint")


def write_log(path, t, chains):
    """Writes a joint-state log for :func:`replay` and ``lc3sim replay`` (README,
    "Replaying a robot log") from arrays, e.g. a robot's recorded joint states: `t` the
    time of each row [s] (strictly increasing; time stamps are fine, the replay counts from
    the first), `chains` {chain name: {"joints": [names], "q": rows × joints [rad],
    "dq": rows × joints [rad/s], optional "dq_cmd": the commands sent, rows × joints,
    optional "ref": the reference pose, rows × 7 (x, y, z [m], qw, qx, qy, qz)}}. Numbers
    are written in the shortest form that reads back as the same double. A wrong shape, a
    value that is not finite, or a t that does not increase is a ValueError naming it, and
    nothing is written; so is a name the log's CSV header cannot carry as the replay reads
    it: a chain name other than a scenario's (letters, digits, '_', '-', '.'), a joint name
    that is empty, holds a comma, a double quote or a line break, has spaces around it, or
    is the chain's twice (a name or a list of names of a wrong type is a TypeError). `path`
    is a str, bytes or os.PathLike; the file (UTF-8) is written whole or not at all."""
    path = _path(path, "write_log: path")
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
    temporary = f"{path}.part"
    try:
        with open(temporary, "w", newline="", encoding="utf-8") as file:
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


def _not_utf8(file):
    """Where `file` is not UTF-8: "file:line: not UTF-8 text: …", as InputError's message
    (read again as bytes: the decoder's own position is that of its last buffer)."""
    with open(file, "rb") as f:
        data = f.read()
    try:
        data.decode("utf-8")
    except UnicodeDecodeError as error:
        line = data.count(b"\n", 0, error.start) + 1
        column = error.start - data.rfind(b"\n", 0, error.start)  # from 1
        return (f"{file}:{line}: not UTF-8 text: byte 0x{data[error.start]:02x} at byte {column} "
                "of the line (lc3sim writes UTF-8: was the file saved in another encoding?)")
    return f"{file}: not UTF-8 text"


def _read_csv(file):
    """The header and rows of a CSV file lc3sim wrote; an empty file, a file that is not
    UTF-8, a column that appears twice or a row of another length than the header (a file
    cut off mid-line) is an InputError with its line."""
    try:
        with open(file, newline="", encoding="utf-8-sig") as f:
            reader = _csv.reader(f)
            header = next(reader, None)
            if header is None:
                raise InputError(f"{file}:1: empty file, expected a header row")
            rows = list(reader)
    except UnicodeDecodeError:
        raise InputError(_not_utf8(file)) from None
    _distinct_columns(file, header)
    for line, row in enumerate(rows, start=2):
        if len(row) != len(header):
            raise InputError(f"{file}:{line}: {len(row)} fields, the header has {len(header)}")
    return header, rows


def _distinct_columns(file, header):
    """A column twice would leave one of them unread, silently: refused as ``lc3sim
    replay`` refuses it."""
    repeat = _first_repeat(header)
    if repeat:
        earlier, index, name = repeat
        raise InputError(f"{file}:1: column {index + 1} ({name}): the column appears twice "
                         f"(also column {earlier + 1})")


def _run_chains(path, columns):
    """The chains of run folder `path`'s metrics.json, when it has one whose every chain has
    a q column of each of its joints in `columns`; else None (Trace finds them from the
    columns). A metrics.json that does not read is no reason to refuse the trace."""
    try:
        with open(_os.path.join(path, "metrics.json"), encoding="utf-8") as f:
            chains = _json.load(f)["chains"]
        if all(all(f"{name}.q.{joint}" in columns for joint in chain["joints"])
               for name, chain in chains.items()):
            return list(chains)
    except (OSError, ValueError, LookupError, TypeError, AttributeError):
        pass
    return None


def load_trace(path, pandas=False):
    """The trace of a run folder (or a trace.csv path; str, bytes or os.PathLike): a
    :class:`Trace` of numpy arrays (``status`` columns as strings), or a pandas DataFrame
    with ``pandas=True``. Its chains are those of the run's metrics.json, given a run folder
    that has one, else found from the columns (:class:`Trace`). A file that is not UTF-8, a
    column that appears twice, a row of the wrong length or a number that does not parse is
    an :class:`InputError` naming the file, line and column."""
    path = _path(path, "load_trace: path")
    file = _run_file(path, "trace.csv")
    header, rows = _read_csv(file)
    columns = {}
    values = list(zip(*rows)) if rows else [()] * len(header)
    for index, (name, column) in enumerate(zip(header, values)):
        try:
            columns[name] = _np.array([float(v) for v in column], dtype=float)
        except ValueError:
            if _is_status_column(name, column):
                columns[name] = _np.array(column, dtype=str)
                continue
            line = next(k for k, v in enumerate(column, start=2) if not _is_number(v))
            raise InputError(f"{file}:{line}: {name}: not a number: '{rows[line - 2][index]}'") \
                from None
    trace = Trace(columns, _run_chains(path, columns) if file != path else None)
    return trace.to_pandas() if pandas else trace


def _is_status_column(name, column):
    """A step-status column ``<chain>.status``: the name, and a first cell that is not a
    number (as lc3sim's own reader decides). The name alone is not enough: a joint named
    ``status`` has the column ``<chain>.q.status`` of numbers, and a chain's name may hold
    '.'. A step status is a word (``ok``, ``recovered``, …), never a number."""
    return name.endswith(".status") and len(column) > 0 and column[0] != "" \
        and not _is_number(column[0])


def _is_number(text):
    try:
        float(text)
        return True
    except ValueError:
        return False


def _is_json_number(value):
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _arrays(value, joints=None):
    """metrics.json's lists of numbers as float arrays (load_metrics' docstring has the
    rule); `joints`: the number of joints of the chain `value` is in, or None."""
    if isinstance(value, dict):
        names = value.get("joints")
        if isinstance(names, list) and all(isinstance(name, str) for name in names):
            joints = len(names)
        return {k: _arrays(v, joints) for k, v in value.items()}
    if not isinstance(value, list):
        return value
    numeric = all(_is_json_number(v) or v is None for v in value)
    if value and numeric and (any(v is not None for v in value) or len(value) == joints):
        return _np.array([_np.nan if v is None else v for v in value], dtype=float)
    return [_arrays(v, joints) for v in value]


def load_metrics(path):
    """A run's metrics.json (a run folder or the file; str, bytes or os.PathLike) as a dict.

    A list of numbers and nulls with at least one number is a float array, NaN for each
    null (lc3sim writes a value that is not finite, or none, as null: ``jerk_max`` of
    joints without a jerk limit), and so is a list of nulls only with one per joint of its
    chain (a per-joint metric with no value on any joint); every other list stays a list:
    the strings of ``joints``, ``warnings`` and ``sweep_grid``, and empty lists (a per-joint
    metric of a run that recorded no step, or no warnings), which hold no dtype to tell.
    A file that is not JSON or not UTF-8 is an InputError naming the file and line."""
    file = _run_file(_path(path, "load_metrics: path"), "metrics.json")
    try:
        with open(file, encoding="utf-8") as f:
            return _arrays(_json.load(f))
    except UnicodeDecodeError:
        raise InputError(_not_utf8(file)) from None
    except _json.JSONDecodeError as error:
        raise InputError(f"{file}:{error.lineno}: not JSON: {error.msg}") from None


def load_summary(batch_dir, pandas=False):
    """A batch's summary.csv (`batch_dir`: str, bytes or os.PathLike): column name → numpy
    array (numbers as float, the rest as strings), or a pandas DataFrame with
    ``pandas=True``."""
    batch_dir = _path(batch_dir, "load_summary: batch_dir")
    file = _os.path.join(batch_dir, "summary.csv")
    if not _os.path.exists(file) and _os.path.exists(_os.path.join(batch_dir, "metrics.json")):
        raise FileNotFoundError(f"{batch_dir}: a run folder, not a batch: pass the folder above "
                                "it (its summary.csv)")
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
