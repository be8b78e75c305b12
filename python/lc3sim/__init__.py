"""lc3sim from Python (README, "lc3sim from Python").

Robots from URDF (:class:`Robot`, :func:`load_chain`) with forward kinematics and the
Jacobian of a chain; the DLS, paper LC³ and robust LC³ controllers with every parameter
(:func:`DlsController`, :func:`Lc3Controller`), one ``step()`` at a time; scenario batches
(:func:`run`) and recorded-log replays (:func:`replay`, of logs :func:`write_log` writes
from arrays), with the GIL released; and a run's trace and metrics as numpy arrays
(:func:`load_trace`, :func:`load_metrics`).
"""
import os as _os

# An installed package (PREFIX/lib/python3/dist-packages/lc3sim) finds the built-in
# robots of its prefix, as the installed CLI does; a build tree's uses the source tree's.
_installed_robots = _os.path.normpath(
    _os.path.join(_os.path.dirname(__file__), "..", "..", "..", "..", "share", "lc3sim", "robots"))
if "LC3SIM_ROBOTS_DIR" not in _os.environ and _os.path.isdir(_installed_robots):
    _os.environ["LC3SIM_ROBOTS_DIR"] = _installed_robots

from ._lc3sim import (  # noqa: E402
    Chain,
    Controller,
    DlsParameters,
    InputError,
    JointLimits,
    Lc3Parameters,
    Robot,
    TaskParameters,
    builtin_robots,
    has_lpsolve,
    load_chain,
    robots_directory,
)
from .controllers import DlsController, Lc3Controller  # noqa: E402
from .outputs import load_metrics, load_summary, load_trace, replay, run, write_log  # noqa: E402

__all__ = [
    "Chain", "Controller", "DlsController", "DlsParameters", "InputError", "JointLimits",
    "Lc3Controller", "Lc3Parameters", "Robot", "TaskParameters", "builtin_robots",
    "has_lpsolve", "load_chain", "load_metrics", "load_summary", "load_trace", "replay",
    "robots_directory", "run", "write_log",
]
