#include "rigorpush/common/dds/node_report.hpp"

#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/topics.hpp"

#include <algorithm>
#include <thread>

namespace rp::dds {

msg::NodeReport make_node_report(const std::string& node, std::uint16_t robot_id, const TrafficCounter& traffic,
                                 std::uint64_t dropped, const std::vector<std::uint32_t>& behavior_steps) {
  msg::NodeReport r;
  r.node(node);
  r.robot_id(robot_id);
  r.dropped_samples(static_cast<std::uint32_t>(std::min<std::uint64_t>(dropped, UINT32_MAX)));
  for (const auto& [topic, t] : traffic.snapshot()) {
    if (r.topics().size() >= 16) break;
    msg::TopicBytes tb;
    tb.topic(topic);
    tb.samples(t.samples);
    tb.bytes(t.bytes);
    r.topics().push_back(tb);
  }
  for (std::size_t i = 0; i < behavior_steps.size() && i < 16; ++i) r.behavior_steps().push_back(behavior_steps[i]);
  return r;
}

NodeReporter::NodeReporter(Participant& p) : writer_(p, topics::kNodeReport, Qos::Latched, kUncounted) {}

void NodeReporter::publish(const msg::NodeReport& report, std::chrono::milliseconds linger) {
  writer_.write(report);
  writer_.wait_for_acks(std::chrono::milliseconds(2000));
  const auto until = std::chrono::steady_clock::now() + linger;
  while (writer_.matched() > 0 && std::chrono::steady_clock::now() < until) {
    std::this_thread::sleep_for(std::chrono::milliseconds(20));
  }
}

}  // namespace rp::dds
