#include "rigorpush/recorder/record_node.hpp"

#include "rigorpush/common/dds/topics.hpp"
#include "rigorpush/common/scenario.hpp"
#include "rigorpush/recorder/recording.hpp"
#include "rigorpush/recorder/scene_cdr.hpp"
#include "rigorpush/recorder/taps.hpp"

#include <spdlog/spdlog.h>

#include <chrono>
#include <condition_variable>
#include <deque>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

namespace rp::recorder {

namespace {

using Clock = std::chrono::steady_clock;

// Samples handed from the DDS thread to the writer thread. Unbounded: a
// recording loses nothing it heard; a disk slower than the run only grows it.
class ItemQueue {
 public:
  void push(std::vector<Item>&& batch) {
    if (batch.empty()) return;
    {
      std::lock_guard<std::mutex> lock(mutex_);
      for (auto& i : batch) items_.push_back(std::move(i));
    }
    batch.clear();
    cv_.notify_one();
  }
  /// Blocks until items or close(); false when closed and empty.
  bool pop_all(std::deque<Item>& out) {
    std::unique_lock<std::mutex> lock(mutex_);
    cv_.wait(lock, [this] { return !items_.empty() || closed_; });
    if (items_.empty()) return false;
    out.swap(items_);
    return true;
  }
  void close() {
    {
      std::lock_guard<std::mutex> lock(mutex_);
      closed_ = true;
    }
    cv_.notify_one();
  }

 private:
  std::mutex mutex_;
  std::condition_variable cv_;
  std::deque<Item> items_;
  bool closed_ = false;
};

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

}  // namespace

struct RecordNode::Impl {
  explicit Impl(const RecordOptions& o)
      : opts(o),
        participant(o.common.participant("rp_record", /*outlives_writers=*/true)),
        recording(o.out, idl_text(), writer_options(o)) {
    if (o.scenario_file.empty()) return;
    tracker = std::make_unique<SceneTracker>(scene_static(scenario::load_scenario(o.scenario_file)));
    const std::string name = o.scenario_file.substr(o.scenario_file.find_last_of('/') + 1);
    recording.set_scene(tracker->still(), name, read_file(o.scenario_file), now_ns());
  }

  static mcap::WriterOptions writer_options(const RecordOptions& o) {
    mcap::WriterOptions w;
    w.compression = o.compression == "none" ? mcap::Compression::None : mcap::Compression::Zstd;
    w.chunk_size = o.chunk_kib * 1024;
    return w;
  }

  // On the writer thread. A write that fails (a full disk) ends the
  // recording's writing; the DDS side drains on and run() reports it.
  void write_loop() {
    try {
      write_items();
    } catch (const std::exception& e) {
      write_error = e.what();
      std::deque<Item> rest;
      while (queue.pop_all(rest)) rest.clear();
    }
  }

  void write_items() {
    std::deque<Item> batch;
    while (queue.pop_all(batch)) {
      for (const Item& i : batch) {
        recording.add_sample(i.topic, i.type, i.cdr, i.log_time, i.publish_time);
        if (i.topic == topics::kWorld) {
          // Decoded once, for the missed-step count and the scene.
          msg::World w;
          if (!from_cdr(i.cdr, w)) continue;
          note_world_step(w.step());
          if (tracker) recording.add_frame(tracker->still(), tracker->on_world(frame_of(w)), i.log_time);
          continue;
        }
        if (i.topic == topics::kPlanReply) {
          msg::PlanReply r;
          if (from_cdr(i.cdr, r)) recording.add_plan(plan_json(r), i.log_time);
        }
        if (tracker) feed(*tracker, i.topic, i.cdr);
      }
      batch.clear();
    }
  }

  // Steps the world skipped in what was heard: a best-effort sample missed.
  void note_world_step(std::uint32_t step) {
    if (have_step && step > last_step + 1) missed_steps += step - last_step - 1;
    if (!have_step) first_step = step;
    have_step = true;
    last_step = std::max(last_step, step);
  }

  void report() {
    std::ostringstream line;
    const auto counts = recording.per_topic();
    std::uint64_t total = 0;
    for (const auto& [topic, n] : counts) total += n;
    line << opts.out << ": " << total << " messages on " << counts.size() << " channels, "
         << recording.statistics().chunk_count << " chunks";
    if (have_step) line << "; world steps " << first_step << "-" << last_step << ", " << missed_steps << " missed";
    std::printf("rp_record: %s\n", line.str().c_str());
    for (const auto& [topic, n] : counts) std::printf("  %-28s %10llu\n", topic.c_str(), static_cast<unsigned long long>(n));
    std::fflush(stdout);
  }

  RecordOptions opts;
  dds::Participant participant;
  Recording recording;
  std::unique_ptr<Taps> taps;
  dds::Waiter waiter;
  std::unique_ptr<SceneTracker> tracker;
  ItemQueue queue;
  std::string write_error;
  std::uint32_t first_step = 0, last_step = 0;
  std::uint64_t missed_steps = 0;
  bool have_step = false;
};

RecordNode::RecordNode(const RecordOptions& opts) : impl_(std::make_unique<Impl>(opts)) {}

RecordNode::~RecordNode() = default;

void RecordNode::stop() { impl_->waiter.stop(); }

int RecordNode::run() {
  Impl& m = *impl_;
  m.recording.add_metadata("recording", {{"domain", std::to_string(m.opts.common.domain)},
                                         {"transport", m.opts.common.transport},
                                         {"discovery", m.opts.common.discovery},
                                         {"scenario", m.opts.scenario_file}});
  m.taps = std::make_unique<Taps>(m.participant, TapSet::All, m.opts.robots);
  std::thread writer([&m] { m.write_loop(); });
  spdlog::info("recording every rp/ topic of domain {} to {}", m.opts.common.domain, m.opts.out);
  const auto start = Clock::now();
  std::vector<Item> batch;
  auto drain = [&] {
    m.taps->drain(batch);
    m.queue.push(std::move(batch));
  };
  bool heard = false;
  while (m.waiter.wait(kPollPeriod)) {
    drain();
    if (!heard && m.taps->hears_core_writers()) {
      heard = true;  // run_experiment.sh starts the robots on this line
      std::printf("rp_record: hears the run's writers (world, states and replies of robots 1-%d)\n", m.opts.robots);
      std::fflush(stdout);
    }
    if (m.opts.seconds > 0 && Clock::now() - start >= std::chrono::duration<double>(m.opts.seconds)) break;
  }
  drain();  // what arrived with the stop
  m.queue.close();
  writer.join();
  if (!m.write_error.empty()) {
    spdlog::error("recording stopped: {}", m.write_error);
    return 1;
  }
  m.recording.close();
  m.report();
  return 0;
}

}  // namespace rp::recorder
