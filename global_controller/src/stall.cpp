#include "rigorpush/controller/stall.hpp"

#include "rigorpush/common/pose_filter.hpp"

#include <algorithm>
#include <cmath>

namespace rp::controller {

StallParams StallParams::from_scenario(const scenario::Scenario& s) {
  StallParams p;
  if (s.controller.stall_steps > 0) {
    p.window_steps = static_cast<std::uint32_t>(s.controller.stall_steps);
  } else {
    const double ring = geom::kPi * (s.object_diameter() + 2.0 * s.buffer());
    p.window_steps = static_cast<std::uint32_t>(std::ceil(3.0 * ring / (s.robots.max_speed * kStepSeconds)));
  }
  // Progress is what a sub-task's threshold can see: half the alignment
  // epsilon, a fifth of the orientation one.
  // On a noisy estimate, not less than three of its deviations: a new best
  // by less is mostly the noise's record low.
  const EstimateError noise = estimate_error(s);
  p.length_epsilon = std::max(0.5 * s.controller.align_epsilon, 3.0 * noise.position);
  p.angle_epsilon = std::max(0.2 * s.controller.orient_epsilon, 3.0 * noise.heading);
  p.crawl_length = s.robots.diameter;
  p.crawl_angle = s.robots.diameter / std::max(1e-9, 0.5 * s.object_diameter());
  return p;
}

bool StallDetector::improves(double& best, double value, double epsilon) {
  if (value < best - epsilon) {
    best = value;
    return true;
  }
  return false;
}

void StallDetector::restart(std::uint32_t step) {
  watching_ = false;
  stalled_ = false;
  crawling_ = false;
  last_progress_ = step;
}

void StallDetector::watch(std::uint32_t step, const TaskProgress& p) {
  watching_ = true;
  stalled_ = false;
  crawling_ = false;
  task_index_ = p.task_index;
  last_progress_ = step;
  window_start_ = step;
  window_value_ = p.type == TaskType::Push ? p.remaining : p.rotation_remaining;
  best_remaining_ = p.remaining;
  best_lateral_ = p.lateral;
  best_heading_ = p.heading_error;
  best_rotation_ = p.rotation_remaining;
  best_off_centre_ = p.off_centre;
}

void StallDetector::check_crawl(std::uint32_t step, const TaskProgress& p) {
  if (step - window_start_ < params_.window_steps) return;
  const bool push = p.type == TaskType::Push;
  const double main = push ? p.remaining : p.rotation_remaining;
  const double crawl = push ? params_.crawl_length : params_.crawl_angle;
  // Near the end a task has less than a crawl left to gain: only the
  // no-progress rule watches it there.
  if (crawl > 0.0 && window_value_ > 2.0 * crawl && window_value_ - main < crawl) {
    stalled_ = true;
    crawling_ = true;
    crawl_gain_ = window_value_ - main;
  }
  window_start_ = step;
  window_value_ = main;
}

bool StallDetector::update(std::uint32_t step, const TaskProgress& p) {
  const bool watched = p.type == TaskType::Push || p.type == TaskType::Rotate;
  if (!watched) {
    watching_ = false;
    stalled_ = false;
    last_progress_ = step;
    return false;
  }
  if (!watching_ || p.task_index != task_index_) {
    watch(step, p);
    return false;
  }
  const double le = params_.length_epsilon, ae = params_.angle_epsilon;
  // Every measure is tried (no short cut), so each best stays current.
  bool progress = false;
  if (p.type == TaskType::Push) {
    progress |= improves(best_remaining_, p.remaining, le);
    progress |= improves(best_lateral_, p.lateral, le);
    progress |= improves(best_heading_, p.heading_error, ae);
  } else {
    progress |= improves(best_rotation_, p.rotation_remaining, ae);
    progress |= improves(best_off_centre_, p.off_centre, le);
  }
  if (progress) last_progress_ = step;
  if (step - last_progress_ >= params_.window_steps) stalled_ = true;
  if (!stalled_) check_crawl(step, p);
  return stalled_;
}

const char* rung_name(Rung r) {
  switch (r) {
    case Rung::kReissueTask:
      return "re-issue the task";
    case Rung::kReplan:
      return "re-plan from M's pose";
    case Rung::kFail:
      return "fail";
  }
  return "unknown";
}

Rung RecoveryLadder::next() {
  ++stalls_;
  Rung r = Rung::kFail;
  if (stalls_ == 1) {
    r = Rung::kReissueTask;
  } else if (stalls_ == 2 && replans_ < kMaxReplans) {
    r = Rung::kReplan;
    ++replans_;
  }
  if (r != Rung::kFail) ++recoveries_;
  return r;
}

double physical_bound_steps(const scenario::Scenario& s, double length_px, double rotation_rad) {
  const double radius = 0.5 * s.object_diameter();
  const geom::Polygon m = geom::transform(s.object.vertices, s.start);
  const double taxi = std::max(0.0, geom::distance_point_boundary(s.robots.entrance, m) - 0.5 * s.robots.diameter);
  const double px = length_px + rotation_rad * radius + taxi;
  return px / (s.robots.max_speed * kStepSeconds);
}

std::uint32_t plan_step_limit(const scenario::Scenario& s, double length_px, double rotation_rad, double factor) {
  const double steps = physical_bound_steps(s, length_px, rotation_rad);
  return static_cast<std::uint32_t>(std::ceil(factor * std::max(steps, 1.0)));
}

}  // namespace rp::controller
