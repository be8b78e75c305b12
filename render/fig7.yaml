# fig7: the paper's Fig. 7. One Baxter servoing both hands to mirrored points from the
# untucked pose (scenarios/baxter_mirror.yaml): its right arm driven by LC³, its left arm
# by DLS. (a) just after the start, where DLS's velocity spike has already moved the left
# arm far; (b) both arms converged to mirror-image configurations.
#
# lc3sim runs each controller variant on both arms, so the picture takes the right arm's
# joints from the LC³ run and the left arm's from the DLS run. That is faithful: the arms
# are mechanically independent chains on Baxter's fixed torso (no joint is shared; the
# base does not move), so one arm's motion does not depend on what the other arm's
# controller does, and the combined pose is exactly what one Baxter with one controller
# per arm would show.
#
#   lc3sim run scenarios -o results/run    # the shipped batch, which has these runs
#   lc3sim render render/fig7.yaml -o results/figures/fig7.png
#
# The format is explained in fig5.yaml.
figure: snapshots
title: "Baxter servoing both hands to mirrored points: right arm robust LC³, left arm DLS"
batch: .
size: [1280, 720]
supersampling: 2
panels_per_row: 2
times:
  - {t: 0.4, label: "(a) t = 0.4 s: the DLS arm (right in the picture) has already moved far"}
  - {t: 5.0, label: "(b) t = 5 s: both hands near their targets"}
camera:                          # straight in front of Baxter (it faces +x): the mirror symmetry shows
  eye: [2.7, 0.0, 1.9]
  target: [0.4, 0.0, 0.45]
  up: [0, 0, 1]
  fov: 24
show: {targets: true, paths: true, ghosts: 4, ghost_spacing: 0.1}   # ghosts: the arms 0.1, 0.2, … s earlier
robots:
  - run: baxter_mirror-lc3_robust   # places the robot (and poses chains not listed below)
    robot: baxter
    chains:
      - {chain: right, run: baxter_mirror-lc3_robust, label: "robust LC³ (right arm)"}
      - {chain: left, run: baxter_mirror-dls, label: "DLS (left arm)"}
