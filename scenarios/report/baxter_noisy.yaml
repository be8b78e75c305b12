# baxter_noisy: the report's analogue of the paper's Fig. 8 (the physical Baxter) and its
# noise sweep. The mirror experiment of baxter_mirror.yaml with what a real arm adds:
# Gaussian noise on the measured joint positions (σ_q = 0.5 mrad) and velocities, and a
# one-step measurement delay. The grid sweeps the velocity noise σ_q̇ from 0 to 0.05 rad/s;
# the acceleration limit lets a joint's velocity change by q̈_max Δt = 0.001 rad/s per
# step, so from g001 (0.002) on the noise is larger than one step's correction.
#
# Paper LC³ and robust_measured feed the measured velocity back (q̇_u = q̇_a + Δq̇), so
# their commands carry the noise, as the paper notes; robust LC³ builds on its previous
# command (velocity_source: commanded) and robust_filtered on an alpha filter. DLS is
# feed-forward; dls_exact is DLS with the exact nullspace projector, the baseline that
# reaches the target at the default damping. Convergence and final errors are measured on
# the simulated (true) tip, not the noisy measurement.
name: baxter_noisy
description: Baxter mirror experiment with measurement noise and a one-step delay (paper Fig. 8 proxy, noise sweep)
sim: {engine: bullet, dt: 0.001, duration: 6.0, seed: 8, noise: {q: 0.0005, dq: 0.0}, delay_steps: 1}
robots:
  - {name: baxter, model: baxter}
controllers:
  - {name: dls, type: dls}
  - {name: dls_exact, type: dls, nullspace: exact}
  - {name: lc3_paper, type: lc3, mode: paper}
  - {name: lc3_robust, type: lc3, mode: robust}
  - {name: robust_measured, type: lc3, mode: robust, velocity_source: measured}
  - {name: robust_filtered, type: lc3, mode: robust, velocity_source: filtered}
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
sweep:
  grid:
    sim.noise.dq: [0.0, 0.002, 0.005, 0.01, 0.02, 0.05]   # g000 … g005 [rad/s]
