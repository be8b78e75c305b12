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
"""
import numpy as _np

from ._lc3sim import Controller, DlsParameters, Lc3Parameters

_TASK = ("dt", "gains", "axes", "pose_error", "pseudo_inverse", "damping", "singular_threshold")


def _apply(parameters, options, kind):
    """Sets each option on `parameters` (its task's for the task options); TypeError for
    an option the controller does not have."""
    for name, value in options.items():
        if name == "gains":
            value = _np.broadcast_to(_np.asarray(value, dtype=float), (6,)).copy()
        if name in _TASK:
            task = parameters.task  # a copy: set it back whole
            setattr(task, name, value)
            parameters.task = task
        elif name != "task" and hasattr(parameters, name):
            setattr(parameters, name, value)
        else:
            raise TypeError(f"{kind}: unknown option '{name}'")
    return parameters


def DlsController(limits, **options):
    """The DLS baseline q̇_u = J⁺Ẋ_r + g N q̇_rn for a chain with `limits` (JointLimits)."""
    return Controller(_apply(DlsParameters(), options, "DlsController"), limits)


def Lc3Controller(limits, mode="robust", **options):
    """LC³ in `mode` "paper" (the paper's §II) or "robust" (every extension), then `options`."""
    if mode not in ("paper", "robust"):
        raise ValueError(f"Lc3Controller: mode: expected 'paper' or 'robust', got '{mode}'")
    parameters = Lc3Parameters.paper() if mode == "paper" else Lc3Parameters.robust()
    return Controller(_apply(parameters, options, "Lc3Controller"), limits)
