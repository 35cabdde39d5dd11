#pragma once
// Who may speak for a robot. A robot writes its commands and requests in the
// DDS partition "robot_<id>"; under DDS Security its signed permissions let
// it write in that partition only, so the partition of a sample's writer,
// learnt from discovery, is the authenticated name of the robot it speaks
// for. A sample that names another robot than its writer's partition is
// refused: a robot's valid certificate cannot command another robot. No DDS
// here: the glue feeds discovery events in and asks about samples.

#include <array>
#include <cstdint>
#include <map>
#include <mutex>
#include <optional>
#include <string>
#include <vector>

namespace rp {

/// The partition robot `id` writes in: "robot_<id>".
std::string robot_partition(std::uint16_t id);
/// The id of a "robot_<id>" partition (decimal, 1..65535, no sign, no
/// leading zero); nullopt for any other name.
std::optional<std::uint16_t> robot_of_partition(const std::string& name);

/// A DDS writer's GUID (prefix and entity id), 16 bytes.
using WriterGuid = std::array<std::uint8_t, 16>;

enum class SenderVerdict {
  Own,          ///< the writer speaks for the robot the sample names
  Unannounced,  ///< no discovery of this writer yet (or it left)
  Other,        ///< the writer speaks for another robot, or for none
};

/// Whether a sample naming `sample_robot` may come from a writer that
/// speaks for `writer_robot` (nullopt: a known writer in no robot's
/// partition).
SenderVerdict check_sender(std::optional<std::uint16_t> writer_robot, std::uint16_t sample_robot);

/// Why a sample of this verdict is refused ("from another robot's writer",
/// "from an unannounced writer"), or nullptr for Own. The lockstep repairs
/// an unannounced writer's sample (its discovery lags its data by moments).
const char* refused_sender(SenderVerdict v);

/// The robot each discovered writer speaks for. Thread-safe: discovery
/// threads update it while the node's loop reads it.
class WriterRobots {
 public:
  /// A writer was discovered (or changed its QoS) with these partitions.
  void on_discovered(const WriterGuid& writer, const std::vector<std::string>& partitions);
  /// A writer left.
  void on_removed(const WriterGuid& writer);
  /// The verdict for a sample naming `sample_robot` from `writer`.
  SenderVerdict check(const WriterGuid& writer, std::uint16_t sample_robot) const;
  std::size_t size() const;

 private:
  mutable std::mutex mutex_;
  /// nullopt: known, but in no single robot's partition.
  std::map<WriterGuid, std::optional<std::uint16_t>> robots_;
};

}  // namespace rp
