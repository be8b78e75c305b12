# ur10_waypoints: a workspace path through four poses, each held 2 s. path.max_deviation_m
# measures how far the tool strays from the straight segment to each waypoint: the box
# objective of the paper lets each axis saturate on its own; the direction objective
# keeps the commanded acceleration on the line. The holds are shorter than reaching the
# 1 mm tolerance of the longer moves takes at K = 3: every controller misses two of the four
# targets (tracking.targets_missed 2), and the tracking metrics cover the other two.
name: ur10_waypoints
description: UR10 through a sequence of workspace waypoints
sim: {engine: bullet, dt: 0.001, duration: 10.0}
robots:
  - {name: ur10, model: ur10}
controllers:
  - {name: lc3_robust, type: lc3, mode: robust}
  - {name: lc3_paper, type: lc3, mode: paper}
  - {name: lc3_robust_box, type: lc3, mode: robust, objective: box}
  - {name: dls, type: dls}
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 3.0}
    start: {q: [0.0, -1.57, 1.57, -1.57, -1.57, 0.0]}
    targets:
      - {position: [0.3, 0.0, 0.0], frame: start, hold: 2.0}
      - {position: [0.3, 0.3, 0.2], frame: start, hold: 2.0}
      - {position: [0.0, 0.3, -0.1], rpy: [0.0, 0.0, 0.5], frame: start, hold: 2.0}
      - {position: [0.0, 0.0, 0.0], frame: start}
