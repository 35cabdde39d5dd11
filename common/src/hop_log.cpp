#include "rigorpush/common/hop_log.hpp"

#include <time.h>

#include <cstdlib>
#include <fstream>

namespace rp {

const char* to_string(Hop h) {
  switch (h) {
    case Hop::PhysicsPublish:
      return "physics_publish";
    case Hop::PhysicsCommands:
      return "physics_commands";
    case Hop::RobotState:
      return "robot_state";
    case Hop::RobotRequest:
      return "robot_request";
    case Hop::RobotReply:
      return "robot_reply";
    case Hop::RobotCommand:
      return "robot_command";
    case Hop::ControllerWorld:
      break;
  }
  return "controller_world";
}

HopLog::HopLog(std::string dir, std::string node) : dir_(std::move(dir)), node_(std::move(node)) {
  if (enabled()) events_.reserve(1 << 16);
}

HopLog::~HopLog() { flush(); }

HopLog& HopLog::process(const std::string& node) {
  const char* dir = std::getenv("RP_HOP_LOG");
  static HopLog log(dir ? dir : "", node);
  return log;
}

void HopLog::record(Hop hop, std::uint32_t step) {
  if (!enabled()) return;
  timespec ts{};
  clock_gettime(CLOCK_MONOTONIC, &ts);
  events_.push_back({static_cast<std::uint64_t>(ts.tv_sec) * 1000000000ull + static_cast<std::uint64_t>(ts.tv_nsec),
                     step, hop});
}

void HopLog::flush() {
  if (!enabled() || events_.empty()) return;
  std::ofstream out(dir_ + "/hops_" + node_ + ".csv");
  out << "step,hop,t_ns\n";
  for (const Event& e : events_) out << e.step << ',' << to_string(e.hop) << ',' << e.t_ns << '\n';
  events_.clear();
}

}  // namespace rp
