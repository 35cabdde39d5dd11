// rp_traffic: joins a running experiment's domain and shows, once a second,
// the samples and serialized bytes per topic (every robot's per-robot
// topics grouped) and where the run is. Watching adds one reader per topic,
// so it costs the writers one more delivery each.

#include "rigorpush/common/dds/messages.hpp"
#include "rigorpush/common/dds/node_options.hpp"
#include "rigorpush/common/dds/stop_signal.hpp"
#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/protocol.hpp"

#include <chrono>
#include <cstdio>
#include <map>
#include <string>

namespace {

using Clock = std::chrono::steady_clock;

// One reader and its byte count for one topic (or one robot's copy of a
// per-robot topic, counted under the topic's class).
struct Watched {
  virtual ~Watched() = default;
  virtual void drain(rp::TrafficCounter& counter) = 0;
};

template <typename T>
struct WatchedTopic final : Watched {
  WatchedTopic(rp::dds::Participant& p, const std::string& topic, rp::dds::Qos qos, std::string cls,
               const std::string& partition)
      : reader(p, topic, qos, partition), type(typename rp::dds::PubSubOf<T>::type()), cls_(std::move(cls)) {}
  void drain(rp::TrafficCounter& counter) override {
    T sample;
    while (reader.take(sample)) {
      counter.add(cls_, type.getSerializedSizeProvider(&sample)());
      on_sample(sample);
    }
  }
  virtual void on_sample(const T&) {}
  rp::dds::Reader<T> reader;
  typename rp::dds::PubSubOf<T>::type type;
  std::string cls_;
};

void print_status(const rp::msg::RunStatus& status, std::size_t robots) {
  std::printf("step %u, task %u/%u (%s), progress %.0f%%, %zu robots%s%s\n", status.step(), status.task_index(),
              status.task_count(), std::string(rp::to_string(static_cast<rp::TaskType>(status.task_type()))).c_str(),
              100.0 * status.progress(), robots, status.reason().size() ? ", " : "", status.reason().c_str());
}

// Samples and bytes per second of each topic since the last print.
void print_rates(const std::map<std::string, rp::TopicTraffic>& snap, std::map<std::string, rp::TopicTraffic>& last,
                 double since) {
  std::printf("%-22s %12s %12s %10s\n", "topic", "samples/s", "bytes/s", "bytes/sample");
  for (const auto& [topic, t] : snap) {
    const auto& before = last[topic];
    const double n = static_cast<double>(t.samples - before.samples), b = static_cast<double>(t.bytes - before.bytes);
    std::printf("%-22s %12.1f %12.1f %10.1f\n", topic.c_str(), n / since, b / since, n > 0 ? b / n : 0.0);
  }
  last = snap;
}

void print_totals(const rp::TrafficCounter& counter) {
  std::printf("\ntotals since start\n%-22s %12s %14s\n", "topic", "samples", "bytes");
  for (const auto& [topic, t] : counter.snapshot()) {
    std::printf("%-22s %12llu %14llu\n", topic.c_str(), static_cast<unsigned long long>(t.samples),
                static_cast<unsigned long long>(t.bytes));
  }
}

}  // namespace

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;
  rp::dds::CommonFlags flags;
  double seconds = 0.0;
  CLI::App app{"inspect a running experiment's DDS traffic", "rp_traffic"};
  flags.add_to(app);
  app.add_option("--seconds", seconds, "stop after this long and print the totals (default: until Ctrl-C)");
  CLI11_PARSE(app, argc, argv);
  flags.setup_logging("traffic");
  try {
    rp::dds::Participant p(flags.participant("rp_traffic", true));
    // Readers before the waiter: the waiter detaches from them when it goes.
    std::vector<std::unique_ptr<Watched>> watched;
    // The status and fleet readers are kept apart: they steer the display.
    rp::dds::Reader<rp::msg::RunStatus> status_reader(p, rp::topics::kRunStatus, rp::dds::Qos::Latched);
    rp::dds::Reader<rp::msg::Fleet> fleet_reader(p, rp::topics::kFleet, rp::dds::Qos::Latched);
    rp::dds::Waiter waiter;
    signals.on_stop([&waiter] { waiter.stop(); });
    waiter.attach(status_reader);
    waiter.attach(fleet_reader);
    rp::TrafficCounter counter;
    rp::msg::RunStatus status;
    bool have_status = false;
    std::map<std::uint16_t, bool> robots;  // robots whose per-robot topics are watched
    auto watch = [&](auto* tag, const std::string& topic, rp::dds::Qos qos, const std::string& cls,
                     const std::string& partition = "") {
      using T = std::remove_pointer_t<decltype(tag)>;
      auto w = std::make_unique<WatchedTopic<T>>(p, topic, qos, cls, partition);
      waiter.attach(w->reader);
      watched.push_back(std::move(w));
    };
    watch(static_cast<rp::msg::World*>(nullptr), rp::topics::kWorld, rp::dds::Qos::Lockstep, rp::topics::kWorld);
    watch(static_cast<rp::msg::RobotCommand*>(nullptr), rp::topics::kRobotCommand, rp::dds::Qos::LockstepKeyed,
          rp::topics::kRobotCommand, rp::topics::kRobotPartitions);
    watch(static_cast<rp::msg::GcRequest*>(nullptr), rp::topics::kGcRequest, rp::dds::Qos::LockstepKeyed,
          rp::topics::kGcRequest, rp::topics::kRobotPartitions);
    watch(static_cast<rp::msg::Contacts*>(nullptr), rp::topics::kContact, rp::dds::Qos::Step, rp::topics::kContact);

    const auto start = Clock::now();
    auto last_print = start;
    std::map<std::string, rp::TopicTraffic> last;
    while (waiter.wait(std::chrono::milliseconds(100))) {
      for (auto& w : watched) w->drain(counter);
      rp::msg::RunStatus st;
      while (status_reader.take(st)) {
        status = st;
        have_status = true;
      }
      rp::msg::Fleet f;
      while (fleet_reader.take(f)) {
        for (const auto& m : f.members()) {
          if (robots.count(m.id())) continue;
          robots[m.id()] = true;
          watch(static_cast<rp::msg::RobotState*>(nullptr), rp::topics::robot_state(m.id()), rp::dds::Qos::Lockstep,
                rp::topics::kRobotStateClass);
          watch(static_cast<rp::msg::GcReply*>(nullptr), rp::topics::robot_gc_reply(m.id()), rp::dds::Qos::Lockstep,
                rp::topics::kRobotGcReplyClass);
        }
      }
      const auto now = Clock::now();
      const double since = std::chrono::duration<double>(now - last_print).count();
      const bool done = seconds > 0.0 && std::chrono::duration<double>(now - start).count() >= seconds;
      if (since < 1.0 && !done) continue;
      std::printf("\n");
      if (have_status) print_status(status, robots.size());
      print_rates(counter.snapshot(), last, since);
      last_print = now;
      if (done) break;
    }
    print_totals(counter);
    return 0;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "rp_traffic: %s\n", e.what());
    return 2;
  }
}
