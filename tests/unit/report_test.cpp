// The run's pictures and report.md.
#include "rigorpush/controller/report.hpp"

#include "controller_fixtures.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

using namespace rp;
using namespace rp::controller;
using namespace rp::controller::testing;
using geom::Polygon;
using geom::Vec2;

TEST(Report, PathPictureDrawsWorkspaceObstaclesPosesAndTrace) {
  scenario::Scenario s;
  s.name = "pic";
  s.workspace = {400, 300};
  s.obstacles = {{{100, 0}, {120, 0}, {120, 100}, {100, 100}}, {{200, 200}, {220, 200}, {220, 300}}};
  s.object.vertices = kRect;
  s.start = {60, 60, 0};
  s.goal = {300, 60, 0};
  std::vector<TraceSample> trace;
  for (std::uint32_t k = 0; k < 100; ++k) trace.push_back({k, {60.0 + k, 60, 0}, 0.1 * (k % 7), k > 80});
  const std::string svg = path_svg(s, {s.start, s.goal}, trace, 10);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  std::size_t polygons = 0;
  for (std::size_t at = svg.find("<polygon"); at != std::string::npos; at = svg.find("<polygon", at + 1)) ++polygons;
  EXPECT_EQ(polygons, 2u + 10u);  // obstacles + M every 10 of 100 steps
  // y is flipped: the start (y = 60) sits 60 px above the bottom edge (300 + margin 10).
  EXPECT_NE(svg.find("cx=\"70.0\" cy=\"250.0\""), std::string::npos);
  const std::string dev = deviation_svg(trace, 120);
  EXPECT_NE(dev.find("#ff7f0e"), std::string::npos);  // the rotate run
  EXPECT_NE(dev.find("#1f77b4"), std::string::npos);
}

TEST(Report, MarkdownCarriesTheSummaryTables) {
  const nlohmann::json s = nlohmann::json::parse(R"({
    "scenario": "corridor", "robots": 3, "seed": 1, "completed": true, "failure": null,
    "time_steps": 4945, "taxi_steps": 160, "wall_seconds": 2.5, "steps_per_second": 1978.0,
    "object_diameter": 120.0,
    "plan": {"planner": "grid", "segments": 4, "rotations": 0, "length": 1440.0, "cost": 144.0, "planning_ms": 7.5},
    "deviation": {"push": {"max": 2.4, "mean": 0.3, "std": 0.2}, "rotate": {"max": null, "mean": null, "std": null}},
    "final_error": {"position": 0.6, "angle_deg": 0.1},
    "behavior_pct": {"pushing": 10.0, "rotating": 0.0, "realignment": 40.0, "reorientation": 5.0, "repositioning": 15.0, "waiting": 30.0},
    "collisions_reposition": {"robot_robot": 1, "robot_object": 14},
    "traffic": {"payload_bytes": {"robot_controller": 100, "robot_physics": 50, "total": 200}, "rtps_bytes": null}})");
  const std::string md = report_markdown(s);
  EXPECT_NE(md.find("| grid | 4 | 0 | 1440.0 | 144.0 | 7.5 |"), std::string::npos) << md;
  EXPECT_NE(md.find("| push | 2.40 | 0.30 | 0.20 | 2.0% |"), std::string::npos) << md;
  EXPECT_NE(md.find("| rotate | – | – | – | – |"), std::string::npos) << md;
  EXPECT_NE(md.find("| 1 | 14 |"), std::string::npos) << md;
}
