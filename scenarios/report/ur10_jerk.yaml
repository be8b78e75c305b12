# ur10_jerk: the report's jerk figure (docs/controllers.md, "Jerk limit"). The UR10 from a
# fast start (every joint moving, up to 0.8 rad/s) to a point 0.1 m away; DLS, paper LC³,
# robust LC³ and robust LC³ with a 20 rad/s³ jerk limit (robust_jerk; the others do not
# read jerk_max). The figure plots the elbow's commanded velocity, acceleration and jerk.
name: ur10_jerk
description: UR10 from a fast start, with and without a jerk limit (the report's jerk figure)
sim: {engine: bullet, dt: 0.001, duration: 4.0}
robots:
  - {name: ur10, model: ur10}
controllers:
  - {name: dls, type: dls}
  - {name: lc3_paper, type: lc3, mode: paper}
  - {name: lc3_robust, type: lc3, mode: robust}
  - {name: robust_jerk, type: lc3, mode: robust, jerk_limit: true}
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 3.0}
    start:
      q: [0.1, -1.5, 1.6, -1.4, -1.6, 0.2]
      dq: [0.8, -0.5, 0.6, 0.4, -0.7, 0.3]
    limits: {jerk_max: 20.0}   # [rad/s³]
    targets:
      - {position: [0.1, -0.1, 0.05], frame: start}
