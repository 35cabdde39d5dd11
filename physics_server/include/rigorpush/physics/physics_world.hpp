#pragma once
// The Box2D world of a scenario: workspace walls and obstacles static, M
// dynamic with floor friction through a friction joint to a static ground
// body, one dynamic disk per robot. No gravity (a top-down floor).
//
// Units at this interface are the scenario's: px, px/s, radians, N. Box2D
// runs in metres; `px_per_metre` (default 100: a 10 px robot is 0.1 m, a
// 120 px object 1.2 m) keeps bodies inside Box2D's tuned 0.1-10 m range.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"

#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rp::physics {

/// Built from a scenario by default; every field can be overridden.
struct PhysicsWorldDef {
  double px_per_metre = 100.0;    ///< scale, px per m
  double time_step = 1.0 / 60.0;  ///< s per step (DESIGN.md: one step is 1/60 s)
  int velocity_iterations = 8;
  int position_iterations = 3;
  double gravity = 9.81;          ///< m/s², turns friction coefficients into forces
  double wall_thickness = 100.0;  ///< px, outside the workspace

  double object_mass = 2.0;            ///< kg
  double object_floor_friction = 0.3;  ///< μ against the floor
  double object_contact_friction = 0.2;
  double object_restitution = 0.0;

  double robot_diameter = 10.0;        ///< px
  double robot_mass = 0.5;             ///< kg
  double robot_max_force = 10.0;       ///< N, actuator limit
  double robot_boost_factor = 2.0;     ///< limit multiplier while boosting
  double robot_spin_rate = 12.0;       ///< rad/s while spinning
  double robot_linear_damping = 1.0;   ///< 1/s
  double robot_angular_damping = 5.0;  ///< 1/s
  double robot_friction = 0.2;         ///< robot-robot and robot-obstacle surface friction
  /// Relative error of a carried-out command (noise::carried_out), drawn
  /// from `noise_seed`, the step and the robot; 0: forces are exact.
  double force_noise = 0.0;
  std::uint64_t noise_seed = 1;

  /// `seed` is the run's: it draws the force noise.
  static PhysicsWorldDef from_scenario(const scenario::Scenario& s, std::uint64_t seed = 1);
};

struct BodyState {
  geom::Vec2 position{0, 0};  ///< px
  double theta = 0.0;         ///< rad
  geom::Vec2 velocity{0, 0};  ///< px/s
  double omega = 0.0;         ///< rad/s
};

struct Contact {
  ContactKind kind;
  std::uint16_t a = kNoRobot;  ///< robot id, or kNoRobot
  std::uint16_t b = kNoRobot;
};

/// Why a command was refused; the caller counts and logs it.
enum class CommandError { None, UnknownRobot, LostRobot, NotFinite, OverLimit };
std::string to_string(CommandError e);

class PhysicsWorld {
 public:
  PhysicsWorld(const scenario::Scenario& s, const PhysicsWorldDef& def);
  explicit PhysicsWorld(const scenario::Scenario& s);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  /// Adds a robot disk at a spawn point (px). Ids are unique; false if taken.
  bool add_robot(std::uint16_t id, const geom::Vec2& spawn);
  /// A lost robot keeps its body (a dead robot still blocks and can be
  /// pushed) but is never actuated again.
  void mark_lost(std::uint16_t id);
  bool has_robot(std::uint16_t id) const;
  bool is_lost(std::uint16_t id) const;
  std::vector<std::uint16_t> robot_ids() const;  ///< ascending

  /// Sets the force (N) and flags a robot applies during the next step.
  /// Refused commands leave the robot unactuated for that step.
  CommandError set_command(std::uint16_t id, const geom::Vec2& force, std::uint8_t flags);
  /// Advances one time-step; commands are applied in ascending robot id
  /// order and then cleared.
  void step();

  std::uint32_t step_count() const { return steps_; }
  BodyState object() const;
  BodyState robot(std::uint16_t id) const;
  /// Begin-contacts that started during the last step().
  const std::vector<Contact>& contacts() const;
  /// Hash of every body's state quantised to 1e-3 px / 1e-5 rad, for
  /// determinism tests.
  std::uint64_t state_hash() const;
  const PhysicsWorldDef& def() const { return def_; }

 private:
  struct Impl;
  PhysicsWorldDef def_;
  std::unique_ptr<Impl> impl_;
  std::uint32_t steps_ = 0;
};

/// Splits a convex polygon into convex pieces of at most max_vertices each
/// (a fan from vertex 0; neighbouring pieces share an edge).
std::vector<geom::Polygon> split_convex(const geom::Polygon& poly, std::size_t max_vertices);

}  // namespace rp::physics
