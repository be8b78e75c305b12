# baxter_mirror: the paper's Fig. 6/7. Baxter starts untucked and servos both hands to
# mirrored points. Both 7-DOF arms are redundant: LC³ and DLS centre the joints in the
# nullspace (Eq. 17). Each variant drives both arms; `render/fig7.yaml` shows the right arm
# with LC³ beside the left with DLS.
name: baxter_mirror
description: Baxter, both arms to mirrored points from the untucked pose (paper Fig. 6/7)
sim: {engine: bullet, dt: 0.001, duration: 6.0}
robots:
  - {name: baxter, model: baxter}
chains:
  - name: right
    base_link: base
    tip_link: right_hand
    task: {gains: 2.0}
    start: {q: [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5]}   # untucked
    targets:
      - {position: [0.15, -0.2, 0.15], frame: start}
  - name: left
    base_link: base
    tip_link: left_hand
    task: {gains: 2.0}
    start: {q: [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5]}  # untucked
    targets:
      - {position: [0.15, 0.2, 0.15], frame: start}            # the mirror image in y
