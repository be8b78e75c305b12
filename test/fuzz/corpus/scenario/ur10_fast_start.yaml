# ur10_fast_start: 50 seeded random start velocities, up to the velocity limits, in a
# workcell that confines each joint to ±0.45 rad around its start. Every start can still
# brake in time (0.45 rad > (2 rad/s)²/(2 · 5 rad/s²) = 0.4 rad), so a controller that respects
# acceleration limits need never cross a position limit. The paper's one-step bound
# (Eq. 9) brakes too late; robust LC³'s viability bound does not (docs/controllers.md).
name: ur10_fast_start
description: UR10 from random fast start states near confining joint limits
sim: {engine: bullet, dt: 0.001, duration: 4.0}
robots:
  - {name: ur10, model: ur10}
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 2.0}
    start:
      q: [0.0, -1.57, 1.57, -1.57, -1.57, 0.0]
      dq: [0, 0, 0, 0, 0, 0]     # replaced by the sweep
    limits:
      q_min: [-0.45, -2.02, 1.12, -2.02, -2.02, -0.45]
      q_max: [0.45, -1.12, 2.02, -1.12, -1.12, 0.45]
    targets:
      - {position: [0.25, 0.2, -0.2], frame: start}
sweep:
  random:
    count: 50
    seed: 2026
    ranges:
      chains[0].start.dq: [-2.0, 2.0]   # each joint drawn in [-2, 2] rad/s
