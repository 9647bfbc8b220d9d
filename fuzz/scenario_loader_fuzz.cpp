// libFuzzer target for the scenario loader: any byte string must either load
// or be refused with InputError; never crash, hang, leak or trip a sanitizer.

#include <cstddef>
#include <cstdint>
#include <string>

#include "starling/common/errors.hpp"
#include "starling/scenario/load_scenario.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const starling::Scenario s = starling::parse_scenario(text, "fuzz.yaml");
    // A scenario that loads must also write out and read back identically.
    const std::string yaml = starling::scenario_to_yaml(s);
    const starling::Scenario again = starling::parse_scenario(yaml, "resolved.yaml");
    if (starling::scenario_to_yaml(again) != yaml) __builtin_trap();
  } catch (const starling::InputError&) {
    // Refused cleanly: the expected outcome for most inputs.
  }
  return 0;
}
