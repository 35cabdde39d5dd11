#pragma once
// The end-of-run accounting sample each node publishes on rp/node_report, so
// the controller can put every process's written bytes in summary.json.

#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/traffic.hpp"

#include <rigorpush.h>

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
  void publish(const msg::NodeReport& report);

 private:
  Writer<msg::NodeReport> writer_;
};

}  // namespace rp::dds
