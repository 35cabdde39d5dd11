// rp_postmortem --out DIR --reason TEXT ...: the summary of a run whose
// controller died before writing one (run_experiment.sh calls it), from the
// trace the controller kept on disk. Leaves an existing summary alone.

#include "rigorpush/controller/results.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>
#include <sstream>

int main(int argc, char** argv) {
  std::string out, reason, scenario;
  int robots = 0, seed = 0;
  CLI::App app{"write the summary of a run whose controller died", "rp_postmortem"};
  app.add_option("--out", out, "the run's results directory")->required();
  app.add_option("--reason", reason, "what happened, e.g. 'the controller died (signal 9)'")->required();
  app.add_option("--scenario", scenario, "the scenario's name")->required();
  app.add_option("--robots", robots, "the run's robots")->required();
  app.add_option("--seed", seed, "the run's seed")->required();
  CLI11_PARSE(app, argc, argv);
  namespace fs = std::filesystem;
  const fs::path summary = fs::path(out) / "summary.json";
  if (fs::exists(summary)) return 0;
  std::ifstream in(fs::path(out) / "trace.csv");
  std::stringstream trace;
  trace << in.rdbuf();
  const auto s = rp::controller::postmortem_summary(trace.str(), reason, scenario, robots, seed);
  std::ofstream(summary) << s.dump(2) << "\n";
  if (!std::ofstream(summary, std::ios::app)) {
    std::cerr << "rp_postmortem: " << summary.string() << ": cannot be written\n";
    return 2;
  }
  std::cout << "rp_postmortem: " << s["failure"].get<std::string>() << "\n";
  return 0;
}
