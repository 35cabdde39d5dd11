#pragma once
// Our DDS samples as CDR bytes and back (the generated types, no
// participant), and a sample fed by topic into a SceneTracker.

#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/recorder/scene.hpp"

#include <cstring>
#include <optional>
#include <string>
#include <string_view>

namespace rp::recorder {

/// The sample's CDR bytes, encapsulation header first (as on the wire).
template <typename T>
std::string to_cdr(const T& sample) {
  static thread_local typename dds::PubSubOf<T>::type type;
  // The type support takes a non-const pointer; serializing reads only.
  T* data = const_cast<T*>(&sample);
  eprosima::fastrtps::rtps::SerializedPayload_t payload(type.getSerializedSizeProvider(data)());
  if (!type.serialize(data, &payload)) return {};
  return std::string(reinterpret_cast<const char*>(payload.data), payload.length);
}

/// Decodes CDR bytes; false (out unspecified) if they are not a T.
template <typename T>
bool from_cdr(std::string_view bytes, T& out) {
  static thread_local typename dds::PubSubOf<T>::type type;
  if (bytes.empty()) return false;  // no encapsulation header (and no buffer to copy from: UBSan)
  eprosima::fastrtps::rtps::SerializedPayload_t payload(static_cast<std::uint32_t>(bytes.size()));
  std::memcpy(payload.data, bytes.data(), bytes.size());
  payload.length = static_cast<std::uint32_t>(bytes.size());
  return type.deserialize(&payload, &out);  // Checked: bytes that are not a T return false
}

/// The IDL type name a topic of ours carries ("rp::msg::World"), or "".
std::string type_of_topic(const std::string& topic);
/// The robot id of a per-robot topic ("rp/robot_7/state" -> 7), or -1.
int robot_of_topic(const std::string& topic);

/// Feeds one sample of `topic` to the tracker. Returns the frame a world
/// sample makes; nullopt for other topics and for bytes that do not decode
/// (`bad` is then set).
std::optional<SceneFrame> feed(SceneTracker& tracker, const std::string& topic, std::string_view cdr,
                               bool* bad = nullptr);

/// A world sample's frame: step, M's pose, the robots (the rest is the
/// tracker's to fill in).
SceneFrame frame_of(const msg::World& w);

/// The plan attachment's JSON: poses [x, y, theta] and the reply's figures.
std::string plan_json(const msg::PlanReply& reply);

}  // namespace rp::recorder
