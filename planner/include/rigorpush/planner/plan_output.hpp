#pragma once
// A plan for people and programs: the segment listing rp_plan prints, its
// JSON, and an SVG like the thesis's Figures 5, 13 and 47.

#include "rigorpush/common/scenario.hpp"
#include "rigorpush/planner/planner.hpp"

#include <string>

namespace rp::planner {

/// One line per move ("translate (x, y) -> (x, y), L px" / "rotate at (x, y)
/// θ° -> θ° (ccw Δ°)") and a summary line: segments, rotations, length,
/// cost, planning time.
std::string plan_text(const PlanResult& r);

/// {"scenario", "planner", "ok", "error", "segments", "rotations", "length",
///  "cost", "planning_ms", "build_ms", "vertices", "expanded", "params",
///  "poses": [{x, y, theta_deg}], "moves": [{type, from, to, ...}]}.
std::string plan_json(const scenario::Scenario& s, const PlanResult& r, const PlanParams& params);

/// Workspace, obstacles, the path (C's polyline), M drawn at every pose and
/// along each translation, M' dashed at the start, rotations marked.
std::string plan_svg(const scenario::Scenario& s, const PlanResult& r, const geom::Polygon& buffered);

}  // namespace rp::planner
