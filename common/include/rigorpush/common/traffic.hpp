#pragma once
// Pure accounting shared by every node: serialized bytes written per topic
// class, and the bad-input policy's "dropped, counted, logged once".

#include <cstdint>
#include <map>
#include <mutex>
#include <string>

namespace rp {

struct TopicTraffic {
  std::uint64_t samples = 0;
  std::uint64_t bytes = 0;  ///< serialized payload bytes (CDR + 4-byte encapsulation)
};

/// Bytes written per topic class ("rp/robot_*/state" groups every robot's
/// state topic). Thread-safe: DDS callbacks and the main loop may both write.
class TrafficCounter {
 public:
  void add(const std::string& topic_class, std::uint64_t bytes);
  std::map<std::string, TopicTraffic> snapshot() const;
  std::uint64_t total_bytes() const;

 private:
  mutable std::mutex mutex_;
  std::map<std::string, TopicTraffic> topics_;
};

/// Counts dropped samples per reason; note() is true only for the first
/// sample of each reason, so a flood of bad samples logs one line.
class DropCounter {
 public:
  bool note(const std::string& reason);
  std::uint64_t total() const;
  std::map<std::string, std::uint64_t> by_reason() const;

 private:
  std::map<std::string, std::uint64_t> counts_;
  std::uint64_t total_ = 0;
};

/// The bad-input policy for a node or core: count the dropped sample, log
/// the first of each reason (one line naming the reason and the sample).
void drop_sample(DropCounter& drops, const std::string& reason, const std::string& detail);

}  // namespace rp
