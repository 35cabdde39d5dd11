#include "rigorpush/recorder/replay_node.hpp"

#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/mcap.hpp"
#include "rigorpush/recorder/replay_schedule.hpp"
#include "rigorpush/recorder/scene_cdr.hpp"

#include <spdlog/spdlog.h>

#include <atomic>
#include <chrono>
#include <map>
#include <thread>

namespace rp::recorder {

namespace {

using Clock = std::chrono::steady_clock;

struct Republisher {
  virtual ~Republisher() = default;
  /// Publishes one recorded sample; false if its bytes do not decode.
  virtual bool publish(std::string_view cdr) = 0;
  virtual int matched() const = 0;
  virtual void linger(std::chrono::milliseconds timeout) = 0;
};

// One topic's samples, written as recorded. A robot's commands and
// requests (`by_robot`) go in its robot's partition as the robot wrote
// them: one writer per robot, made at its first sample; every other topic
// has one writer, made at once so that its readers match before the first.
template <typename T>
struct TypedRepublisher final : Republisher {
  TypedRepublisher(dds::Participant& part, std::string name, dds::Qos role, bool by_robot = false)
      : p(part), topic(std::move(name)), qos(role), per_robot(by_robot) {
    if (!per_robot) writer_at(kShared);
  }
  bool publish(std::string_view cdr) override {
    T sample;
    if (!from_cdr(cdr, sample)) return false;
    writer_for(sample).write(sample);
    return true;
  }
  int matched() const override { return writers.empty() ? 0 : writers.begin()->second.matched(); }
  void linger(std::chrono::milliseconds timeout) override {
    for (auto& [key, w] : writers) w.wait_for_acks(timeout);
  }

  static constexpr int kShared = -1;  ///< the key of the one writer of a topic not by robot

  dds::Writer<T>& writer_for(const T& sample) {
    if constexpr (requires { sample.robot_id(); }) {
      if (per_robot) return writer_at(sample.robot_id());
    }
    return writer_at(kShared);
  }

  dds::Writer<T>& writer_at(int key) {
    auto it = writers.find(key);
    if (it == writers.end()) {
      const std::string partition = key == kShared ? std::string() : robot_partition(static_cast<std::uint16_t>(key));
      it = writers.emplace(key, dds::Writer<T>(p, topic, qos, dds::kUncounted, partition)).first;
    }
    return it->second;
  }

  dds::Participant& p;
  std::string topic;
  dds::Qos qos;
  bool per_robot;
  std::map<int, dds::Writer<T>> writers;
};

// The system's QoS role of each of our topics, so that every reader of a
// live run matches the replay too.
std::unique_ptr<Republisher> republisher(dds::Participant& p, const std::string& topic, const std::string& type) {
  using dds::Qos;
  if (type == "rp::msg::World") return std::make_unique<TypedRepublisher<msg::World>>(p, topic, Qos::Lockstep);
  if (type == "rp::msg::RobotState") return std::make_unique<TypedRepublisher<msg::RobotState>>(p, topic, Qos::Lockstep);
  if (type == "rp::msg::GcReply") return std::make_unique<TypedRepublisher<msg::GcReply>>(p, topic, Qos::Lockstep);
  if (type == "rp::msg::RobotCommand") return std::make_unique<TypedRepublisher<msg::RobotCommand>>(p, topic, Qos::LockstepKeyed, true);
  if (type == "rp::msg::GcRequest") return std::make_unique<TypedRepublisher<msg::GcRequest>>(p, topic, Qos::LockstepKeyed, true);
  if (type == "rp::msg::Contacts") return std::make_unique<TypedRepublisher<msg::Contacts>>(p, topic, Qos::Step);
  if (type == "rp::msg::PlanRequest") return std::make_unique<TypedRepublisher<msg::PlanRequest>>(p, topic, Qos::Latched);
  if (type == "rp::msg::PlanReply") return std::make_unique<TypedRepublisher<msg::PlanReply>>(p, topic, Qos::Latched);
  if (type == "rp::msg::Fleet") return std::make_unique<TypedRepublisher<msg::Fleet>>(p, topic, Qos::Latched);
  if (type == "rp::msg::RunStatus") return std::make_unique<TypedRepublisher<msg::RunStatus>>(p, topic, Qos::Latched);
  if (type == "rp::msg::NodeReport") return std::make_unique<TypedRepublisher<msg::NodeReport>>(p, topic, Qos::Latched);
  return nullptr;
}

bool latched_type(const std::string& type) {
  return type == "rp::msg::PlanRequest" || type == "rp::msg::PlanReply" || type == "rp::msg::Fleet" ||
         type == "rp::msg::RunStatus";
}

}  // namespace

struct ReplayNode::Impl {
  explicit Impl(const ReplayOptions& o) : opts(o), file(o.file), participant(o.common.participant("rp_replay", false)) {
    load();
    schedule = replay_schedule(messages, o.rate, o.from_step);
  }

  // Every DDS message of the file, in recorded order, with its channel.
  void load() {
    std::map<std::uint16_t, std::size_t> by_channel;
    for (const auto& [id, c] : file.channels()) {
      if (c.message_encoding != "cdr") continue;  // /scene and other non-DDS channels
      const std::string type = c.metadata.count("dds_type") ? c.metadata.at("dds_type") : type_of_topic(c.topic);
      auto pub = republisher(participant, c.topic, type);
      if (!pub) {
        spdlog::warn("{}: channel {} has type '{}', none of ours: not replayed", opts.file, c.topic, type);
        continue;
      }
      by_channel[id] = channels.size();
      channels.push_back({c.topic, type, std::move(pub)});
    }
    file.for_each_message([&](const mcap::MessageView& m) {
      auto it = by_channel.find(m.channel_id);
      if (it == by_channel.end()) return;
      RecordedMessage r{it->second, m.log_time, -1, latched_type(channels[it->second].type)};
      if (channels[it->second].topic == topics::kWorld) {
        msg::World w;
        if (from_cdr(m.data, w)) r.world_step = w.step();
      }
      messages.push_back(r);
      data.emplace_back(m.data);
    });
  }

  // A reader of rp/world (the viewer, a recorder, rp_traffic) before playing.
  void await_reader() {
    const Channel* world = nullptr;
    for (const auto& c : channels) {
      if (c.topic == topics::kWorld) world = &c;
    }
    if (!world || opts.wait_s <= 0) return;
    const auto deadline = Clock::now() + std::chrono::duration<double>(opts.wait_s);
    while (world->pub->matched() == 0 && Clock::now() < deadline && !stopping) {
      std::this_thread::sleep_for(std::chrono::milliseconds(10));
    }
    if (world->pub->matched() == 0) spdlog::warn("no reader of rp/world after {} s; playing anyway", opts.wait_s);
  }

  struct Channel {
    std::string topic, type;
    std::unique_ptr<Republisher> pub;
  };

  ReplayOptions opts;
  mcap::Reader file;
  dds::Participant participant;
  std::vector<Channel> channels;
  std::vector<RecordedMessage> messages;
  std::vector<std::string> data;
  std::vector<ScheduledMessage> schedule;
  std::atomic<bool> stopping{false};
};

ReplayNode::ReplayNode(const ReplayOptions& opts) : impl_(std::make_unique<Impl>(opts)) {}
ReplayNode::~ReplayNode() = default;
void ReplayNode::stop() { impl_->stopping = true; }

int ReplayNode::run() {
  Impl& m = *impl_;
  spdlog::info("replaying {} ({} messages on {} topics) on domain {} at rate {}", m.opts.file, m.schedule.size(),
               m.channels.size(), m.opts.common.domain, m.opts.rate);
  m.await_reader();
  const auto start = Clock::now();
  auto last_note = start;
  std::size_t sent = 0, bad = 0;
  std::int64_t step = -1;
  for (const ScheduledMessage& s : m.schedule) {
    const auto due = start + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(s.at_seconds));
    // Sleep in slices so that a stop is heard within 50 ms.
    while (!m.stopping && Clock::now() < due) std::this_thread::sleep_until(std::min(due, Clock::now() + std::chrono::milliseconds(50)));
    if (m.stopping) break;
    const RecordedMessage& r = m.messages[s.index];
    if (m.channels[r.channel].pub->publish(m.data[s.index])) ++sent; else ++bad;
    if (r.world_step >= 0) step = r.world_step;
    if (Clock::now() - last_note >= std::chrono::seconds(2)) {
      spdlog::info("step {} ({} of {} messages)", step, sent, m.schedule.size());
      last_note = Clock::now();
    }
  }
  for (auto& c : m.channels) c.pub->linger(std::chrono::milliseconds(500));  // the last reliable samples delivered
  const double secs = std::chrono::duration<double>(Clock::now() - start).count();
  std::printf("rp_replay: %s: %zu messages replayed in %.1f s, last world step %lld%s\n", m.opts.file.c_str(), sent, secs,
              static_cast<long long>(step), m.stopping ? " (stopped)" : "");
  if (bad > 0) spdlog::warn("{} recorded samples did not decode and were not sent", bad);
  return 0;
}

}  // namespace rp::recorder
