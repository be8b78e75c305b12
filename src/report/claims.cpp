#include "lc3sim/report/claims.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "report/format.h"

namespace lc3sim::report {
namespace {

using metrics::ChainMetrics;

// The randomised batches of the report (scenarios/report/*_random*.yaml) and the fast
// start batch shipped with the default scenarios.
const std::vector<std::string> kRandomScenarios = {"ur10_fast_start", "ur10_random",
                                                   "ur10_random_kinematic", "baxter_random",
                                                   "baxter_random_kinematic"};

class Lookup {
 public:
  explicit Lookup(const Evidence& evidence) : evidence_(evidence) {}

  const ChainMetrics& Chain(const std::string& run, const std::string& chain) const {
    const ChainMetrics* found = Run(run).FindChain(chain);
    if (found == nullptr)
      throw std::out_of_range("report: run '" + run + "' has no chain " + chain);
    return *found;
  }
  bool Failed(const std::string& run) const { return Run(run).failed; }
  double PeakCommandedAcceleration(const std::string& run, const std::string& chain) const {
    return Chain(run, chain).commanded.peak_ratio.acceleration;
  }
  // Peak acceleration / limit of the command sequence itself, (q̇_u[k] − q̇_u[k−1])/Δt.
  double PeakCommandChange(const std::string& run, const std::string& chain) const {
    return Chain(run, chain).command_change.peak_ratio.acceleration;
  }
  double SettlingTime(const std::string& run, const std::string& chain) const {
    return Chain(run, chain).settling_time_s;
  }
  double FinalPositionError(const std::string& run, const std::string& chain) const {
    return Chain(run, chain).final_position_error_m;
  }
  // Steps beyond a true (simulated) position or acceleration limit.
  long long TruePositionViolations(const std::string& run, const std::string& chain) const {
    return Chain(run, chain).true_state.violations.position;
  }
  long long TrueAccelerationViolations(const std::string& run, const std::string& chain) const {
    return Chain(run, chain).true_state.violations.acceleration;
  }
  const GroupStatistics& Group(const std::string& scenario, const std::string& variant) const {
    return FindGroup(evidence_.groups, scenario, variant);
  }
  // Sums `field` of the groups of `variant` over the random batches.
  template <typename Field>
  long long SumOverRandom(const std::string& variant, Field field) const {
    long long total = 0;
    for (const std::string& scenario : kRandomScenarios) {
      // ur10_fast_start has no ablation variants; sum over those that exist.
      for (const GroupStatistics& g : evidence_.groups) {
        if (g.scenario == scenario && g.variant == variant)
          total += static_cast<long long>(field(g));
      }
    }
    return total;
  }
  const bench::BenchResult& bench() const { return evidence_.bench; }
  size_t ChainsOverRandom(const std::string& variant) const {
    return static_cast<size_t>(
        SumOverRandom(variant, [](const GroupStatistics& g) { return g.chains; }));
  }

 private:
  const metrics::RunMetrics& Run(const std::string& run) const {
    const auto found = evidence_.runs.find(run);
    if (found == evidence_.runs.end())
      throw std::out_of_range("report: run '" + run + "' is missing");
    return found->second;
  }
  const Evidence& evidence_;
};

// The paper's reproduced runs: (run prefix, chain) of Figs. 4/5 and 6/7.
struct FigureChain {
  const char* scenario;
  const char* chain;
};
constexpr FigureChain kFigureChains[] = {
    {"ur10_point", "arm"}, {"baxter_mirror", "right"}, {"baxter_mirror", "left"}};

// The Fig. 8 analogue: baxter_noisy's σ_q̇ = 0.002 rad/s grid point.
const std::string kFig8 = "baxter_noisy-g001";

// The peak commanded acceleration ratio of `variant` on every figure chain: the least, the
// largest, and "ur10_point/arm <value>, …" with each value written by `write`.
struct FigurePeaks {
  double least = INFINITY, largest = 0.0;
  std::string text;
};
template <typename Write>
FigurePeaks PeaksOnFigureChains(const Lookup& at, const std::string& variant, Write write) {
  FigurePeaks peaks;
  for (const FigureChain& f : kFigureChains) {
    const double peak =
        at.PeakCommandedAcceleration(std::string(f.scenario) + "-" + variant, f.chain);
    peaks.least = std::min(peaks.least, peak);
    peaks.largest = std::max(peaks.largest, peak);
    peaks.text +=
        Format("%s%s/%s ", peaks.text.empty() ? "" : ", ", f.scenario, f.chain) + write(peak);
  }
  return peaks;
}

// Figs. 4, 6 (d): LC³ ramps within the acceleration limits.
Claim PaperLc3WithinAccelerationLimits(const Lookup& at) {
  Claim c{"paper.lc3_within_acceleration_limits",
          "paper Figs. 4, 6 (d), §III-A",
          "LC³ gives a limited velocity ramp, bounded by the acceleration limits",
          "",
          "",
          0,
          false,
          1e-6,
          0};
  const FigurePeaks peaks =
      PeaksOnFigureChains(at, "lc3_paper", [](double v) { return Format("%.3f", v); });
  c.metric = "largest peak commanded acceleration / limit of paper LC³ in Figs. 4, 6";
  c.value = peaks.largest;
  c.reproduced = peaks.largest <= 1.0 + 1e-6;
  c.evidence = "peak commanded acceleration / limit of paper LC³: " + peaks.text + ".";
  return c;
}

// Figs. 4, 6 (c): DLS starts with a velocity spike.
Claim PaperDlsVelocitySpike(const Lookup& at) {
  Claim c{"paper.dls_velocity_spike",
          "paper Figs. 4, 6 (c), §III-A",
          "the baseline DLS generates a large initial velocity spike",
          "",
          "",
          0,
          false,
          0,
          1e-3};
  const FigurePeaks peaks =
      PeaksOnFigureChains(at, "dls", [](double v) { return Format("%.0f×", v); });
  c.metric = "smallest peak commanded acceleration / limit of DLS in Figs. 4, 6";
  c.value = peaks.least;
  c.reproduced = peaks.least > 10.0;
  c.evidence = "DLS's first step asks for " + peaks.text + " the acceleration limit.";
  return c;
}

// Figs. 4–7: both converge in about the same time.
Claim PaperSimilarConvergenceTime(const Lookup& at) {
  Claim c{"paper.similar_convergence_time",
          "paper Figs. 4–7, §III-A",
          "both LC³ and DLS converge to the target at approximately the same time",
          "",
          "",
          0,
          false,
          0.01,
          0};
  double worst = 0.0;
  std::string numbers;
  for (const FigureChain& f : kFigureChains) {
    const std::string lc3 = std::string(f.scenario) + "-lc3_paper",
                      dls = std::string(f.scenario) + "-dls";
    const double ratio = at.SettlingTime(lc3, f.chain) / at.SettlingTime(dls, f.chain);
    worst = std::max(worst, ratio);
    numbers += Format(
        "%s%s/%s %.2f s against %.2f s (%.2f and %.2f mm off)", numbers.empty() ? "" : "; ",
        f.scenario, f.chain, at.SettlingTime(lc3, f.chain), at.SettlingTime(dls, f.chain),
        1e3 * at.FinalPositionError(lc3, f.chain), 1e3 * at.FinalPositionError(dls, f.chain));
  }
  c.metric = "largest settling time of paper LC³ / DLS in Figs. 4, 6";
  c.value = worst;
  c.reproduced = worst <= 1.25;
  c.evidence =
      "settling time (the tip within 1 mm of where it ends), paper LC³ against DLS: " + numbers +
      Format(
          " (at most %.2f×; \"about the same\" taken as ≤ 1.25×). Both use the paper's damped "
          "nullspace "
          "projector, which holds the tool off the target at the default λ = 0.05 (claim "
          "`robust.exact_nullspace`), so they are compared on settling, not on reaching 1 mm.",
          worst);
  return c;
}

// Figs. 5, 7 (b): both reach about the same configuration.
Claim PaperSameFinalConfiguration(const Lookup& at) {
  Claim c{"paper.same_final_configuration",
          "paper Figs. 5, 7 (b)",
          "LC³ and DLS converge to approximately the same configuration",
          "",
          "",
          0,
          false,
          1e-4,
          0};
  double worst = 0.0;
  std::string numbers;
  for (const FigureChain& f : kFigureChains) {
    const std::vector<double>& lc3 =
        at.Chain(std::string(f.scenario) + "-lc3_paper", f.chain).final_q;
    const std::vector<double>& dls = at.Chain(std::string(f.scenario) + "-dls", f.chain).final_q;
    double difference = 0.0;
    for (size_t i = 0; i < lc3.size() && i < dls.size(); ++i) {
      difference = std::max(difference, std::abs(lc3[i] - dls[i]));
    }
    worst = std::max(worst, difference);
    numbers +=
        Format("%s%s/%s %.2g rad", numbers.empty() ? "" : ", ", f.scenario, f.chain, difference);
  }
  c.metric = "largest joint difference between paper LC³ and DLS at the end of Figs. 4, 6 [rad]";
  c.value = worst;
  c.reproduced = worst <= 0.1;
  c.evidence = "largest |q_LC³ − q_DLS| over the joints at the end: " + numbers +
               " (the 6-DOF UR10 has one solution; the redundant Baxter arms end apart by the "
               "nullspace motion). "
               "\"Approximately\" taken as ≤ 0.1 rad.";
  return c;
}

// Fig. 3: LC³ costs about 20× DLS.
Claim PaperFig3Lc3Cost(const Lookup& at) {
  Claim c{"paper.fig3_lc3_cost",
          "paper Fig. 3",
          "LC³ takes about 20 times as long as DLS (7-DOF arm: LC³-LU 18.9×, LC³-SVD 21.5× DLS-LU)",
          "",
          "",
          0,
          false,
          0,
          0.5};
  const bench::BenchResult& b = at.bench();
  const double lu = bench::Find(b, "baxter", "lc3_lu").ratio_to_dls_lu;
  const double svd = bench::Find(b, "baxter", "lc3_svd").ratio_to_dls_lu;
  const double robust = bench::Find(b, "baxter", "lc3_robust_lu").ratio_to_dls_lu;
  c.metric = "LC³-LU (lp_solve) / DLS-LU median step time, Baxter arm";
  c.value = lu;
  c.reproduced = lu >= 20.0 / std::sqrt(10.0) && lu <= 20.0 * std::sqrt(10.0);
  c.evidence = Format(
      "Baxter arm, paper LC³ on lp_solve: LC³-LU %.1f×, LC³-SVD %.1f× DLS-LU (UR10: %.1f×, %.1f×). "
      "Robust LC³ on lc3sim's simplex: %.1f× (UR10 %.1f×). \"About 20\" taken as the same order of "
      "magnitude, 20 × 10^±½ = 6.3× to 63×: the ratio grows as DLS gets faster.",
      lu, svd, bench::Find(b, "ur10", "lc3_lu").ratio_to_dls_lu,
      bench::Find(b, "ur10", "lc3_svd").ratio_to_dls_lu, robust,
      bench::Find(b, "ur10", "lc3_robust_lu").ratio_to_dls_lu);
  return c;
}

// Fig. 3: all methods run at 1 kHz.
Claim PaperFig3FastEnoughFor1khz(const Lookup& at) {
  Claim c{"paper.fig3_fast_enough_for_1khz",
          "paper Fig. 3",
          "all methods are fast enough to operate at typical control rates of 1 kHz",
          "",
          "",
          0,
          false,
          50.0,
          1.0};
  double worst = 0.0;
  std::string where;
  for (const bench::MethodTiming& m : at.bench().methods) {
    if (m.method != "dls_lu" && m.method != "dls_svd" && m.method != "lc3_lu" &&
        m.method != "lc3_svd")
      continue;
    if (m.timing.p99_us > worst) {
      worst = m.timing.p99_us;
      where = m.robot + " " + m.label;
    }
  }
  c.metric = "largest p99 step time of the four Fig. 3 methods [µs]";
  c.value = worst;
  c.reproduced = worst < 1000.0;
  c.evidence = Format("the slowest p99 is %.1f µs (%s), %.1f%% of a 1 ms period.", worst,
                      where.c_str(), worst / 10.0);
  return c;
}

// §I, §IV: singularity robust.
Claim PaperSingularityRobust(const Lookup& at) {
  Claim c{"paper.singularity_robust",
          "paper §I, §IV",
          "LC³ is singularity robust by way of the damped pseudo-inverse",
          "",
          "",
          0,
          false,
          1e-6,
          1e-3};
  double worst = 0.0;
  std::string numbers;
  bool failed = false;
  for (const char* variant : {"lc3_paper", "lc3_robust"}) {
    const std::string run = std::string("ur10_singularity-") + variant;
    failed = failed || at.Failed(run);
    const ChainMetrics& chain = at.Chain(run, "arm");
    const double peak = chain.commanded.peak_ratio.velocity;
    worst = std::max(worst, peak);
    numbers += Format(
        "%s%s: peak q̇_u %.2f of the limit, %lld infeasible LPs, %lld commanded acceleration "
        "violations",
        numbers.empty() ? "" : "; ", variant, peak, static_cast<long long>(chain.lp.infeasible),
        static_cast<long long>(chain.commanded.violations.acceleration));
  }
  c.metric = "largest peak commanded velocity / limit of LC³ through the UR10 wrist singularity";
  c.value = worst;
  c.reproduced = !failed && worst <= 1.0 + 1e-6;
  c.evidence = "ur10_singularity (wrist_2 through 0): " + numbers + ".";
  return c;
}

// Eq. 17, §IV: the nullspace term centres the joints.
Claim PaperNullspaceCentresJoints(const Lookup& at) {
  Claim c{"paper.nullspace_centres_joints",
          "paper Eq. (17), §III, §IV",
          "for a redundant arm, the nullspace term moves the joints towards the centres of their "
          "ranges",
          "",
          "",
          0,
          false,
          1e-4,
          0};
  double with = 0.0, without = 0.0, start = 0.0;
  for (const char* chain : {"right", "left"}) {
    with += 0.5 * at.Chain("baxter_nullspace-lc3_paper", chain).joint_centring.at_end;
    without +=
        0.5 * at.Chain("baxter_nullspace-lc3_paper_no_nullspace", chain).joint_centring.at_end;
    start += 0.5 * at.Chain("baxter_nullspace-lc3_paper", chain).joint_centring.at_start;
  }
  c.metric =
      "joint_centring.final with the nullspace term − without it (Baxter mirror, mean of both "
      "arms)";
  c.value = with - without;
  c.reproduced = with < without;
  c.evidence = Format(
      "mean |q − q_c| / half range, Baxter mirror: %.3f at the start, %.3f at the end with the "
      "nullspace term, %.3f with k_max = 0 (%.0f%% closer to the centres).",
      start, with, without, 100.0 * (without - with) / without);
  return c;
}

// Fig. 8: with a real arm's noise, DLS spikes and LC³ ramps.
Claim PaperFig8RampUnderNoise(const Lookup& at) {
  Claim c{"paper.fig8_ramp_under_noise",
          "paper Fig. 8, §III-B",
          "on the physical robot (noise, delay) DLS still produces a large velocity spike while "
          "LC³ ramps",
          "",
          "",
          0,
          false,
          1e-6,
          0};
  // Each LC³ limits acceleration against the velocity it builds on: paper LC³ against
  // the measurement (Eq. 5), robust LC³ against its previous command.
  double paper = 0.0, robust = 0.0, dls = INFINITY;
  for (const char* chain : {"right", "left"}) {
    paper = std::max(paper, at.PeakCommandedAcceleration(kFig8 + "-lc3_paper", chain));
    robust = std::max(robust, at.PeakCommandChange(kFig8 + "-lc3_robust", chain));
    dls = std::min(dls, at.PeakCommandChange(kFig8 + "-dls", chain));
  }
  c.metric =
      "largest peak acceleration / limit of LC³ with noise and delay (paper LC³: Eq. 5; robust: "
      "command to command)";
  c.value = std::max(paper, robust);
  c.reproduced = c.value <= 1.0 + 1e-6 && dls > 10.0;
  c.evidence = Format(
      "Baxter, σ_q = 0.5 mrad, σ_q̇ = 0.002 rad/s, one-step delay (baxter_noisy g001): paper LC³ at "
      "most %.3f of the acceleration limit relative to the measured velocity (Eq. 5), robust LC³ "
      "%.3f "
      "from one command to the next; DLS's commands change at least %.0f× the limit at the start.",
      paper, robust, dls);
  return c;
}

// Fig. 8: … while converging in similar time.
Claim PaperFig8SimilarConvergenceTime(const Lookup& at) {
  Claim c{"paper.fig8_similar_convergence_time",
          "paper §III-B",
          "on the physical robot LC³ converges in similar time to DLS",
          "",
          "",
          0,
          false,
          0.01,
          0};
  double worst = 0.0, robust = 0.0;
  std::string numbers;
  for (const char* chain : {"right", "left"}) {
    const double paper_time = at.SettlingTime(kFig8 + "-lc3_paper", chain);
    const double dls_time = at.SettlingTime(kFig8 + "-dls", chain);
    worst = std::max(worst, paper_time / dls_time);
    robust = std::max(robust, at.SettlingTime(kFig8 + "-lc3_robust", chain) /
                                  at.SettlingTime(kFig8 + "-dls_exact", chain));
    numbers += Format("%s%s %.2f s against %.2f s", numbers.empty() ? "" : "; ", chain, paper_time,
                      dls_time);
  }
  c.metric = "largest settling time of paper LC³ / DLS with noise and delay (baxter_noisy g001)";
  c.value = worst;
  c.reproduced = worst <= 1.25;
  c.evidence = "settling times, paper LC³ against DLS: " + numbers +
               Format(
                   " (at most %.2f×). Paper LC³ adds its step Δq̇ to a measured velocity one step "
                   "old, so under the "
                   "delay it accelerates at about half its limit. Robust LC³, building on its "
                   "previous command, "
                   "settles within %.2f× of DLS with the exact projector.",
                   worst, robust);
  return c;
}

// §IV: acceleration-limited regardless of the initial state.
Claim PaperAccelerationLimitedFromAnyState(const Lookup& at) {
  Claim c{"paper.acceleration_limited_from_any_state",
          "paper §IV",
          "LC³ will produce acceleration-limited motion regardless of initial configurations or "
          "velocities",
          "",
          "",
          0,
          false,
          0,
          0};
  const auto cmd_acc = [](const GroupStatistics& g) { return g.commanded_acceleration_chains; };
  const auto infeasible = [](const GroupStatistics& g) { return g.infeasible_steps; };
  const long long paper = at.SumOverRandom("lc3_paper", cmd_acc);
  c.metric =
      "paper-LC³ chains with a commanded acceleration violation over the random start batches";
  c.value = static_cast<double>(paper);
  c.reproduced = paper == 0;
  c.evidence = Format(
      "over the %zu random fast-start chains (ur10_fast_start, ur10_random, baxter_random, both "
      "engines) paper LC³ exceeds the acceleration limit in %lld chains: its LP is infeasible in "
      "%lld steps and it then commands q̇ = 0. Robust LC³: %lld chains.",
      at.ChainsOverRandom("lc3_paper"), paper, at.SumOverRandom("lc3_paper", infeasible),
      at.SumOverRandom("lc3_robust", cmd_acc));
  return c;
}

// Robust LC³ is always feasible (docs/controllers.md, recovery).
Claim SpecAlwaysFeasible(const Lookup& at) {
  Claim c{"spec.always_feasible",
          "SPEC §2.5.1",
          "robust LC³ always returns a command within the acceleration limits, recovering from "
          "states outside the "
          "envelope (where the paper's LP is infeasible), and counts the recovery steps",
          "",
          "",
          0,
          false,
          0,
          0};
  const auto steps = [](const GroupStatistics& g) { return g.commanded_acceleration_steps; };
  const long long robust = at.SumOverRandom("lc3_robust", steps);
  const long long recovered =
      at.SumOverRandom("lc3_robust", [](const GroupStatistics& g) { return g.recovered_steps; });
  const long long paper_infeasible =
      at.SumOverRandom("lc3_paper", [](const GroupStatistics& g) { return g.infeasible_steps; });
  const long long no_recovery = at.SumOverRandom("robust_no_recovery", steps);
  c.metric =
      "robust-LC³ steps with a commanded acceleration violation over the random start batches";
  c.value = static_cast<double>(robust);
  c.reproduced = robust == 0 && recovered > 0 && paper_infeasible > 0;
  c.evidence = Format(
      "random start batches: paper LC³ infeasible in %lld steps with %lld acceleration-violating "
      "steps; robust LC³ recovered in %lld steps with %lld violating steps; robust without "
      "recovery "
      "%lld violating steps.",
      paper_infeasible, at.SumOverRandom("lc3_paper", steps), recovered, robust, no_recovery);
  return c;
}

// Robust LC³ keeps the position limits (docs/controllers.md, viability).
Claim SpecViablePositionLimits(const Lookup& at) {
  Claim c{"spec.viable_position_limits",
          "SPEC §2.5.2",
          "with the viability bound, zero actual position-limit violations over randomised fast "
          "start states, "
          "where paper mode has some",
          "",
          "",
          0,
          false,
          0,
          0};
  const auto steps = [](const GroupStatistics& g) { return g.actual_position_steps; };
  const auto chains = [](const GroupStatistics& g) { return g.actual_position_chains; };
  const long long robust = at.SumOverRandom("lc3_robust", steps);
  const long long paper = at.SumOverRandom("lc3_paper", steps);
  c.metric = "robust-LC³ steps beyond a position limit (measured) over the random start batches";
  c.value = static_cast<double>(robust);
  c.reproduced = robust == 0 && paper > 0;
  c.evidence = Format(
      "actual position violations, random start batches: paper LC³ %lld steps in %lld chains, "
      "robust without viability %lld steps in %lld chains, DLS %lld steps in %lld chains, robust "
      "LC³ %lld steps.",
      paper, at.SumOverRandom("lc3_paper", chains), at.SumOverRandom("robust_no_viability", steps),
      at.SumOverRandom("robust_no_viability", chains), at.SumOverRandom("dls", steps),
      at.SumOverRandom("dls", chains), robust);
  return c;
}

// The direction objective keeps the path straight, from rest (docs/controllers.md).
Claim SpecDirectionPreservingFromRest(const Lookup& at) {
  Claim c{"spec.direction_preserving_from_rest",
          "SPEC §2.5.3",
          "the direction objective keeps the end-effector nearer the straight line than the "
          "per-axis box (from rest)",
          "",
          "",
          0,
          false,
          0,
          1e-3};
  const GroupStatistics& direction = at.Group("ur10_line", "lc3_robust");
  const GroupStatistics& box = at.Group("ur10_line", "robust_box");
  const GroupStatistics& paper = at.Group("ur10_line", "lc3_paper");
  const GroupStatistics& paper_direction = at.Group("ur10_line", "paper_direction");
  const GroupStatistics& dls = at.Group("ur10_line", "dls");
  c.metric = "median path deviation, direction / box objective (robust LC³, ur10_line)";
  c.value = direction.path_max_deviation_m.median / box.path_max_deviation_m.median;
  c.reproduced = c.value < 1.0;
  c.evidence = Format(
      "50 straight lines from rest, median (p90) path deviation: robust LC³ with the direction "
      "objective %.1f (%.1f) mm, with the box %.1f (%.1f) mm; paper LC³ %.1f mm, with the "
      "direction "
      "objective %.1f mm; DLS %.1f mm.",
      1e3 * direction.path_max_deviation_m.median, 1e3 * direction.path_max_deviation_m.p90,
      1e3 * box.path_max_deviation_m.median, 1e3 * box.path_max_deviation_m.p90,
      1e3 * paper.path_max_deviation_m.median, 1e3 * paper_direction.path_max_deviation_m.median,
      1e3 * dls.path_max_deviation_m.median);
  return c;
}

// The same from fast starts.
Claim SpecDirectionPreservingFromFastStarts(const Lookup& at) {
  Claim c{"spec.direction_preserving_from_fast_starts",
          "SPEC §2.5.3",
          "the direction objective keeps the end-effector nearer the straight line than the "
          "per-axis box (from "
          "fast start states)",
          "",
          "",
          0,
          false,
          0,
          1e-3};
  std::string numbers;
  double worst = 0.0;
  for (const char* scenario : {"ur10_random", "baxter_random"}) {
    const GroupStatistics& direction = at.Group(scenario, "lc3_robust");
    const GroupStatistics& box = at.Group(scenario, "robust_box");
    const double ratio = direction.path_max_deviation_m.median / box.path_max_deviation_m.median;
    worst = std::max(worst, ratio);
    numbers +=
        Format("%s%s %.1f mm against %.1f mm", numbers.empty() ? "" : "; ", scenario,
               1e3 * direction.path_max_deviation_m.median, 1e3 * box.path_max_deviation_m.median);
  }
  c.metric =
      "largest median path deviation ratio, direction / box (robust LC³, ur10_random and "
      "baxter_random)";
  c.value = worst;
  c.reproduced = worst < 1.0;
  c.evidence = "median path deviation, direction against box objective: " + numbers +
               ". From a fast start the deviation is the braking excursion; the box brakes each "
               "workspace axis at "
               "its own limit, the direction objective only as fast as the slowest allows.";
  return c;
}

// The exact nullspace projector (docs/controllers.md).
Claim RobustExactNullspace(const Lookup& at) {
  Claim c{"robust.exact_nullspace",
          "docs/controllers.md, Nullspace projector",
          "with the exact nullspace projector the loop settles on its target at the default "
          "damping; with the "
          "paper's damped N = I − J⁺J joint centring holds the tool off it",
          "",
          "",
          0,
          false,
          1e-6,
          0};
  double worst = 0.0, worst_orientation = 0.0, damped_least = INFINITY;
  std::string numbers;
  for (const char* chain : {"ur10", "right", "left"}) {
    const double exact = at.FinalPositionError("nullspace_bias-lc3_robust", chain);
    const double damped = at.FinalPositionError("nullspace_bias-robust_damped", chain);
    worst = std::max(worst, exact);
    worst_orientation =
        std::max(worst_orientation,
                 at.Chain("nullspace_bias-lc3_robust", chain).final_orientation_error_rad);
    damped_least = std::min(damped_least, damped);
    numbers +=
        Format("%s%s: robust LC³ %.2g m exact, %.2f mm damped; DLS %.2g m exact, %.2f mm damped",
               numbers.empty() ? "" : "; ", chain, exact, 1e3 * damped,
               at.FinalPositionError("nullspace_bias-dls_exact", chain),
               1e3 * at.FinalPositionError("nullspace_bias-dls", chain));
  }
  c.metric =
      "largest final position error of robust LC³ with the exact projector (nullspace_bias, λ = "
      "0.05) [m]";
  c.value = worst;
  c.reproduced = worst <= 1e-5 && worst_orientation <= 1e-5 && damped_least > 100.0 * worst;
  auto centring = [&](const char* run) {
    return 0.5 * (at.Chain(run, "right").joint_centring.at_end +
                  at.Chain(run, "left").joint_centring.at_end);
  };
  c.evidence =
      "final position error after 8 s at λ = 0.05 (nullspace_bias): " + numbers +
      Format(
          ". Largest orientation error with the exact projector %.2g rad. The damped projector's "
          "offset is the centring motion it lets into the task: Baxter's joints end %.4f from "
          "their "
          "centres with it, %.4f with the exact one (joint_centring.final, robust LC³).",
          worst_orientation, centring("nullspace_bias-robust_damped"),
          centring("nullspace_bias-lc3_robust"));
  return c;
}

// The commanded velocity source under noise and delay (docs/controllers.md).
Claim RobustNoiseAndDelay(const Lookup& at) {
  Claim c{
      "robust.noise_and_delay",
      "docs/controllers.md, Velocity source",
      "building on its previous command, robust LC³ converges within 1 mm with no true position or "
      "acceleration violation for velocity noise up to σ_q̇ = 0.02 rad/s with a one-step delay, "
      "within 1.25× "
      "DLS's time",
      "",
      "",
      0,
      false,
      0.01,
      0};
  double worst = 0.0;
  long long violations = 0;
  bool converged = true;
  for (int g = 0; g < 5; ++g) {  // σ_q̇ ≤ 0.02 rad/s
    const std::string point = Format("baxter_noisy-g%03d-", g);
    for (const char* chain : {"right", "left"}) {
      const ChainMetrics& robust = at.Chain(point + "lc3_robust", chain);
      converged = converged && robust.converged;
      violations += at.TruePositionViolations(point + "lc3_robust", chain) +
                    at.TrueAccelerationViolations(point + "lc3_robust", chain);
      if (robust.converged) {
        worst = std::max(worst,
                         robust.convergence_time_s / at.SettlingTime(point + "dls_exact", chain));
      }
    }
  }
  const std::string loud = "baxter_noisy-g004-";
  c.metric =
      "largest convergence time of robust LC³ / DLS (exact projector), σ_q̇ ≤ 0.02 rad/s with delay";
  c.value = worst;
  c.reproduced = converged && violations == 0 && worst <= 1.25;
  c.evidence = Format(
      "baxter_noisy, σ_q = 0.5 mrad, one-step delay, σ_q̇ from 0 to 0.02 rad/s: robust LC³ "
      "converges in every case, "
      "at most %.2f× DLS's time, with %lld steps beyond a true position or acceleration limit. At "
      "σ_q̇ = 0.02 rad/s "
      "it ends %.3f mm from the target; feeding the measurement back instead (robust_measured) "
      "ends %.0f mm off "
      "with %lld steps beyond a position limit; the alpha filter ends %.3f mm off with %lld steps "
      "beyond the true "
      "acceleration limit; paper LC³ ends %.0f mm off.",
      worst, violations, 1e3 * at.FinalPositionError(loud + "lc3_robust", "right"),
      1e3 * at.FinalPositionError(loud + "robust_measured", "right"),
      at.TruePositionViolations(loud + "robust_measured", "right"),
      1e3 * at.FinalPositionError(loud + "robust_filtered", "right"),
      at.TrueAccelerationViolations(loud + "robust_filtered", "right"),
      1e3 * at.FinalPositionError(loud + "lc3_paper", "right"));
  return c;
}

}  // namespace

std::vector<Claim> EvaluateClaims(const Evidence& evidence) {
  const Lookup at(evidence);
  return {PaperLc3WithinAccelerationLimits(at),
          PaperDlsVelocitySpike(at),
          PaperSimilarConvergenceTime(at),
          PaperSameFinalConfiguration(at),
          PaperFig3Lc3Cost(at),
          PaperFig3FastEnoughFor1khz(at),
          PaperSingularityRobust(at),
          PaperNullspaceCentresJoints(at),
          PaperFig8RampUnderNoise(at),
          PaperFig8SimilarConvergenceTime(at),
          PaperAccelerationLimitedFromAnyState(at),
          SpecAlwaysFeasible(at),
          SpecViablePositionLimits(at),
          SpecDirectionPreservingFromRest(at),
          SpecDirectionPreservingFromFastStarts(at),
          RobustExactNullspace(at),
          RobustNoiseAndDelay(at)};
}

}  // namespace lc3sim::report
