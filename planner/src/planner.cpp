#include "rigorpush/planner/planner.hpp"

#include "rigorpush/common/protocol.hpp"

#include "rigorpush/planner/layered_grid.hpp"
#include "rigorpush/planner/ompl_planner.hpp"

#include <cmath>

namespace rp::planner {

using geom::Pose;
using geom::Vec2;

double motion_cost(const Pose& a, const Pose& b, const PlanParams& params) {
  const double move = (b.position() - a.position()).norm() / params.grid_spacing;
  const double turn = std::abs(geom::wrap_angle(b.theta - a.theta));
  // A single-layer grid has no rotation edges; charge a turn as if a layer
  // were 10°, so costs stay comparable.
  const double step = params.angle_step > 0.0 ? params.angle_step : geom::deg_to_rad(10.0);
  return move + params.rotation_cost * turn / step;
}

const char* plan_error_name(PlanError e) {
  switch (e) {
    case PlanError::kNone:
      return "none";
    case PlanError::kBadRequest:
      return "bad_request";
    case PlanError::kUnknownPlanner:
      return "unknown_planner";
    case PlanError::kUnknownScenario:
      return "unknown_scenario";
    case PlanError::kStartInCollision:
      return "start_in_collision";
    case PlanError::kGoalInCollision:
      return "goal_in_collision";
    case PlanError::kUnreachable:
      return "unreachable";
    case PlanError::kBudgetExhausted:
      return "budget_exhausted";
  }
  return "unknown";
}

const std::vector<std::string>& planner_names() {
  static const std::vector<std::string> names(kPlannerNames.begin(), kPlannerNames.end());
  return names;
}

PlanResult Planner::plan(const Pose& start, const Pose& goal, Termination& budget) {
  const Stopwatch clock;
  PlanResult r;
  r.planner = name();
  if (!checker_->pose_valid(start)) {
    r.code = PlanError::kStartInCollision;
    r.error = "start pose: the buffered object M' collides with an obstacle or the workspace boundary";
  } else if (!checker_->pose_valid(goal)) {
    r.code = PlanError::kGoalInCollision;
    r.error = "goal pose: the buffered object M' collides with an obstacle or the workspace boundary";
  } else {
    solve(start, goal, budget, r);
  }
  r.planning_ms = clock.ms();
  return r;
}

bool is_sampling_planner(const std::string& name) { return name.rfind("ompl:", 0) == 0; }

PlanJob::PlanJob(const scenario::Scenario& s, const PlanOverrides& o) : scenario(s), overrides(o) {
  if (o.buffer >= 0.0) scenario.planner.buffer = o.buffer;
  planner = o.planner.empty() ? scenario.planner.algorithm : o.planner;
  params = plan_params(scenario);
  if (o.grid_spacing > 0.0) params.grid_spacing = o.grid_spacing;
  if (o.angle_step > 0.0) params.angle_step = o.angle_step;
  if (o.rotation_cost > 0.0) params.rotation_cost = o.rotation_cost;
  params.seed = o.seed;
}

PlanResult PlanJob::run(const Pose& start, const Pose& goal) const {
  auto p = make_planner(planner, scenario, params, scenario.buffered_object());
  if (!p) {
    PlanResult bad;
    bad.code = PlanError::kUnknownPlanner;
    bad.planner = planner;
    bad.error = "unknown planner '" + planner + "' (known: " + planner_name_list() + ")";
    return bad;
  }
  const int ms = is_sampling_planner(planner) ? overrides.sampling_budget_ms : overrides.grid_budget_ms;
  Termination budget = Termination::deadline(std::chrono::milliseconds(ms),
                                             overrides.max_iterations > 0 ? overrides.max_iterations : UINT64_MAX);
  return p->plan(start, goal, budget);
}

PlanParams plan_params(const scenario::Scenario& s) {
  PlanParams p;
  p.grid_spacing = s.planner.grid_spacing;
  p.angle_step = s.planner.angle_step;
  p.rotation_cost = s.planner.rotation_cost;
  return p;
}

std::unique_ptr<Planner> make_planner(const std::string& name, const scenario::Scenario& s, const PlanParams& params,
                                      const geom::Polygon& shape) {
  auto checker = std::make_shared<PolygonValidityChecker>(shape, s.workspace.width, s.workspace.height, s.obstacles);
  checker->set_push_rule(s.push_rule());
  const double w = s.workspace.width, h = s.workspace.height;
  if (name == "dijkstra" || name.empty()) {
    return std::make_unique<LayeredGridPlanner>(checker, w, h, params, GridSearch::kDijkstra);
  }
  if (name == "astar") return std::make_unique<LayeredGridPlanner>(checker, w, h, params, GridSearch::kAStar);
  const std::string prefix = "ompl:";
  if (name.rfind(prefix, 0) == 0) {
    const auto algorithm = ompl_algorithm(name.substr(prefix.size()));
    if (algorithm) return std::make_unique<OmplPlanner>(*algorithm, checker, w, h, params);
  }
  return nullptr;
}

void finalize_path(PlanResult& r, const PlanParams& params) {
  std::vector<Pose> merged;
  for (Pose p : r.poses) {
    p.theta = geom::wrap_angle(p.theta);
    if (!merged.empty()) {
      const Pose& last = merged.back();
      if (!moves(last, p) && !turns(last, p)) continue;  // repeated pose
    }
    if (merged.size() >= 2) {
      const Pose& a = merged[merged.size() - 2];
      const Pose& b = merged.back();
      const double turn_ab = geom::wrap_angle(b.theta - a.theta), turn_bp = geom::wrap_angle(p.theta - b.theta);
      const bool ab_translation = !turns(a, b), bp_translation = !turns(b, p);
      if (ab_translation && bp_translation) {
        const Vec2 u = b.position() - a.position();
        const Vec2 v = p.position() - b.position();
        if (std::abs(geom::cross(u, v)) < 1e-9 * u.norm() * v.norm() && u.dot(v) > 0.0) {
          merged.back() = p;  // same direction: one longer push
          continue;
        }
      }
      const bool ab_rotation = !ab_translation && !moves(a, b);
      const bool bp_rotation = !bp_translation && !moves(b, p);
      // One rotation while it keeps turning the same way and stays under
      // 180°, so the pair's wrapped difference still names its direction.
      if (ab_rotation && bp_rotation && turn_ab * turn_bp > 0.0 && std::abs(turn_ab + turn_bp) < geom::kPi - 1e-6) {
        merged.back() = p;
        continue;
      }
    }
    merged.push_back(p);
  }
  r.poses = std::move(merged);
  const PathTotals t = path_totals(r.poses, params);
  r.segments = t.segments;
  r.rotations = t.rotations;
  r.length = t.length;
  r.cost = t.cost;
}

PathTotals path_totals(const std::vector<Pose>& poses, const PlanParams& params) {
  PathTotals t;
  for (std::size_t i = 1; i < poses.size(); ++i) {
    if (moves(poses[i - 1], poses[i])) {
      ++t.segments;
      t.length += (poses[i].position() - poses[i - 1].position()).norm();
    } else {
      ++t.rotations;
    }
    t.cost += motion_cost(poses[i - 1], poses[i], params);
  }
  return t;
}

}  // namespace rp::planner
