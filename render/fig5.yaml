# fig5: the paper's Fig. 5. Two UR10s side by side, each servoing its tool to the same
# point from the zero configuration (scenarios/ur10_point.yaml): LC³ on the left, DLS on
# the right. (a) just after the start, where DLS's velocity spike has already swung its
# arm far while LC³ is still ramping up within the acceleration limits; (b) both
# converged to about the same configuration.
#
#   lc3sim run scenarios -o results/run    # the shipped batch, which has these runs
#   lc3sim render render/fig5.yaml -o results/figures/fig5.png
#
# Figure files: every key is listed here; unknown keys are errors. Units: m, rad, s, deg.
figure: snapshots               # snapshots (lc3sim render) | plot (lc3sim plot)
title: "UR10 servoing to a point: robust LC³ (left) and DLS (right)"
batch: .                        # run folders are in <--runs DIR>/<batch>/<run id>
size: [1600, 720]               # each panel [px], at least 1280 × 720
supersampling: 2                # anti-aliasing: drawn at 2× and filtered down (1–4)
panels_per_row: 1               # 0: all panels in one row
times:                          # one panel per time [s]; a number alone is labelled "t = … s"
  - {t: 0.25, label: "(a) t = 0.25 s: DLS's start spike has already swung its arm up"}
  - {t: 5.0, label: "(b) t = 5 s: both converged"}
camera:                         # fitted to every panel at once, so both share one view:
  azimuth: -90                  #   from +x towards +y [deg]
  elevation: 28                 #   above the horizontal [deg]
  fov: 30                       #   vertical field of view [deg]
  zoom: 1.0                     #   > 1 moves closer
  # or a fixed camera: eye: [x, y, z], target: [x, y, z], up: [0, 0, 1], fov: 30
show:
  targets: true                 # target frames as axes (x red, y green, z blue)
  paths: true                   # the tool's path so far, dotted
  ghosts: 4                     # translucent earlier poses per robot
  ghost_spacing: 0.05           # [s] between ghosts
robots:                         # each drawn from its run's scenario (model, base pose, targets)
  - run: ur10_point-lc3_robust  # run id in the batch folder
    # robot: ur10               # robot instance of the run (default: its only robot)
    position: [-0.85, 0, 0]     # moved by this in the figure [m], with its target and path
    rpy: [0, 0, -0.35]          # and turned by this [rad] (towards the camera)
    label: "robust LC³"         # set above the robot
    # chains:                   # pose chains from other runs (see fig7.yaml) or label them
    #   - {chain: arm, run: ur10_point-lc3_paper, label: "LC³ paper"}
  - run: ur10_point-dls
    position: [0.85, 0, 0]
    rpy: [0, 0, -0.35]
    label: "DLS"
