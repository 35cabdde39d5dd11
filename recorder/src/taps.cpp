#include "rigorpush/recorder/taps.hpp"

#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/recorder/scene_cdr.hpp"

#include <chrono>

namespace rp::recorder {

std::uint64_t now_ns() {
  return static_cast<std::uint64_t>(
      std::chrono::duration_cast<std::chrono::nanoseconds>(std::chrono::system_clock::now().time_since_epoch()).count());
}

struct Taps::Tap {
  virtual ~Tap() = default;
  virtual void drain(std::vector<Item>& out, std::uint64_t& clock) = 0;
  virtual int matched() const = 0;
};

template <typename T>
struct Taps::TypedTap final : Taps::Tap {
  TypedTap(dds::Participant& p, const std::string& topic, dds::Qos qos, const std::string& partition)
      : reader(p, topic, qos, partition), topic_(topic), type_(type_of_topic(topic)) {}
  void drain(std::vector<Item>& out, std::uint64_t& clock) override {
    T sample;
    eprosima::fastdds::dds::SampleInfo info;
    while (reader.take(sample, info)) {
      // Log times never go back, even if the system clock does.
      clock = std::max(clock + 1, now_ns());
      const auto& ts = info.source_timestamp;
      const std::uint64_t published = static_cast<std::uint64_t>(ts.seconds()) * 1000000000ull + ts.nanosec();
      out.push_back({topic_, type_, to_cdr(sample), clock, published});
      if (on_sample) on_sample(sample);
    }
  }
  int matched() const override { return reader.matched(); }
  dds::Reader<T> reader;
  std::function<void(const T&)> on_sample;
  std::string topic_, type_;
};

template <typename T>
Taps::TypedTap<T>& Taps::tap(const std::string& topic, dds::Qos qos, const std::string& partition) {
  auto t = std::make_unique<TypedTap<T>>(participant_, topic, qos, partition);
  TypedTap<T>& ref = *t;
  taps_.push_back(std::move(t));
  return ref;
}

void Taps::tap_robot(std::uint16_t id, bool core) {
  if (!robots_.insert(id).second) return;
  if (set_ == TapSet::All) {
    auto& state = tap<msg::RobotState>(topics::robot_state(id), dds::Qos::Record);
    if (core) core_.push_back(&state);
  }
  auto& reply = tap<msg::GcReply>(topics::robot_gc_reply(id), dds::Qos::Record);
  if (core) core_.push_back(&reply);
}

bool Taps::hears_core_writers() const {
  for (const Tap* t : core_) {
    if (t->matched() < 1) return false;
  }
  return true;
}

Taps::Taps(dds::Participant& p, TapSet set, int robots) : participant_(p), set_(set) {
  // Latched topics are read keeping every sample (Collect): a status that
  // follows another quickly is heard too.
  tap<msg::PlanReply>(topics::kPlanReply, dds::Qos::Collect);
  tap<msg::RunStatus>(topics::kRunStatus, dds::Qos::Collect);
  core_.push_back(&tap<msg::World>(topics::kWorld, dds::Qos::Record));
  tap<msg::Fleet>(topics::kFleet, dds::Qos::Collect).on_sample = [this](const msg::Fleet& f) {
    for (const auto& m : f.members()) pending_robots_.push_back(m.id());
  };
  if (set == TapSet::All) {
    tap<msg::PlanRequest>(topics::kPlanRequest, dds::Qos::Collect);
    tap<msg::NodeReport>(topics::kNodeReport, dds::Qos::Collect);
    tap<msg::Contacts>(topics::kContact, dds::Qos::Step);
    tap<msg::RobotCommand>(topics::kRobotCommand, dds::Qos::Record, topics::kRobotPartitions);
    tap<msg::GcRequest>(topics::kGcRequest, dds::Qos::Record, topics::kRobotPartitions);
  }
  for (int id = 1; id <= robots; ++id) tap_robot(static_cast<std::uint16_t>(id), true);
}

Taps::~Taps() = default;

void Taps::drain(std::vector<Item>& out) {
  for (auto& t : taps_) t->drain(out, clock_);
  for (std::uint16_t id : pending_robots_) tap_robot(id);
  pending_robots_.clear();
}

}  // namespace rp::recorder
