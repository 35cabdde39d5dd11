#include "rigorpush/controller/team_sizing.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>

namespace rp::controller {

double top_cruise_share() { return std::sqrt(1.0 - kCorrectingSpeedShare * kCorrectingSpeedShare); }

double cruise_speed(const scenario::Scenario& s) { return top_cruise_share() * s.robots.max_speed; }

double cruise_share(const ForceNeeds& f, int pushers) {
  const double beyond = pushers * f.per_pusher - f.slide;
  if (beyond <= 0.0 || f.max_speed <= 0.0) return 0.0;
  return std::min(top_cruise_share(), std::sqrt(2.0 * f.run_up * beyond / f.mass) / f.max_speed);
}

namespace {

// The torque a rotation's couple needs, N·m. The couple pushes at most at
// half MAX_SPEED (SpeedPolicy::couple), so M's farthest point turns at most
// at that pace: reaching it within a robot diameter of arc, M's spin-up
// takes I·ω²/(2·Δθ) with ω = v/r_max and Δθ = d/r_max.
double turn_torque(const scenario::Scenario& s) {
  const double k = 1.0 / s.physics.px_per_metre;  // m per px
  const geom::Polygon& shape = s.object.vertices;
  const double r_max = geom::sweep_radius(shape, geom::centroid(shape)) * k;
  const double friction = s.slide_force() * geom::mean_radius(shape) * k;
  if (r_max <= 0.0) return friction;
  const double omega = 0.5 * s.robots.max_speed * k / r_max;
  const double arc = s.robots.diameter * k / r_max;
  return friction + s.object.mass * geom::gyration_sq(shape) * k * k * omega * omega / (2.0 * arc);
}

}  // namespace

ForceNeeds force_needs(const scenario::Scenario& s) {
  ForceNeeds f;
  const double v = cruise_speed(s) / s.physics.px_per_metre;          // m/s
  const double d = s.robots.diameter / s.physics.px_per_metre;        // m
  f.slide = s.slide_force();
  f.mass = s.object.mass;
  f.run_up = d;
  f.max_speed = s.robots.max_speed / s.physics.px_per_metre;
  // M from rest to v over one robot diameter: a = v²/2d. Without it a team
  // that only just beats friction creeps and the stall watch takes it for
  // a stall.
  f.accelerate = s.object.mass * v * v / (2.0 * d);
  f.px_per_metre = s.physics.px_per_metre;
  f.turn = turn_torque(s);
  f.per_pusher = std::max(1e-9, s.robots.max_force - s.robots.mass * s.robots.linear_damping * v);
  // A hair of slack keeps an exact multiple (60 N against 6 × 10 N) from
  // counting as enough: equal forces do not move M.
  f.min_pushers = std::max(1, static_cast<int>(std::floor(f.slide / s.robots.max_force)) + 1);
  f.cruise_pushers = std::max(f.min_pushers, static_cast<int>(std::ceil((f.slide + f.accelerate) / f.per_pusher)));
  return f;
}

// One adjuster serves both sides, going where the drift is, and forms the
// couple with a pusher (role_switch.hpp).
int min_team(const ForceNeeds& f) { return f.min_pushers + 1; }

std::optional<std::string> too_weak(const scenario::Scenario& s, int robots) {
  const ForceNeeds f = force_needs(s);
  if (robots >= min_team(f)) return std::nullopt;
  return fmt::format(
      "M needs {:.1f} N to slide ({:g} kg, floor friction {:g}): {} pusher(s) of {:.1f} N and an adjuster, {} "
      "robots; the team has {} ({:.1f} N at most)",
      f.slide, s.object.mass, s.object.floor_friction, f.min_pushers, s.robots.max_force, min_team(f), robots,
      robots * s.robots.max_force);
}

TeamSizes size_teams(const ForceNeeds& f, int robots) {
  TeamSizes t;
  // The balanced deal: pusher, left, right, pusher, ... in id order.
  t.pushers = (robots + 2) / 3;
  t.left = (robots + 1) / 3;
  t.right = robots / 3;
  // The cruise team and an adjuster each side, or at least the pushers that
  // slide M and one adjuster.
  const int wanted = std::max(std::min(f.cruise_pushers, robots - 2), std::min(f.min_pushers, robots - 1));
  if (t.pushers >= wanted) return t;
  t.pushers = std::max(wanted, 1);
  const int rest = robots - t.pushers;
  t.left = (rest + 1) / 2;
  t.right = rest / 2;
  return t;
}

}  // namespace rp::controller
