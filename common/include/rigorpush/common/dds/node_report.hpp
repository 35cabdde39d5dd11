#pragma once
// The end-of-run accounting sample each node publishes on rp/node_report, so
// the controller can put every process's written bytes in summary.json.

#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/traffic.hpp"

#include <rigorpush.h>

#include <chrono>
#include <cstdint>
#include <string>
#include <vector>

namespace rp::dds {

msg::NodeReport make_node_report(const std::string& node, std::uint16_t robot_id, const TrafficCounter& traffic,
                                 std::uint64_t dropped, const std::vector<std::uint32_t>& behavior_steps = {});

/// Owns the node's report writer from start-up (so it is long matched when
/// the run ends) and publishes the report once, waiting for its delivery.
class NodeReporter {
 public:
  explicit NodeReporter(Participant& p);
  /// Publishes the report, waits for its delivery, then lingers until its
  /// reader (the controller) has left, at most `linger`. The controller
  /// thus leaves first and never sees 50 participants go at once: Fast DDS
  /// 2.9's discovery has aborted on an internal assertion
  /// (PDP::check_remote_participant_liveliness) in a controller watching
  /// 48 robots leave, after the run was over, failing a completed run.
  void publish(const msg::NodeReport& report, std::chrono::milliseconds linger = std::chrono::milliseconds(3000));

 private:
  Writer<msg::NodeReport> writer_;
};

}  // namespace rp::dds
