#include "rigorpush/controller/report.hpp"

#include "rigorpush/controller/metrics.hpp"

#include "rigorpush/common/svg.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace rp::controller {

using geom::Vec2;

using svg::num;

std::string path_svg(const scenario::Scenario& s, const std::vector<geom::Pose>& plan,
                     const std::vector<TraceSample>& trace, std::uint32_t pose_every) {
  svg::WorkspaceSvg out(s, s.name + ": M along the path");
  if (pose_every == 0) pose_every = std::max<std::uint32_t>(1, static_cast<std::uint32_t>(trace.size() / 40));
  for (std::size_t i = 0; i < trace.size(); i += pose_every) {
    out.polygon(geom::transform(s.object.vertices, trace[i].pose),
                "fill=\"none\" stroke=\"#4a7fbf\" stroke-opacity=\"0.45\"");
  }
  std::vector<Vec2> line;
  for (const auto& p : plan) line.push_back(p.position());
  out.polyline(line, "fill=\"none\" stroke=\"#2a9d3a\" stroke-width=\"2\" stroke-dasharray=\"6 4\"");
  line.clear();
  for (const auto& t : trace) line.push_back(t.pose.position());
  out.polyline(line, "fill=\"none\" stroke=\"#d62728\" stroke-width=\"1.2\"");
  out.start_goal(s.start, s.goal);
  out.text({8, s.workspace.height - 18},
           s.name + ": path (green, dashed), C's trace (red), M every " + std::to_string(pose_every) + " steps (blue)");
  return out.finish();
}

std::string deviation_svg(const std::vector<TraceSample>& trace, double object_diameter) {
  const double w = 900, h = 320, left = 60, right = 20, top = 30, bottom = 40;
  const double pw = w - left - right, ph = h - top - bottom;
  double ymax = 1.0;
  for (const auto& t : trace) ymax = std::max(ymax, t.deviation);
  ymax = std::ceil(ymax * 1.1);
  const double steps = std::max<double>(1.0, trace.empty() ? 1.0 : trace.back().step);
  auto X = [&](double step) { return num(left + pw * step / steps); };
  auto Y = [&](double d) { return num(top + ph * (1.0 - d / ymax)); };
  std::ostringstream o;
  o << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << w << "\" height=\"" << h << "\">\n";
  o << "<rect width=\"100%\" height=\"100%\" fill=\"white\"/>\n";
  o << "<text x=\"" << left << "\" y=\"18\" font-family=\"sans-serif\" font-size=\"13\">deviation of C (px) per "
    << "time-step: push (blue), rotate (orange); M's diameter " << num(object_diameter) << " px</text>\n";
  o << "<line x1=\"" << left << "\" y1=\"" << top + ph << "\" x2=\"" << left + pw << "\" y2=\"" << top + ph
    << "\" stroke=\"black\"/>\n";
  o << "<line x1=\"" << left << "\" y1=\"" << top << "\" x2=\"" << left << "\" y2=\"" << top + ph
    << "\" stroke=\"black\"/>\n";
  for (int i = 0; i <= 5; ++i) {
    const double d = ymax * i / 5.0, s = steps * i / 5.0;
    o << "<text x=\"" << left - 6 << "\" y=\"" << Y(d) << "\" text-anchor=\"end\" font-size=\"11\" "
      << "font-family=\"sans-serif\">" << num(d) << "</text>\n";
    o << "<text x=\"" << X(s) << "\" y=\"" << top + ph + 16 << "\" text-anchor=\"middle\" font-size=\"11\" "
      << "font-family=\"sans-serif\">" << num(s, 0) << "</text>\n";
  }
  // One polyline per run of samples of the same measure.
  for (std::size_t i = 0; i < trace.size();) {
    const bool rot = trace[i].rotate;
    o << "<polyline fill=\"none\" stroke=\"" << (rot ? "#ff7f0e" : "#1f77b4") << "\" stroke-width=\"1\" points=\"";
    std::size_t j = i;
    for (; j < trace.size() && trace[j].rotate == rot; ++j)
      o << X(trace[j].step) << "," << Y(trace[j].deviation) << " ";
    o << "\"/>\n";
    i = j;
  }
  o << "</svg>\n";
  return o.str();
}

std::string report_markdown(const nlohmann::json& s) {
  auto v = [](const nlohmann::json& j, int decimals = 2) -> std::string {
    if (j.is_null()) return "–";
    if (j.is_number_float()) return num(j.get<double>(), decimals);
    if (j.is_number()) return std::to_string(j.get<long long>());
    if (j.is_boolean()) return j.get<bool>() ? "yes" : "no";
    return j.is_string() ? j.get<std::string>() : j.dump();
  };
  const double d = s.value("object_diameter", 1.0);
  auto pct = [&](const nlohmann::json& j) {
    return j.is_null() ? std::string("–") : num(100.0 * j.get<double>() / d) + "%";
  };
  std::ostringstream o;
  o << "# Run report: " << v(s["scenario"]) << ", " << v(s["robots"]) << " robots, seed " << v(s["seed"]) << "\n\n";
  o << "Completed: " << v(s["completed"]);
  if (!s["failure"].is_null()) o << " (" << v(s["failure"]) << ")";
  o << ". " << v(s["time_steps"]) << " time-steps (" << v(s["taxi_steps"]) << " taxiing), " << v(s["wall_seconds"])
    << " s wall, " << v(s["steps_per_second"], 1) << " steps/s.\n\n";
  o << "## Path\n\n| planner | segments | rotations | length px | cost | planning ms "
       "|\n|---|---:|---:|---:|---:|---:|\n";
  const auto& p = s["plan"];
  o << "| " << v(p["planner"]) << " | " << v(p["segments"]) << " | " << v(p["rotations"]) << " | " << v(p["length"], 1)
    << " | " << v(p["cost"], 1) << " | " << v(p["planning_ms"], 1) << " |\n\n";
  o << "## Deviation (px; % of M's diameter " << num(d)
    << ")\n\n| task | max | mean | std | max % |\n|---|---:|---:|---:|---:|\n";
  for (const char* k : {"push", "rotate"}) {
    const auto& x = s["deviation"][k];
    o << "| " << k << " | " << v(x["max"]) << " | " << v(x["mean"]) << " | " << v(x["std"]) << " | " << pct(x["max"])
      << " |\n";
  }
  o << "\nFinal error: " << v(s["final_error"]["position"]) << " px (" << pct(s["final_error"]["position"]) << "), "
    << v(s["final_error"]["angle_deg"]) << "°.\n\n";
  o << "## Behaviours (% of robot-steps, thesis Tables 2, 5, 7, 9, 11, 13)\n\n"
    << "|";
  for (Behavior b : kListedBehaviors) o << " " << to_string(b) << " |";
  o << "\n|";
  for (std::size_t i = 0; i < kListedBehaviors.size(); ++i) o << "---:|";
  o << "\n| ";
  for (Behavior b : kListedBehaviors) o << v(s["behavior_pct"][std::string(to_string(b))], 1) << " | ";
  o << "\n\n## Collisions while repositioning (thesis Tables 3, 4, 6, 8, 10, 12)\n\n| robot-robot | robot-M "
       "|\n|---:|---:|\n| "
    << v(s["collisions_reposition"]["robot_robot"]) << " | " << v(s["collisions_reposition"]["robot_object"])
    << " |\n\n";
  const auto& t = s["traffic"];
  o << "## Traffic (thesis Table 14)\n\nSerialized payload bytes written: robot–controller "
    << v(t["payload_bytes"]["robot_controller"]) << ", robot–physics " << v(t["payload_bytes"]["robot_physics"])
    << ", all topics " << v(t["payload_bytes"]["total"]) << ".\n";
  const auto& tm = t["thesis_model"];
  if (tm.is_object() && tm["per_behavior"].is_object()) {
    o << "\nThesis byte model (request 1, point 2, boolean 1, angle 1, task type 1), bytes per robot:\n\n"
      << "| behaviour | send | receive |\n|---|---:|---:|\n";
    for (const auto& [name, row] : tm["per_behavior"].items()) {
      o << "| " << name << " | " << v(row["send"], 1) << " | " << v(row["receive"], 1) << " |\n";
    }
    o << "\nPer time-step: " << v(tm["bytes_per_step_per_robot"]) << " bytes per robot, " << v(tm["bytes_per_step_all"])
      << " for all robots.\n";
  }
  if (t["rtps_bytes"].is_object()) {
    o << "On the wire (UDP capture): robot–controller " << v(t["rtps_bytes"]["robot_controller"]) << ", robot–physics "
      << v(t["rtps_bytes"]["robot_physics"]) << ", all frames " << v(t["rtps_bytes"]["all_frames"]) << ".\n";
  }
  return o.str();
}

}  // namespace rp::controller
