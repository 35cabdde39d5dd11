// rp_replay FILE.mcap [--domain D] [--rate X] [--from STEP]
#include "rigorpush/common/dds/node_main.hpp"
#include "rigorpush/recorder/replay_node.hpp"

int main(int argc, char** argv) {
  rp::dds::StopSignal signals;
  rp::recorder::ReplayOptions o;
  CLI::App app{"publish a recorded run's samples again on DDS", "rp_replay"};
  o.common.add_to(app);
  app.add_option("file", o.file, "MCAP file written by rp_record")->required()->check(CLI::ExistingFile);
  app.add_option("--rate", o.rate, "speed: 2 plays twice as fast, 0.5 at half speed")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  app.add_option("--from", o.from_step, "start at this world step (the plan, fleet and status before it are sent first)");
  app.add_option("--wait", o.wait_s, "seconds to wait for a reader of rp/world before playing (0: none)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return rp::dds::run_node<rp::recorder::ReplayNode>(argc, argv, signals, app, o, [] { return "replay"; });
}
