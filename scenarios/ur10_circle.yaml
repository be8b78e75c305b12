# UR10 tool tracing a horizontal circle: a moving reference (docs/scenarios.md, `circle`).
# The tip starts on the circle (0.15 m from its centre) at rest; the angular speed ramps up
# linearly over 1 s to one turn per 4 s (0.24 m/s along the path), and the reference twist
# is fed forward. The tracking metrics (README, "Metrics": tracking.*) measure the error and
# the lag from the end of the ramp; `converged` means within the convergence tolerances of
# the moving reference from some step to the end. A grid over the task gain shows how the
# lag shrinks with it (statistics.md, `lc3sim plot DIR --compare tracking.mean_lag_s`).
name: ur10_circle
description: UR10 tool tracing a 0.15 m circle at one turn per 4 s, task gain swept
sim: {engine: bullet, dt: 0.001, duration: 9.0}
robots:
  - {name: ur10, model: ur10}
controllers:
  - {name: lc3_robust, type: lc3, mode: robust}
  - {name: lc3_paper, type: lc3, mode: paper}
  - {name: dls, type: dls}
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 3.0}
    start: {q: [0.0, -1.57, 1.57, -1.57, -1.57, 0.0]}
    circle:
      center: [0.0, 0.15, 0.0]   # [m] from the start position, world axes
      normal: [0.0, 0.0, 1.0]    # the circle's plane: horizontal
      period: 4.0                # [s] per turn, after the ramp
      ramp: 1.0                  # [s] of linear angular-speed ramp from rest
    convergence: {position: 0.001, orientation: 0.01}   # [m], [rad]
sweep:
  grid: {"chains[0].task.gains": [1.0, 3.0, 10.0]}
