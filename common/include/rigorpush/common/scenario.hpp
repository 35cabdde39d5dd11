#pragma once
// Scenario files (YAML, schema in DESIGN.md "Scenario files") loaded into one
// validated struct that every process shares.
//
// Units: lengths in scenario units (px), angles in radians in this struct
// (degrees in the file), masses in kg, forces in N, speeds in px/s.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/push_rule.hpp"

#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace rp::scenario {

using rp::PushRule;

/// The most robots a run takes (robots.count, --robots, and robots that
/// join later). The IDL's per-robot sequences hold 1024.
inline constexpr int kMaxRobots = 1000;
/// The largest workspace side a scenario may have, px: 1 km at the thesis's
/// 1 cm/px (found by fuzz_scenario: a width of 1e71 overflowed the
/// reachability grid's size).
inline constexpr double kMaxWorkspaceSide = 100000.0;
/// The most cells the loader's reachability check may take (a quarter robot
/// diameter each, one byte a cell): 50 MB.
inline constexpr double kMaxReachCells = 5e7;

/// A rejected scenario. what() is one line: "FILE: FIELD: PROBLEM".
class ScenarioError : public std::runtime_error {
 public:
  ScenarioError(std::string file, std::string field, std::string problem);
  const std::string& file() const { return file_; }
  const std::string& field() const { return field_; }
  const std::string& problem() const { return problem_; }

 private:
  std::string file_, field_, problem_;
};

struct Workspace {
  double width = 0.0;   ///< px, origin at the bottom-left corner
  double height = 0.0;  ///< px
};

struct ObjectSpec {
  geom::Polygon vertices;         ///< convex, CCW, relative to the centre C (its centroid)
  double mass = 2.0;              ///< kg
  double floor_friction = 0.3;    ///< Coulomb coefficient against the floor (friction joint)
  double contact_friction = 0.2;  ///< robot-object surface friction
  double restitution = 0.0;       ///< the thesis keeps restitution minimal
};

struct RobotSpec {
  int count = 3;
  double diameter = 10.0;       ///< px
  geom::Vec2 entrance{0, 0};    ///< h, px
  double mass = 0.5;            ///< kg
  double max_speed = 50.0;      ///< px/s, thesis MAX_SPEED
  double max_force = 10.0;      ///< N, thesis MAX_FORCE
  double boost_factor = 2.0;    ///< force multiplier of the avoiding behaviour's boost
  double spin_rate = 12.0;      ///< rad/s of the avoiding behaviour's spin
  double linear_damping = 1.0;  ///< 1/s, rolling resistance on the floor
  /// Relative standard deviation of the force a drive applies against the
  /// commanded one, along it and across it (noise.hpp); 0: exact.
  double force_noise = 0.0;
  static constexpr double kMaxForceNoise = 1.0;
};

struct PlannerSpec {
  double grid_spacing = 10.0;   ///< d, px
  double angle_step = 0.0;      ///< a, radians (degrees in the file); divides 360
  double rotation_cost = 10.0;  ///< weight of a layer-interconnecting edge (thesis: 10), in [kMin, kMax]
  /// A grid step costs 1; rotation costs outside this range would make the
  /// search's bucket ring (max edge / min edge buckets) absurdly large.
  static constexpr double kMinRotationCost = 0.01;
  static constexpr double kMaxRotationCost = 1000.0;
  double buffer = -1.0;  ///< px added on every side of M to make M'; <0: 3 robot diameters
  std::string algorithm = "dijkstra";
  /// rad (degrees in the file): the grid planners push M only along
  /// directions within this angle of an edge's normal (push_rule.hpp);
  /// <0: the default, Scenario::push_obliquity(); 180° turns the rule off.
  double push_obliquity = -1.0;
};

struct PhysicsSpec {
  double px_per_metre = 100.0;  ///< Box2D runs in metres; 100 px = 1 m keeps bodies in 0.1-10 m
  double gravity = 9.81;        ///< m/s², only to turn friction coefficients into forces
  int velocity_iterations = 8;
  int position_iterations = 3;
};

/// The overhead camera's error (noise.hpp): Gaussian, drawn afresh every
/// time-step from the run's seed, on the pose the controller sees of M and
/// the position each robot (and the controller) sees of each robot.
struct SensingSpec {
  double position_noise = 0.0;  ///< px, standard deviation of each coordinate
  double heading_noise = 0.0;   ///< rad (degrees in the file), standard deviation of M's heading
  /// The controller filters a noisy camera (pose_filter.hpp); false hands it
  /// the raw measurement (to measure what the filter buys).
  bool filter = true;
  static constexpr double kMaxHeadingNoise = 0.7853981633974483;  ///< rad (45°)
  bool exact() const { return position_noise == 0.0 && heading_noise == 0.0; }
};

struct ControllerSpec {
  double align_epsilon = 0.5;          ///< px of lateral offset that starts a realignment
  double orient_epsilon = 0.0087266;   ///< rad (0.5°) of heading error that starts a reorientation
  double rotation_recentre = 10.0;     ///< px from p_i that starts the temporary push (Alg. 4.6)
  double rotation_gamma = 0.349066;    ///< rad (20°), thesis γ
  double rest_distance = -1.0;         ///< px from a balance point to its rest point; <0: 2.5 diameters
  double push_end_tolerance = 0.5;     ///< px: a push ends when C is this close to its segment end
  double angle_tolerance = 0.0087266;  ///< rad (0.5°): a rotation ends this close to its target
  int ready_timeout_steps = 1200;      ///< a reposition ends after this many steps regardless
  int max_steps = 0;                   ///< a run that has not completed by then fails; 0: 20x the plan's lower bound
  int stall_steps = 0;                 ///< steps without progress that make a stall; 0: 3 rounds of M's buffer ring
};

/// The rigor bounds of DESIGN.md "Results", as shares of M's diameter: C's
/// largest distance from the path during a push and from its centre during
/// a rotation. The controller keeps inside them; the result tables check
/// them (launch_scripts/bounds.py).
inline constexpr double kPushDeviationBound = 0.02;
inline constexpr double kRotateDeviationBound = 0.05;
/// C's distance from the goal when the run ends, as a share of M's diameter.
inline constexpr double kFinalErrorBound = 0.01;

struct Scenario {
  std::string file;  ///< where it was loaded from, for messages
  std::string name;
  Workspace workspace;
  std::vector<geom::Polygon> obstacles;  ///< absolute coordinates, convex, CCW
  ObjectSpec object;
  geom::Pose start;
  geom::Pose goal;
  RobotSpec robots;
  PlannerSpec planner;
  PhysicsSpec physics;
  ControllerSpec controller;
  SensingSpec sensing;

  /// Diameter of M's smallest enclosing circle, px.
  double object_diameter() const;
  /// The planning buffer per side, px (resolves the default).
  double buffer() const;
  /// Distance of a rest point beyond its balance point, px.
  double rest_distance() const;
  /// M' = M ⊕ square(buffer): the shape the planner moves (thesis §3.4).
  geom::Polygon buffered_object() const;
  /// The largest push obliquity the planner allows, rad (resolves the default).
  double push_obliquity() const;
  /// The planner's push rule for M (push_rule.hpp).
  PushRule push_rule() const;
  /// The force that slides M against the floor's friction, μ·m·g, N.
  double slide_force() const;
};

/// Loads and validates a scenario file. Throws ScenarioError naming the file,
/// the field and the problem (DESIGN.md "Bad input").
Scenario load_scenario(const std::string& path);
/// Same, from YAML text; `file` is only used in messages.
Scenario parse_scenario(const std::string& yaml_text, const std::string& file);

/// Applies a command-line robot count / seed override and revalidates it.
void override_robot_count(Scenario& s, int count);

/// True if M placed at pose lies inside the workspace and overlaps no obstacle.
bool object_pose_free(const Scenario& s, const geom::Polygon& shape, const geom::Pose& pose);

}  // namespace rp::scenario
