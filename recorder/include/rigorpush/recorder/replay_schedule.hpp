#pragma once
// When rp_replay publishes each recorded message. Pure: no DDS, no clock.

#include <cstdint>
#include <string>
#include <vector>

namespace rp::recorder {

struct RecordedMessage {
  std::size_t channel = 0;    ///< index into the replay's channel list
  std::uint64_t log_time = 0; ///< ns
  std::int64_t world_step = -1;  ///< the step of an rp/world sample, else -1
  bool latched = false;       ///< a state topic (plan, fleet, status): its last sample before --from is kept
};

struct ScheduledMessage {
  std::size_t index = 0;   ///< into the recorded messages
  double at_seconds = 0.0; ///< after the replay's start
};

/// The messages to publish, in recorded order: those from the first world
/// sample of step >= from_step on, at their recorded spacing divided by
/// `rate`, preceded (at 0 s) by the last sample before that point of each
/// latched channel, so a reader joining a replay mid-run learns the plan,
/// the fleet and the run's status. from_step 0: from the start.
/// Throws std::invalid_argument if rate <= 0 or no world sample reaches
/// from_step.
std::vector<ScheduledMessage> replay_schedule(const std::vector<RecordedMessage>& messages, double rate,
                                              std::uint32_t from_step);

}  // namespace rp::recorder
