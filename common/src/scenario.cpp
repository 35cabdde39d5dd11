#include "rigorpush/common/scenario.hpp"

#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/reachability.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <fstream>
#include <functional>
#include <map>
#include <set>
#include <sstream>

namespace rp::scenario {

ScenarioError::ScenarioError(std::string file, std::string field, std::string problem)
    : std::runtime_error(file + ": " + field + ": " + problem),
      file_(std::move(file)),
      field_(std::move(field)),
      problem_(std::move(problem)) {}

double Scenario::object_diameter() const { return 2.0 * geom::smallest_enclosing_circle(object.vertices).radius; }

double Scenario::slide_force() const { return object.floor_friction * object.mass * physics.gravity; }

double Scenario::buffer() const { return planner.buffer >= 0.0 ? planner.buffer : 3.0 * robots.diameter; }

double Scenario::rest_distance() const {
  return controller.rest_distance >= 0.0 ? controller.rest_distance : 2.5 * robots.diameter;
}

double Scenario::push_obliquity() const {
  if (planner.push_obliquity >= 0.0) return planner.push_obliquity;
  // The friction cone of the robot-object contact: a push this far off the
  // edge's normal does not slide the pusher along the edge.
  return std::atan(object.contact_friction);
}

PushRule Scenario::push_rule() const {
  // One adjuster a side must slide M sideways: MAX_FORCE cos φ > μ·m·g. An
  // M no single robot can slide at all leaves the adjusters' edges free
  // (the team's size decides; a team too weak to push is refused at the
  // start).
  const double ratio = slide_force() / robots.max_force;
  const bool off = planner.push_obliquity >= geom::kPi - 1e-9 || ratio >= 1.0;
  return PushRule{object.vertices, robots.diameter, push_obliquity(), 2.0 * controller.push_end_tolerance,
                  off ? 0.0 : ratio};
}

geom::Polygon Scenario::buffered_object() const {
  const double b = buffer();
  if (b <= 0.0) return object.vertices;
  return geom::minkowski_sum(object.vertices, geom::square(b));
}

bool object_pose_free(const Scenario& s, const geom::Polygon& shape, const geom::Pose& pose) {
  const geom::Polygon placed = geom::transform(shape, pose);
  for (const geom::Vec2& v : placed) {
    if (v.x() < 0.0 || v.y() < 0.0 || v.x() > s.workspace.width || v.y() > s.workspace.height) return false;
  }
  for (const geom::Polygon& o : s.obstacles) {
    if (geom::convex_overlap(placed, o)) return false;
  }
  return true;
}

namespace {

std::string fmt_num(double v) {
  std::ostringstream os;
  os << v;
  return os.str();
}

// Walks the YAML tree keeping the dotted path of the node being read, so
// every error names its field exactly as the file spells it.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  [[noreturn]] void fail(const std::string& field, const std::string& problem) const {
    throw ScenarioError(file_, field, problem);
  }

  void expect_map(const YAML::Node& n, const std::string& field) const {
    if (!n || !n.IsMap()) fail(field, "must be a mapping");
  }

  void check_keys(const YAML::Node& n, const std::string& field, const std::set<std::string>& allowed) const {
    for (const auto& kv : n) {
      // A complex key ("? - [..]") is valid YAML but names nothing (found by
      // fuzz_scenario: as<std::string>() threw past every ScenarioError).
      if (!kv.first.IsScalar()) {
        fail(field.empty() ? "(top level)" : field,
             "line " + std::to_string(kv.first.Mark().line + 1) + ": a key must be a plain name");
      }
      const std::string key = kv.first.as<std::string>();
      if (!allowed.count(key)) {
        std::string list;
        for (const auto& a : allowed) list += (list.empty() ? "" : ", ") + a;
        fail(join(field, key), "unknown key (allowed: " + list + ")");
      }
    }
  }

  static std::string join(const std::string& a, const std::string& b) { return a.empty() ? b : a + "." + b; }

  YAML::Node require(const YAML::Node& n, const std::string& field, const std::string& key) const {
    const YAML::Node c = n[key];
    if (!c || c.IsNull()) fail(join(field, key), "missing required key");
    return c;
  }

  double number(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(field, "must be a number");
    double v = 0.0;
    try {
      v = n.as<double>();
    } catch (const YAML::Exception&) {
      fail(field, "must be a number, got '" + n.Scalar() + "'");
    }
    if (!std::isfinite(v)) fail(field, "must be finite, got '" + n.Scalar() + "'");
    return v;
  }

  double positive(const YAML::Node& n, const std::string& field) const {
    const double v = number(n, field);
    if (v <= 0.0) fail(field, "must be positive, got " + fmt_num(v));
    return v;
  }

  double non_negative(const YAML::Node& n, const std::string& field) const {
    const double v = number(n, field);
    if (v < 0.0) fail(field, "must not be negative, got " + fmt_num(v));
    return v;
  }

  int integer(const YAML::Node& n, const std::string& field, int min_value) const {
    const double v = number(n, field);
    if (v != std::floor(v) || std::abs(v) > 1e9) fail(field, "must be an integer, got " + fmt_num(v));
    if (v < min_value) fail(field, "must be at least " + std::to_string(min_value) + ", got " + fmt_num(v));
    return static_cast<int>(v);
  }

  bool boolean(const YAML::Node& n, const std::string& field) const {
    if (n.IsScalar()) {
      if (n.Scalar() == "true") return true;
      if (n.Scalar() == "false") return false;
    }
    fail(field, "must be true or false");
  }

  std::string string(const YAML::Node& n, const std::string& field) const {
    if (!n.IsScalar()) fail(field, "must be a string");
    return n.Scalar();
  }

  geom::Vec2 point(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence() || n.size() != 2) fail(field, "must be a point [x, y]");
    return {number(n[0], field + "[0]"), number(n[1], field + "[1]")};
  }

  geom::Vec2 xy(const YAML::Node& n, const std::string& field) const {
    expect_map(n, field);
    check_keys(n, field, {"x", "y"});
    return {number(require(n, field, "x"), join(field, "x")), number(require(n, field, "y"), join(field, "y"))};
  }

  geom::Pose pose(const YAML::Node& n, const std::string& field) const {
    expect_map(n, field);
    check_keys(n, field, {"x", "y", "theta"});
    geom::Pose p;
    p.x = number(require(n, field, "x"), join(field, "x"));
    p.y = number(require(n, field, "y"), join(field, "y"));
    p.theta = geom::deg_to_rad(number(require(n, field, "theta"), join(field, "theta")));
    return p;
  }

  geom::Polygon convex_polygon(const YAML::Node& n, const std::string& field) const {
    if (!n.IsSequence()) fail(field, "must be a list of points [[x, y], ...]");
    geom::Polygon poly;
    for (std::size_t i = 0; i < n.size(); ++i) poly.push_back(point(n[i], field + "[" + std::to_string(i) + "]"));
    if (poly.size() < 3) fail(field, "a polygon needs at least 3 vertices, got " + std::to_string(poly.size()));
    if (!geom::is_simple(poly)) fail(field, "polygon is self-intersecting or repeats a vertex");
    if (geom::signed_area(poly) <= 0.0)
      fail(field, "polygon is clockwise or degenerate; list its vertices counter-clockwise");
    if (!geom::is_convex_ccw(poly)) fail(field, "polygon is not convex");
    return poly;
  }

  // Reads an optional key into `out` through `read` if present.
  template <typename T, typename F>
  void optional(const YAML::Node& n, const std::string& field, const std::string& key, T& out, F read) const {
    const YAML::Node c = n[key];
    if (!c) return;
    if (c.IsNull()) fail(join(field, key), "has no value");
    out = read(c, join(field, key));
  }

 private:
  std::string file_;
};

void validate_geometry(const Scenario& s, const Reader& r) {
  const double w = s.workspace.width, h = s.workspace.height;
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    for (const auto& v : s.obstacles[i]) {
      if (v.x() < 0.0 || v.y() < 0.0 || v.x() > w || v.y() > h) {
        r.fail("obstacles[" + std::to_string(i) + "]",
               "vertex (" + fmt_num(v.x()) + ", " + fmt_num(v.y()) + ") lies outside the workspace");
      }
    }
  }
  const geom::Vec2 c = geom::centroid(s.object.vertices);
  const double diameter = s.object_diameter();
  if (c.norm() > 1e-3 * std::max(1.0, diameter)) {
    r.fail("object.vertices", "centroid is at (" + fmt_num(c.x()) + ", " + fmt_num(c.y()) +
                                  "), not at the origin; give M relative to its centre C");
  }
  auto check_pose = [&](const geom::Pose& p, const std::string& field) {
    const geom::Polygon placed = geom::transform(s.object.vertices, p);
    for (const auto& v : placed) {
      if (v.x() < 0.0 || v.y() < 0.0 || v.x() > w || v.y() > h) {
        r.fail(field, "M at this pose reaches outside the workspace");
      }
    }
    for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
      if (geom::convex_overlap(placed, s.obstacles[i])) {
        r.fail(field, "M at this pose collides with obstacles[" + std::to_string(i) + "]");
      }
    }
  };
  check_pose(s.start, "start");
  check_pose(s.goal, "goal");
  const geom::Vec2 e = s.robots.entrance;
  const double rr = s.robots.diameter / 2.0;
  if (e.x() < rr || e.y() < rr || e.x() > w - rr || e.y() > h - rr) {
    r.fail("robots.entrance", "a robot at the entrance would reach outside the workspace");
  }
  for (std::size_t i = 0; i < s.obstacles.size(); ++i) {
    if (geom::point_in_convex(e, s.obstacles[i]) || geom::distance_point_boundary(e, s.obstacles[i]) < rr) {
      r.fail("robots.entrance", "a robot at the entrance would overlap obstacles[" + std::to_string(i) + "]");
    }
  }
  const geom::Polygon m_start = geom::transform(s.object.vertices, s.start);
  if (geom::point_in_convex(e, m_start) || geom::distance_point_boundary(e, m_start) < rr) {
    r.fail("robots.entrance", "a robot at the entrance would overlap M at its start pose");
  }
  const ReachQuery reach{w, h, s.obstacles, m_start, e, s.robots.diameter};
  if (reach_cells(reach) > kMaxReachCells) {
    r.fail("robots.diameter", fmt_num(s.robots.diameter) + " px is too small for a " + fmt_num(w) + " x " + fmt_num(h) +
                                  " px workspace: checking that robots reach M would take more than " +
                                  fmt_num(kMaxReachCells) + " cells");
  }
  if (!robots_reach_object(reach)) {
    r.fail("robots.entrance", "no way for a " + fmt_num(s.robots.diameter) +
                                  "-px robot from the entrance to M at its start pose (walled in by the obstacles)");
  }
}

// name: letters, digits, _ and -.
void parse_name(const YAML::Node& root, const Reader& r, Scenario& s) {
  s.name = r.string(r.require(root, "", "name"), "name");
  if (s.name.empty()) r.fail("name", "must not be empty");
  for (char ch : s.name) {
    if (!(std::isalnum(static_cast<unsigned char>(ch)) || ch == '_' || ch == '-')) {
      r.fail("name", "may only contain letters, digits, '_' and '-'");
    }
  }
}

// workspace: {width, height}; obstacles: a list of convex polygons.
void parse_workspace(const YAML::Node& root, const Reader& r, Scenario& s) {
  const YAML::Node ws = r.require(root, "", "workspace");
  r.expect_map(ws, "workspace");
  r.check_keys(ws, "workspace", {"width", "height"});
  s.workspace.width = r.positive(r.require(ws, "workspace", "width"), "workspace.width");
  s.workspace.height = r.positive(r.require(ws, "workspace", "height"), "workspace.height");
  for (const auto& [side, v] : {std::pair{"workspace.width", s.workspace.width}, {"workspace.height", s.workspace.height}}) {
    if (v > kMaxWorkspaceSide) r.fail(side, "must be at most " + fmt_num(kMaxWorkspaceSide) + " px, got " + fmt_num(v));
  }

  const YAML::Node obs = root["obstacles"];
  if (!obs) r.fail("obstacles", "missing required key (use [] for none)");
  if (!obs.IsSequence()) r.fail("obstacles", "must be a list of polygons");
  for (std::size_t i = 0; i < obs.size(); ++i) {
    s.obstacles.push_back(r.convex_polygon(obs[i], "obstacles[" + std::to_string(i) + "]"));
  }
}

// object: its convex vertices and optional physical properties.
void parse_object(const YAML::Node& root, const Reader& r, Scenario& s) {
  auto pos = [&](const YAML::Node& n, const std::string& f) { return r.positive(n, f); };
  auto nonneg = [&](const YAML::Node& n, const std::string& f) { return r.non_negative(n, f); };
  const YAML::Node obj = r.require(root, "", "object");
  r.expect_map(obj, "object");
  r.check_keys(obj, "object", {"vertices", "mass", "floor_friction", "contact_friction", "restitution"});
  s.object.vertices = r.convex_polygon(r.require(obj, "object", "vertices"), "object.vertices");
  r.optional(obj, "object", "mass", s.object.mass, pos);
  r.optional(obj, "object", "floor_friction", s.object.floor_friction, nonneg);
  r.optional(obj, "object", "contact_friction", s.object.contact_friction, nonneg);
  r.optional(obj, "object", "restitution", s.object.restitution, [&](const YAML::Node& n, const std::string& f) {
    const double v = r.non_negative(n, f);
    if (v > 1.0) r.fail(f, "must be between 0 and 1, got " + fmt_num(v));
    return v;
  });
}

// robots: count, diameter, entrance and optional properties.
void parse_robots(const YAML::Node& root, const Reader& r, Scenario& s) {
  auto pos = [&](const YAML::Node& n, const std::string& f) { return r.positive(n, f); };
  auto nonneg = [&](const YAML::Node& n, const std::string& f) { return r.non_negative(n, f); };
  const YAML::Node rob = r.require(root, "", "robots");
  r.expect_map(rob, "robots");
  r.check_keys(rob, "robots",
               {"count", "diameter", "entrance", "mass", "max_speed", "max_force", "boost_factor", "spin_rate",
                "linear_damping", "force_noise"});
  s.robots.count = r.integer(r.require(rob, "robots", "count"), "robots.count", 2);
  if (s.robots.count > kMaxRobots) {
    r.fail("robots.count", "at most " + std::to_string(kMaxRobots) + " robots are supported");
  }
  s.robots.diameter = r.positive(r.require(rob, "robots", "diameter"), "robots.diameter");
  s.robots.entrance = r.xy(r.require(rob, "robots", "entrance"), "robots.entrance");
  r.optional(rob, "robots", "mass", s.robots.mass, pos);
  r.optional(rob, "robots", "max_speed", s.robots.max_speed, pos);
  r.optional(rob, "robots", "max_force", s.robots.max_force, pos);
  r.optional(rob, "robots", "boost_factor", s.robots.boost_factor, [&](const YAML::Node& n, const std::string& f) {
    const double v = r.positive(n, f);
    if (v < 1.0) r.fail(f, "must be at least 1, got " + fmt_num(v));
    return v;
  });
  r.optional(rob, "robots", "spin_rate", s.robots.spin_rate, nonneg);
  r.optional(rob, "robots", "linear_damping", s.robots.linear_damping, nonneg);
  r.optional(rob, "robots", "force_noise", s.robots.force_noise, [&](const YAML::Node& n, const std::string& f) {
    const double v = r.non_negative(n, f);
    if (v > RobotSpec::kMaxForceNoise) {
      r.fail(f, "must be within [0, " + fmt_num(RobotSpec::kMaxForceNoise) + "] (a share of the commanded force), got " +
                    fmt_num(v));
    }
    return v;
  });
}

// sensing (optional): the camera's noise. A camera that errs by more than a
// robot's diameter cannot tell the robots apart, so that is the bound.
void parse_sensing(const YAML::Node& root, const Reader& r, Scenario& s) {
  const YAML::Node se = root["sensing"];
  if (!se) return;
  r.expect_map(se, "sensing");
  r.check_keys(se, "sensing", {"position_noise", "heading_noise", "filter"});
  r.optional(se, "sensing", "position_noise", s.sensing.position_noise, [&](const YAML::Node& n, const std::string& f) {
    const double v = r.non_negative(n, f);
    if (v > s.robots.diameter) {
      r.fail(f, "must be at most a robot diameter (" + fmt_num(s.robots.diameter) + " px), got " + fmt_num(v));
    }
    return v;
  });
  r.optional(se, "sensing", "heading_noise", s.sensing.heading_noise, [&](const YAML::Node& n, const std::string& f) {
    const double v = r.non_negative(n, f);
    if (v > geom::rad_to_deg(SensingSpec::kMaxHeadingNoise)) {
      r.fail(f, "must be within [0, " + fmt_num(geom::rad_to_deg(SensingSpec::kMaxHeadingNoise)) + "] degrees, got " +
                    fmt_num(v));
    }
    return geom::deg_to_rad(v);
  });
  r.optional(se, "sensing", "filter", s.sensing.filter, [&](const YAML::Node& n, const std::string& f) {
    return r.boolean(n, f);
  });
}

// planner: grid spacing, angle step and the optional rest.
void parse_planner(const YAML::Node& root, const Reader& r, Scenario& s) {
  auto nonneg = [&](const YAML::Node& n, const std::string& f) { return r.non_negative(n, f); };
  const YAML::Node pl = r.require(root, "", "planner");
  r.expect_map(pl, "planner");
  r.check_keys(pl, "planner", {"grid_spacing", "angle_step", "rotation_cost", "buffer", "algorithm", "push_obliquity"});
  s.planner.grid_spacing = r.positive(r.require(pl, "planner", "grid_spacing"), "planner.grid_spacing");
  const double step_deg = r.positive(r.require(pl, "planner", "angle_step"), "planner.angle_step");
  const double layers = 360.0 / step_deg;
  if (std::abs(layers - std::round(layers)) > 1e-9 || step_deg > 360.0) {
    r.fail("planner.angle_step", "must divide 360 degrees into whole layers, got " + fmt_num(step_deg));
  }
  s.planner.angle_step = geom::deg_to_rad(step_deg);
  r.optional(pl, "planner", "rotation_cost", s.planner.rotation_cost, [&](const YAML::Node& n, const std::string& f) {
    const double v = r.positive(n, f);
    if (v < PlannerSpec::kMinRotationCost || v > PlannerSpec::kMaxRotationCost) {
      r.fail(f, "must be within [" + fmt_num(PlannerSpec::kMinRotationCost) + ", " +
                    fmt_num(PlannerSpec::kMaxRotationCost) + "] (a grid step costs 1), got " + fmt_num(v));
    }
    return v;
  });
  r.optional(pl, "planner", "buffer", s.planner.buffer, nonneg);
  r.optional(pl, "planner", "push_obliquity", s.planner.push_obliquity, [&](const YAML::Node& n, const std::string& f) {
    const double v = r.non_negative(n, f);
    if (v > 180.0) r.fail(f, "must be within [0, 180] degrees, got " + fmt_num(v));
    return geom::deg_to_rad(v);
  });
  r.optional(pl, "planner", "algorithm", s.planner.algorithm, [&](const YAML::Node& n, const std::string& f) {
    std::string name = r.string(n, f);
    if (std::find(kPlannerNames.begin(), kPlannerNames.end(), name) == kPlannerNames.end()) {
      r.fail(f, "unknown planner '" + name + "' (known: " + planner_name_list() + ")");
    }
    return name;
  });
}

// physics (optional).
void parse_physics(const YAML::Node& root, const Reader& r, Scenario& s) {
  auto pos = [&](const YAML::Node& n, const std::string& f) { return r.positive(n, f); };
  if (const YAML::Node ph = root["physics"]) {
    r.expect_map(ph, "physics");
    r.check_keys(ph, "physics", {"px_per_metre", "gravity", "velocity_iterations", "position_iterations"});
    r.optional(ph, "physics", "px_per_metre", s.physics.px_per_metre, pos);
    r.optional(ph, "physics", "gravity", s.physics.gravity, pos);
    auto iters = [&](const YAML::Node& n, const std::string& f) { return r.integer(n, f, 1); };
    r.optional(ph, "physics", "velocity_iterations", s.physics.velocity_iterations, iters);
    r.optional(ph, "physics", "position_iterations", s.physics.position_iterations, iters);
  }
}

// controller (optional).
void parse_controller(const YAML::Node& root, const Reader& r, Scenario& s) {
  auto pos = [&](const YAML::Node& n, const std::string& f) { return r.positive(n, f); };
  if (const YAML::Node co = root["controller"]) {
    r.expect_map(co, "controller");
    r.check_keys(co, "controller",
                 {"align_epsilon", "orient_epsilon", "rotation_recentre", "rotation_gamma", "rest_distance",
                  "push_end_tolerance", "angle_tolerance", "ready_timeout_steps", "max_steps", "stall_steps"});
    auto deg = [&](const YAML::Node& n, const std::string& f) { return geom::deg_to_rad(r.positive(n, f)); };
    r.optional(co, "controller", "align_epsilon", s.controller.align_epsilon, pos);
    r.optional(co, "controller", "orient_epsilon", s.controller.orient_epsilon, deg);
    r.optional(co, "controller", "rotation_recentre", s.controller.rotation_recentre, pos);
    r.optional(co, "controller", "rotation_gamma", s.controller.rotation_gamma,
               [&](const YAML::Node& n, const std::string& f) {
                 const double v = r.positive(n, f);
                 if (v >= 90.0) r.fail(f, "must be below 90 degrees, got " + fmt_num(v));
                 return geom::deg_to_rad(v);
               });
    r.optional(co, "controller", "rest_distance", s.controller.rest_distance, pos);
    r.optional(co, "controller", "push_end_tolerance", s.controller.push_end_tolerance, pos);
    r.optional(co, "controller", "angle_tolerance", s.controller.angle_tolerance, deg);
    auto steps = [&](const YAML::Node& n, const std::string& f) { return r.integer(n, f, 1); };
    r.optional(co, "controller", "ready_timeout_steps", s.controller.ready_timeout_steps, steps);
    r.optional(co, "controller", "max_steps", s.controller.max_steps, steps);
    r.optional(co, "controller", "stall_steps", s.controller.stall_steps, steps);
  }
}

}  // namespace

Scenario parse_scenario(const std::string& text, const std::string& file) {
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::ParserException& e) {
    throw ScenarioError(file, "line " + std::to_string(e.mark.line + 1), "YAML syntax error: " + e.msg);
  }
  const Reader r(file);
  if (!root || !root.IsMap()) r.fail("(top level)", "must be a mapping of the scenario keys");
  r.check_keys(
      root, "",
      {"name", "workspace", "obstacles", "object", "start", "goal", "robots", "planner", "physics", "controller", "sensing"});

  Scenario s;
  s.file = file;
  parse_name(root, r, s);
  parse_workspace(root, r, s);
  parse_object(root, r, s);
  s.start = r.pose(r.require(root, "", "start"), "start");
  s.goal = r.pose(r.require(root, "", "goal"), "goal");
  parse_robots(root, r, s);
  parse_planner(root, r, s);
  parse_physics(root, r, s);
  parse_controller(root, r, s);
  parse_sensing(root, r, s);
  validate_geometry(s, r);
  return s;
}

Scenario load_scenario(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw ScenarioError(path, "(file)", "cannot be opened");
  std::stringstream buf;
  buf << in.rdbuf();
  return parse_scenario(buf.str(), path);
}

void override_robot_count(Scenario& s, int count) {
  // Two: a pusher and an adjuster, which switch specialties where the work
  // needs it (role_switch.hpp); a couple needs two robots.
  if (count < 2)
    throw ScenarioError(s.file, "--robots", "must be at least 2 (a pusher and an adjuster), got " + std::to_string(count));
  if (count > kMaxRobots) {
    throw ScenarioError(s.file, "--robots", "at most " + std::to_string(kMaxRobots) + " robots are supported");
  }
  s.robots.count = count;
}

}  // namespace rp::scenario
