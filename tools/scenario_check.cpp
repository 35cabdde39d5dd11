// rp_scenario_check: validates a scenario file exactly as every node loads
// it, so the launcher can refuse bad input before starting anything.

#include "rigorpush/common/scenario.hpp"

#include <CLI/CLI.hpp>

#include <iostream>

int main(int argc, char** argv) {
  std::string file;
  int robots = -1;
  bool print_count = false;
  CLI::App app{"rp_scenario_check: validate a rigorpush scenario file"};
  app.add_option("scenario", file, "scenario YAML file")->required();
  app.add_option("--robots", robots, "robot count that will override the file");
  app.add_flag("--print-count", print_count, "print only the robot count the run will use");
  CLI11_PARSE(app, argc, argv);
  try {
    rp::scenario::Scenario s = rp::scenario::load_scenario(file);
    if (robots != -1) rp::scenario::override_robot_count(s, robots);
    if (print_count) {
      std::cout << s.robots.count << "\n";
    } else {
      std::cout << file << ": ok: '" << s.name << "', " << s.obstacles.size() << " obstacles, M diameter "
                << s.object_diameter() << ", " << s.robots.count << " robots\n";
    }
    return 0;
  } catch (const rp::scenario::ScenarioError& e) {
    std::cerr << e.what() << "\n";
    return 2;
  }
}
