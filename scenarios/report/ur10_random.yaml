# ur10_random: the report's UR10 statistics (lc3sim report, item 4), Bullet dynamics.
# 200 seeded random start states and targets: every joint starts within ±0.3 rad of a
# nominal pose at up to ±1.5 rad/s, in a workcell that confines it to ±0.6 rad; the
# tool is sent up to 0.15 m along each axis. Every start can brake in time
# ((1.5 rad/s)² / (2 · 5 rad/s²) = 0.225 rad < 0.3 rad), so a controller that respects
# the acceleration limits need never cross a position limit. Eight controllers: DLS,
# paper LC³, robust LC³, robust LC³ with each extension of docs/controllers.md turned off, robust LC³
# with the aligned objective (robust_aligned, docs/controllers.md, "Aligned objective"), and
# robust LC³ with the jerk limit (robust_jerk,
# docs/controllers.md, "Jerk limit"). ur10_random_kinematic.yaml is the same batch
# on the kinematic engine.
name: ur10_random
description: UR10, 200 random fast start states and targets near confining joint limits (Bullet)
sim: {engine: bullet, dt: 0.001, duration: 5.0}
robots:
  - {name: ur10, model: ur10}
controllers:
  - {name: dls, type: dls}
  - {name: lc3_paper, type: lc3, mode: paper}
  - {name: lc3_robust, type: lc3, mode: robust}
  - {name: robust_no_recovery, type: lc3, mode: robust, recovery: false}
  - {name: robust_no_viability, type: lc3, mode: robust, viability: false}
  - {name: robust_box, type: lc3, mode: robust, objective: box}
  - {name: robust_aligned, type: lc3, mode: robust, objective: aligned}
  - {name: robust_jerk, type: lc3, mode: robust, jerk_limit: true}   # jerk_max below
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 3.0}
    start:
      q: [0.0, -1.57, 1.57, -1.57, -1.57, 0.0]   # nominal; each joint replaced by the sweep
      dq: [0, 0, 0, 0, 0, 0]
    limits:
      q_min: [-0.6, -2.17, 0.97, -2.17, -2.17, -0.6]
      q_max: [0.6, -0.97, 2.17, -0.97, -0.97, 0.6]
      jerk_max: 20.0   # [rad/s³], read by robust_jerk only: a 0.25 s ramp to 5 rad/s²
    targets:
      - {position: [0, 0, 0], frame: start}      # replaced by the sweep
sweep:
  random:
    count: 200
    seed: 5
    ranges:
      chains[0].start.q[0]: [-0.3, 0.3]
      chains[0].start.q[1]: [-1.87, -1.27]
      chains[0].start.q[2]: [1.27, 1.87]
      chains[0].start.q[3]: [-1.87, -1.27]
      chains[0].start.q[4]: [-1.87, -1.27]
      chains[0].start.q[5]: [-0.3, 0.3]
      chains[0].start.dq: [-1.5, 1.5]
      chains[0].targets[0].position: [-0.15, 0.15]
