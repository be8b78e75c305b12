# baxter_random: the report's Baxter statistics (lc3sim report, item 4), Bullet dynamics.
# 200 seeded random start states and targets for both 7-DOF arms (400 chains per
# controller): every joint starts within ±0.5 rad of the untucked pose at up to
# ±0.5 rad/s, with Baxter's own joint limits (the elbow e1 can start 0.18 rad from its
# upper limit, more than its braking distance (0.5 rad/s)² / (2 · 1 rad/s²) = 0.125 rad);
# each hand is sent up to 0.2 m along each axis. The eight controllers of ur10_random.yaml.
# baxter_random_kinematic.yaml is the same batch on the kinematic engine.
name: baxter_random
description: Baxter, 200 random start states and targets for both arms (Bullet)
sim: {engine: bullet, dt: 0.001, duration: 5.0}
robots:
  - {name: baxter, model: baxter}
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
  - name: right
    base_link: base
    tip_link: right_hand
    task: {gains: 2.0}
    limits: {jerk_max: 5.0}   # [rad/s³], read by robust_jerk only: a 0.2 s ramp to 1 rad/s²
    start: {q: [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5], dq: [0, 0, 0, 0, 0, 0, 0]}  # untucked; swept
    targets:
      - {position: [0, 0, 0], frame: start}                     # replaced by the sweep
  - name: left
    base_link: base
    tip_link: left_hand
    task: {gains: 2.0}
    limits: {jerk_max: 5.0}   # [rad/s³], read by robust_jerk only: a 0.2 s ramp to 1 rad/s²
    start: {q: [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5], dq: [0, 0, 0, 0, 0, 0, 0]}
    targets:
      - {position: [0, 0, 0], frame: start}
sweep:
  random:
    count: 200
    seed: 7
    ranges:
      chains[0].start.q[0]: [-0.42, 0.58]
      chains[0].start.q[1]: [-1.5, -0.5]
      chains[0].start.q[2]: [0.69, 1.69]
      chains[0].start.q[3]: [1.44, 2.44]
      chains[0].start.q[4]: [-1.17, -0.17]
      chains[0].start.q[5]: [0.53, 1.53]
      chains[0].start.q[6]: [0.0, 1.0]
      chains[0].start.dq: [-0.5, 0.5]
      chains[0].targets[0].position: [-0.2, 0.2]
      chains[1].start.q[0]: [-0.58, 0.42]
      chains[1].start.q[1]: [-1.5, -0.5]
      chains[1].start.q[2]: [-1.69, -0.69]
      chains[1].start.q[3]: [1.44, 2.44]
      chains[1].start.q[4]: [0.17, 1.17]
      chains[1].start.q[5]: [0.53, 1.53]
      chains[1].start.q[6]: [-1.0, 0.0]
      chains[1].start.dq: [-0.5, 0.5]
      chains[1].targets[0].position: [-0.2, 0.2]
