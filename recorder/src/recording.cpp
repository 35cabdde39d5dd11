#include "rigorpush/recorder/recording.hpp"

namespace rp::recorder {

Recording::Recording(const std::string& path, std::string idl, mcap::WriterOptions options)
    : writer_(path, [&options] {
        options.profile = kProfile;
        return options;
      }()),
      idl_(std::move(idl)) {}

std::uint16_t Recording::channel_for(const std::string& topic, const std::string& type) {
  auto it = channels_.find(topic);
  if (it != channels_.end()) return it->second.first;
  auto s = schemas_.find(type);
  if (s == schemas_.end()) s = schemas_.emplace(type, writer_.add_schema(type, "omgidl", idl_)).first;
  const std::uint16_t id = writer_.add_channel(s->second, topic, "cdr", {{"dds_topic", topic}, {"dds_type", type}});
  channels_.emplace(topic, std::make_pair(id, 0u));
  return id;
}

void Recording::add_sample(const std::string& topic, const std::string& type, std::string_view cdr,
                           std::uint64_t log_time, std::uint64_t publish_time) {
  const std::uint16_t id = channel_for(topic, type);
  writer_.write(id, channels_[topic].second++, log_time, publish_time, cdr.data(), cdr.size());
}

void Recording::set_scene(const SceneStatic& still, const std::string& scenario_name, const std::string& scenario_text,
                          std::uint64_t time) {
  if (scene_channel_) return;
  const std::uint16_t schema = writer_.add_schema("foxglove.SceneUpdate", "jsonschema", foxglove_scene_update_schema());
  scene_channel_ = writer_.add_channel(schema, kSceneTopic, "json",
                                       {{"metres_per_px", std::to_string(kFoxgloveMetresPerPx)}, {"frame_id", "rp_world"}});
  writer_.attach({time, time, scenario_name, "application/yaml", scenario_text});
  writer_.add_metadata("scenario", {{"name", still.name},
                                    {"file", scenario_name},
                                    {"width_px", std::to_string(still.width)},
                                    {"height_px", std::to_string(still.height)},
                                    {"object_diameter_px", std::to_string(still.object_diameter)}});
}

void Recording::add_plan(const std::string& plan_json, std::uint64_t time) {
  writer_.attach({time, time, "plan.json", "application/json", plan_json});
}

void Recording::add_frame(const SceneStatic& still, const SceneFrame& frame, std::uint64_t time) {
  if (!scene_channel_) return;
  if (!scene_ || scene_->plan_size() != still.plan.size()) scene_.emplace(still);
  const std::string update = scene_->update(frame, time);
  writer_.write(*scene_channel_, scene_sequence_++, time, time, update.data(), update.size());
}

std::map<std::string, std::uint64_t> Recording::per_topic() const {
  std::map<std::string, std::uint64_t> out;
  const auto& counts = writer_.statistics().channel_message_counts;
  for (const auto& [topic, ch] : channels_) {
    auto it = counts.find(ch.first);
    out[topic] = it == counts.end() ? 0 : it->second;
  }
  if (scene_channel_) out[kSceneTopic] = scene_sequence_;
  return out;
}

}  // namespace rp::recorder
