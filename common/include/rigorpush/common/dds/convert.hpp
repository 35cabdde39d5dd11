#pragma once
// IDL <-> core conversions of the types every boundary shares. Node-specific
// conversions live beside each node, one place per boundary.

#include "rigorpush/common/geometry.hpp"

#include <cstdint>
#include <string>

#include <rigorpush.h>

namespace rp::dds {

inline geom::Vec2 from_msg(const msg::Vec2& v) { return {v.x(), v.y()}; }
inline msg::Vec2 to_msg(const geom::Vec2& v) {
  msg::Vec2 m;
  m.x(static_cast<float>(v.x()));
  m.y(static_cast<float>(v.y()));
  return m;
}
inline geom::Pose from_msg(const msg::Pose2D& p) { return {p.x(), p.y(), p.theta()}; }
inline msg::Pose2D to_msg(const geom::Pose& p) {
  msg::Pose2D m;
  m.x(p.x);
  m.y(p.y);
  m.theta(p.theta);
  return m;
}

/// A plan request that keeps the scenario's grid spacing, angle step and
/// rotation cost (the fields' "keep" values, see the IDL), and its buffer
/// unless one (px, >= 0) is given.
inline msg::PlanRequest plan_request(std::uint32_t id, const std::string& scenario, const std::string& planner,
                                     const geom::Pose& start, const geom::Pose& goal, std::uint32_t seed,
                                     std::uint64_t max_iterations = 0, double buffer = -1.0) {
  msg::PlanRequest q;
  q.request_id(id);
  q.scenario(scenario);
  q.planner(planner);
  q.start(to_msg(start));
  q.goal(to_msg(goal));
  q.grid_spacing(0.0);
  q.angle_step(0.0);
  q.rotation_cost(0.0);
  q.buffer(buffer);
  q.seed(seed);
  q.max_iterations(max_iterations);
  return q;
}

}  // namespace rp::dds
