# fig8: the report's analogue of the paper's Fig. 8 (the physical Baxter). The mirror
# experiment with measurement noise (0.5 mrad, 0.002 rad/s) and a one-step delay
# (scenarios/report/baxter_noisy.yaml, its grid point g001), the right arm: measured
# joint positions q_a on top, measured velocities q̇_a in the middle, commanded
# velocities q̇_u below; DLS, paper LC³ and robust LC³ side by side. DLS still starts
# with a spike; LC³ ramps. Paper LC³'s command carries the measurement noise because it
# feeds q̇_a back; robust LC³ builds on its previous command, so its command is smooth.
#
#   lc3sim run scenarios/report/baxter_noisy.yaml -o results/noise
#   lc3sim plot render/fig8.yaml --runs results/noise -o results/figures/fig8.png
figure: plot
title: "Baxter right arm with measurement noise and delay: DLS, paper LC³, robust LC³"
batch: .
size: [2100, 1200]
rows: [q, dq, dq_cmd]
time: [0, 5]
columns:
  - {run: baxter_noisy-g001-dls, chain: right, label: DLS}
  - {run: baxter_noisy-g001-lc3_paper, chain: right, label: "paper LC³"}
  - {run: baxter_noisy-g001-lc3_robust, chain: right, label: "robust LC³"}
