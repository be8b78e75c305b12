# baxter_noisy: the report's analogue of the paper's Fig. 8 (the physical Baxter). The
# mirror experiment of baxter_mirror.yaml, with what a real arm adds: Gaussian noise on
# the measured joint positions (0.5 mrad) and velocities, and a one-step measurement
# delay. LC³ feeds the measured velocity back (q̇_u = q̇_a + …), so its command carries
# the noise, as the paper notes; DLS's command does not. Two velocity noise levels:
# g000 with σ = 0.002 rad/s, about twice what the acceleration limit lets a step change
# (q̈_max Δt = 0.001 rad/s), and g001 with σ = 0.02 rad/s, twenty times that, where the
# fed-back noise outgrows what the controller may correct per step.
name: baxter_noisy
description: Baxter mirror experiment with measurement noise and a one-step delay (paper Fig. 8 proxy)
sim: {engine: bullet, dt: 0.001, duration: 6.0, seed: 8, noise: {q: 0.0005, dq: 0.002}, delay_steps: 1}
robots:
  - {name: baxter, model: baxter}
controllers:
  - {name: dls, type: dls}
  - {name: lc3_paper, type: lc3, mode: paper}
  - {name: lc3_robust, type: lc3, mode: robust}
chains:
  - name: right
    base_link: base
    tip_link: right_hand
    task: {gains: 2.0, damping: 0.02}
    start: {q: [0.08, -1.0, 1.19, 1.94, -0.67, 1.03, 0.5]}   # untucked
    targets:
      - {position: [0.15, -0.2, 0.15], frame: start}
    convergence: {position: 0.003, orientation: 0.02}   # noisy measurements: 3 mm, as on a real arm
  - name: left
    base_link: base
    tip_link: left_hand
    task: {gains: 2.0, damping: 0.02}
    start: {q: [-0.08, -1.0, -1.19, 1.94, 0.67, 1.03, -0.5]}  # untucked
    targets:
      - {position: [0.15, 0.2, 0.15], frame: start}
    convergence: {position: 0.003, orientation: 0.02}
sweep:
  grid:
    sim.noise.dq: [0.002, 0.02]
