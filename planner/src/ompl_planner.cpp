#include "rigorpush/planner/ompl_planner.hpp"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <chrono>
#include <cmath>
#include <mutex>

namespace rp::planner {

namespace ob = ompl::base;
namespace og = ompl::geometric;
using geom::Pose;

std::optional<OmplAlgorithm> ompl_algorithm(const std::string& name) {
  if (name == "rrtconnect") return OmplAlgorithm::kRrtConnect;
  if (name == "rrtstar") return OmplAlgorithm::kRrtStar;
  if (name == "prmstar") return OmplAlgorithm::kPrmStar;
  return std::nullopt;
}

double ompl_heading_weight(const PlanParams& params) {
  // d times what turning by one radian costs: OMPL's length = our cost · d.
  return params.grid_spacing * motion_cost(Pose{0.0, 0.0, 0.0}, Pose{0.0, 0.0, 1.0}, params);
}

namespace {

Pose to_pose(const ob::State* s) {
  const auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  return Pose{se2->getX(), se2->getY(), se2->getYaw()};
}

void set_state(ob::State* s, const Pose& p) {
  auto* se2 = s->as<ob::SE2StateSpace::StateType>();
  se2->setXY(p.x, p.y);
  se2->setYaw(geom::wrap_angle(p.theta));
}

// A motion is what the controller can push: one checked translation and one
// checked in-place rotation (decompose_motion), the same test the grid's
// edges pass, not OMPL's interpolation at a resolution.
class PureMotionValidator final : public ob::MotionValidator {
 public:
  PureMotionValidator(const ob::SpaceInformationPtr& si, const ValidityChecker& checker)
      : ob::MotionValidator(si), checker_(checker) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    const bool ok = decompose_motion(checker_, to_pose(s1), to_pose(s2)).has_value();
    // OMPL counts in these; PRM* calls from two threads.
    std::lock_guard<std::mutex> lock(mutex_);
    (ok ? valid_ : invalid_)++;
    return ok;
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2, std::pair<ob::State*, double>& last_valid) const override {
    if (checkMotion(s1, s2)) return true;
    if (last_valid.first != nullptr) si_->copyState(last_valid.first, s1);
    last_valid.second = 0.0;
    return false;
  }

 private:
  const ValidityChecker& checker_;
  mutable std::mutex mutex_;
};

}  // namespace

OmplPlanner::OmplPlanner(OmplAlgorithm algorithm, std::shared_ptr<const ValidityChecker> checker, double width,
                         double height, PlanParams params)
    : Planner(std::move(checker)), algorithm_(algorithm), width_(width), height_(height), params_(params) {}

std::string OmplPlanner::name() const {
  switch (algorithm_) {
    case OmplAlgorithm::kRrtConnect:
      return "ompl:rrtconnect";
    case OmplAlgorithm::kRrtStar:
      return "ompl:rrtstar";
    case OmplAlgorithm::kPrmStar:
      return "ompl:prmstar";
  }
  return "ompl";
}

namespace {
ob::SpaceInformationPtr space_information(double width_, double height_, const PlanParams& params_,
                                          const std::shared_ptr<const ValidityChecker>& checker_) {
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  bounds.setLow(0, 0.0);
  bounds.setHigh(0, width_);
  bounds.setLow(1, 0.0);
  bounds.setHigh(1, height_);
  space->setBounds(bounds);
  space->setSubspaceWeight(1, ompl_heading_weight(params_));
  auto si = std::make_shared<ob::SpaceInformation>(space);
  const std::shared_ptr<const ValidityChecker> checker = checker_;
  si->setStateValidityChecker([checker](const ob::State* s) { return checker->pose_valid(to_pose(s)); });
  si->setMotionValidator(std::make_shared<PureMotionValidator>(si, *checker_));
  si->setup();
  return si;
}

/// The planner of `algorithm_`, and its stop condition in `stop`.
ob::PlannerPtr make_planner(OmplAlgorithm algorithm_, const ob::SpaceInformationPtr& si, Termination& budget,
                            std::function<bool()>& stop) {
  stop = [&budget] { return budget.tick(); };
  switch (algorithm_) {
    case OmplAlgorithm::kRrtConnect:
      return std::make_shared<og::RRTConnect>(si);
    case OmplAlgorithm::kRrtStar:
      return std::make_shared<og::RRTstar>(si);
    case OmplAlgorithm::kPrmStar: {
      auto prm = std::make_shared<og::PRMstar>(si);
      // PRM* evaluates its condition from two threads: count milestones,
      // which only the roadmap thread adds, instead of calls.
      const std::uint64_t cap = budget.max_iterations();
      og::PRMstar* raw = prm.get();
      stop = [raw, cap, &budget] { return raw->milestoneCount() >= cap || budget.deadline_passed(); };
      return prm;
    }
  }
  return nullptr;
}
}  // namespace

void OmplPlanner::solve(const Pose& start, const Pose& goal, Termination& budget, PlanResult& r) {
  const Stopwatch clock;

  // OMPL logs to stderr on its own; our result carries what went wrong. The
  // seed generator is global: re-seeding it before any of this plan's RNGs
  // exist makes their seeds a function of ours (OMPL complains when seeds
  // were drawn before, and re-seeds anyway).
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(params_.seed == 0 ? 1u : params_.seed);

  const ob::SpaceInformationPtr si = space_information(width_, height_, params_, checker_);
  ob::ScopedState<ob::SE2StateSpace> s(si->getStateSpace()), g(si->getStateSpace());
  set_state(s.get(), start);
  set_state(g.get(), goal);
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  pdef->setStartAndGoalStates(s, g, 1e-6);
  pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));

  std::function<bool()> stop;
  const ob::PlannerPtr planner = make_planner(algorithm_, si, budget, stop);
  planner->setProblemDefinition(pdef);
  planner->setup();
  r.build_ms = clock.ms();

  const ob::PlannerStatus status = planner->solve(ob::PlannerTerminationCondition(stop));
  {
    ob::PlannerData data(si);
    planner->getPlannerData(data);
    r.vertices = data.numVertices();
  }
  r.expanded = algorithm_ == OmplAlgorithm::kPrmStar ? r.vertices : budget.count();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) {
    r.code = PlanError::kBudgetExhausted;
    r.error = name() + ": no exact solution within the budget (" + status.asString() + ")";
    return;
  }
  og::PathGeometric path(*pdef->getSolutionPath()->as<og::PathGeometric>());
  // Only simplifications that join existing vertices: shortcutPath would cut
  // a motion at an SE(2)-interpolated point, and a piece of a checked
  // "translate, then turn" motion, interpolated OMPL's way, is a different
  // motion nobody checked.
  og::PathSimplifier simplifier(si);
  simplifier.reduceVertices(path);
  simplifier.collapseCloseVertices(path);
  simplifier.reduceVertices(path);
  std::vector<Pose> states;
  for (std::size_t i = 0; i < path.getStateCount(); ++i)
    states.push_back(to_pose(path.getState(static_cast<unsigned int>(i))));
  to_pure_motions(std::move(states), start, goal, r);
}

void OmplPlanner::to_pure_motions(std::vector<Pose> states, const Pose& start, const Pose& goal, PlanResult& r) const {
  states.front() = start;  // exact ends, not OMPL's copies within tolerance
  if (moves(states.back(), goal) || turns(states.back(), goal)) {
    states.push_back(goal);
  } else {
    states.back() = goal;
  }
  r.poses.push_back(start);
  for (std::size_t i = 1; i < states.size(); ++i) {
    auto pieces = decompose_motion(*checker_, states[i - 1], states[i]);
    if (!pieces) {
      r.poses.clear();
      r.code = PlanError::kBadRequest;
      r.error = name() + ": the simplified path's motion " + std::to_string(i) + " has no collision-free decomposition";
      return;
    }
    r.poses.insert(r.poses.end(), pieces->begin() + 1, pieces->end());
  }
  r.ok = true;
  finalize_path(r, params_);
}

}  // namespace rp::planner
