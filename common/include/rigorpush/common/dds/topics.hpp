#pragma once
// Topic names of DESIGN.md "Processes and topics", in one place.

#include <cstdint>
#include <string>

namespace rp::topics {

inline constexpr const char* kPlanRequest = "rp/plan_request";
inline constexpr const char* kPlanReply = "rp/plan_reply";
inline constexpr const char* kFleet = "rp/fleet";
inline constexpr const char* kWorld = "rp/world";
inline constexpr const char* kContact = "rp/contact";
inline constexpr const char* kRobotCommand = "rp/robot_command";
inline constexpr const char* kGcRequest = "rp/gc_request";
inline constexpr const char* kRunStatus = "rp/run_status";
inline constexpr const char* kNodeReport = "rp/node_report";

/// Per-robot topics carry the id in the name, as ROS 2 namespaces do.
inline std::string robot_state(std::uint16_t id) { return "rp/robot_" + std::to_string(id) + "/state"; }
inline std::string robot_gc_reply(std::uint16_t id) { return "rp/robot_" + std::to_string(id) + "/gc_reply"; }
/// The partitions robots write their commands and requests in, one each
/// ("robot_<id>", see sender_check.hpp): the readers' pattern.
inline constexpr const char* kRobotPartitions = "robot_*";

/// Traffic classes group all robots' copies of a per-robot topic.
inline constexpr const char* kRobotStateClass = "rp/robot_*/state";
inline constexpr const char* kRobotGcReplyClass = "rp/robot_*/gc_reply";

}  // namespace rp::topics
