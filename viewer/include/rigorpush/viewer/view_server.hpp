#pragma once
// The viewer's web server: HTTP for the page (plain HTML, CSS and JavaScript
// built into the executable) and a WebSocket (/ws) that sends each page the
// run from a FrameStore, 25 times a second, as much as the page's socket
// has taken (a slow page falls behind; the run does not).

#include "rigorpush/viewer/frame_store.hpp"

#include <cstdint>
#include <memory>
#include <string>

namespace rp::viewer {

class ViewServer {
 public:
  /// Listens on 127.0.0.1:`port` (0: a free port). Throws std::runtime_error
  /// naming the port if it cannot.
  ViewServer(FrameStore& store, int port);
  ~ViewServer();
  /// The port listened on.
  int port() const;
  /// Serves until stop(); call from one thread.
  void run();
  /// Thread-safe.
  void stop();

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// The page's files, built in: path ("/", "/viewer.js", "/viewer.css") to
/// body and content type; false for any other path.
bool web_asset(const std::string& path, std::string& body, std::string& content_type);

}  // namespace rp::viewer
