#pragma once
// Readers of a run's rp/ topics that hand each sample on as its CDR bytes
// with its topic and times: what rp_record writes and rp_view draws. The
// per-robot topics of robots 1..N are read from the start, those of any
// robot that joins later from rp/fleet. Best-effort readers with a deep
// history (Qos::Record) on the per-step topics: a tap never slows the run.

#include "rigorpush/common/dds/messages.hpp"

#include <chrono>
#include <cstdint>
#include <functional>
#include <memory>
#include <set>
#include <string>
#include <vector>

namespace rp::recorder {

struct Item {
  std::string topic;
  std::string type;  ///< IDL name, "rp::msg::World"
  std::string cdr;
  std::uint64_t log_time = 0;      ///< ns since the epoch, when taken (never decreasing)
  std::uint64_t publish_time = 0;  ///< ns, the writer's source timestamp
};

/// Which topics to read: every rp/ topic, or what a picture of the run needs
/// (world, plan reply, status, fleet, replies).
enum class TapSet { All, Scene };

class Taps {
 public:
  /// Creates the readers on `p`. They are attached to no waiter: the owner
  /// drains them every kPollPeriod instead of waking for each sample, for a
  /// tap woken 26,000 times a second (3 robots at 2,000 steps/s) took a
  /// core's share from the lockstep on a 2-core machine (steps/s halved);
  /// the deep history holds what arrives in between.
  Taps(dds::Participant& p, TapSet set, int robots);
  ~Taps();
  /// Appends every sample taken since the last call to `out`.
  void drain(std::vector<Item>& out);
  /// True once the world topic and every per-robot topic of robots 1..N
  /// (the physics server's and the controller's writers, made before any
  /// robot) have a matched writer.
  bool hears_core_writers() const;

 private:
  struct Tap;
  template <typename T>
  struct TypedTap;
  template <typename T>
  TypedTap<T>& tap(const std::string& topic, dds::Qos qos, const std::string& partition = "");
  void tap_robot(std::uint16_t id, bool core = false);

  dds::Participant& participant_;
  TapSet set_;
  std::vector<std::unique_ptr<Tap>> taps_;
  std::vector<const Tap*> core_;  ///< the taps hears_core_writers() looks at
  std::set<std::uint16_t> robots_;
  std::vector<std::uint16_t> pending_robots_;
  std::uint64_t clock_ = 0;
};

/// How often a tap's owner drains it: 10 ms, 20 samples a topic at 2,000
/// steps/s, well inside Qos::Record's 1024.
inline constexpr std::chrono::milliseconds kPollPeriod{10};

/// ns since the Unix epoch.
std::uint64_t now_ns();

}  // namespace rp::recorder
