// rp_view --domain D --scenario FILE | --replay FILE.mcap  [--port P]
#include "rigorpush/common/dds/node_main.hpp"
#include "rigorpush/viewer/view_node.hpp"

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;
  rp::viewer::ViewOptions o;
  CLI::App app{"watch a run in the browser: live from a domain, or a recording", "rp_view"};
  o.common.add_to(app);
  auto* replay = app.add_option("--replay", o.replay_file, "an MCAP recording (rp_record) to play")->check(CLI::ExistingFile);
  app.add_option("--scenario", o.scenario_file, "live: the running experiment's scenario file")
      ->check(CLI::ExistingFile)
      ->excludes(replay);
  app.add_option("--robots", o.robots, "live: read robots 1..N from the start (later ones: from rp/fleet)")
      ->check(CLI::Range(0, 1000));
  app.add_option("--port", o.port, "HTTP/WebSocket port on 127.0.0.1 (0: any free one)")
      ->check(CLI::Range(0, 65535))
      ->capture_default_str();
  app.callback([&] {
    if (o.replay_file.empty() && o.scenario_file.empty()) throw CLI::ValidationError("live view: --scenario FILE is required (or --replay FILE.mcap)");
  });
  return rp::dds::run_node<rp::viewer::ViewNode>(argc, argv, signals, app, o, [] { return "view"; });
}
