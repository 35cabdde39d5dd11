#include "rigorpush/common/traffic.hpp"

#include <spdlog/spdlog.h>

namespace rp {

void TrafficCounter::add(const std::string& topic_class, std::uint64_t bytes) {
  std::lock_guard<std::mutex> lock(mutex_);
  TopicTraffic& t = topics_[topic_class];
  t.samples += 1;
  t.bytes += bytes;
}

std::map<std::string, TopicTraffic> TrafficCounter::snapshot() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return topics_;
}

std::uint64_t TrafficCounter::total_bytes() const {
  std::lock_guard<std::mutex> lock(mutex_);
  std::uint64_t sum = 0;
  for (const auto& [name, t] : topics_) sum += t.bytes;
  return sum;
}

bool DropCounter::note(const std::string& reason) {
  ++total_;
  return ++counts_[reason] == 1;
}

std::uint64_t DropCounter::total() const { return total_; }

std::map<std::string, std::uint64_t> DropCounter::by_reason() const { return counts_; }

void drop_sample(DropCounter& drops, const std::string& reason, const std::string& detail) {
  if (drops.note(reason)) spdlog::warn("dropped sample: {} ({}); further ones are only counted", reason, detail);
}

}  // namespace rp
