# The claims of `lc3sim report` (docs/claims.md): what each claim says, the evaluator that
# computes its number on the reproduction batch, the rule that makes it reproduced, the
# tolerance that results/baseline.json gates its number with, and its text. Text fields are
# templates: {name} is a number of the claim (value, an evaluator's, `also`, `thresholds`),
# {items} the evaluator's items each written by `item`; {run RUN/CHAIN/METRIC},
# {setting RUN/FIELD}, {group SCENARIO/VARIANT/COLUMN} and {bench ROBOT/METHOD/FIELD} quote
# the batch and the scenario files. `|mm`, `|mrad`, `|percent` scale; `:.3f` formats.

sets:
  # The paper's reproduced runs of Figs. 4/5 and 6/7: RUN_PREFIX/CHAIN.
  figure_chains: [ur10_point/arm, baxter_mirror/right, baxter_mirror/left]
  # The Fig. 8 analogue: baxter_noisy's g001 grid point.
  fig8_chains: [baxter_noisy-g001/right, baxter_noisy-g001/left]
  # baxter_noisy's grid points g000 … g004, both arms.
  noise_points: [baxter_noisy-g000/right, baxter_noisy-g000/left, baxter_noisy-g001/right,
                 baxter_noisy-g001/left, baxter_noisy-g002/right, baxter_noisy-g002/left,
                 baxter_noisy-g003/right, baxter_noisy-g003/left, baxter_noisy-g004/right,
                 baxter_noisy-g004/left]
  # The randomised batches (scenarios/report/*_random*.yaml) and the shipped fast starts.
  random_batches: [ur10_fast_start, ur10_random, ur10_random_kinematic, baxter_random,
                   baxter_random_kinematic]

claims:
  - id: paper.lc3_within_acceleration_limits
    source: paper Figs. 4, 6 (d), §III-A
    statement: LC³ gives a limited velocity ramp, bounded by the acceleration limits
    metric: largest peak commanded acceleration / limit of paper LC³ in Figs. 4, 6
    evaluator: chain_reduce
    parameters: {chains: figure_chains, variants: [lc3_paper],
                 metric: peak_ratio.commanded.acceleration, reduce: max}
    thresholds: {limit: 1.000001}  # the limit, and rounding
    reproduced_when: [value <= limit]
    tolerance: {abs: 1.0e-6, rel: 0}
    evidence: "peak commanded acceleration / limit of paper LC³: {items}."
    item: "{scenario}/{chain} {value:.3f}"

  - id: paper.dls_velocity_spike
    source: paper Figs. 4, 6 (c), §III-A
    statement: the baseline DLS generates a large initial velocity spike
    metric: smallest peak commanded acceleration / limit of DLS in Figs. 4, 6
    evaluator: chain_reduce
    parameters: {chains: figure_chains, variants: [dls],
                 metric: peak_ratio.commanded.acceleration, reduce: min}
    thresholds: {spike: 10}
    reproduced_when: [value > spike]
    tolerance: {abs: 0, rel: 1.0e-3}
    evidence: "DLS's first step asks for {items} the acceleration limit."
    item: "{scenario}/{chain} {value:.0f}×"

  - id: paper.similar_convergence_time
    source: paper Figs. 4–7, §III-A
    statement: both LC³ and DLS converge to the target at approximately the same time
    metric: largest settling time of paper LC³ / DLS in Figs. 4, 6
    evaluator: chain_ratio
    parameters:
      chains: figure_chains
      numerator: {variant: lc3_paper, metric: settling_time_s}
      denominator: {variant: dls, metric: settling_time_s}
      reduce: max
    thresholds: {about_the_same: 1.25}
    reproduced_when: [value <= about_the_same]
    tolerance: {abs: 0.01, rel: 0}
    evidence: >-
      settling time (the tip within
      {setting ur10_point-lc3_paper/chains.arm.convergence.position|mm} mm of where it ends),
      paper LC³ against DLS: {items} (at most {value:.2f}×; "about the same" taken as
      ≤ {about_the_same}×). Both use the paper's damped nullspace projector, which holds the
      tool off the target at the default λ = {setting ur10_point-lc3_paper/chains.arm.task.damping}
      (claim `robust.exact_nullspace`), so they are compared on settling, not on reaching
      {setting ur10_point-lc3_paper/chains.arm.convergence.position|mm} mm.
    item: >-
      {scenario}/{chain} {lc3_paper.settling_time_s:.2f} s against {dls.settling_time_s:.2f} s
      ({lc3_paper.final_position_error_m|mm:.2f} and {dls.final_position_error_m|mm:.2f} mm off)
    separator: "; "

  - id: paper.same_final_configuration
    source: paper Figs. 5, 7 (b)
    statement: LC³ and DLS converge to approximately the same configuration
    metric: largest joint difference between paper LC³ and DLS at the end of Figs. 4, 6 [rad]
    evaluator: final_configuration_difference
    parameters: {chains: figure_chains, variant: lc3_paper, other: dls}
    thresholds: {approximately: 0.1}
    reproduced_when: [value <= approximately]
    tolerance: {abs: 1.0e-4, rel: 0}
    evidence: >-
      largest |q_LC³ − q_DLS| over the joints at the end: {items} (the 6-DOF UR10 has one
      solution; the redundant Baxter arms end apart by the nullspace motion). "Approximately"
      taken as ≤ {approximately} rad.
    item: "{scenario}/{chain} {value:.2g} rad"

  - id: paper.fig3_lc3_cost
    source: paper Fig. 3
    statement: "LC³ takes about 20 times as long as DLS (7-DOF arm: LC³-LU 18.9×, LC³-SVD 21.5× DLS-LU)"
    metric: LC³-LU (lp_solve) / DLS-LU median step time, Baxter arm
    evaluator: bench_ratio
    parameters: {robot: baxter, method: lc3_lu}
    # "About 20": the same order of magnitude, 20 × 10^±½.
    thresholds: {low: 6.324555320336758, high: 63.24555320336759}
    reproduced_when: [value >= low, value <= high]
    tolerance: {abs: 0, rel: 0.5}
    evidence: >-
      Baxter arm, paper LC³ on lp_solve: LC³-LU {value:.1f}×, LC³-SVD
      {bench baxter/lc3_svd/ratio_to_dls_lu:.1f}× DLS-LU (UR10:
      {bench ur10/lc3_lu/ratio_to_dls_lu:.1f}×, {bench ur10/lc3_svd/ratio_to_dls_lu:.1f}×).
      Robust LC³ on lc3sim's simplex: {bench baxter/lc3_robust_lu/ratio_to_dls_lu:.1f}× (UR10
      {bench ur10/lc3_robust_lu/ratio_to_dls_lu:.1f}×). "About 20" taken as the same order of
      magnitude, 20 × 10^±½ = {low:.1f}× to {high:.0f}×: the ratio grows as DLS gets faster.

  - id: paper.fig3_fast_enough_for_1khz
    source: paper Fig. 3
    statement: all methods are fast enough to operate at typical control rates of 1 kHz
    metric: largest p99 step time of the four Fig. 3 methods [µs]
    evaluator: bench_max_p99
    parameters: {methods: [dls_lu, dls_svd, lc3_lu, lc3_svd]}
    thresholds: {period_us: 1000}  # 1 kHz
    reproduced_when: [value < period_us]
    tolerance: {abs: 50.0, rel: 1.0}
    evidence: "the slowest p99 is {value:.1f} µs ({slowest}); the period at 1 kHz is {period_us} µs."

  - id: paper.singularity_robust
    source: paper §I, §IV
    statement: LC³ is singularity robust by way of the damped pseudo-inverse
    metric: largest peak commanded velocity / limit of LC³ through the UR10 wrist singularity
    evaluator: chain_reduce
    parameters: {chains: [ur10_singularity/arm], variants: [lc3_paper, lc3_robust],
                 metric: peak_ratio.commanded.velocity, reduce: max}
    thresholds: {limit: 1.000001}  # the limit, and rounding
    reproduced_when: [failed_runs == 0, value <= limit]
    tolerance: {abs: 1.0e-6, rel: 1.0e-3}
    evidence: "ur10_singularity (wrist_2 through 0): {items}."
    item: >-
      {variant}: peak q̇_u {value:.2f} of the limit, {lp.infeasible} infeasible LPs,
      {violations.commanded.acceleration} commanded acceleration violations
    separator: "; "

  - id: paper.nullspace_centres_joints
    source: paper Eq. (17), §III, §IV
    statement: >-
      for a redundant arm, the nullspace term moves the joints towards the centres of their
      ranges
    metric: >-
      joint_centring.final with the nullspace term − without it (Baxter mirror, mean of both
      arms)
    evaluator: mean_difference
    parameters: {chains: [baxter_nullspace/right, baxter_nullspace/left],
                 metric: joint_centring.final, variant: lc3_paper,
                 baseline: lc3_paper_no_nullspace}
    also:
      start:
        evaluator: chain_reduce
        parameters: {chains: [baxter_nullspace/right, baxter_nullspace/left],
                     variants: [lc3_paper], metric: joint_centring.start, reduce: mean}
    reproduced_when: [value < 0]
    tolerance: {abs: 1.0e-4, rel: 0}
    evidence: >-
      mean |q − q_c| / half range, Baxter mirror: {start:.3f} at the start, {mean:.3f} at the
      end with the nullspace term, {baseline_mean:.3f} with k_max = 0
      ({reduction|percent:.0f}% closer to the centres).

  - id: paper.fig8_ramp_under_noise
    source: paper Fig. 8, §III-B
    statement: >-
      on the physical robot (noise, delay) DLS still produces a large velocity spike while
      LC³ ramps
    metric: >-
      largest peak acceleration / limit of LC³ with noise and delay (paper LC³: Eq. 5; robust:
      command to command)
    # Each LC³ limits acceleration against the velocity it builds on: paper LC³ against the
    # measurement (Eq. 5), robust LC³ against its previous command.
    evaluator: chain_reduce
    parameters:
      chains: fig8_chains
      variants: [lc3_paper, lc3_robust]
      metric: {lc3_paper: peak_ratio.commanded.acceleration,
               lc3_robust: peak_ratio.command_change.acceleration}
      reduce: max
    also:
      paper:
        evaluator: chain_reduce
        parameters: {chains: fig8_chains, variants: [lc3_paper],
                     metric: peak_ratio.commanded.acceleration, reduce: max}
      robust:
        evaluator: chain_reduce
        parameters: {chains: fig8_chains, variants: [lc3_robust],
                     metric: peak_ratio.command_change.acceleration, reduce: max}
      dls:
        evaluator: chain_reduce
        parameters: {chains: fig8_chains, variants: [dls],
                     metric: peak_ratio.command_change.acceleration, reduce: min}
    thresholds: {limit: 1.000001, spike: 10}
    reproduced_when: [value <= limit, dls > spike]
    tolerance: {abs: 1.0e-6, rel: 0}
    evidence: >-
      Baxter, σ_q = {setting baxter_noisy-g001-lc3_paper/sim.noise.q|mrad} mrad,
      σ_q̇ = {setting baxter_noisy-g001-lc3_paper/sim.noise.dq} rad/s,
      {setting baxter_noisy-g001-lc3_paper/sim.delay_steps}-step delay (baxter_noisy g001):
      paper LC³ at most {paper:.3f} of the acceleration limit relative to the measured
      velocity (Eq. 5), robust LC³ {robust:.3f} from one command to the next; DLS's commands
      change at least {dls:.0f}× the limit at the start.

  - id: paper.fig8_similar_convergence_time
    source: paper §III-B
    statement: on the physical robot LC³ converges in similar time to DLS
    metric: largest settling time of paper LC³ / DLS with noise and delay (baxter_noisy g001)
    evaluator: chain_ratio
    parameters:
      chains: fig8_chains
      numerator: {variant: lc3_paper, metric: settling_time_s}
      denominator: {variant: dls, metric: settling_time_s}
      reduce: max
    also:
      robust:
        evaluator: chain_ratio
        parameters:
          chains: fig8_chains
          numerator: {variant: lc3_robust, metric: settling_time_s}
          denominator: {variant: dls_exact, metric: settling_time_s}
          reduce: max
    thresholds: {about_the_same: 1.25}
    reproduced_when: [value <= about_the_same]
    tolerance: {abs: 0.01, rel: 0}
    evidence: >-
      settling times, paper LC³ against DLS: {items} (at most {value:.2f}×). Paper LC³ adds
      its step Δq̇ to the delayed measured velocity, so under the delay it accelerates at
      about half its limit. Robust LC³, building on its previous command, settles within
      {robust:.2f}× of DLS with the exact projector.
    item: "{chain} {lc3_paper.settling_time_s:.2f} s against {dls.settling_time_s:.2f} s"
    separator: "; "

  - id: paper.acceleration_limited_from_any_state
    source: paper §IV
    statement: >-
      LC³ will produce acceleration-limited motion regardless of initial configurations or
      velocities
    metric: paper-LC³ chains with a commanded acceleration violation over the random start batches
    evaluator: group_sum
    parameters: {scenarios: random_batches, variant: lc3_paper,
                 column: commanded_acceleration_chains}
    also:
      chains:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: lc3_paper, column: chains}
      infeasible:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: lc3_paper, column: lp_infeasible_steps}
      robust:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: lc3_robust,
                     column: commanded_acceleration_chains}
    reproduced_when: [value == 0]
    tolerance: {abs: 0, rel: 0}
    evidence: >-
      over the {chains} random fast-start chains (ur10_fast_start, ur10_random,
      baxter_random, both engines) paper LC³ exceeds the acceleration limit in {value} chains:
      its LP is infeasible in {infeasible} steps and it then commands q̇ = 0. Robust LC³:
      {robust} chains.

  - id: spec.always_feasible
    source: docs/controllers.md, Recovery
    statement: >-
      robust LC³ always returns a command within the acceleration limits, recovering from
      states outside the envelope (where the paper's LP is infeasible), and counts the
      recovery steps
    metric: robust-LC³ steps with a commanded acceleration violation over the random start batches
    evaluator: group_sum
    parameters: {scenarios: random_batches, variant: lc3_robust,
                 column: commanded_acceleration_steps}
    also:
      recovered:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: lc3_robust, column: lp_recovered_steps}
      paper_infeasible:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: lc3_paper, column: lp_infeasible_steps}
      paper_violating:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: lc3_paper,
                     column: commanded_acceleration_steps}
      no_recovery:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: robust_no_recovery,
                     column: commanded_acceleration_steps}
    reproduced_when: [value == 0, recovered > 0, paper_infeasible > 0]
    tolerance: {abs: 0, rel: 0}
    evidence: >-
      random start batches: paper LC³ infeasible in {paper_infeasible} steps with
      {paper_violating} acceleration-violating steps; robust LC³ recovered in {recovered}
      steps with {value} violating steps; robust without recovery {no_recovery} violating
      steps.

  - id: spec.viable_position_limits
    source: docs/controllers.md, Viability
    statement: >-
      with the viability bound, zero actual position-limit violations over randomised fast
      start states, where paper mode has some
    metric: robust-LC³ steps beyond a position limit (measured) over the random start batches
    evaluator: group_sum
    parameters: {scenarios: random_batches, variant: lc3_robust, column: actual_position_steps}
    also:
      paper:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: lc3_paper, column: actual_position_steps}
      paper_chains:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: lc3_paper, column: actual_position_chains}
      no_viability:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: robust_no_viability,
                     column: actual_position_steps}
      no_viability_chains:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: robust_no_viability,
                     column: actual_position_chains}
      dls:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: dls, column: actual_position_steps}
      dls_chains:
        evaluator: group_sum
        parameters: {scenarios: random_batches, variant: dls, column: actual_position_chains}
    reproduced_when: [value == 0, paper > 0]
    tolerance: {abs: 0, rel: 0}
    evidence: >-
      actual position violations, random start batches: paper LC³ {paper} steps in
      {paper_chains} chains, robust without viability {no_viability} steps in
      {no_viability_chains} chains, DLS {dls} steps in {dls_chains} chains, robust LC³
      {value} steps.

  - id: spec.direction_preserving_from_rest
    source: docs/controllers.md, Direction objective
    statement: >-
      the direction objective keeps the end-effector nearer the straight line than the
      per-axis box (from rest)
    metric: median path deviation, direction / box objective (robust LC³, ur10_line)
    evaluator: group_ratio
    parameters: {scenarios: [ur10_line], numerator: lc3_robust, denominator: robust_box,
                 column: path_deviation_median_m, reduce: max}
    reproduced_when: [value < 1]
    tolerance: {abs: 0, rel: 1.0e-3}
    evidence: >-
      {group ur10_line/lc3_robust/chains} straight lines from rest, median (p90) path
      deviation: robust LC³ with the direction objective
      {group ur10_line/lc3_robust/path_deviation_median_m|mm:.2f}
      ({group ur10_line/lc3_robust/path_deviation_p90_m|mm:.2f}) mm, with the aligned
      objective {group ur10_line/robust_aligned/path_deviation_median_m|mm:.2f}
      ({group ur10_line/robust_aligned/path_deviation_p90_m|mm:.2f}) mm, with the box
      {group ur10_line/robust_box/path_deviation_median_m|mm:.1f}
      ({group ur10_line/robust_box/path_deviation_p90_m|mm:.1f}) mm; paper LC³
      {group ur10_line/lc3_paper/path_deviation_median_m|mm:.1f} mm, with the direction
      objective {group ur10_line/paper_direction/path_deviation_median_m|mm:.1f} mm; DLS
      {group ur10_line/dls/path_deviation_median_m|mm:.1f} mm.

  - id: spec.direction_preserving_from_fast_starts
    source: docs/controllers.md, Direction objective
    statement: >-
      the direction objective keeps the end-effector nearer the straight line than the
      per-axis box (from fast start states)
    metric: >-
      largest median path deviation ratio, direction / box (robust LC³, ur10_random and
      baxter_random)
    evaluator: group_ratio
    parameters: {scenarios: [ur10_random, baxter_random], numerator: lc3_robust,
                 denominator: robust_box, column: path_deviation_median_m, reduce: max}
    reproduced_when: [value < 1]
    tolerance: {abs: 0, rel: 1.0e-3}
    evidence: >-
      median path deviation, direction objective against the box (and the aligned
      objective): {items}. From a fast start the deviation is the braking excursion; the box
      brakes each workspace axis at its own limit, the direction objective only as fast as
      the slowest allows (claim robust.aligned_beats_box_and_direction).
    item: >-
      {scenario} {lc3_robust.path_deviation_median_m|mm:.1f} mm against
      {robust_box.path_deviation_median_m|mm:.1f} mm
      ({robust_aligned.path_deviation_median_m|mm:.1f} mm)
    separator: "; "

  - id: robust.aligned_beats_box_and_direction
    source: docs/controllers.md, Aligned objective
    statement: >-
      the aligned objective keeps the end-effector nearer the straight line than the better
      of the box and the direction objective, from fast starts and from rest
    metric: >-
      largest median path deviation ratio, aligned / min(box, direction) (robust LC³;
      ur10_random, baxter_random against the box, ur10_line against the direction objective)
    evaluator: group_ratio
    parameters: {scenarios: [ur10_random, baxter_random], numerator: robust_aligned,
                 denominator: robust_box, column: path_deviation_median_m, reduce: max}
    also:
      from_rest: {evaluator: group_ratio,
                  parameters: {scenarios: [ur10_line], numerator: robust_aligned,
                               denominator: lc3_robust, column: path_deviation_median_m,
                               reduce: max}}
    reproduced_when: [value < 1, from_rest < 1]
    tolerance: {abs: 0, rel: 1.0e-3}
    evidence: >-
      median path deviation of the aligned objective against the box from fast starts:
      {items}; from rest (ur10_line)
      {group ur10_line/robust_aligned/path_deviation_median_m|mm:.2f} mm against the direction
      objective's {group ur10_line/lc3_robust/path_deviation_median_m|mm:.2f} mm (ratio
      {from_rest:.2f}). Its commands are bang-bang like the paper's box (median jerk_rms on
      ur10_random {group ur10_random/robust_aligned/jerk_rms_median:.0f} against
      {group ur10_random/lc3_robust/jerk_rms_median:.0f} rad/s³), which is why robust LC³
      keeps the direction objective.
    item: >-
      {scenario} {robust_aligned.path_deviation_median_m|mm:.1f} mm against
      {robust_box.path_deviation_median_m|mm:.1f} mm
    separator: "; "

  - id: robust.aligned_convergence_cost
    source: docs/controllers.md, Aligned objective
    statement: >-
      the aligned objective converges no more than 5 % later than the direction objective
    metric: >-
      largest median convergence time ratio, aligned / direction objective (robust LC³,
      ur10_line, ur10_random, baxter_random)
    evaluator: group_ratio
    parameters: {scenarios: [ur10_line, ur10_random, baxter_random], numerator: robust_aligned,
                 denominator: lc3_robust, column: convergence_time_median_s, reduce: max}
    reproduced_when: [value <= 1.05]
    tolerance: {abs: 0, rel: 1.0e-3}
    evidence: >-
      median convergence time, aligned against direction objective: {items}.
    item: >-
      {scenario} {robust_aligned.convergence_time_median_s:.3f} s against
      {lc3_robust.convergence_time_median_s:.3f} s
    separator: "; "

  - id: robust.jerk_limit_holds
    source: docs/controllers.md, Jerk limit
    statement: >-
      with a jerk limit, robust LC³'s command stays within it on every step it does not
      recover, with no acceleration and no position violation, from fast random starts
    metric: >-
      steps of robust LC³ with the jerk limit beyond it (not recovering), ur10_random and
      baxter_random
    evaluator: group_sum
    parameters: {scenarios: [ur10_random, baxter_random], variant: robust_jerk,
                 column: jerk_violation_steps}
    also:
      acceleration:
        evaluator: group_sum
        parameters: {scenarios: [ur10_random, baxter_random], variant: robust_jerk,
                     column: commanded_acceleration_steps}
      position:
        evaluator: group_sum
        parameters: {scenarios: [ur10_random, baxter_random], variant: robust_jerk,
                     column: actual_position_steps}
      relaxed:
        evaluator: group_sum
        parameters: {scenarios: [ur10_random, baxter_random], variant: robust_jerk,
                     column: jerk_relaxed_steps}
      recovered:
        evaluator: group_sum
        parameters: {scenarios: [ur10_random, baxter_random], variant: robust_jerk,
                     column: lp_recovered_steps}
      chains:
        evaluator: group_sum
        parameters: {scenarios: [ur10_random, baxter_random], variant: robust_jerk,
                     column: chains}
    reproduced_when: [value == 0, acceleration == 0, position == 0]
    tolerance: {abs: 0, rel: 0}
    evidence: >-
      over {chains} random fast-start chains, robust LC³ with the jerk limit (UR10 20,
      Baxter 5 rad/s³): {value} steps beyond it; largest |jerk| / limit on those steps
      {group ur10_random/robust_jerk/jerk_peak_ratio_max:.6f} (UR10),
      {group baxter_random/robust_jerk/jerk_peak_ratio_max:.6f} (Baxter); {acceleration}
      acceleration and {position} position violating steps. The jerk bound gave way in
      {relaxed} steps; {recovered} steps recovered a joint outside its envelope.

  - id: robust.jerk_limit_smoother_than_dls
    source: docs/controllers.md, Jerk limit
    statement: >-
      with a jerk limit, robust LC³'s commands are as smooth as DLS's (RMS jerk), at a
      reported cost in convergence time
    metric: >-
      largest median jerk_rms ratio, robust LC³ with the jerk limit / DLS (ur10_random,
      baxter_random)
    evaluator: group_ratio
    parameters: {scenarios: [ur10_random, baxter_random], numerator: robust_jerk,
                 denominator: dls, column: jerk_rms_median, reduce: max}
    also:
      convergence_cost:
        evaluator: group_ratio
        parameters: {scenarios: [ur10_random, baxter_random], numerator: robust_jerk,
                     denominator: lc3_robust, column: convergence_time_median_s, reduce: max}
    reproduced_when: [value <= 1]
    tolerance: {abs: 0, rel: 1.0e-3}
    evidence: >-
      median jerk_rms: {items}. Median convergence time with the jerk limit at most
      {convergence_cost:.2f}× robust LC³'s (ur10_random
      {group ur10_random/robust_jerk/convergence_time_median_s:.2f} s against
      {group ur10_random/lc3_robust/convergence_time_median_s:.2f} s, converged
      {group ur10_random/robust_jerk/converged_chains} against
      {group ur10_random/lc3_robust/converged_chains}; baxter_random
      {group baxter_random/robust_jerk/convergence_time_median_s:.2f} s against
      {group baxter_random/lc3_robust/convergence_time_median_s:.2f} s, converged
      {group baxter_random/robust_jerk/converged_chains} against
      {group baxter_random/lc3_robust/converged_chains}).
    item: >-
      {scenario} {robust_jerk.jerk_rms_median:.1f} rad/s³ with the jerk limit,
      {lc3_robust.jerk_rms_median:.1f} without, DLS {dls.jerk_rms_median:.1f}
    separator: "; "

  - id: robust.exact_nullspace
    source: docs/controllers.md, Nullspace projector
    statement: >-
      with the exact nullspace projector the loop settles on its target at the default
      damping; with the paper's damped N = I − J⁺J joint centring holds the tool off it
    metric: >-
      largest final position error of robust LC³ with the exact projector (nullspace_bias,
      λ = {setting nullspace_bias-lc3_robust/chains.ur10.task.damping}) [m]
    evaluator: chain_reduce
    parameters: {chains: [nullspace_bias/ur10, nullspace_bias/right, nullspace_bias/left],
                 variants: [lc3_robust], metric: final_position_error_m, reduce: max}
    also:
      orientation:
        evaluator: chain_reduce
        parameters: {chains: [nullspace_bias/ur10, nullspace_bias/right, nullspace_bias/left],
                     variants: [lc3_robust], metric: final_orientation_error_rad, reduce: max}
      damped_least:
        evaluator: chain_reduce
        parameters: {chains: [nullspace_bias/ur10, nullspace_bias/right, nullspace_bias/left],
                     variants: [robust_damped], metric: final_position_error_m, reduce: min}
      centring_damped:
        evaluator: chain_reduce
        parameters: {chains: [nullspace_bias/right, nullspace_bias/left],
                     variants: [robust_damped], metric: joint_centring.final, reduce: mean}
      centring_exact:
        evaluator: chain_reduce
        parameters: {chains: [nullspace_bias/right, nullspace_bias/left],
                     variants: [lc3_robust], metric: joint_centring.final, reduce: mean}
    # On the target, in position and orientation; the damped projector's offset at least
    # `offset_factor` times larger.
    thresholds: {settled: 1.0e-5, offset_factor: 100}
    reproduced_when: [value <= settled, orientation <= settled,
                      damped_least > offset_factor * value]
    tolerance: {abs: 1.0e-6, rel: 0}
    evidence: >-
      final position error after {setting nullspace_bias-lc3_robust/sim.duration} s at
      λ = {setting nullspace_bias-lc3_robust/chains.ur10.task.damping} (nullspace_bias):
      {items}. Largest orientation error with the exact projector {orientation:.2g} rad. The
      damped projector's offset is the centring motion it lets into the task: Baxter's joints
      end {centring_damped:.4f} from their centres with it, {centring_exact:.4f} with the
      exact one (joint_centring.final, robust LC³).
    item: >-
      {chain}: robust LC³ {value:.2g} m exact, {robust_damped.final_position_error_m|mm:.2f}
      mm damped; DLS {dls_exact.final_position_error_m:.2g} m exact,
      {dls.final_position_error_m|mm:.2f} mm damped
    separator: "; "

  - id: robust.noise_and_delay
    source: docs/controllers.md, Velocity source
    statement: >-
      building on its previous command, robust LC³ converges within
      {setting baxter_noisy-g004-lc3_robust/chains.right.convergence.position|mm} mm with no
      true position or acceleration violation for velocity noise up to
      σ_q̇ = {setting baxter_noisy-g004-lc3_robust/sim.noise.dq} rad/s with a
      {setting baxter_noisy-g004-lc3_robust/sim.delay_steps}-step delay, within
      {about_the_same}× the settling time of DLS with the exact nullspace projector
      (dls_exact; with the damped one DLS does not converge at all here)
    metric: >-
      largest convergence time of robust LC³ / DLS (exact projector),
      σ_q̇ ≤ {setting baxter_noisy-g004-lc3_robust/sim.noise.dq} rad/s with delay
    evaluator: chain_ratio
    parameters:
      chains: noise_points
      numerator: {variant: lc3_robust, metric: convergence_time_s}
      denominator: {variant: dls_exact, metric: settling_time_s}
      reduce: max
    also:
      converged:  # 1 when every chain converged
        evaluator: chain_reduce
        parameters: {chains: noise_points, variants: [lc3_robust], metric: converged,
                     reduce: min}
      violations:
        evaluator: chain_reduce
        parameters: {chains: noise_points, variants: [lc3_robust],
                     metric: [violations.true.position, violations.true.acceleration],
                     reduce: sum}
    thresholds: {about_the_same: 1.25}
    reproduced_when: [converged == 1, violations == 0, value <= about_the_same]
    tolerance: {abs: 0.01, rel: 0}
    evidence: >-
      baxter_noisy, σ_q = {setting baxter_noisy-g000-lc3_robust/sim.noise.q|mrad} mrad,
      {setting baxter_noisy-g000-lc3_robust/sim.delay_steps}-step delay, σ_q̇ from
      {setting baxter_noisy-g000-lc3_robust/sim.noise.dq} to
      {setting baxter_noisy-g004-lc3_robust/sim.noise.dq} rad/s: robust LC³ converges in every
      case, at most {value:.2f}× DLS's time, with {violations} steps beyond a true position or
      acceleration limit. At σ_q̇ = {setting baxter_noisy-g004-lc3_robust/sim.noise.dq} rad/s
      it ends {run baxter_noisy-g004-lc3_robust/right/final_position_error_m|mm:.3f} mm from
      the target; feeding the measurement back instead (robust_measured) ends
      {run baxter_noisy-g004-robust_measured/right/final_position_error_m|mm:.0f} mm off with
      {run baxter_noisy-g004-robust_measured/right/violations.true.position} steps beyond a
      position limit; the alpha filter ends
      {run baxter_noisy-g004-robust_filtered/right/final_position_error_m|mm:.3f} mm off with
      {run baxter_noisy-g004-robust_filtered/right/violations.true.acceleration} steps beyond
      the true acceleration limit; paper LC³ ends
      {run baxter_noisy-g004-lc3_paper/right/final_position_error_m|mm:.0f} mm off.
