#include "lc3sim/figures/bench_chart.h"

#include <cmath>
#include <cstdio>
#include <stdexcept>

#include "lc3sim/render/plot.h"

namespace lc3sim::figures {
namespace {

struct Method {
  const char* key;
  const char* label;
};
constexpr Method kMethods[] = {
    {"dls_lu", "DLS-LU"}, {"dls_svd", "DLS-SVD"}, {"lc3_lu", "LC³-LU"}, {"lc3_svd", "LC³-SVD"}};

std::string RobotLabel(const std::string& key, int dof) {
  std::string name = key == "ur10" ? "UR10" : key == "baxter" ? "Baxter arm" : key;
  return dof > 0 ? name + " (" + std::to_string(dof) + " DOF)" : name;
}

}  // namespace

render::Image RenderBenchChart(const std::vector<bench::MethodTiming>& timings, int width,
                               int height) {
  std::vector<std::string> robots;
  std::vector<int> dofs;
  for (const bench::MethodTiming& t : timings) {
    bool known = false;
    for (const std::string& r : robots) known = known || r == t.robot;
    if (!known) {
      robots.push_back(t.robot);
      dofs.push_back(t.dof);
    }
  }
  auto median = [&](const std::string& robot, const std::string& method) -> double {
    for (const bench::MethodTiming& t : timings) {
      if (t.robot == robot && t.method == method) return t.timing.median_us;
    }
    return std::nan("");
  };

  render::BarChart chart;
  chart.title = "Controller step time, normalised to DLS-LU (paper Fig. 3)";
  chart.y_label = "median time / DLS-LU median";
  for (size_t r = 0; r < robots.size(); ++r)
    chart.categories.push_back(RobotLabel(robots[r], dofs[r]));
  for (size_t m = 0; m < std::size(kMethods); ++m) {
    render::BarSeries series;
    series.name = kMethods[m].label;
    series.colour = render::PaletteColour(static_cast<int>(m));
    for (const std::string& robot : robots) {
      const double reference = median(robot, "dls_lu");
      if (!(reference > 0.0)) {
        throw std::invalid_argument("RenderBenchChart: robot '" + robot + "' has no dls_lu timing");
      }
      const double value = median(robot, kMethods[m].key);
      series.values.push_back(value / reference);
      char label[64] = "";
      if (std::isfinite(value))
        std::snprintf(label, sizeof label, "%.1f× · %.2f µs", value / reference, value);
      series.value_labels.push_back(label);
    }
    chart.series.push_back(std::move(series));
  }
  chart.reference_line = 1.0;
  chart.reference_label = "DLS-LU = 1";
  return render::RenderBarChart(chart, width, height);
}

}  // namespace lc3sim::figures
