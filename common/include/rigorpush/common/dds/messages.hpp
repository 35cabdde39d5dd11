#pragma once
// Binds each generated IDL type to its generated PubSubType for the glue.

#include "rigorpush/common/dds/participant.hpp"

#include "rigorpush/common/dds/checked_type.hpp"

#include <rigorpushPubSubTypes.h>

namespace rp::dds {

#define RP_BIND_PUBSUB(T)                         \
  template <>                                     \
  struct PubSubOf<rp::msg::T> {                   \
    using type = Checked<rp::msg::T##PubSubType>; \
  };

RP_BIND_PUBSUB(PlanRequest)
RP_BIND_PUBSUB(PlanReply)
RP_BIND_PUBSUB(Fleet)
RP_BIND_PUBSUB(RunStatus)
RP_BIND_PUBSUB(World)
RP_BIND_PUBSUB(Contacts)
RP_BIND_PUBSUB(RobotState)
RP_BIND_PUBSUB(RobotCommand)
RP_BIND_PUBSUB(GcRequest)
RP_BIND_PUBSUB(GcReply)
RP_BIND_PUBSUB(NodeReport)

#undef RP_BIND_PUBSUB

}  // namespace rp::dds
