// libFuzzer target: the scenario loader on arbitrary text. A bad scenario
// must come out as one ScenarioError; anything else (another exception, a
// crash, a sanitizer report) is a bug.

#include "rigorpush/common/scenario.hpp"

#include <cstddef>
#include <cstdint>
#include <string>

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  try {
    rp::scenario::parse_scenario(std::string(reinterpret_cast<const char*>(data), size), "fuzz.yaml");
  } catch (const rp::scenario::ScenarioError&) {
  }
  return 0;
}
