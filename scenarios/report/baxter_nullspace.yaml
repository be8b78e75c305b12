# baxter_nullspace: what the nullspace term of Eq. (17) does. The mirror experiment of
# baxter_mirror.yaml with paper LC³ as it is and with the nullspace gain bound k_max = 0
# (no joint centring); joint_centring.final (0: every joint at its range centre, 1: at a
# limit) compares them.
name: baxter_nullspace
description: Baxter mirror experiment with and without LC³'s nullspace joint centring
sim: {engine: bullet, dt: 0.001, duration: 6.0}
robots:
  - {name: baxter, model: baxter}
controllers:
  - {name: lc3_paper, type: lc3, mode: paper}
  - {name: lc3_paper_no_nullspace, type: lc3, mode: paper, k_max: 0}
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
      - {position: [0.15, 0.2, 0.15], frame: start}
