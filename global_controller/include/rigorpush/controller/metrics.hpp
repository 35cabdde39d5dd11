#pragma once
// What a run measures (DESIGN.md "Results of a run"): deviation statistics,
// behaviour shares, repositioning collisions, the per-step trace, and the
// summary.json document. Pure: the node feeds it and writes the files.

#include "rigorpush/common/protocol.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rp::controller {

/// Running max / mean / standard deviation (Welford).
class RunningStats {
 public:
  void add(double v);
  std::size_t count() const { return n_; }
  double max() const { return max_; }
  double mean() const { return mean_; }
  double stddev() const;
  /// {max, mean, std}, or nulls when nothing was added.
  nlohmann::json to_json() const;

 private:
  std::size_t n_ = 0;
  double mean_ = 0.0, m2_ = 0.0, max_ = 0.0;
};

struct TraceRow {
  std::uint32_t step = 0;
  std::size_t task_index = 0;
  TaskType task_type = TaskType::None;
  SubTask subtask = SubTask::None;
  double x = 0.0, y = 0.0, theta = 0.0;  ///< px, px, rad
  double deviation = 0.0;                ///< px
};

/// One trace.csv line; fixed formatting so identical runs give identical bytes.
std::string format_trace_row(const TraceRow& r);
std::string trace_header();

struct ContactRecord {
  ContactKind kind;
  Behavior behavior_a = Behavior::Waiting;
  Behavior behavior_b = Behavior::Waiting;
};

/// The behaviours summary.json's behavior_pct lists, in the thesis's table
/// order, with avoiding after repositioning (taxiing is counted apart: see
/// taxi_steps).
inline constexpr std::array<Behavior, 7> kListedBehaviors{
    Behavior::Pushing,       Behavior::Rotating, Behavior::Realignment, Behavior::Reorientation,
    Behavior::Repositioning, Behavior::Avoiding, Behavior::Waiting};

class RunMetrics {
 public:
  void add_deviation(double deviation, bool rotate);
  /// One robot-step in which `b` won the robot's arbitration.
  void add_behavior(Behavior b);
  /// Begin-contacts of a step; counts those of repositioning robots.
  void add_contact(const ContactRecord& c);

  const RunningStats& push_deviation() const { return push_; }
  const RunningStats& rotate_deviation() const { return rotate_; }
  std::uint64_t reposition_robot_robot() const { return rr_; }
  std::uint64_t reposition_robot_object() const { return ro_; }
  std::uint64_t behavior_steps(Behavior b) const { return behavior_[static_cast<std::size_t>(b)]; }
  /// Shares (0-100) of the six behaviours DESIGN.md lists, over the
  /// robot-steps any of them won (taxiing and avoiding are not among them).
  nlohmann::json behavior_pct() const;

 private:
  RunningStats push_, rotate_;
  std::uint64_t rr_ = 0, ro_ = 0;
  std::array<std::uint64_t, static_cast<std::size_t>(Behavior::Count)> behavior_{};
};

}  // namespace rp::controller
