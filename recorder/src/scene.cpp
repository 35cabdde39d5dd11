#include "rigorpush/recorder/scene.hpp"

#include "rigorpush/common/protocol.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <fmt/format.h>

#include <iterator>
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

// foxglove.SceneUpdate written as text: one per world sample, so built
// without a JSON tree (which took a tenth of the recorder's CPU).
constexpr int kLineStrip = 0, kLineLoop = 1;

void put_color(std::string& out, const std::string& hex, double alpha) {
  auto channel = [&hex](int i) { return std::stoi(hex.substr(1 + 2 * i, 2), nullptr, 16) / 255.0; };
  fmt::format_to(std::back_inserter(out), R"({{"r":{},"g":{},"b":{},"a":{}}})", channel(0), channel(1), channel(2), alpha);
}

void put_point(std::string& out, const geom::Vec2& p, double z = 0.0) {
  fmt::format_to(std::back_inserter(out), R"({{"x":{},"y":{},"z":{}}})", p.x() * kFoxgloveMetresPerPx,
                 p.y() * kFoxgloveMetresPerPx, z);
}

void put_pose(std::string& out, const geom::Vec2& p, double z = 0.0) {
  out += R"({"position":)";
  put_point(out, p, z);
  out += R"(,"orientation":{"x":0,"y":0,"z":0,"w":1}})";
}

void put_line(std::string& out, int type, const std::vector<geom::Vec2>& points, const std::string& color,
              double thickness_px, double alpha = 1.0) {
  if (out.back() == '}') out += ',';
  fmt::format_to(std::back_inserter(out), R"({{"type":{},"pose":)", type);
  put_pose(out, {0, 0});
  fmt::format_to(std::back_inserter(out), R"(,"thickness":{},"scale_invariant":false,"points":[)",
                 thickness_px * kFoxgloveMetresPerPx);
  for (std::size_t i = 0; i < points.size(); ++i) {
    if (i > 0) out += ',';
    put_point(out, points[i]);
  }
  out += R"(],"color":)";
  put_color(out, color, alpha);
  out += R"(,"colors":[],"indices":[]})";
}

// One entity: `field` ("lines", "cylinders", "spheres") holds `items` (JSON
// objects, comma-separated), every other primitive list empty.
void put_entity(std::string& out, const char* id, std::uint64_t t, const std::string& field, const std::string& items) {
  if (out.back() == '}') out += ',';
  fmt::format_to(std::back_inserter(out),
                 R"({{"timestamp":{{"sec":{},"nsec":{}}},"frame_id":"rp_world","id":"{}","lifetime":{{"sec":0,"nsec":0}},)"
                 R"("frame_locked":false,"metadata":[])",
                 t / 1000000000u, t % 1000000000u, id);
  for (const char* f : {"arrows", "cubes", "spheres", "cylinders", "lines", "triangles", "texts", "models"}) {
    fmt::format_to(std::back_inserter(out), R"(,"{}":[{}])", f, f == field ? items : std::string());
  }
  out += '}';
}

}  // namespace

FoxgloveScene::FoxgloveScene(const SceneStatic& s) : still_(s) {
  workspace_ = "{";
  put_line(workspace_, kLineLoop, {{0, 0}, {s.width, 0}, {s.width, s.height}, {0, s.height}}, "#000000", 2);
  for (const auto& o : s.obstacles) put_line(workspace_, kLineLoop, o, "#555555", 2);
  workspace_.erase(0, 1);
  std::vector<geom::Vec2> path;
  for (const auto& p : s.plan) path.push_back(p.position());
  if (path.size() > 1) {
    path_ = "{";
    put_line(path_, kLineStrip, path, "#2a9d3a", 1.5);
    path_.erase(0, 1);
  }
}

std::string FoxgloveScene::update(const SceneFrame& f, std::uint64_t t) const {
  std::string out = R"({"deletions":[],"entities":[)";
  out.reserve(4096 + 256 * f.robots.size());
  put_entity(out, "workspace", t, "lines", workspace_);
  put_entity(out, "path", t, "lines", path_);
  std::string items = "{";
  put_line(items, kLineLoop, geom::transform(still_.object, f.object), "#1f4e9c", 2);
  put_line(items, kLineLoop, geom::transform(still_.buffered_object, f.object), "#1f4e9c", 0.6, 0.5);
  put_entity(out, "object", t, "lines", items.substr(1));
  const double d = still_.robot_diameter * kFoxgloveMetresPerPx;
  items.clear();
  for (const auto& r : f.robots) {
    if (!items.empty()) items += ',';
    items += R"({"pose":)";
    put_pose(items, r.position, d / 2);
    fmt::format_to(std::back_inserter(items), R"(,"size":{{"x":{},"y":{},"z":{}}},"bottom_scale":1,"top_scale":1,"color":)", d, d, d);
    put_color(items, r.lost ? "#000000" : behavior_color(r.behavior), r.lost ? 0.3 : 1.0);
    items += '}';
  }
  put_entity(out, "robots", t, "cylinders", items);
  items.clear();
  for (const auto& p : f.targets) {
    if (!items.empty()) items += ',';
    items += R"({"pose":)";
    put_pose(items, p.point);
    fmt::format_to(std::back_inserter(items), R"(,"size":{{"x":{},"y":{},"z":{}}},"color":)", d / 2, d / 2, d / 2);
    put_color(items, "#000000", 0.8);
    items += '}';
  }
  put_entity(out, "targets", t, "spheres", items);
  out += "]}";
  return out;
}

std::string foxglove_scene_update(const SceneStatic& s, const SceneFrame& f, std::uint64_t t) {
  return FoxgloveScene(s).update(f, t);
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
