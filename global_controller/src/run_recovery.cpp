// The run's answers to a push that cannot go on (issue 12): a team too weak
// for M's floor friction is refused at the start (team_sizing.hpp); a stalled task climbs the
// recovery ladder (stall.hpp) and the run never runs silently to its limit.
#include "rigorpush/controller/run.hpp"
#include "rigorpush/controller/couple_axis.hpp"
#include "rigorpush/controller/task_list.hpp"
#include "rigorpush/controller/team_sizing.hpp"

#include <spdlog/fmt/fmt.h>
#include <spdlog/spdlog.h>

#include <cmath>
#include <utility>

namespace rp::controller {

namespace {

double total_rotation(const std::vector<geom::Pose>& poses) {
  double sum = 0.0;
  for (std::size_t i = 1; i < poses.size(); ++i) sum += std::abs(geom::wrap_angle(poses[i].theta - poses[i - 1].theta));
  return sum;
}

}  // namespace

std::optional<std::string> Run::push_force_problem() const {
  int robots = 0;
  for (const auto& [id, m] : fleet_.members()) robots += m.lost ? 0 : 1;
  if (auto weak = too_weak(scenario_, robots)) return weak;
  // Every robot can join a rotation's couple (role_switch.hpp), but a team
  // smaller than both sides of it never turns M: refused now, not after a
  // stall, a re-plan and a second stall (a 60-kg M at 24 robots: a couple
  // of 13 a side, 4561 steps to fail).
  const int couple = monitor_ ? monitor_->largest_couple() : 1;
  if (robots >= 2 * couple) return std::nullopt;
  return fmt::format(
      "M's rotation needs {:.1f} N·m against the floor ({:g} kg, floor friction {:g}): a couple of {} robot(s) a "
      "side of {:.1f} N, {} robots; the team has {}",
      force_needs(scenario_).turn, scenario_.object.mass, scenario_.object.floor_friction, couple,
      scenario_.robots.max_force, 2 * couple, robots);
}

std::vector<Task> Run::tasks_for(const std::vector<geom::Pose>& poses) const {
  return with_couple_axes(build_tasks(poses), scenario_.object.vertices, StabilizerParams::from_scenario(scenario_));
}

void Run::set_step_limit(const PlanResult& r, std::uint32_t from_step) {
  if (physical_bound_ == 0.0) physical_bound_ = physical_bound_steps(scenario_, r.length, total_rotation(r.poses));
  if (scenario_.controller.max_steps > 0) {
    step_limit_ = static_cast<std::uint32_t>(scenario_.controller.max_steps);
    return;
  }
  const std::uint32_t limit = from_step + plan_step_limit(scenario_, r.length, total_rotation(r.poses));
  if (first_step_limit_ == 0) first_step_limit_ = limit;
  // A re-plan earns the new path its own bound, but the run as a whole
  // gets at most twice the first plan's: re-plans that each stall again
  // must not stretch a run without end (one ran 102,856 steps).
  step_limit_ = std::min(std::max(step_limit_, limit), 2 * first_step_limit_);
  spdlog::info("step limit {} (20x the plan's lower bound)", step_limit_);
}

void Run::recover(std::uint32_t k, const std::vector<RobotView>& views) {
  const std::string what = monitor_->stall_report(k);
  const Rung rung = replan_pending_ != 0 ? Rung::kFail : ladder_.next();
  recoveries_.push_back({k, rung, what});
  spdlog::warn("step {}: stall: {}; recovery: {}", k, what, rung_name(rung));
  if (rung == Rung::kReissueTask) {
    monitor_->reissue_task(k, views);
  } else if (rung == Rung::kReplan) {
    // The teams stand back while the planner works; its answer replaces
    // the rest of the path (on_replan).
    replan_buffer_ = scenario_.buffer();
    request_replan();
    monitor_->reissue_task(k, views);
  } else {
    std::string tried;
    for (const Recovery& r : recoveries_) {
      if (r.rung != Rung::kFail) tried += fmt::format("{}{} at step {}", tried.empty() ? "" : ", ", rung_name(r.rung), r.step);
    }
    fail("stalled: " + what + (tried.empty() ? "" : "; recovery tried: " + tried));
  }
}

void Run::request_replan() {
  replan_pending_ = next_request_id_++;
  replan_due_ = applied_step_.value_or(0) + params_.replan_wait_steps;
  replan_answer_.reset();
  outbox_.emplace_back(PlanRequestOut{replan_pending_, estimate_, scenario_.goal, replan_buffer_});
}

void Run::apply_replan() {
  const PlanResult r = *std::exchange(replan_answer_, std::nullopt);
  held_since_.reset();
  on_replan(r);
  if (!over() && !holding()) answer_pending(*applied_step_);
}

void Run::on_replan(const PlanResult& r) {
  replan_pending_ = 0;
  const std::uint32_t k = applied_step_.value_or(0);
  if (!r.ok && replan_buffer_ > 0.0) {
    // M drifted near an obstacle, where M' with the full buffer no longer
    // fits: the rest of the way with less room round M beats no way. Half,
    // a quarter, then M itself.
    replan_buffer_ = replan_buffer_ > 0.3 * scenario_.buffer() ? 0.5 * replan_buffer_ : 0.0;
    spdlog::warn("step {}: re-plan failed ({}); again with a {:.1f} px buffer", k, r.error, replan_buffer_);
    request_replan();
    return;
  }
  if (!r.ok) {
    fail("stalled: " + recoveries_.back().stall + "; the re-plan from M's pose failed: " + r.error);
    return;
  }
  spdlog::info("step {}: re-plan: {} segments, {} rotations, length {:.1f}", k, r.segments, r.rotations, r.length);
  monitor_->replace_rest(tasks_for(r.poses), k, last_views_);
  set_step_limit(r, k);
}

}  // namespace rp::controller
