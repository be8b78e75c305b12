# ur10_line: path distortion (docs/controllers.md, "Aligned objective"). From rest at a non-singular pose, the tool is
# sent 50 seeded random pure translations of up to 0.3 m per axis (orientation kept), so
# the reference of Eq. (16) is the straight line and path.max_deviation_m measures how
# far each controller strays from it. The paper's box objective 0 ≤ X̃_u ≤ X̃_r lets each
# workspace axis saturate on its own; the direction objective (robust LC³) scales Ẍ_r as a
# whole; the aligned objective (robust_aligned) saturates only the axis along the motion.
name: ur10_line
description: UR10 from rest along 50 random straight lines (path distortion)
sim: {engine: bullet, dt: 0.001, duration: 5.0}
robots:
  - {name: ur10, model: ur10}
controllers:
  - {name: dls, type: dls}
  - {name: lc3_paper, type: lc3, mode: paper}
  - {name: lc3_robust, type: lc3, mode: robust}
  - {name: robust_box, type: lc3, mode: robust, objective: box}
  - {name: robust_aligned, type: lc3, mode: robust, objective: aligned}
  - {name: paper_direction, type: lc3, mode: paper, objective: direction}
chains:
  - name: arm
    base_link: base_link
    tip_link: tool0
    task: {gains: 3.0}
    start: {q: [0.0, -1.57, 1.57, -1.57, -1.57, 0.0]}
    targets:
      - {position: [0, 0, 0], frame: start}   # replaced by the sweep
sweep:
  random:
    count: 50
    seed: 3
    ranges:
      chains[0].targets[0].position: [-0.3, 0.3]
