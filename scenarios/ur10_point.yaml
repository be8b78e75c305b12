# ur10_point: the paper's Fig. 4/5. A UR10 starts with every joint at zero and servos its
# tool to a point. DLS commands a velocity spike at t = 0; LC³ ramps up within the
# acceleration limits; both converge in about the same time.
#
# Copy this file to make a scenario of your own. Every key is listed here with its
# default, except where a comment says this scenario sets its own value (duration, gains).
# Not listed here, and described in docs/scenarios.md: a robot's `limits_file`, the
# top-level `allow_outside_limits`, `sim.faults`, and a chain's `circle` (center, normal,
# period, ramp) in place of `targets`. Unknown keys are errors. Units: m, rad, s.
name: ur10_point                 # run ids start with this (default: the file name)
description: UR10 from the zero configuration to a point (paper Fig. 4/5)

sim:
  engine: bullet                 # bullet (dynamics, default) | kinematic (q += dq_cmd dt)
  dt: 0.001                      # control and physics period [s]
  duration: 8.0                  # [s] (this scenario's; default 5.0)
  seed: 1                        # seeds the measurement noise
  noise: {q: 0.0, dq: 0.0}       # std. dev. of Gaussian noise on measured q [rad], dq [rad/s]
  delay_steps: 0                 # 1: the controller sees the previous step's state
  gravity: true
  abort_joint_speed: 100.0       # a measured |dq| above this ends the run as failed [rad/s]

robots:
  - name: ur10                   # instance name (default: the model)
    model: ur10                  # built-in (ur10, baxter, panda) or a URDF path relative to this file
    position: [0, 0, 0]          # root link in world [m]
    rpy: [0, 0, 0]               # [rad]

# Controller variants. Every chain without its own `controller:` runs once per variant;
# `lc3sim run --controllers lc3` keeps the lc3 ones. Default: these three.
controllers:
  - {name: lc3_robust, type: lc3, mode: robust}   # docs/controllers.md: recovery, viability, direction, exact nullspace, commanded velocity
  - {name: lc3_paper, type: lc3, mode: paper}     # the paper's LP (errata fixed)
  - {name: dls, type: dls}                        # damped least squares baseline
  # lc3 options (docs/controllers.md; defaults paper | robust):
  #   recovery, viability: true/false (false | true)
  #   objective: box | direction | aligned | linear_first (box | direction)
  #   nullspace: damped | exact (damped | exact): N = I - J+J with the damped J+, or the
  #     exact projector that joint centring cannot move the task through
  #   velocity_source: measured | commanded | filtered (measured | commanded): the joint
  #     velocity each step builds on
  #   velocity_tolerance: 0.25 [rad/s], how far (commanded) the previous command may be
  #     trusted away from the measurement; set it above ~5x the velocity noise
  #   velocity_filter_gain: 0.1, alpha of the filtered source, in (0, 1]
  #   k_max: 1, nullspace_weight (C_u): 1
  #   lp_backend: simplex | lpsolve (simplex | simplex): the project's allocation-free
  #     simplex, or lp_solve as in the paper (needs a build with lp_solve, the default one)
  #   jerk_limit: false (false | false): bound the command's change per step by the chain's
  #     jerk_max (limits file or chains[i].limits); needs recovery
  # dls options: nullspace_gain (1), nullspace: damped | exact (damped).

chains:
  - name: arm
    robot: ur10                  # may be left out when there is one robot
    base_link: base_link
    tip_link: tool0
    # controller: lc3_robust     # pin this chain to one variant
    task:
      gains: 2.0                 # K [1/s]: one number or 6 for [v; ω] (this scenario's; default 1.0)
      axes: pose                 # pose: position and orientation | position: the point only, orientation free
      pose_error: dual_quaternion_log   # Eq. (16) | split
      pseudo_inverse: lu         # lu: J^T (J J^T + λ² I)^-1 | svd: thresholded singular values
      damping: 0.05              # λ of lu
      singular_threshold: 0.05   # s_ε of svd
    start:
      q: [0, 0, 0, 0, 0, 0]      # [rad], chain order base → tip
      dq: [0, 0, 0, 0, 0, 0]     # [rad/s]
    # limits: {q_min: [...], q_max: [...], dq_max: 2.0, ddq_max: [...]}  # override robots/ur10
    targets:                     # held in turn; the last until the end. Or `circle:` instead.
      - position: [-0.3, -0.25, 0.35]   # [m]
        frame: start             # start: offset from the start pose (world axes) | world
        # rpy: [0, 0, 0]         # orientation; absent: keep the start orientation
        hold: 0.0                # [s]
    convergence: {position: 0.001, orientation: 0.01}   # [m], [rad]

# sweep:                         # expand this file into many runs (see ur10_fast_start.yaml)
#   grid: {"chains[0].task.gains": [1.0, 2.0]}      # paths quoted inside { }
#   random: {count: 10, seed: 3, ranges: {"chains[0].start.dq": [-1, 1]}}
