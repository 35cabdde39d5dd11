#pragma once
// Stall detection and the recovery ladder (issue 12). A run must never push
// silently into its step limit: the path monitor feeds the detector every
// step's measures, and a task none of whose measures improves for a window
// of steps is stalled. The ladder then says what to try: re-issue the task
// (the teams reposition to fresh slots), re-plan the rest of the path from
// M's pose, and at last fail with a reason.
//
// Units: px, radians, time-steps.

#include "rigorpush/common/protocol.hpp"
#include "rigorpush/common/scenario.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

namespace rp::controller {

struct StallParams {
  std::uint32_t window_steps = 2000;  ///< steps without progress that make a stall
  double length_epsilon = 0.5;        ///< px a length measure must gain to count as progress
  double angle_epsilon = 0.0034907;   ///< rad (0.2°) an angle measure must gain
  /// px a push must advance along its segment in every window while more
  /// than twice this remains, and rad a rotation must turn: a task that
  /// keeps improving by crumbs (a reorientation after every 2 px) is as
  /// stuck as one that does not move, and would run into the step limit.
  double crawl_length = 10.0;
  double crawl_angle = 0.2;

  /// The window from the scenario's controller.stall_steps, or by default
  /// the time a robot at MAX_SPEED takes to go three times round M's
  /// buffer ring (diameter + 2 buffers): long enough for every team to move
  /// to the points a new sub-task needs, and scaled with M and the robots.
  /// A crawl is less than a robot diameter per window along a push, or the
  /// angle that moves M's farthest point a robot diameter in a rotation.
  static StallParams from_scenario(const scenario::Scenario& s);
};

/// What the monitor measured of the current task this step.
struct TaskProgress {
  std::size_t task_index = 0;
  TaskType type = TaskType::None;
  double remaining = 0.0;           ///< px along a push still to go
  double lateral = 0.0;             ///< |px| of C off the segment's line
  double heading_error = 0.0;       ///< |rad| off the task's heading
  double rotation_remaining = 0.0;  ///< rad of a rotation still to turn
  double off_centre = 0.0;          ///< px of C from the rotation's centre
};

/// Watches one task at a time: a new task index starts a new watch.
/// Repositions and settling are not watched (their own timeouts end them).
class StallDetector {
 public:
  explicit StallDetector(StallParams p) : params_(p) {}
  /// Feeds step `step`; true if the task is stalled (no measure improved for
  /// window_steps). Stays true until restart() or a new task.
  bool update(std::uint32_t step, const TaskProgress& p);
  /// After a recovery: the watch starts afresh at `step`.
  void restart(std::uint32_t step);
  bool stalled() const { return stalled_; }
  /// Steps since the last progress.
  std::uint32_t since_progress(std::uint32_t step) const { return step - last_progress_; }
  /// True when the stall is a crawl: the task kept improving, too slowly.
  bool crawling() const { return crawling_; }
  /// A crawl's gain over its window: px along a push, rad of a rotation.
  double crawl_gain() const { return crawl_gain_; }
  const StallParams& params() const { return params_; }

 private:
  bool improves(double& best, double value, double epsilon);
  void watch(std::uint32_t step, const TaskProgress& p);
  /// The crawl check at the end of each window of the task's main measure.
  void check_crawl(std::uint32_t step, const TaskProgress& p);

  StallParams params_;
  bool watching_ = false;
  std::size_t task_index_ = 0;
  std::uint32_t last_progress_ = 0;
  bool stalled_ = false;
  bool crawling_ = false;
  double crawl_gain_ = 0.0;
  std::uint32_t window_start_ = 0;
  double window_value_ = 0.0;
  double best_remaining_ = 0, best_lateral_ = 0, best_heading_ = 0, best_rotation_ = 0, best_off_centre_ = 0;
};

/// The recovery rungs, in the order they are tried.
enum class Rung : std::uint8_t {
  kReissueTask,  ///< the teams reposition to fresh slots and the task goes on
  kReplan,       ///< the planner plans the rest of the path from M's pose
  kFail,         ///< the run ends with the stall as its reason
};
const char* rung_name(Rung r);

/// Which rung a stall gets: the first stall of a task re-issues it, the
/// second re-plans, the third fails. A task that completes puts the ladder
/// back on its first rung. Re-plans are capped per run, so a path that
/// stalls anew after every plan still ends.
class RecoveryLadder {
 public:
  static constexpr int kMaxReplans = 3;
  /// The rung for a stall now.
  Rung next();
  void task_completed() { stalls_ = 0; }
  int replans() const { return replans_; }
  int recoveries() const { return recoveries_; }

 private:
  int stalls_ = 0;
  int replans_ = 0;
  int recoveries_ = 0;
};

/// The plan's physical lower bound (issue 13), time-steps: C's path length
/// (px), plus the arc M's farthest point sweeps in the rotations
/// (`rotation_rad` summed), plus the shortest taxi (the straight way from
/// the entrance to M's nearest edge, less a robot radius), all at
/// MAX_SPEED. No team of robots capped at MAX_SPEED can do it faster.
double physical_bound_steps(const scenario::Scenario& s, double length_px, double rotation_rad);

/// The default step limit of a run (issue 12): `factor` times
/// physical_bound_steps, at least `factor`.
std::uint32_t plan_step_limit(const scenario::Scenario& s, double length_px, double rotation_rad,
                              double factor = 20.0);

}  // namespace rp::controller
