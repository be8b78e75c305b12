# fig8: the report's analogue of the paper's Fig. 8 (the physical Baxter). The mirror
# experiment with measurement noise (0.5 mrad, 0.002 rad/s) and a one-step delay
# (scenarios/report/baxter_noisy.yaml, its first grid point), the right arm: measured
# joint positions q_a on top, measured velocities q̇_a in the middle, commanded
# velocities q̇_u below; DLS left, LC³ right. DLS still starts with a spike; LC³ ramps,
# and its command carries the measurement noise because it feeds q̇_a back.
#
#   lc3sim run scenarios/report/baxter_noisy.yaml -o results/run
#   lc3sim plot render/fig8.yaml -o results/figures/fig8.png
figure: plot
title: "Baxter right arm with measurement noise and delay: DLS (left) and LC³ (right)"
batch: .
size: [1600, 1200]
rows: [q, dq, dq_cmd]
time: [0, 5]
columns:
  - {run: baxter_noisy-g000-dls, chain: right, label: DLS}
  - {run: baxter_noisy-g000-lc3_robust, chain: right, label: "LC³"}
