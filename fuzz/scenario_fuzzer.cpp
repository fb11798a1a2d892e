// The scenario loader (environments/src/scenario_io.cpp) on arbitrary bytes. Properties: any
// input either loads or is rejected with a ConfigError (nothing else escapes, no sanitizer
// report), and a loaded scenario survives the round trip: written with toJson, read back, and
// written again, it is the same document (nothing lost, rounded or unreadable).
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rtplan::environments::parseScenario;
  using rtplan::environments::toJson;
  rtplan::Scenario first;
  try {
    first = parseScenario(rtplan::fuzz::asText(data, size), "fuzz");
  } catch (const rtplan::ConfigError&) {
    return 0;  // rejected with a message: the expected outcome for most inputs
  }
  const nlohmann::json written = toJson(first);
  const std::string text = written.dump();
  rtplan::Scenario second;
  try {
    second = parseScenario(text, "fuzz-roundtrip");
  } catch (const rtplan::ConfigError& e) {
    rtplan::fuzz::violated("round trip: the written scenario does not load again",
                           std::string(e.what()) + "\nwritten: " + text);
  }
  const nlohmann::json rewritten = toJson(second);
  if (rewritten != written) {
    rtplan::fuzz::violated("round trip: load(write(s)) differs from s",
                           "first:  " + text + "\nsecond: " + rewritten.dump());
  }
  return 0;
}
