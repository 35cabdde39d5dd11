#include "rigorpush/viewer/frame_store.hpp"

namespace rp::viewer {

void FrameStore::set_still(std::string still_json) {
  std::lock_guard<std::mutex> lock(mutex_);
  still_ = std::move(still_json);
  ++still_version_;
}

void FrameStore::append(std::string frame_json) {
  std::lock_guard<std::mutex> lock(mutex_);
  frames_.push_back(std::move(frame_json));
}

void FrameStore::finish() {
  std::lock_guard<std::mutex> lock(mutex_);
  finished_ = true;
}

std::size_t FrameStore::size() const {
  std::lock_guard<std::mutex> lock(mutex_);
  return frames_.size();
}

std::vector<std::string> PageCursor::next(const FrameStore& store, std::size_t max_frames) {
  std::vector<std::string> out;
  std::lock_guard<std::mutex> lock(store.mutex_);
  if (store.still_version_ != still_version_ && !store.still_.empty()) {
    out.push_back(std::string("{\"type\":\"scene\",\"live\":") + (store.live_ ? "true" : "false") +
                  ",\"scene\":" + store.still_ + "}");
    still_version_ = store.still_version_;
  }
  if (still_version_ == 0) return out;  // frames only after a scene to draw them in
  const std::size_t end = std::min(store.frames_.size(), sent_ + max_frames);
  if (end > sent_) {
    std::string m = "{\"type\":\"frames\",\"first\":" + std::to_string(sent_) + ",\"frames\":[";
    for (std::size_t i = sent_; i < end; ++i) {
      if (i > sent_) m += ',';
      m += store.frames_[i];
    }
    m += "]}";
    out.push_back(std::move(m));
    sent_ = end;
  }
  if (store.finished_ && sent_ == store.frames_.size() && !finished_sent_) {
    out.push_back("{\"type\":\"end\",\"frames\":" + std::to_string(sent_) + "}");
    finished_sent_ = true;
  }
  return out;
}

}  // namespace rp::viewer
