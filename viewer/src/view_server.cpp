#include "rigorpush/viewer/view_server.hpp"

#define ASIO_STANDALONE
#include <websocketpp/config/asio_no_tls.hpp>
#include <websocketpp/server.hpp>

#include <map>
#include <stdexcept>

namespace rp::viewer {

namespace {

using Server = websocketpp::server<websocketpp::config::asio>;
using Hdl = websocketpp::connection_hdl;

constexpr long kTickMs = 40;
constexpr std::size_t kMaxFramesPerMessage = 2000;
constexpr std::size_t kMaxBuffered = 4u << 20;  ///< bytes queued to a page before it is skipped a tick

}  // namespace

struct ViewServer::Impl {
  Impl(FrameStore& s, int port) : store(s) {
    server.clear_access_channels(websocketpp::log::alevel::all);
    server.clear_error_channels(websocketpp::log::elevel::all);
    server.init_asio();
    server.set_reuse_addr(true);
    server.set_http_handler([this](Hdl h) { on_http(h); });
    server.set_open_handler([this](Hdl h) { pages[h] = PageCursor{}; });
    server.set_close_handler([this](Hdl h) { pages.erase(h); });
    websocketpp::lib::asio::error_code ec;
    const auto address = websocketpp::lib::asio::ip::make_address("127.0.0.1");
    server.listen(websocketpp::lib::asio::ip::tcp::endpoint(address, static_cast<unsigned short>(port)), ec);
    if (ec) throw std::runtime_error("cannot listen on 127.0.0.1:" + std::to_string(port) + ": " + ec.message());
    server.start_accept();
    bound_port = server.get_local_endpoint(ec).port();
  }

  void on_http(Hdl h) {
    Server::connection_ptr con = server.get_con_from_hdl(h);
    std::string body, type;
    if (con->get_request().get_method() == "GET" && web_asset(con->get_resource(), body, type)) {
      con->set_status(websocketpp::http::status_code::ok);
      con->append_header("Content-Type", type);
      con->append_header("Cache-Control", "no-store");
      con->set_body(body);
    } else {
      con->set_status(websocketpp::http::status_code::not_found);
      con->set_body("not found\n");
    }
  }

  void tick() {
    for (auto& [hdl, cursor] : pages) {
      websocketpp::lib::error_code ec;
      Server::connection_ptr con = server.get_con_from_hdl(hdl, ec);
      if (ec || con->get_state() != websocketpp::session::state::open) continue;
      if (con->get_buffered_amount() > kMaxBuffered) continue;
      for (const std::string& m : cursor.next(store, kMaxFramesPerMessage)) con->send(m, websocketpp::frame::opcode::text);
    }
    if (!stopping) server.set_timer(kTickMs, [this](const websocketpp::lib::error_code&) { tick(); });
  }

  FrameStore& store;
  Server server;
  std::map<Hdl, PageCursor, std::owner_less<Hdl>> pages;
  int bound_port = 0;
  bool stopping = false;
};

ViewServer::ViewServer(FrameStore& store, int port) : impl_(std::make_unique<Impl>(store, port)) {}
ViewServer::~ViewServer() = default;
int ViewServer::port() const { return impl_->bound_port; }

void ViewServer::run() {
  impl_->server.set_timer(kTickMs, [this](const websocketpp::lib::error_code&) { impl_->tick(); });
  impl_->server.run();
}

void ViewServer::stop() {
  // On the server's own thread: websocketpp's endpoint is not thread-safe.
  websocketpp::lib::asio::post(impl_->server.get_io_service(), [this] {
    impl_->stopping = true;
    websocketpp::lib::error_code ec;
    impl_->server.stop_listening(ec);
    for (auto& [hdl, cursor] : impl_->pages) impl_->server.close(hdl, websocketpp::close::status::going_away, "viewer stopped", ec);
    impl_->server.stop();
  });
}

}  // namespace rp::viewer
