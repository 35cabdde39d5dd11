#include "rigorpush/tools/scenario_gen.hpp"

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/planner/planner.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>

namespace rp::tools {

using geom::Polygon;
using geom::Vec2;

std::uint64_t Rng::next() {
  // SplitMix64: fixed by the seed on every platform.
  std::uint64_t z = (state_ += 0x9E3779B97F4A7C15ull);
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

double Rng::uniform(double a, double b) { return a + (b - a) * static_cast<double>(next() >> 11) * 0x1.0p-53; }

int Rng::integer(int a, int b) {
  return a + static_cast<int>(next() % static_cast<std::uint64_t>(b - a + 1));
}

const std::vector<Family>& all_families() {
  static const std::vector<Family> f{Family::kRectangle,      Family::kBar,  Family::kAcuteTriangle,
                                     Family::kRightTriangle,  Family::kObtuseTriangle, Family::kNgon,
                                     Family::kHull,           Family::kTrapezoid};
  return f;
}

const char* family_name(Family f) {
  switch (f) {
    case Family::kRectangle: return "rectangle";
    case Family::kBar: return "bar";
    case Family::kAcuteTriangle: return "acute_triangle";
    case Family::kRightTriangle: return "right_triangle";
    case Family::kObtuseTriangle: return "obtuse_triangle";
    case Family::kNgon: return "ngon";
    case Family::kHull: return "hull";
    case Family::kTrapezoid: return "trapezoid";
  }
  return "unknown";
}

std::optional<std::vector<Family>> parse_family(const std::string& name) {
  if (name == "triangle") return std::vector<Family>{Family::kAcuteTriangle, Family::kRightTriangle, Family::kObtuseTriangle};
  for (Family f : all_families()) {
    if (name == family_name(f)) return std::vector<Family>{f};
  }
  return std::nullopt;
}

namespace {

constexpr double kGrid = 10.0;       // px, the grid spacing of every generated scenario
constexpr double kAngleStep = 10.0;  // degrees
constexpr double kRobotDiameter = 10.0;

double round_to(double v, double step) { return std::round(v / step) * step; }

// Scales to the wanted enclosing diameter and moves the centroid to the
// origin, CCW.
Polygon normalise(Polygon p, double diameter) {
  p = geom::convex_hull(p);
  const geom::Circle c = geom::smallest_enclosing_circle(p);
  for (Vec2& v : p) v = (v - c.center) * (0.5 * diameter / c.radius);
  const Vec2 g = geom::centroid(p);
  for (Vec2& v : p) v = Vec2{std::round((v - g).x() * 100.0) / 100.0, std::round((v - g).y() * 100.0) / 100.0};
  return p;
}

Polygon triangle(Rng& rng, Family f) {
  double a = 0, b = 0;  // two angles, degrees; the third is 180 - a - b
  if (f == Family::kRightTriangle) {
    a = 90.0;
    b = rng.uniform(20.0, 70.0);
  } else if (f == Family::kObtuseTriangle) {
    a = rng.uniform(100.0, 140.0);
    b = rng.uniform(15.0, 180.0 - a - 15.0);
  } else {
    do {
      a = rng.uniform(35.0, 85.0);
      b = rng.uniform(35.0, 85.0);
    } while (180.0 - a - b >= 85.0 || 180.0 - a - b <= 35.0);
  }
  // Side AB along x, A at the origin; C from the angles at A and B.
  const double ra = geom::deg_to_rad(a), rb = geom::deg_to_rad(b);
  const double ac = std::sin(rb) / std::sin(ra + rb);  // law of sines with AB = 1
  return {Vec2{0, 0}, Vec2{1, 0}, Vec2{ac * std::cos(ra), ac * std::sin(ra)}};
}

Polygon shape_of(Family f, Rng& rng) {
  switch (f) {
    case Family::kRectangle:
    case Family::kBar: {
      const double aspect = f == Family::kBar ? rng.uniform(3.5, 6.0) : rng.uniform(1.0, 2.5);
      return {Vec2{-aspect, -1}, Vec2{aspect, -1}, Vec2{aspect, 1}, Vec2{-aspect, 1}};
    }
    case Family::kTrapezoid: {
      const double top = rng.uniform(0.3, 0.8), h = rng.uniform(0.35, 0.9), shift = rng.uniform(-0.2, 0.2);
      return {Vec2{-1, 0}, Vec2{1, 0}, Vec2{shift + top, h}, Vec2{shift - top, h}};
    }
    case Family::kNgon: {
      const int n = rng.integer(5, 12);
      std::vector<double> angles;
      for (int i = 0; i < n; ++i) angles.push_back(rng.uniform(0.0, 2 * geom::kPi));
      std::sort(angles.begin(), angles.end());
      Polygon p;
      for (double t : angles) p.push_back(Vec2{std::cos(t), std::sin(t)} * rng.uniform(0.85, 1.0));
      return p;
    }
    case Family::kHull: {
      const double sx = rng.uniform(0.5, 1.0);
      Polygon p;
      const int n = rng.integer(8, 20);
      for (int i = 0; i < n; ++i) p.push_back(Vec2{rng.uniform(-sx, sx), rng.uniform(-1.0, 1.0)});
      return p;
    }
    default:
      return triangle(rng, f);
  }
}

// Drops vertices closer than half a robot diameter to the previous one, so a
// random hull has no sliver edges a robot cannot even touch.
Polygon merge_close(const Polygon& p) {
  Polygon out;
  for (const Vec2& v : p) {
    if (out.empty() || (v - out.back()).norm() >= 0.5 * kRobotDiameter) out.push_back(v);
  }
  while (out.size() > 3 && (out.front() - out.back()).norm() < 0.5 * kRobotDiameter) out.pop_back();
  return out;
}

// Height of M turned to theta (rad), px.
double extent_y(const Polygon& m, double theta) {
  double lo = 1e300, hi = -1e300;
  for (const Vec2& v : m) {
    const double y = geom::rotate(v, theta).y();
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  return hi - lo;
}

Polygon box(double x0, double y0, double x1, double y1) {
  return {Vec2{x0, y0}, Vec2{x1, y0}, Vec2{x1, y1}, Vec2{x0, y1}};
}

struct Draw {
  double width = 0, height = 0;
  std::vector<Polygon> obstacles;
  Polygon object;
  double mass = 2.0;
  geom::Pose start, goal;
  Vec2 entrance;
};

std::string num(double v) {
  std::ostringstream o;
  o << std::setprecision(10) << (std::abs(v) < 1e-9 ? 0.0 : v);
  return o.str();
}

std::string poly_yaml(const Polygon& p) {
  std::string s = "[";
  for (std::size_t i = 0; i < p.size(); ++i) {
    s += (i ? ", [" : "[") + num(p[i].x()) + ", " + num(p[i].y()) + "]";
  }
  return s + "]";
}

std::string to_yaml(const Draw& d, const std::string& name, Family f, const GenOptions& o, int k) {
  std::ostringstream y;
  y << "# Generated by rp_scenario_gen --seed " << o.seed << " (scenario " << k << ")\n";
  y << "# family: " << family_name(f) << "\n";
  y << "name: " << name << "\n";
  y << "workspace: {width: " << num(d.width) << ", height: " << num(d.height) << "}\n";
  y << "obstacles:" << (d.obstacles.empty() ? " []" : "") << "\n";
  for (const Polygon& p : d.obstacles) y << "  - " << poly_yaml(p) << "\n";
  y << "object:\n  vertices: " << poly_yaml(d.object) << "\n";
  auto pose = [&](const geom::Pose& p) {
    return "{x: " + num(p.x) + ", y: " + num(p.y) + ", theta: " + num(std::round(geom::rad_to_deg(p.theta))) + "}";
  };
  y << "start: " << pose(d.start) << "\n";
  y << "goal:  " << pose(d.goal) << "\n";
  y << "robots: {count: " << o.robots << ", diameter: " << num(kRobotDiameter) << ", entrance: {x: "
    << num(d.entrance.x()) << ", y: " << num(d.entrance.y()) << "}}\n";
  y << "planner: {grid_spacing: " << num(kGrid) << ", angle_step: " << num(kAngleStep) << "}\n";
  return y.str();
}

double heading(Rng& rng) { return geom::deg_to_rad(kAngleStep * rng.integer(0, static_cast<int>(360 / kAngleStep) - 1)); }

// A wall across the workspace at x0..x1 with a gap that M' passes only at
// some headings: a little wider than M' at its narrowest.
void add_wall(Draw& d, Rng& rng, double buffer) {
  const double x0 = round_to(rng.uniform(0.4, 0.55) * d.width, kGrid);
  const double x1 = x0 + round_to(rng.uniform(40.0, 100.0), kGrid);
  double lo = 1e300, hi = 0;
  for (int i = 0; i < 36; ++i) {
    const double e = extent_y(d.object, geom::deg_to_rad(5.0 * i)) + 2 * buffer;
    lo = std::min(lo, e);
    hi = std::max(hi, e);
  }
  const double gap = lo + 2 * kGrid + rng.uniform(0.0, 0.5) * (hi - lo);
  const double y0 = round_to(rng.uniform(0.25 * d.height, 0.75 * d.height - gap), kGrid);
  if (y0 <= 0.0 || y0 + gap >= d.height) return;
  d.obstacles.push_back(box(x0, 0, x1, y0));
  d.obstacles.push_back(box(x0, y0 + gap, x1, d.height));
}

Draw draw(Family f, Rng& rng) {
  Draw d;
  d.width = round_to(rng.uniform(900, 1400), kGrid);
  d.height = round_to(rng.uniform(700, 1000), kGrid);
  d.object = merge_close(normalise(shape_of(f, rng), rng.uniform(60.0, 200.0)));
  const double buffer = 3.0 * kRobotDiameter;
  const double reach = 0.5 * 2.0 * geom::smallest_enclosing_circle(d.object).radius + buffer + kGrid;
  const bool wall = rng.uniform(0, 1) < 0.6;
  if (wall) add_wall(d, rng, buffer);
  // Start and goal on opposite sides of the wall (or anywhere, far apart).
  const double x_wall0 = d.obstacles.empty() ? 0.5 * d.width : d.obstacles[0][0].x();
  const double x_wall1 = d.obstacles.empty() ? 0.5 * d.width : d.obstacles[0][1].x();
  auto y_any = [&] { return round_to(rng.uniform(reach, d.height - reach), kGrid); };
  double sx = round_to(rng.uniform(reach, std::max(reach, x_wall0 - reach)), kGrid);
  double gx = round_to(rng.uniform(std::min(d.width - reach, x_wall1 + reach), d.width - reach), kGrid);
  if (rng.uniform(0, 1) < 0.5) std::swap(sx, gx);
  d.start = geom::Pose{sx, y_any(), heading(rng)};
  d.goal = geom::Pose{gx, y_any(), heading(rng)};
  // Extra blocks, clear of M' at the start and the goal.
  const int extra = rng.integer(0, wall ? 3 : 5);
  for (int i = 0; i < extra; ++i) {
    const double s = rng.uniform(30.0, 120.0);
    const Vec2 c{rng.uniform(0, d.width), rng.uniform(0, d.height)};
    Polygon p;
    for (int v = 0; v < 6; ++v) p.push_back(c + Vec2{rng.uniform(-s, s), rng.uniform(-s, s)} * 0.5);
    p = geom::convex_hull(p);
    bool ok = p.size() >= 3;
    for (const Vec2& v : p) ok = ok && v.x() >= 0 && v.y() >= 0 && v.x() <= d.width && v.y() <= d.height;
    for (const geom::Pose* pose : {&d.start, &d.goal}) {
      ok = ok && geom::distance_point_convex(pose->position(), p) > reach + kGrid;
    }
    if (ok) d.obstacles.push_back(p);
  }
  const double m = 3.0 * kRobotDiameter;
  const Vec2 corners[4] = {{m, m}, {d.width - m, m}, {d.width - m, d.height - m}, {m, d.height - m}};
  d.entrance = rng.uniform(0, 1) < 0.7 ? corners[rng.integer(0, 3)]
                                       : Vec2{round_to(rng.uniform(m, d.width - m), 1.0), round_to(rng.uniform(m, d.height - m), 1.0)};
  return d;
}

}  // namespace

std::optional<GeneratedScenario> generate_scenario(const GenOptions& o, int k) {
  const Family f = o.families[static_cast<std::size_t>(k) % o.families.size()];
  const std::string name = std::string("gen_") + family_name(f) + "_s" + std::to_string(o.seed) + "_" + std::to_string(k);
  for (int attempt = 0; attempt < o.max_attempts; ++attempt) {
    Rng rng(o.seed * 0x100000001B3ull + static_cast<std::uint64_t>(k) * 7919u + static_cast<std::uint64_t>(attempt) * 104729u);
    const Draw d = draw(f, rng);
    const std::string yaml = to_yaml(d, name, f, o, k);
    scenario::Scenario s;
    try {
      s = scenario::parse_scenario(yaml, name);
    } catch (const scenario::ScenarioError&) {
      continue;  // a draw the loader refuses (overlap, unreachable M, ...)
    }
    const planner::PlanJob job(s, planner::PlanOverrides{});
    const planner::PlanResult plan = job.run(s.start, s.goal);
    if (!plan.ok) continue;
    GeneratedScenario g;
    g.name = name;
    g.family = f;
    g.yaml = yaml;
    g.attempts = attempt + 1;
    g.plan_length = plan.length;
    g.plan_rotations = plan.rotations;
    return g;
  }
  return std::nullopt;
}

}  // namespace rp::tools
