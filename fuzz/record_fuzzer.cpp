// The trial-record readers on arbitrary bytes: rtplan::fromJson (framework/src/record_json.cpp,
// one `rtplan run --json` record) and metrics::suiteTrialFromJson (one trials.jsonl line, the
// record plus the suite's identity). Properties: a ConfigError or a record, nothing else; and a
// record read is written back (toJson) to a document that reads to the same record.
#include <cstddef>
#include <cstdint>

#include "fuzz_support.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/record_json.hpp"
#include "rtplan/metrics/suite_trial.hpp"

namespace {

template <typename Read, typename Write>
void checkRoundTrip(const nlohmann::json& doc, Read read, Write write, const char* reader) {
  decltype(read(doc, "fuzz")) first;
  try {
    first = read(doc, "fuzz");
  } catch (const rtplan::ConfigError&) {
    return;
  }
  const nlohmann::json written = write(first);
  decltype(first) second;
  try {
    second = read(written, "fuzz-roundtrip");
  } catch (const rtplan::ConfigError& e) {
    rtplan::fuzz::violated(std::string(reader) + ": the written record does not read again",
                           std::string(e.what()) + "\nwritten: " + written.dump());
  }
  if (write(second) != written) {
    rtplan::fuzz::violated(std::string(reader) + ": read(write(r)) differs from r",
                           "first:  " + written.dump() + "\nsecond: " + write(second).dump());
  }
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  // The records are JSON objects; the JSON parser itself is nlohmann's, not ours.
  const nlohmann::json doc =
      nlohmann::json::parse(rtplan::fuzz::asText(data, size), nullptr, /*allow_exceptions=*/false);
  if (doc.is_discarded()) {
    return 0;
  }
  checkRoundTrip(
      doc, [](const nlohmann::json& j, std::string_view s) { return rtplan::fromJson(j, s); },
      [](const rtplan::TrialRecord& r) { return rtplan::toJson(r); }, "fromJson");
  checkRoundTrip(
      doc,
      [](const nlohmann::json& j, std::string_view s) {
        return rtplan::metrics::suiteTrialFromJson(j, s);
      },
      [](const rtplan::metrics::SuiteTrial& t) { return rtplan::metrics::toJson(t); },
      "suiteTrialFromJson");
  return 0;
}
