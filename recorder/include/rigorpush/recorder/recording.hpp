#pragma once
// A recording of a run as an MCAP file: a channel per DDS topic holding the
// samples' CDR bytes (schema: our IDL, encoding omgidl), a /scene channel of
// foxglove.SceneUpdate JSON drawn from every world sample, the scenario file
// and the plan as attachments, and the run's settings as metadata. Pure: the
// DDS side hands in bytes and decoded values.

#include "rigorpush/common/mcap.hpp"
#include "rigorpush/recorder/scene.hpp"

#include <cstdint>
#include <map>
#include <optional>
#include <string>
#include <string_view>

namespace rp::recorder {

/// The scene channel's topic (Foxglove's convention: a leading slash).
inline constexpr const char* kSceneTopic = "/scene";

/// The MCAP profile field: none of the registered ones (ros1, ros2) fit.
inline constexpr const char* kProfile = "rigorpush";

class Recording {
 public:
  /// `idl`: the text of rigorpush.idl, every DDS channel's schema.
  Recording(const std::string& path, std::string idl, mcap::WriterOptions options = {});

  /// One DDS sample: `type` its IDL name ("rp::msg::World"), `cdr` its
  /// serialized bytes with the encapsulation header, times in ns.
  void add_sample(const std::string& topic, const std::string& type, std::string_view cdr, std::uint64_t log_time,
                  std::uint64_t publish_time);
  /// Turns on the /scene channel and attaches the scenario file.
  void set_scene(const SceneStatic& still, const std::string& scenario_name, const std::string& scenario_text,
                 std::uint64_t time);
  /// Attaches the plan (JSON: poses [x, y, theta] and the reply's figures).
  void add_plan(const std::string& plan_json, std::uint64_t time);
  /// Writes the frame's foxglove.SceneUpdate on /scene (after set_scene).
  void add_frame(const SceneStatic& still, const SceneFrame& frame, std::uint64_t time);
  void add_metadata(const std::string& name, const mcap::KeyValues& values) { writer_.add_metadata(name, values); }
  void close() { writer_.close(); }

  const mcap::Statistics& statistics() const { return writer_.statistics(); }
  /// Messages written per topic.
  std::map<std::string, std::uint64_t> per_topic() const;

 private:
  std::uint16_t channel_for(const std::string& topic, const std::string& type);

  mcap::Writer writer_;
  std::string idl_;
  std::map<std::string, std::uint16_t> schemas_;                              ///< IDL type -> schema id
  std::map<std::string, std::pair<std::uint16_t, std::uint32_t>> channels_;  ///< topic -> (channel, next sequence)
  std::optional<std::uint16_t> scene_channel_;
  std::optional<FoxgloveScene> scene_;  ///< remade when the plan arrives
  std::uint32_t scene_sequence_ = 0;
};

}  // namespace rp::recorder

namespace rp::recorder {
/// The text of idl/rigorpush.idl this program was built with.
const std::string& idl_text();
}  // namespace rp::recorder
