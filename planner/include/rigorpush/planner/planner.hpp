#pragma once
// Path planning for M' (thesis chapter 3). The planner sees the world only
// through a ValidityChecker; its time budget is a Termination object.
//
// Units: px and radians. A path is a list of poses of C where each
// consecutive pair is a pure translation or a pure in-place rotation.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/scenario.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rp::planner {

/// Which placements and motions of the moving shape are allowed.
class ValidityChecker {
 public:
  virtual ~ValidityChecker() = default;
  /// Shape placed at pose lies inside the workspace and overlaps no obstacle.
  virtual bool pose_valid(const geom::Pose& pose) const = 0;
  /// Every placement on the straight move a -> b (same heading) is valid.
  virtual bool translation_valid(const geom::Pose& a, const geom::Pose& b) const = 0;
  /// Every placement while turning in place from a.theta to b.theta (the
  /// shorter way, |Δθ| < π) about a's position is valid.
  virtual bool rotation_valid(const geom::Pose& a, const geom::Pose& b) const = 0;
};

/// Checks M' placements against a scenario's obstacles with the geometry core.
class PolygonValidityChecker final : public ValidityChecker {
 public:
  PolygonValidityChecker(geom::Polygon shape, double width, double height, std::vector<geom::Polygon> obstacles);
  bool pose_valid(const geom::Pose& pose) const override;
  bool translation_valid(const geom::Pose& a, const geom::Pose& b) const override;
  bool rotation_valid(const geom::Pose& a, const geom::Pose& b) const override;

 private:
  bool placed_valid(const geom::Polygon& placed) const;
  geom::Polygon shape_;
  double width_, height_;
  std::vector<geom::Polygon> obstacles_;
  std::vector<geom::Aabb> obstacle_boxes_;
};

/// Stops a search: an iteration cap and an optional wall-clock deadline
/// (tests use only the cap, so they never depend on the machine's speed).
class Termination {
 public:
  static Termination iterations(std::uint64_t max_iterations);
  static Termination deadline(std::chrono::milliseconds budget, std::uint64_t max_iterations = UINT64_MAX);
  /// Counts one iteration; true once the budget is spent.
  bool tick();
  bool exhausted() const { return exhausted_; }

 private:
  std::uint64_t max_iterations_ = UINT64_MAX;
  std::uint64_t count_ = 0;
  std::optional<std::chrono::steady_clock::time_point> deadline_;
  bool exhausted_ = false;
};

struct PlanParams {
  double grid_spacing = 10.0;   ///< d, px
  double angle_step = 0.0;      ///< a, radians
  double rotation_cost = 10.0;  ///< cost of one layer change
};

struct PlanResult {
  bool ok = false;
  std::string error;  ///< one line when !ok
  std::string planner;
  std::vector<geom::Pose> poses;  ///< start ... goal
  double cost = 0.0;              ///< grid steps + rotation_cost per layer change
  double length = 0.0;            ///< px travelled by C
  int segments = 0;               ///< translations
  int rotations = 0;              ///< in-place rotations
  double planning_ms = 0.0;
  std::uint64_t vertices = 0;  ///< vertices the search settled
};

class Planner {
 public:
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  virtual PlanResult plan(const geom::Pose& start, const geom::Pose& goal, Termination& budget) = 0;
};

/// One layer of the thesis's grid graph at the start heading: vertices d
/// apart where M' fits, 4-connected edges whose swept hull is free, Dijkstra
/// with ties broken towards fewer turns. Start and goal off the grid are
/// joined by checked straight moves. Headings must match (translations only).
class GridPlanner final : public Planner {
 public:
  GridPlanner(std::shared_ptr<const ValidityChecker> checker, double width, double height, PlanParams params);
  std::string name() const override { return "grid"; }
  PlanResult plan(const geom::Pose& start, const geom::Pose& goal, Termination& budget) override;

 private:
  std::shared_ptr<const ValidityChecker> checker_;
  double width_, height_;
  PlanParams params_;
};

/// Builds the planner a scenario asks for with M' as the moving shape.
/// Unknown names give nullptr.
std::unique_ptr<Planner> make_planner(const std::string& name, const scenario::Scenario& s, const PlanParams& params,
                                      const geom::Polygon& shape);

/// Merges collinear consecutive translations and recomputes counts/length.
void finalize_path(PlanResult& r);

}  // namespace rp::planner
