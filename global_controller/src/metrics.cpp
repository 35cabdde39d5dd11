#include "rigorpush/controller/metrics.hpp"

#include "rigorpush/common/geometry.hpp"

#include <cmath>
#include <cstdio>

namespace rp::controller {

void RunningStats::add(double v) {
  ++n_;
  const double d = v - mean_;
  mean_ += d / static_cast<double>(n_);
  m2_ += d * (v - mean_);
  if (n_ == 1 || v > max_) max_ = v;
}

double RunningStats::stddev() const { return n_ > 1 ? std::sqrt(m2_ / static_cast<double>(n_)) : 0.0; }

nlohmann::json RunningStats::to_json() const {
  if (n_ == 0) return {{"max", nullptr}, {"mean", nullptr}, {"std", nullptr}};
  return {{"max", max_}, {"mean", mean_}, {"std", stddev()}};
}

std::string trace_header() { return "step,task_index,task_type,subtask,x,y,theta_deg,deviation\n"; }

std::string format_trace_row(const TraceRow& r) {
  char buf[256];
  std::snprintf(buf, sizeof buf, "%u,%zu,%s,%s,%.4f,%.4f,%.4f,%.4f\n", r.step, r.task_index,
                std::string(to_string(r.task_type)).c_str(), std::string(to_string(r.subtask)).c_str(), r.x, r.y,
                geom::rad_to_deg(r.theta), r.deviation);
  return buf;
}

void RunMetrics::add_deviation(double deviation, bool rotate) { (rotate ? rotate_ : push_).add(deviation); }

void RunMetrics::add_behavior(Behavior b) {
  const auto i = static_cast<std::size_t>(b);
  if (i < behavior_.size()) ++behavior_[i];
}

void RunMetrics::add_contact(const ContactRecord& c) {
  // Avoiding is what a robot moving freely does in a crowd (going round M,
  // to or at its rest point): its contacts count as the reposition's.
  auto moving = [](Behavior b) { return b == Behavior::Repositioning || b == Behavior::Avoiding; };
  const bool a_rep = moving(c.behavior_a);
  const bool b_rep = moving(c.behavior_b);
  if (c.kind == ContactKind::RobotRobot && (a_rep || b_rep)) ++rr_;
  if (c.kind == ContactKind::RobotObject && a_rep) ++ro_;
}

nlohmann::json RunMetrics::behavior_pct() const {
  std::uint64_t total = 0;
  for (Behavior b : kListedBehaviors) total += behavior_steps(b);
  nlohmann::json j = nlohmann::json::object();
  for (Behavior b : kListedBehaviors) {
    j[std::string(to_string(b))] =
        total ? 100.0 * static_cast<double>(behavior_steps(b)) / static_cast<double>(total) : 0.0;
  }
  return j;
}

}  // namespace rp::controller
