# nullspace_bias: what the nullspace projector does to the task. N = I − J⁺J with the
# damped J⁺ is not a projector onto the nullspace of J: J N = λ²(JJᵀ + λ²I)⁻¹ J ≠ 0, so
# the joint-centring motion of Eq. (17) moves the tool and the loop settles where the task
# feedback balances it, off the target. The exact projector N = I − J⁺_ε J (nullspace:
# exact) cannot move the tool. A UR10 and a Baxter (both arms) in one world, each servoing
# to a point at the default damping λ = 0.05, with each projector under DLS and robust
# LC³. (The robots share the world but not their dynamics.)
name: nullspace_bias
description: The damped against the exact nullspace projector, DLS and robust LC³, UR10 and Baxter at λ = 0.05
sim: {engine: bullet, dt: 0.001, duration: 8.0}
robots:
  - {name: ur10, model: ur10, position: [0, 2, 0]}
  - {name: baxter, model: baxter}
controllers:
  - {name: dls, type: dls}
  - {name: dls_exact, type: dls, nullspace: exact}
  - {name: robust_damped, type: lc3, mode: robust, nullspace: damped}
  - {name: lc3_robust, type: lc3, mode: robust}
chains:
  - name: ur10
    robot: ur10
    base_link: base_link
    tip_link: tool0
    task: {gains: 2.0}
    start: {q: [0, 0, 0, 0, 0, 0]}
    targets:
      - {position: [-0.3, -0.25, 0.35], frame: start}
  - name: right
    robot: baxter
    base_link: base
    tip_link: right_hand
    task: {gains: 2.0}
    start: {q: [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5]}
    targets:
      - {position: [0.15, -0.2, 0.15], frame: start}
  - name: left
    robot: baxter
    base_link: base
    tip_link: left_hand
    task: {gains: 2.0}
    start: {q: [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5]}
    targets:
      - {position: [0.15, 0.2, 0.15], frame: start}
