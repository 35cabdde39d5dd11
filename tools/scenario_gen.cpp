// rp_scenario_gen: writes random, valid, plannable scenarios from the object
// families (issue 12) for campaigns.

#include "rigorpush/tools/scenario_gen.hpp"

#include <CLI/CLI.hpp>

#include <filesystem>
#include <fstream>
#include <iostream>

int main(int argc, char** argv) {
  std::uint64_t seed = 1;
  int count = 10;
  std::string out;
  std::vector<std::string> family_names;
  rp::tools::GenOptions o;
  CLI::App app{"rp_scenario_gen: random valid, plannable rigorpush scenarios"};
  app.add_option("--seed", seed, "seed; scenario k of a seed is always the same");
  app.add_option("--count", count, "scenarios to write")->check(CLI::PositiveNumber);
  app.add_option("--out", out, "directory for the YAML files")->required();
  app.add_option("--robots", o.robots, "robots.count of every scenario")->check(CLI::Range(2, 250));
  app.add_option("--family", family_names,
                 "family to draw from (repeatable): rectangle, bar, triangle, acute_triangle, right_triangle, "
                 "obtuse_triangle, ngon, hull, trapezoid (default: all, in turn)");
  CLI11_PARSE(app, argc, argv);
  o.seed = seed;
  if (!family_names.empty()) {
    o.families.clear();
    for (const std::string& n : family_names) {
      const auto f = rp::tools::parse_family(n);
      if (!f) {
        std::cerr << "rp_scenario_gen: --family: unknown family '" << n << "'\n";
        return 2;
      }
      o.families.insert(o.families.end(), f->begin(), f->end());
    }
  }
  std::error_code ec;
  std::filesystem::create_directories(out, ec);
  if (ec) {
    std::cerr << "rp_scenario_gen: " << out << ": cannot create: " << ec.message() << "\n";
    return 2;
  }
  int failed = 0;
  for (int k = 0; k < count; ++k) {
    const auto g = rp::tools::generate_scenario(o, k);
    if (!g) {
      std::cerr << "rp_scenario_gen: scenario " << k << ": no valid, plannable draw in " << o.max_attempts
                << " attempts\n";
      ++failed;
      continue;
    }
    const std::string path = out + "/" + g->name + ".yaml";
    std::ofstream f(path);
    f << g->yaml;
    if (!f) {
      std::cerr << "rp_scenario_gen: " << path << ": cannot write\n";
      return 2;
    }
    std::cout << path << "  " << rp::tools::family_name(g->family) << "  plan " << g->plan_length << " px, "
              << g->plan_rotations << " rotations (" << g->attempts << " draws)\n";
  }
  return failed == 0 ? 0 : 1;
}
