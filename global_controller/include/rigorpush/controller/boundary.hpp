#pragma once
// The one place the controller converts samples to core types and back:
// every sample the node takes goes through here, so the fuzzers (fuzz/)
// can feed it arbitrary bytes through the generated types. No middleware.

#include "rigorpush/controller/run.hpp"

#include <rigorpush.h>

#include <vector>

namespace rp::controller {

/// A request the core may take: finite position, known point types.
bool request_valid(const msg::GcRequest& r);
Request from_msg(const msg::GcRequest& r);
PlanResult from_msg(const msg::PlanReply& r);
/// Behaviour codes outside the enumeration read as Waiting.
WorldView from_msg(const msg::World& w);
std::vector<ContactRecord> from_msg(const msg::Contacts& c);
NodeTraffic from_msg(const msg::NodeReport& r);
msg::GcReply to_msg(const Reply& rep);
msg::RunStatus to_msg(const StatusView& s);
msg::Fleet to_msg(const FleetView& f);

}  // namespace rp::controller
