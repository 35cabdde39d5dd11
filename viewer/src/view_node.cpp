#include "rigorpush/viewer/view_node.hpp"

#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/mcap.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/recorder/scene_cdr.hpp"
#include "rigorpush/recorder/taps.hpp"
#include "rigorpush/viewer/view_server.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <thread>

namespace rp::viewer {

namespace {

using recorder::SceneTracker;

// A frame for the page, with its time (ms) since the run's first frame.
std::string frame_json(const recorder::SceneFrame& f, std::uint64_t log_time, std::uint64_t& t0) {
  if (t0 == 0) t0 = log_time;
  nlohmann::json j = recorder::view_frame_json(f);
  j["t"] = static_cast<double>(log_time - t0) * 1e-6;
  return j.dump();
}

// Feeds one sample to the tracker and the store: a frame for a world
// sample, the still scene again when the plan arrives.
void take_sample(SceneTracker& tracker, FrameStore& store, const std::string& topic, std::string_view cdr,
                 std::uint64_t log_time, std::uint64_t& t0) {
  const bool had_plan = tracker.have_plan();
  const auto step_before = tracker.last_step();
  const std::uint8_t phase_before = tracker.phase();
  // A world sample the lockstep re-sent repeats its step: one frame a step.
  if (auto f = recorder::feed(tracker, topic, cdr); f && step_before != f->step) {
    store.append(frame_json(*f, log_time, t0));
  }
  if (!had_plan && tracker.have_plan()) store.set_still(recorder::view_static_json(tracker.still()).dump());
  // The run's end arrives after its last world sample: that frame again,
  // with the final phase, so the page says how the run ended.
  if (step_before && topic == topics::kRunStatus && tracker.phase() != phase_before) {
    store.append(frame_json(*tracker.last_frame(), log_time, t0));
  }
}

// The scenario attached to a recording (rp_record attaches the file).
scenario::Scenario attached_scenario(const mcap::Reader& file, const std::string& path) {
  for (const auto& a : file.attachments()) {
    if (a.media_type == "application/yaml") return scenario::parse_scenario(a.data, path + ":" + a.name);
  }
  throw std::runtime_error(path + ": no scenario attached (recorded without --scenario?)");
}

}  // namespace

struct ViewNode::Impl {
  explicit Impl(const ViewOptions& o) : opts(o), store(o.replay_file.empty()) {
    if (o.replay_file.empty()) {
      tracker = std::make_unique<SceneTracker>(recorder::scene_static(scenario::load_scenario(o.scenario_file)));
      participant = std::make_unique<dds::Participant>(o.common.participant("rp_view", /*outlives_writers=*/true));
      taps = std::make_unique<recorder::Taps>(*participant, recorder::TapSet::Scene, o.robots);
    } else {
      load_recording();
    }
    store.set_still(recorder::view_static_json(tracker->still()).dump());
    server = std::make_unique<ViewServer>(store, o.port);
  }

  void load_recording() {
    const mcap::Reader file(opts.replay_file);
    tracker = std::make_unique<SceneTracker>(recorder::scene_static(attached_scenario(file, opts.replay_file)));
    std::uint64_t t0 = 0;
    file.for_each_message([&](const mcap::MessageView& m) {
      const auto& c = file.channels().at(m.channel_id);
      if (c.message_encoding == "cdr") take_sample(*tracker, store, c.topic, m.data, m.log_time, t0);
    });
    store.finish();
  }

  // Live: on its own thread, so that a busy page server never delays a take.
  void follow() {
    std::vector<recorder::Item> batch;
    std::uint64_t t0 = 0;
    while (waiter.wait(recorder::kPollPeriod)) {
      taps->drain(batch);
      for (const auto& i : batch) take_sample(*tracker, store, i.topic, i.cdr, i.log_time, t0);
      batch.clear();
    }
  }

  ViewOptions opts;
  FrameStore store;
  std::unique_ptr<SceneTracker> tracker;
  std::unique_ptr<dds::Participant> participant;
  std::unique_ptr<recorder::Taps> taps;
  dds::Waiter waiter;
  std::unique_ptr<ViewServer> server;
};

ViewNode::ViewNode(const ViewOptions& opts) : impl_(std::make_unique<Impl>(opts)) {}
ViewNode::~ViewNode() = default;

void ViewNode::stop() {
  impl_->waiter.stop();
  impl_->server->stop();
}

int ViewNode::run() {
  Impl& m = *impl_;
  std::thread follower;
  if (m.taps) follower = std::thread([&m] { m.follow(); });
  const std::string what = m.opts.replay_file.empty() ? "domain " + std::to_string(m.opts.common.domain)
                                                      : m.opts.replay_file + " (" + std::to_string(m.store.size()) + " frames)";
  // The line a user (and a test) reads the address from.
  std::printf("rp_view: %s at http://127.0.0.1:%d/\n", what.c_str(), m.server->port());
  std::fflush(stdout);
  m.server->run();
  m.waiter.stop();
  if (follower.joinable()) follower.join();
  return 0;
}

}  // namespace rp::viewer
