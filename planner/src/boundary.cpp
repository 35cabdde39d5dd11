#include "rigorpush/planner/boundary.hpp"

#include "rigorpush/common/dds/convert.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <string>

namespace rp::planner {

msg::PlanReply to_reply(std::uint32_t id, const PlanResult& r) {
  msg::PlanReply m;
  m.request_id(id);
  m.ok(r.ok);
  m.error_code(static_cast<std::uint8_t>(r.code));
  m.error(r.error.substr(0, 255));
  m.planner(r.planner.substr(0, 31));
  for (const geom::Pose& p : r.poses) m.poses().push_back(dds::to_msg(p));
  m.cost(r.cost);
  m.length(r.length);
  m.segments(static_cast<std::uint32_t>(r.segments));
  m.rotations(static_cast<std::uint32_t>(r.rotations));
  m.planning_ms(r.planning_ms);
  m.vertices(static_cast<std::uint32_t>(r.vertices));
  return m;
}

std::string override_problem(const scenario::Scenario& s, const msg::PlanRequest& q) {
  const double side = std::min(s.workspace.width, s.workspace.height);
  if (q.grid_spacing() > 0.0 && (q.grid_spacing() < kMinGridSpacing || q.grid_spacing() > side)) {
    return fmt::format("grid_spacing must be 0 (the scenario's) or {:g} to {:g} px", kMinGridSpacing, side);
  }
  if (q.angle_step() > 0.0) {
    const double layers = 2.0 * geom::kPi / q.angle_step();
    if (q.angle_step() < kMinAngleStep || std::abs(layers - std::round(layers)) > 1e-6) {
      return "angle_step must be 0 (the scenario's) or divide a turn into whole layers of at least 1 degree";
    }
  }
  if (q.buffer() > scenario::kMaxWorkspaceSide) {
    return fmt::format("buffer must be negative (the scenario's) or at most {:g} px", scenario::kMaxWorkspaceSide);
  }
  return "";
}

PlanResult answer(const scenario::Scenario& scenario, const msg::PlanRequest& q, int grid_budget_ms,
                  int sampling_budget_ms) {
  PlanResult bad;
  auto finite = [](const msg::Pose2D& p) { return std::isfinite(p.x()) && std::isfinite(p.y()) && std::isfinite(p.theta()); };
  if (q.scenario().to_string() != scenario.name) {
    bad.code = PlanError::kUnknownScenario;
    bad.error = "unknown scenario '" + q.scenario().to_string() + "' (this planner serves '" + scenario.name + "')";
    return bad;
  }
  if (!finite(q.start()) || !finite(q.goal()) || !std::isfinite(q.grid_spacing()) || !std::isfinite(q.angle_step()) ||
      !std::isfinite(q.rotation_cost()) || !std::isfinite(q.buffer())) {
    bad.code = PlanError::kBadRequest;
    bad.error = "request has a non-finite pose or parameter";
    return bad;
  }
  if (const std::string why = override_problem(scenario, q); !why.empty()) {
    bad.code = PlanError::kBadRequest;
    bad.error = why;
    return bad;
  }
  PlanOverrides o;
  o.planner = q.planner().to_string();
  o.grid_spacing = q.grid_spacing();
  o.angle_step = q.angle_step();
  o.rotation_cost = q.rotation_cost();
  o.buffer = q.buffer();
  o.seed = q.seed();
  o.max_iterations = q.max_iterations();
  o.grid_budget_ms = grid_budget_ms;
  o.sampling_budget_ms = sampling_budget_ms;
  return PlanJob(scenario, o).run(dds::from_msg(q.start()), dds::from_msg(q.goal()));
}

}  // namespace rp::planner
