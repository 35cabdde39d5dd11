#include "rigorpush/recorder/replay_schedule.hpp"

#include <algorithm>
#include <map>
#include <stdexcept>

namespace rp::recorder {

std::vector<ScheduledMessage> replay_schedule(const std::vector<RecordedMessage>& messages, double rate,
                                              std::uint32_t from_step) {
  if (!(rate > 0.0)) throw std::invalid_argument("--rate: must be > 0");
  std::size_t first = 0;
  if (from_step > 0) {
    first = messages.size();
    std::uint32_t last_step = 0;
    for (std::size_t i = 0; i < messages.size(); ++i) {
      if (messages[i].world_step < 0) continue;
      last_step = static_cast<std::uint32_t>(messages[i].world_step);
      if (messages[i].world_step >= static_cast<std::int64_t>(from_step)) {
        first = i;
        break;
      }
    }
    if (first == messages.size()) {
      throw std::invalid_argument("--from " + std::to_string(from_step) + ": the recording's last world step is " +
                                  std::to_string(last_step));
    }
  }
  std::vector<ScheduledMessage> out;
  std::map<std::size_t, std::size_t> last_latched;  // channel -> message index
  for (std::size_t i = 0; i < first; ++i) {
    if (messages[i].latched) last_latched[messages[i].channel] = i;
  }
  std::vector<std::size_t> state;
  for (const auto& [channel, i] : last_latched) state.push_back(i);
  std::sort(state.begin(), state.end());
  for (std::size_t i : state) out.push_back({i, 0.0});
  if (first == messages.size()) return out;
  const std::uint64_t t0 = messages[first].log_time;
  for (std::size_t i = first; i < messages.size(); ++i) {
    const double dt = messages[i].log_time >= t0 ? static_cast<double>(messages[i].log_time - t0) * 1e-9 : 0.0;
    out.push_back({i, dt / rate});
  }
  return out;
}

}  // namespace rp::recorder
