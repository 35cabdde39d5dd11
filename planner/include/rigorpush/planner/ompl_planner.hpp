#pragma once
// OMPL 1.5's sampling-based planners on the same problem as the grid: SE(2)
// states of C, our ValidityChecker for placements, and a motion validator
// that accepts a motion only if decompose_motion finds a checked pure
// translation + pure rotation for it. Paths are simplified by OMPL (joining
// existing vertices only), then
// decomposed into pure moves, each re-validated. OMPL stays behind this
// header: nothing of OMPL appears here.

#include "rigorpush/planner/planner.hpp"

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace rp::planner {

enum class OmplAlgorithm { kRrtConnect, kRrtStar, kPrmStar };

/// "rrtconnect", "rrtstar" or "prmstar"; anything else gives nullopt.
std::optional<OmplAlgorithm> ompl_algorithm(const std::string& name);

/// Distance weight of the heading in the SE(2) metric, px per radian, chosen
/// so OMPL's path length equals our motion_cost times d: turning by one
/// layer costs as much as rotation_cost grid steps.
double ompl_heading_weight(const PlanParams& params);

/// Budget: Termination's iterations are loop iterations for the RRTs and
/// roadmap milestones for PRM*; its deadline applies to all. RRT-Connect and
/// RRT* are reproducible for a seed; PRM* alternates roadmap growth and
/// expansion on wall-clock slices inside OMPL and its checker thread polls
/// on a timer, so its path can differ between runs of the same seed.
class OmplPlanner final : public Planner {
 public:
  OmplPlanner(OmplAlgorithm algorithm, std::shared_ptr<const ValidityChecker> checker, double width, double height,
              PlanParams params);
  std::string name() const override;

 protected:
  void solve(const geom::Pose& start, const geom::Pose& goal, Termination& budget, PlanResult& r) override;

 private:
  /// OMPL's simplified states as our path: exact ends, each motion
  /// decomposed into checked pure translations and rotations.
  void to_pure_motions(std::vector<geom::Pose> states, const geom::Pose& start, const geom::Pose& goal,
                       PlanResult& r) const;

  OmplAlgorithm algorithm_;
  double width_, height_;
  PlanParams params_;
};

}  // namespace rp::planner
