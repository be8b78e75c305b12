# fig4: the paper's Fig. 4. UR10 servoing its tool to a point from the zero configuration
# (scenarios/ur10_point.yaml): joint positions q_a on top, commanded velocities q̇_u
# below; DLS left, LC³ right; one line per joint, dashed lines at the limits. DLS commands
# a velocity spike at t = 0 (c); LC³ ramps up within the acceleration limits (d); both
# converge in about the same time.
#
#   lc3sim run scenarios -o results/run    # the shipped batch, which has these runs
#   lc3sim plot render/fig4.yaml -o results/figures/fig4.png
#
# Plot files: every key is listed here; unknown keys are errors.
figure: plot                   # plot (lc3sim plot) | snapshots (lc3sim render, see fig5.yaml)
title: "UR10 servoing to a point: DLS (left) and robust LC³ (right)"
batch: .                       # run folders are in <--runs DIR>/<batch>/<run id>
size: [1600, 1000]             # [px], at least 1280 × 720
rows: [q, dq_cmd]              # per joint, top to bottom: q (q_a), dq (q̇_a), dq_cmd (q̇_u)
time: [0, 6]                   # x range [s] (default: the whole run)
columns:                       # one run chain per column, left to right
  - {run: ur10_point-dls, chain: arm, label: DLS}
  - {run: ur10_point-lc3_robust, chain: arm, label: "robust LC³"}
