#pragma once
// The viewer's run, as the page receives it: the still scene (JSON, sent
// again whenever it changes, e.g. when the plan arrives) and every frame so
// far (JSON, one per world sample). The DDS or file side appends; the web
// side copies out what each page has not had yet. Pure; thread-safe: every
// call holds one mutex briefly, so the side that takes DDS samples never
// waits on a page.

#include <cstddef>
#include <cstdint>
#include <mutex>
#include <string>
#include <vector>

namespace rp::viewer {

class FrameStore {
 public:
  /// `live`: frames come from a running domain, not a file.
  explicit FrameStore(bool live) : live_(live) {}
  void set_still(std::string still_json);
  void append(std::string frame_json);
  /// No more frames will come (a file read to its end).
  void finish();
  std::size_t size() const;
  bool live() const { return live_; }

 private:
  friend class PageCursor;
  const bool live_;
  mutable std::mutex mutex_;
  std::string still_;
  std::uint64_t still_version_ = 0;
  std::vector<std::string> frames_;
  bool finished_ = false;
};

/// What one page has been sent. next() gives the messages it still needs:
/// the scene if it changed, then up to `max_frames` frames in one message.
class PageCursor {
 public:
  std::vector<std::string> next(const FrameStore& store, std::size_t max_frames);
  std::size_t sent() const { return sent_; }

 private:
  std::size_t sent_ = 0;
  std::uint64_t still_version_ = 0;
  bool finished_sent_ = false;
};

}  // namespace rp::viewer
