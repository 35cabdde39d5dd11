#pragma once
// Path planning for M' (thesis chapter 3). Every planner answers the same
// question the same way: a list of poses of C where each consecutive pair is
// a pure translation or a pure in-place rotation (turning less than 180°,
// the sign of wrap_angle(Δθ) giving the direction), each checked by the
// ValidityChecker, with a cost in the thesis's units.
//
// Units: px and radians.

#include "rigorpush/common/geometry.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/planner/termination.hpp"
#include "rigorpush/planner/validity.hpp"

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

namespace rp::planner {

/// Default wall-clock budgets, ms: grid planners finish in milliseconds and
/// get a generous cap; RRT* and PRM* refine until their budget is spent.
inline constexpr int kGridBudgetMs = 30000;
inline constexpr int kSamplingBudgetMs = 1000;

struct PlanParams {
  double grid_spacing = 10.0;   ///< d, px (thesis: 10)
  double angle_step = 0.0;      ///< a, radians, divides 2π (thesis: 10°)
  double rotation_cost = 10.0;  ///< cost of one layer change (thesis: 10); a grid step costs 1
  std::uint32_t seed = 1;       ///< sampling planners' seed
};

/// Cost of a motion in grid units: |Δp|/d per translation plus
/// rotation_cost·|Δθ|/a per rotation, so one grid edge costs 1 and one layer
/// change rotation_cost, for every planner alike.
double motion_cost(const geom::Pose& a, const geom::Pose& b, const PlanParams& params);

/// Why a plan failed, for programs (the error string is for people).
enum class PlanError : std::uint8_t {
  kNone = 0,
  kBadRequest = 1,  ///< non-finite pose, bad parameter, graph too large
  kUnknownPlanner = 2,
  kUnknownScenario = 3,
  kStartInCollision = 4,  ///< M' at the start overlaps an obstacle or leaves the workspace
  kGoalInCollision = 5,
  kUnreachable = 6,      ///< the search space holds no path (complete planners only)
  kBudgetExhausted = 7,  ///< the termination condition fired first
};
/// "none", "bad_request", "unknown_planner", ...
const char* plan_error_name(PlanError e);

struct PlanResult {
  bool ok = false;
  PlanError code = PlanError::kNone;
  std::string error;  ///< one line when !ok
  std::string planner;
  std::vector<geom::Pose> poses;  ///< start ... goal
  double cost = 0.0;              ///< Σ motion_cost over the path
  double length = 0.0;            ///< px travelled by C
  int segments = 0;               ///< translations
  int rotations = 0;              ///< in-place rotations
  double planning_ms = 0.0;       ///< whole call, wall clock
  double build_ms = 0.0;          ///< graph build (grid) or setup (OMPL)
  std::uint64_t vertices = 0;     ///< free graph vertices (grid) or roadmap/tree states (OMPL)
  std::uint64_t expanded = 0;     ///< states the search settled
};

/// Wall-clock time since construction, ms; what planners report.
class Stopwatch {
 public:
  double ms() const {
    return std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0_).count();
  }

 private:
  std::chrono::steady_clock::time_point t0_ = std::chrono::steady_clock::now();
};

class Planner {
 public:
  /// checker: the only view of the world a planner has.
  explicit Planner(std::shared_ptr<const ValidityChecker> checker) : checker_(std::move(checker)) {}
  virtual ~Planner() = default;
  virtual std::string name() const = 0;
  /// Plans start -> goal within budget. Never throws for a bad problem: a
  /// colliding start or goal, an unreachable goal or a spent budget is !ok
  /// with a code and a one-line error. Times the whole call.
  PlanResult plan(const geom::Pose& start, const geom::Pose& goal, Termination& budget);

 protected:
  /// The planner's own work, called once M' fits at start and goal; fills
  /// r (ok, poses through finalize_path, or code and error).
  virtual void solve(const geom::Pose& start, const geom::Pose& goal, Termination& budget, PlanResult& r) = 0;
  std::shared_ptr<const ValidityChecker> checker_;
};

/// True for the OMPL planners ("ompl:...").
bool is_sampling_planner(const std::string& name);

/// Names make_planner knows: "dijkstra", "astar", "ompl:rrtconnect",
/// "ompl:rrtstar", "ompl:prmstar".
const std::vector<std::string>& planner_names();

/// Builds the named planner over the scenario's workspace and obstacles with
/// shape (normally M') as the moving body. Unknown names give nullptr.
std::unique_ptr<Planner> make_planner(const std::string& name, const scenario::Scenario& s, const PlanParams& params,
                                      const geom::Polygon& shape);

/// What a caller (rp_plan's flags, an rp/plan_request) may change of a
/// scenario's planning. A value <= 0 (buffer < 0, an empty name) keeps the
/// scenario's.
struct PlanOverrides {
  std::string planner;                         ///< "" = the scenario's planner.algorithm
  double grid_spacing = 0.0;                   ///< px
  double angle_step = 0.0;                     ///< rad
  double rotation_cost = 0.0;                  ///< per layer change
  double buffer = -1.0;                        ///< px per side of M
  std::uint32_t seed = 1;                      ///< sampling planners
  std::uint64_t max_iterations = 0;            ///< 0 = no iteration cap
  int grid_budget_ms = kGridBudgetMs;          ///< wall-clock cap of the grid planners
  int sampling_budget_ms = kSamplingBudgetMs;  ///< of the OMPL planners
};

/// A scenario with overrides applied once: the planner it names, its
/// parameters, and the scenario with the buffer that makes M'.
struct PlanJob {
  PlanJob(const scenario::Scenario& s, const PlanOverrides& overrides);
  /// Plans start -> goal with a fresh planner and the overrides' budget; an
  /// unknown planner name is a kUnknownPlanner result listing the known ones.
  PlanResult run(const geom::Pose& start, const geom::Pose& goal) const;

  scenario::Scenario scenario;
  std::string planner;
  PlanParams params;
  PlanOverrides overrides;
};

/// PlanParams from the scenario's planner section.
PlanParams plan_params(const scenario::Scenario& s);

/// Counts and sums of a pose list: translations (segments) and their length
/// (px), rotations, and Σ motion_cost.
struct PathTotals {
  double cost = 0.0;
  double length = 0.0;
  int segments = 0;
  int rotations = 0;
};
PathTotals path_totals(const std::vector<geom::Pose>& poses, const PlanParams& params);

/// Drops repeated poses, merges collinear same-direction translations and
/// same-direction rotations (while the merged turn stays under 180°), then
/// recomputes segments, rotations, length and cost.
void finalize_path(PlanResult& r, const PlanParams& params);

}  // namespace rp::planner
