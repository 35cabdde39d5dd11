#pragma once
// Routes SIGINT/SIGTERM to a node's stop() without doing work in a signal
// handler: the signals are blocked in every thread and one thread sigwait()s.
// Construct it first in main(), before any DDS thread exists, so that every
// thread Fast DDS starts inherits the blocked mask.

#include <atomic>
#include <functional>
#include <thread>

namespace rp::dds {

class StopSignal {
 public:
  StopSignal();
  ~StopSignal();
  StopSignal(const StopSignal&) = delete;
  StopSignal& operator=(const StopSignal&) = delete;

  /// Called once, from the signal thread, when SIGINT or SIGTERM arrives.
  void on_stop(std::function<void()> fn);
  /// The signal number received, or 0.
  int received() const { return received_.load(); }

 private:
  std::function<void()> fn_;
  std::atomic<int> received_{0};
  std::atomic<bool> closing_{false};
  std::thread thread_;
};

}  // namespace rp::dds
