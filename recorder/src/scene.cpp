#include "rigorpush/recorder/scene.hpp"

#include "rigorpush/common/protocol.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>

namespace rp::recorder {

using nlohmann::json;

SceneStatic scene_static(const scenario::Scenario& s) {
  SceneStatic out;
  out.name = s.name;
  out.width = s.workspace.width;
  out.height = s.workspace.height;
  out.obstacles = s.obstacles;
  out.object = s.object.vertices;
  out.buffered_object = s.buffered_object();
  out.object_diameter = s.object_diameter();
  out.robot_diameter = s.robots.diameter;
  out.start = s.start;
  out.goal = s.goal;
  return out;
}

std::string behavior_color(std::uint8_t behavior) {
  // Tableau-like: parked grey, moving blues and purples, work warm colours.
  static constexpr std::array<const char*, 8> colors{"#9e9e9e", "#1f77b4", "#d62728", "#9467bd",
                                                     "#e377c2", "#ff7f0e", "#2ca02c", "#17becf"};
  return behavior < colors.size() ? colors[behavior] : "#000000";
}

namespace {

json fox_color(const std::string& hex, double alpha = 1.0) {
  auto channel = [&hex](int i) { return std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16) / 255.0; };
  return {{"r", channel(0)}, {"g", channel(1)}, {"b", channel(2)}, {"a", alpha}};
}

json fox_point(const geom::Vec2& p, double z = 0.0) {
  return {{"x", p.x() * kFoxgloveMetresPerPx}, {"y", p.y() * kFoxgloveMetresPerPx}, {"z", z}};
}

json fox_pose(const geom::Vec2& p, double z = 0.0) {
  return {{"position", fox_point(p, z)}, {"orientation", {{"x", 0}, {"y", 0}, {"z", 0}, {"w", 1}}}};
}

json fox_line(int type, const std::vector<geom::Vec2>& points, const std::string& color, double thickness_px,
              double alpha = 1.0) {
  json pts = json::array();
  for (const auto& p : points) pts.push_back(fox_point(p));
  return {{"type", type},          {"pose", fox_pose({0, 0})}, {"thickness", thickness_px * kFoxgloveMetresPerPx},
          {"scale_invariant", false}, {"points", pts},           {"color", fox_color(color, alpha)},
          {"colors", json::array()},  {"indices", json::array()}};
}

constexpr int kLineStrip = 0, kLineLoop = 1;

json fox_entity(const std::string& id, std::uint64_t time_ns, json body) {
  json e = {{"timestamp", {{"sec", time_ns / 1000000000u}, {"nsec", time_ns % 1000000000u}}},
            {"frame_id", "rp_world"},
            {"id", id},
            {"lifetime", {{"sec", 0}, {"nsec", 0}}},
            {"frame_locked", false},
            {"metadata", json::array()},
            {"arrows", json::array()},
            {"cubes", json::array()},
            {"spheres", json::array()},
            {"cylinders", json::array()},
            {"lines", json::array()},
            {"triangles", json::array()},
            {"texts", json::array()},
            {"models", json::array()}};
  e.update(body);
  return e;
}

json fox_still(const SceneStatic& s, std::uint64_t t) {
  json lines = json::array();
  lines.push_back(fox_line(kLineLoop, {{0, 0}, {s.width, 0}, {s.width, s.height}, {0, s.height}}, "#000000", 2));
  for (const auto& o : s.obstacles) lines.push_back(fox_line(kLineLoop, o, "#555555", 2));
  std::vector<geom::Vec2> path;
  for (const auto& p : s.plan) path.push_back(p.position());
  json plan = json::array();
  if (path.size() > 1) plan.push_back(fox_line(kLineStrip, path, "#2a9d3a", 1.5));
  return json::array({fox_entity("workspace", t, {{"lines", lines}}), fox_entity("path", t, {{"lines", plan}})});
}

}  // namespace

std::string foxglove_scene_update(const SceneStatic& s, const SceneFrame& f, std::uint64_t t) {
  json entities = fox_still(s, t);
  json object = json::array({fox_line(kLineLoop, geom::transform(s.object, f.object), "#1f4e9c", 2),
                             fox_line(kLineLoop, geom::transform(s.buffered_object, f.object), "#1f4e9c", 0.6, 0.5)});
  entities.push_back(fox_entity("object", t, {{"lines", object}}));
  const double d = s.robot_diameter * kFoxgloveMetresPerPx;
  json robots = json::array();
  for (const auto& r : f.robots) {
    robots.push_back({{"pose", fox_pose(r.position, d / 2)},
                      {"size", {{"x", d}, {"y", d}, {"z", d}}},
                      {"bottom_scale", 1},
                      {"top_scale", 1},
                      {"color", fox_color(r.lost ? "#000000" : behavior_color(r.behavior), r.lost ? 0.3 : 1.0)}});
  }
  entities.push_back(fox_entity("robots", t, {{"cylinders", robots}}));
  json targets = json::array();
  for (const auto& p : f.targets) {
    targets.push_back({{"pose", fox_pose(p.point, 0.0)},
                       {"size", {{"x", d / 2}, {"y", d / 2}, {"z", d / 2}}},
                       {"color", fox_color("#000000", 0.8)}});
  }
  entities.push_back(fox_entity("targets", t, {{"spheres", targets}}));
  return json{{"deletions", json::array()}, {"entities", entities}}.dump();
}

const std::string& foxglove_scene_update_schema() {
  static const std::string schema = [] {
    const json number = {{"type", "number"}};
    const json vec3 = {{"type", "object"}, {"properties", {{"x", number}, {"y", number}, {"z", number}}}};
    const json quat = {{"type", "object"}, {"properties", {{"x", number}, {"y", number}, {"z", number}, {"w", number}}}};
    const json pose = {{"type", "object"}, {"properties", {{"position", vec3}, {"orientation", quat}}}};
    const json color = {{"type", "object"}, {"properties", {{"r", number}, {"g", number}, {"b", number}, {"a", number}}}};
    const json time = {{"type", "object"},
                       {"properties", {{"sec", {{"type", "integer"}, {"minimum", 0}}}, {"nsec", {{"type", "integer"}, {"minimum", 0}}}}}};
    const json line = {{"type", "object"},
                       {"properties",
                        {{"type", {{"type", "integer"}, {"enum", {0, 1, 2}}}},
                         {"pose", pose},
                         {"thickness", number},
                         {"scale_invariant", {{"type", "boolean"}}},
                         {"points", {{"type", "array"}, {"items", vec3}}},
                         {"color", color},
                         {"colors", {{"type", "array"}, {"items", color}}},
                         {"indices", {{"type", "array"}, {"items", {{"type", "integer"}}}}}}}};
    const json sphere = {{"type", "object"}, {"properties", {{"pose", pose}, {"size", vec3}, {"color", color}}}};
    const json cylinder = {{"type", "object"},
                           {"properties",
                            {{"pose", pose}, {"size", vec3}, {"bottom_scale", number}, {"top_scale", number}, {"color", color}}}};
    const json any_array = {{"type", "array"}};
    const json entity = {{"type", "object"},
                         {"properties",
                          {{"timestamp", time},
                           {"frame_id", {{"type", "string"}}},
                           {"id", {{"type", "string"}}},
                           {"lifetime", time},
                           {"frame_locked", {{"type", "boolean"}}},
                           {"metadata", any_array},
                           {"arrows", any_array},
                           {"cubes", any_array},
                           {"spheres", {{"type", "array"}, {"items", sphere}}},
                           {"cylinders", {{"type", "array"}, {"items", cylinder}}},
                           {"lines", {{"type", "array"}, {"items", line}}},
                           {"triangles", any_array},
                           {"texts", any_array},
                           {"models", any_array}}}};
    const json deletion = {{"type", "object"},
                           {"properties", {{"timestamp", time}, {"type", {{"type", "integer"}}}, {"id", {{"type", "string"}}}}}};
    return json{{"$schema", "https://json-schema.org/draft/2020-12/schema"},
                {"title", "foxglove.SceneUpdate"},
                {"description", "An update to the entities displayed in a 3D scene"},
                {"type", "object"},
                {"properties",
                 {{"deletions", {{"type", "array"}, {"items", deletion}}}, {"entities", {{"type", "array"}, {"items", entity}}}}}}
        .dump();
  }();
  return schema;
}

namespace {

json points_json(const std::vector<geom::Vec2>& pts) {
  json a = json::array();
  for (const auto& p : pts) a.push_back({p.x(), p.y()});
  return a;
}

json pose_json(const geom::Pose& p) { return {p.x, p.y, p.theta}; }

}  // namespace

json view_static_json(const SceneStatic& s) {
  json obstacles = json::array(), plan = json::array(), behaviors = json::array();
  for (const auto& o : s.obstacles) obstacles.push_back(points_json(o));
  for (const auto& p : s.plan) plan.push_back(pose_json(p));
  for (std::uint8_t b = 0; b < static_cast<std::uint8_t>(Behavior::Count); ++b) {
    behaviors.push_back({{"name", std::string(to_string(static_cast<Behavior>(b)))}, {"color", behavior_color(b)}});
  }
  return {{"name", s.name},
          {"width", s.width},
          {"height", s.height},
          {"obstacles", obstacles},
          {"object", points_json(s.object)},
          {"buffered", points_json(s.buffered_object)},
          {"object_diameter", s.object_diameter},
          {"robot_diameter", s.robot_diameter},
          {"start", pose_json(s.start)},
          {"goal", pose_json(s.goal)},
          {"plan", plan},
          {"behaviors", behaviors}};
}

json view_frame_json(const SceneFrame& f) {
  json robots = json::array(), targets = json::array();
  // Rounded to 0.01 px: the page draws at most a few px per unit, and the
  // frames of a long run go to the browser by the thousand.
  auto r2 = [](double v) { return std::round(v * 100.0) / 100.0; };
  for (const auto& r : f.robots) robots.push_back({r.id, r2(r.position.x()), r2(r.position.y()), r.behavior, r.lost ? 1 : 0});
  for (const auto& t : f.targets) targets.push_back({t.type, r2(t.point.x()), r2(t.point.y())});
  return {{"step", f.step},
          {"object", {r2(f.object.x), r2(f.object.y), std::round(f.object.theta * 1e5) / 1e5}},
          {"robots", robots},
          {"targets", targets},
          {"deviation", std::round(f.deviation * 1000.0) / 1000.0},
          {"progress", std::round(f.progress * 1000.0) / 1000.0},
          {"task", f.task},
          {"tasks", f.tasks},
          {"phase", f.phase}};
}

void TargetBoard::set(std::uint16_t robot, std::vector<SceneTarget> targets) {
  for (auto& [id, t] : by_robot_) {
    if (id == robot) {
      t = std::move(targets);
      return;
    }
  }
  by_robot_.emplace_back(robot, std::move(targets));
}

std::vector<SceneTarget> TargetBoard::all() const {
  std::map<std::pair<std::uint8_t, std::pair<double, double>>, SceneTarget> distinct;
  for (const auto& [id, ts] : by_robot_) {
    for (const auto& t : ts) distinct.emplace(std::make_pair(t.type, std::make_pair(t.point.x(), t.point.y())), t);
  }
  std::vector<SceneTarget> out;
  for (const auto& [k, t] : distinct) out.push_back(t);
  return out;
}

}  // namespace rp::recorder

namespace rp::recorder {

void SceneTracker::on_plan(std::vector<geom::Pose> plan) {
  progress_ = std::make_unique<controller::PathProgress>(plan);
  still_.plan = std::move(plan);
}

void SceneTracker::on_status(std::uint8_t phase, std::uint16_t task, std::uint16_t tasks) {
  phase_ = phase;
  task_ = task;
  tasks_ = tasks;
}

SceneFrame SceneTracker::on_world(SceneFrame f) {
  if (progress_) {
    f.progress = progress_->update(f.object.position());
    f.deviation = progress_->distance();
  }
  f.targets = targets_.all();
  f.phase = phase_;
  f.task = task_;
  f.tasks = tasks_;
  last_ = f;
  return f;
}

std::optional<SceneFrame> SceneTracker::last_frame() const {
  if (!last_) return std::nullopt;
  SceneFrame f = *last_;
  f.phase = phase_;
  f.task = task_;
  f.tasks = tasks_;
  return f;
}

}  // namespace rp::recorder
