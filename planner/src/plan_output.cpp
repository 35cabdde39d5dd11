#include "rigorpush/planner/plan_output.hpp"

#include "rigorpush/common/svg.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <sstream>

namespace rp::planner {

using geom::Pose;
using svg::num;

namespace {

// Appended piece by piece: GCC 12 misreports "literal" + std::string (-Wrestrict, PR 105329).
std::string xy(const Pose& p) {
  std::string out = "(";
  out += num(p.x);
  out += ", ";
  out += num(p.y);
  out += ")";
  return out;
}

}  // namespace

std::string plan_text(const PlanResult& r) {
  std::ostringstream o;
  if (!r.ok) {
    o << r.planner << ": no path: " << r.error << "\n";
    return o.str();
  }
  for (std::size_t i = 1; i < r.poses.size(); ++i) {
    const Pose &a = r.poses[i - 1], &b = r.poses[i];
    if (!moves(a, b)) {
      const double turn = geom::rad_to_deg(geom::wrap_angle(b.theta - a.theta));
      o << "rotate    at " << xy(a) << " " << num(geom::rad_to_deg(a.theta)) << "° -> "
        << num(geom::rad_to_deg(b.theta)) << "° (" << (turn > 0 ? "ccw " : "cw ") << num(std::abs(turn)) << "°)\n";
    } else {
      o << "translate " << xy(a) << " -> " << xy(b) << ", " << num((b.position() - a.position()).norm()) << " px at "
        << num(geom::rad_to_deg(a.theta)) << "°\n";
    }
  }
  o << r.planner << ": " << r.segments << " segments, " << r.rotations << " rotations, length " << num(r.length)
    << " px, cost " << num(r.cost, 2) << ", planning " << num(r.planning_ms, 2) << " ms (build " << num(r.build_ms, 2)
    << " ms), " << r.vertices << " vertices, " << r.expanded << " expanded\n";
  return o.str();
}

std::string plan_json(const scenario::Scenario& s, const PlanResult& r, const PlanParams& params) {
  nlohmann::json j;
  j["scenario"] = s.name;
  j["planner"] = r.planner;
  j["ok"] = r.ok;
  j["error"] = r.ok ? nlohmann::json(nullptr) : nlohmann::json(r.error);
  j["error_code"] = plan_error_name(r.code);
  j["segments"] = r.segments;
  j["rotations"] = r.rotations;
  j["length"] = r.length;
  j["cost"] = r.cost;
  j["planning_ms"] = r.planning_ms;
  j["build_ms"] = r.build_ms;
  j["vertices"] = r.vertices;
  j["expanded"] = r.expanded;
  j["params"] = {{"grid_spacing", params.grid_spacing},
                 {"angle_step_deg", geom::rad_to_deg(params.angle_step)},
                 {"rotation_cost", params.rotation_cost},
                 {"buffer", s.buffer()},
                 {"seed", params.seed}};
  j["poses"] = nlohmann::json::array();
  for (const Pose& p : r.poses)
    j["poses"].push_back({{"x", p.x}, {"y", p.y}, {"theta_deg", geom::rad_to_deg(p.theta)}});
  j["moves"] = nlohmann::json::array();
  for (std::size_t i = 1; i < r.poses.size(); ++i) {
    const Pose &a = r.poses[i - 1], &b = r.poses[i];
    if (!moves(a, b)) {
      j["moves"].push_back({{"type", "rotate"},
                            {"at", {a.x, a.y}},
                            {"from_deg", geom::rad_to_deg(a.theta)},
                            {"to_deg", geom::rad_to_deg(b.theta)},
                            {"turn_deg", geom::rad_to_deg(geom::wrap_angle(b.theta - a.theta))}});
    } else {
      j["moves"].push_back({{"type", "translate"},
                            {"from", {a.x, a.y}},
                            {"to", {b.x, b.y}},
                            {"heading_deg", geom::rad_to_deg(a.theta)},
                            {"length", (b.position() - a.position()).norm()}});
    }
  }
  return j.dump(2) + "\n";
}

std::string plan_svg(const scenario::Scenario& s, const PlanResult& r, const geom::Polygon& buffered) {
  svg::WorkspaceSvg out(s, s.name + ": planned path (" + r.planner + ")");
  const std::string m_style = "fill=\"#4a7fbf\" fill-opacity=\"0.12\" stroke=\"#4a7fbf\" stroke-width=\"1\"";
  out.polygon(geom::transform(buffered, s.start), "fill=\"none\" stroke=\"#888\" stroke-dasharray=\"5 4\"");
  const double spacing = std::max(10.0, s.object_diameter() / 2.0);
  for (std::size_t i = 0; i < r.poses.size(); ++i) {
    const Pose& p = r.poses[i];
    out.polygon(geom::transform(s.object.vertices, p), m_style);
    if (i + 1 < r.poses.size() && moves(p, r.poses[i + 1])) {
      // M along the push, as the thesis's Figure 5 draws it.
      const Pose& q = r.poses[i + 1];
      const double len = (q.position() - p.position()).norm();
      const int n = static_cast<int>(len / spacing);
      for (int k = 1; k < n; ++k) {
        const double t = k * spacing / len;
        out.polygon(geom::transform(s.object.vertices, Pose{p.x + t * (q.x - p.x), p.y + t * (q.y - p.y), p.theta}),
                    "fill=\"none\" stroke=\"#4a7fbf\" stroke-opacity=\"0.35\"");
      }
    }
    if (i + 1 < r.poses.size() && !moves(p, r.poses[i + 1])) {
      out.circle(p.position(), 6, "fill=\"none\" stroke=\"#e08a00\" stroke-width=\"2\"");
    }
  }
  std::vector<geom::Vec2> line;
  for (const Pose& p : r.poses) line.push_back(p.position());
  out.polyline(line, "fill=\"none\" stroke=\"#2a9d3a\" stroke-width=\"2\"");
  out.start_goal(s.start, s.goal);
  const std::string caption = r.ok ? s.name + " (" + r.planner + "): " + std::to_string(r.segments) + " segments, " +
                                         std::to_string(r.rotations) + " rotations (orange), length " + num(r.length) +
                                         " px; M' dashed"
                                   : s.name + " (" + r.planner + "): no path: " + r.error;
  out.text({8, s.workspace.height - 18}, caption);
  return out.finish();
}

}  // namespace rp::planner
