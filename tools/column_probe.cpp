// rp_column_probe: does a heavy push's force add up? A physics probe with no
// DDS and no controller: M (exp7's 96 x 72 box) stands 62 px in front of a
// wall, k full rows of workers of its balance point's columns start at their
// rest slots (the controller's own formation: the ordinary rest rows, or
// the block in the columns, TeamSlot::workers) and each drives at its
// column's point on M's edge as a robot does (seek, the drive's PI, the
// approach speed of a balance point). M's mass is set so the workers'
// MAX_FORCE is `margin` times its floor friction. Prints, per layout, rows
// and margin, how far M has moved after 20 s. It measures: nothing here is
// asserted (docs/controller.md "A heavy push's workers rest in their
// columns" quotes its table).

#include "rigorpush/common/scenario.hpp"
#include "rigorpush/controller/formation.hpp"
#include "rigorpush/controller/stabilizer.hpp"
#include "rigorpush/controller/team_sizing.hpp"
#include "rigorpush/physics/physics_world.hpp"
#include "rigorpush/robot/behaviors.hpp"
#include "rigorpush/robot/drive.hpp"
#include "rigorpush/robot/seek.hpp"

#include <CLI/CLI.hpp>
#include <fmt/format.h>

#include <algorithm>
#include <string>
#include <vector>

namespace {

using rp::geom::Vec2;

constexpr double kWallGap = 62.0;  ///< px from M's back edge to the wall (exp7_sixty's last push)
constexpr int kColumns = 6;        ///< the columns a 72-px edge holds 1.1 diameters apart

std::string scenario_yaml(double mass) {
  // M's back edge at x = 452; the wall's face 62 px behind it.
  return fmt::format(
      "name: probe\nworkspace: {{width: 1000, height: 800}}\n"
      "obstacles:\n  - [[330, 0], [{0}, 0], [{0}, 800], [330, 800]]\n"
      "object:\n  vertices: [[-48, -36], [48, -36], [48, 36], [-48, 36]]\n  mass: {1}\n"
      "start: {{x: 500, y: 400, theta: 0}}\ngoal: {{x: 850, y: 400, theta: 0}}\n"
      "robots: {{count: 3, diameter: 10, entrance: {{x: 700, y: 30}}}}\n"
      "planner: {{grid_spacing: 10, angle_step: 10}}\n",
      452.0 - kWallGap, mass);
}

/// px M moves in `steps` with `workers` robots starting at their rest slots.
double probe(int workers, double margin, bool columns, int steps) {
  const auto s = rp::scenario::parse_scenario(scenario_yaml(1.0), "probe");
  const double mass = workers * s.robots.max_force / margin / (s.object.floor_friction * s.physics.gravity);
  const auto heavy = rp::scenario::parse_scenario(scenario_yaml(mass), "probe");
  rp::physics::PhysicsWorld world(heavy);
  rp::controller::Stabilizer st(heavy.object.vertices, rp::controller::StabilizerParams::from_scenario(heavy));
  const double d = heavy.robots.diameter;
  auto free = [&](const Vec2&, const Vec2& p) { return p.x() - 0.5 * d > 452.0 - kWallGap; };
  const rp::robot::RobotParams params = rp::robot::RobotParams::from_scenario(heavy);
  // The push's cruise, as the controller sets it from the workers' force.
  const double share = rp::controller::cruise_share(rp::controller::force_needs(heavy), workers) * params.max_speed;
  std::vector<rp::robot::Drive> drives(static_cast<std::size_t>(workers), rp::robot::Drive(params));
  for (int k = 0; k < workers; ++k) {
    st.update({500, 400, 0}, {1, 0});
    const rp::controller::TeamSlot slot{k, workers, 1, columns ? workers : 0};
    world.add_robot(static_cast<std::uint16_t>(k + 1), rp::controller::formation_point(st, rp::PointType::PushRest, slot, d, free));
  }
  for (int t = 0; t < steps; ++t) {
    const auto m = world.object();
    st.update({m.position.x(), m.position.y(), m.theta}, {1, 0});
    for (int k = 0; k < workers; ++k) {
      const auto id = static_cast<std::uint16_t>(k + 1);
      const auto r = world.robot(id);
      const Vec2 target = rp::controller::formation_point(st, rp::PointType::PushBalance, {k, workers, 1}, d);
      // A balance point's approach (at_point.cpp): up to MAX_SPEED while
      // far, the cruise once touching.
      const double dist = (target - r.position).norm();
      const double speed = std::max(share, rp::robot::approach_speed(params, dist));
      auto& drive = drives[static_cast<std::size_t>(k)];
      drive.retarget({rp::robot::DriveTarget::StabilizerPoint, 0});
      world.set_command(id, drive.force(rp::robot::seek(r.position, r.velocity, target, speed)), 0);
    }
    world.step();
  }
  return world.object().position.x() - 500.0;
}

}  // namespace

int main(int argc, char** argv) {
  int max_rows = 5;
  int steps = 1200;
  CLI::App app{"rp_column_probe: M's motion under k rows of column workers, from wide rest rows or their columns"};
  app.add_option("--rows", max_rows, "largest number of full rows of 6 columns")->check(CLI::Range(1, 8));
  app.add_option("--steps", steps, "time-steps per probe (60 a second)")->check(CLI::Range(1, 100000));
  CLI11_PARSE(app, argc, argv);
  fmt::print("| rows | workers | margin | M moved, from the rest rows (px) | M moved, from their columns (px) |\n");
  fmt::print("|---:|---:|---:|---:|---:|\n");
  for (int rows = 1; rows <= max_rows; ++rows) {
    for (const double margin : {1.2, 1.5}) {
      const int workers = rows * kColumns;
      fmt::print("| {} | {} | {:.1f} | {:.1f} | {:.1f} |\n", rows, workers, margin, probe(workers, margin, false, steps),
                 probe(workers, margin, true, steps));
    }
  }
  return 0;
}
