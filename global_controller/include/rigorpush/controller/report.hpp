#pragma once
// The run's pictures and tables (DESIGN.md "Results of a run"):
// plot_path.svg (M's poses and C's trace over the workspace, like the
// thesis's Figures 33/38/41/44), plot_deviation.svg (deviation per
// time-step, push and rotate, like Figure 34) and report.md. Pure text
// builders; the node writes the files.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/scenario.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace rp::controller {

struct TraceSample {
  std::uint32_t step = 0;
  geom::Pose pose{};
  double deviation = 0.0;  ///< px
  bool rotate = false;     ///< the deviation is the rotate measure
};

/// Workspace, obstacles, the planned path, M drawn every `pose_every` steps
/// and the trace of C. Units in the picture: px (y up, as the scenario).
std::string path_svg(const scenario::Scenario& s, const std::vector<geom::Pose>& plan,
                     const std::vector<TraceSample>& trace, std::uint32_t pose_every = 0);

/// Deviation (px) per time-step, push in blue and rotate in orange.
std::string deviation_svg(const std::vector<TraceSample>& trace, double object_diameter);

/// The summary's tables in the thesis's layout (Tables 2-14).
std::string report_markdown(const nlohmann::json& summary);

}  // namespace rp::controller
