#pragma once
// Random, valid, plannable scenarios in our schema (issue 12): the shapes and
// workspaces a user brings, nobody tuned for. Scenario k of a seed depends
// only on (seed, k), so a larger --count extends a smaller one.
//
// Units: px and degrees in the YAML, as the schema.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

namespace rp::tools {

/// The object families. Triangles come in three kinds.
enum class Family { kRectangle, kBar, kAcuteTriangle, kRightTriangle, kObtuseTriangle, kNgon, kHull, kTrapezoid };

/// Every family, in generation order.
const std::vector<Family>& all_families();
const char* family_name(Family f);
/// Parses a family name; "triangle" names the three triangle kinds.
std::optional<std::vector<Family>> parse_family(const std::string& name);

struct GenOptions {
  std::uint64_t seed = 1;
  int robots = 12;
  std::vector<Family> families = all_families();  ///< scenario k has families[k % size]
  int max_attempts = 200;                          ///< draws per scenario before giving up
};

struct GeneratedScenario {
  std::string name;  ///< gen_<family>_s<seed>_<k>
  Family family = Family::kRectangle;
  std::string yaml;  ///< the scenario file's text
  int attempts = 0;  ///< draws it took to get a valid, plannable one
  double plan_length = 0.0;
  int plan_rotations = 0;
};

/// Scenario k of the options' seed: parsed by the scenario loader (every
/// validation, robots' reach included) and planned by the scenario's
/// planner. nullopt if no draw passed within max_attempts.
std::optional<GeneratedScenario> generate_scenario(const GenOptions& o, int k);

/// A 64-bit generator whose sequence is fixed by its seed on every platform
/// (the standard distributions are not).
class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(seed) {}
  std::uint64_t next();
  /// Uniform in [a, b).
  double uniform(double a, double b);
  /// Uniform integer in [a, b].
  int integer(int a, int b);

 private:
  std::uint64_t state_;
};

}  // namespace rp::tools
