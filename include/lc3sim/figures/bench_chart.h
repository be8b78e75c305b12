#pragma once
/// \file
/// The paper's Fig. 3 as a bar chart: per-step controller time of DLS-LU, DLS-SVD, LC³-LU
/// and LC³-SVD for each robot, normalised to DLS-LU, with the absolute time on each bar.

#include <string>
#include <vector>

#include "lc3sim/bench/bench.h"
#include "lc3sim/render/image.h"

namespace lc3sim::figures {

/// `lc3sim bench`'s robots as groups (in order of first appearance), its methods
/// dls_lu, dls_svd, lc3_lu and lc3_svd as bars (others ignored), value =
/// median / the robot's DLS-LU median, labelled with the ratio and the median in µs, a
/// dashed reference line at 1. Throws std::invalid_argument when a robot has no dls_lu.
render::Image RenderBenchChart(const std::vector<bench::MethodTiming>& timings, int width = 1280,
                               int height = 720);

}  // namespace lc3sim::figures
