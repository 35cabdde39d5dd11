#pragma once
// The one place a robot converts samples to core types and back: every
// reply it takes goes through here, so the fuzzers (fuzz/) can feed it
// arbitrary bytes through the generated types. No middleware.

#include "rigorpush/robot/robot_brain.hpp"

#include <rigorpush.h>

#include <cstdint>

namespace rp::robot {

/// Adds what a reply answers of `asked` to `info`; codes outside their
/// enumerations are ignored.
void merge_reply(const msg::GcReply& r, const Needs& asked, ControllerInfo& info);
msg::GcRequest to_request(std::uint16_t id, std::uint32_t step, std::uint32_t seq, const Needs& n,
                          const geom::Vec2& pos);

}  // namespace rp::robot
