"""DlsController and Lc3Controller with their parameters as keyword arguments.

The names and values are the scenario files' (docs/scenarios.md, docs/controllers.md):
task options ``dt`` [s], ``gains`` (a number or 6 values [1/s]), ``axes`` ("pose" |
"position"), ``pose_error``
("dual_quaternion_log" | "split"), ``pseudo_inverse`` ("lu" | "svd"), ``damping``,
``singular_threshold``; DLS ``nullspace_gain``, ``nullspace`` ("damped" | "exact"); LC³
``nullspace_weight``, ``k_max``, ``recovery``, ``viability``, ``objective`` ("aligned" | "box" |
"direction" | "linear_first"), ``nullspace``, ``velocity_source`` ("measured" | "commanded" | "filtered"),
``velocity_tolerance`` [rad/s], ``velocity_filter_gain``, ``jerk_limit`` (bool; the
limits' ``jerk_max``), ``lp_backend`` ("simplex" | "lpsolve").

Each value is checked for its kind before it reaches the parameters (a number is an int
or a float, not a string or a bool; a flag is True or False, not None or "yes"), so that a
wrong one is an error naming the option instead of pybind11's list of signatures; and the
options a scenario file refuses together (a velocity tuning of another velocity source, a
jerk limit without a jerk_max) are refused here alike.
"""
import numbers as _numbers

import numpy as _np

from ._lc3sim import Controller, DlsParameters, Lc3Parameters

_TASK = ("dt", "gains", "axes", "pose_error", "pseudo_inverse", "damping", "singular_threshold")
_NUMBERS = ("dt", "damping", "singular_threshold", "nullspace_gain", "nullspace_weight", "k_max",
            "velocity_tolerance", "velocity_filter_gain")
_FLAGS = ("recovery", "viability", "jerk_limit")
_NAMES = ("axes", "pose_error", "pseudo_inverse", "nullspace", "objective", "velocity_source",
          "lp_backend")


def _is_number(value):
    """An int or a float (numpy's too), not a bool: True is no gain."""
    return isinstance(value, _numbers.Real) and not isinstance(value, (bool, _np.bool_))


def _gains(value, kind):
    """`gains` as 6 floats: one number for every axis, or one per axis of [v; ω]."""
    if _is_number(value):
        return _np.full(6, float(value))
    if isinstance(value, (str, bytes)) or not hasattr(value, "__len__"):
        raise TypeError(f"{kind}: gains: expected one number or 6, got {value!r}")
    try:
        shape = _np.shape(value)
    except ValueError:  # ragged: [[1, 2], [3]]
        shape = (len(value), None)
    if shape != (6,):
        got = len(value) if len(shape) == 1 or None in shape else " × ".join(map(str, shape))
        raise ValueError(f"{kind}: gains: expected one number or 6, got {got}")
    for index, gain in enumerate(value):
        if not _is_number(gain):
            raise TypeError(f"{kind}: gains[{index}]: expected a number, got {gain!r}")
    return _np.array([float(gain) for gain in value])


def _checked(name, value, kind):
    """`value` of option `name` as its parameter takes it; TypeError naming the option for
    a value of the wrong kind (the choices of a name are checked by the parameters)."""
    if name == "gains":
        return _gains(value, kind)
    if name in _NUMBERS and not _is_number(value):
        raise TypeError(f"{kind}: {name}: expected a number, got {value!r}")
    if name in _FLAGS and not isinstance(value, (bool, _np.bool_)):
        raise TypeError(f"{kind}: {name}: expected True or False, got {value!r}")
    if name in _NAMES and not isinstance(value, str):
        raise TypeError(f"{kind}: {name}: expected a name (a string), got {value!r}")
    if name in _FLAGS:
        return bool(value)  # numpy's bool too
    return float(value) if name in _NUMBERS else value


# The C++ checks name their component ("lc3: k_max must be …"); a Python user named the
# class, so the class's name replaces it, as in the checks made here.
_COMPONENTS = ("lc3: ", "dls: ", "controller: ", "pseudo-inverse: ")


def _as_option_error(error, kind):
    """`error` (a ValueError of the parameters or of a constructor) with `kind` in front."""
    message = str(error)
    for component in _COMPONENTS:
        if message.startswith(component):
            message = message[len(component):]
            break
    return ValueError(f"{kind}: {message}")


def _constructed(parameters, limits, kind):
    """Controller(parameters, limits), its ValueErrors named by `kind`."""
    try:
        return Controller(parameters, limits)
    except ValueError as error:
        raise _as_option_error(error, kind) from None


def _apply(parameters, options, kind):
    """Sets each option on `parameters` (its task's for the task options); TypeError for
    an option the controller does not have."""
    for name, value in options.items():
        known = name in _TASK or (name != "task" and hasattr(parameters, name))
        if not known:
            raise TypeError(f"{kind}: unknown option '{name}'")
        value = _checked(name, value, kind)
        try:
            if name in _TASK:
                task = parameters.task  # a copy: set it back whole
                setattr(task, name, value)
                parameters.task = task
            else:
                setattr(parameters, name, value)
        except ValueError as error:  # a name outside its choices
            raise _as_option_error(error, kind) from None
    return parameters


def _check_velocity_source(parameters, options):
    """A velocity tuning given for another source than its own would be ignored silently:
    refused, as the scenario files refuse it (with their reasons)."""
    source = parameters.velocity_source
    if "velocity_tolerance" in options and source != "commanded":
        raise ValueError(f"Lc3Controller: velocity_tolerance: has no effect with velocity_source: "
                         f"{source} (it bounds how far velocity_source: commanded trusts the "
                         "previous command)")
    if "velocity_filter_gain" in options and source != "filtered":
        raise ValueError(f"Lc3Controller: velocity_filter_gain: has no effect with velocity_source: "
                         f"{source} (it is the α of velocity_source: filtered)")


def _check_jerk_limit(limits, options):
    """jerk_limit=True with no finite jerk_max would run unlimited, silently: refused, as
    the scenario files refuse it."""
    jerk_max = _np.asarray(limits.jerk_max, dtype=float)
    if options.get("jerk_limit") and not _np.isfinite(jerk_max).any():
        raise ValueError("Lc3Controller: jerk_limit: True, but the limits have no jerk limit on "
                         "any joint, so it would run without one; give jerk_max in the robot's "
                         "limits file, max_jerk in a MoveIt joint_limits.yaml, or set "
                         "limits.jerk_max (rad/s³, one per joint)")


def DlsController(limits, **options):
    """The DLS baseline q̇_u = J⁺Ẋ_r + g N q̇_rn for a chain with `limits` (JointLimits)."""
    return _constructed(_apply(DlsParameters(), options, "DlsController"), limits, "DlsController")


def Lc3Controller(limits, mode="robust", **options):
    """LC³ in `mode` "paper" (the paper's §II) or "robust" (every extension), then `options`.
    Only the options given are checked against each other: a mode's own defaults are
    consistent."""
    if mode not in ("paper", "robust"):
        raise ValueError(f"Lc3Controller: mode: expected 'paper' or 'robust', got '{mode}'")
    parameters = Lc3Parameters.paper() if mode == "paper" else Lc3Parameters.robust()
    parameters = _apply(parameters, options, "Lc3Controller")
    _check_velocity_source(parameters, options)
    # checks the limits and jerk_limit's recovery
    controller = _constructed(parameters, limits, "Lc3Controller")
    _check_jerk_limit(limits, options)
    return controller
