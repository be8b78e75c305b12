# fig6: the paper's Fig. 6. Baxter servoing its hands to mirrored points from the untucked
# pose (scenarios/baxter_mirror.yaml), the right arm: joint positions q_a on top,
# commanded velocities q̇_u below; DLS left, LC³ right. As in Fig. 4, DLS starts with a
# velocity spike and LC³ with a ramp bounded by the acceleration limits; the redundant
# 7-DOF arm also centres its joints in the nullspace (Eq. 17). The format is explained in
# fig4.yaml.
#
#   lc3sim run scenarios -o results/run    # the shipped batch, which has these runs
#   lc3sim plot render/fig6.yaml -o results/figures/fig6.png
figure: plot
title: "Baxter right arm servoing to a point: DLS (left) and robust LC³ (right)"
batch: .
size: [1600, 1000]
rows: [q, dq_cmd]
time: [0, 5]
columns:
  - {run: baxter_mirror-dls, chain: right, label: DLS}
  - {run: baxter_mirror-lc3_robust, chain: right, label: "robust LC³"}
