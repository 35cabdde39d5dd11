#include "rigorpush/common/sender_check.hpp"

namespace rp {

std::string robot_partition(std::uint16_t id) { return "robot_" + std::to_string(id); }

std::optional<std::uint16_t> robot_of_partition(const std::string& name) {
  static const std::string prefix = "robot_";
  if (name.size() <= prefix.size() || name.compare(0, prefix.size(), prefix) != 0) return std::nullopt;
  const std::string digits = name.substr(prefix.size());
  if (digits.size() > 5 || digits.front() == '0' || digits.find_first_not_of("0123456789") != std::string::npos) {
    return std::nullopt;
  }
  const unsigned long id = std::stoul(digits);
  if (id > 65535) return std::nullopt;
  return static_cast<std::uint16_t>(id);
}

SenderVerdict check_sender(std::optional<std::uint16_t> writer_robot, std::uint16_t sample_robot) {
  return writer_robot && *writer_robot == sample_robot ? SenderVerdict::Own : SenderVerdict::Other;
}

const char* refused_sender(SenderVerdict v) {
  switch (v) {
    case SenderVerdict::Own:
      return nullptr;
    case SenderVerdict::Unannounced:
      return "from an unannounced writer";
    case SenderVerdict::Other:
      break;
  }
  return "from another robot's writer";
}

void WriterRobots::on_discovered(const WriterGuid& writer, const std::vector<std::string>& partitions) {
  // A writer in several partitions (or none) speaks for no one robot.
  std::optional<std::uint16_t> robot;
  if (partitions.size() == 1) robot = robot_of_partition(partitions.front());
  std::lock_guard<std::mutex> lock(mutex_);
  robots_[writer] = robot;
}

void WriterRobots::on_removed(const WriterGuid& writer) {
  std::lock_guard<std::mutex> lock(mutex_);
  robots_.erase(writer);
}

SenderVerdict WriterRobots::check(const WriterGuid& writer, std::uint16_t sample_robot) const {
  std::lock_guard<std::mutex> lock(mutex_);
  const auto it = robots_.find(writer);
  if (it == robots_.end()) return SenderVerdict::Unannounced;
  return check_sender(it->second, sample_robot);
}

std::size_t WriterRobots::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return robots_.size();
}

}  // namespace rp
