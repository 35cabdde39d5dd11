#pragma once
// Per-step timestamps of the lockstep's hops, for measuring where a step's
// time goes (launch_scripts/hop_times.py). Off unless the environment
// variable RP_HOP_LOG names a directory; then each process keeps its events
// in memory (a push per event, no I/O on the step's path) and writes
// DIR/hops_<node>.csv when it ends. Times are CLOCK_MONOTONIC nanoseconds,
// one clock for every process on a host (network namespaces included).

#include <cstdint>
#include <string>
#include <vector>

namespace rp {

enum class Hop : std::uint8_t {
  PhysicsPublish = 0,   ///< physics: step k's states and world written
  PhysicsCommands = 1,  ///< physics: the last command of step k taken
  RobotState = 2,       ///< robot: its state of step k taken
  RobotRequest = 3,     ///< robot: its first request of step k written
  RobotReply = 4,       ///< robot: the reply that settled its decision for step k taken
  RobotCommand = 5,     ///< robot: its command of step k written
  ControllerWorld = 6,  ///< controller: the world of step k applied
};

/// The name of a hop in the CSV ("physics_publish", ...).
const char* to_string(Hop h);

class HopLog {
 public:
  /// Logs nothing if `dir` is empty.
  HopLog(std::string dir, std::string node);
  ~HopLog();
  HopLog(const HopLog&) = delete;
  HopLog& operator=(const HopLog&) = delete;

  /// The process's log, from RP_HOP_LOG, named `node` ("physics",
  /// "robot_3", ...) by its first caller.
  static HopLog& process(const std::string& node);

  bool enabled() const { return !dir_.empty(); }
  void record(Hop hop, std::uint32_t step);
  /// Writes DIR/hops_<node>.csv (step,hop,t_ns); also done on destruction.
  void flush();

 private:
  struct Event {
    std::uint64_t t_ns;
    std::uint32_t step;
    Hop hop;
  };
  std::string dir_, node_;
  std::vector<Event> events_;
};

}  // namespace rp
