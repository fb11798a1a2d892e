// Pinned trial records: a fixed set of trials per planner (and paper preset), scene and
// experiment, whose records (CPU fields aside) and trace digests are checked in. A change
// that is meant to be purely computational (a refactor, an optimisation) must leave every one
// of them identical; a change in behaviour is a declared parameter, and this file is then
// regenerated on purpose:
//
//   RTPLAN_UPDATE_PINNED=1 build/ci/tests/regression/rtplan_pinned_records_test
//
// Only the keys present in the pinned file are compared, so new record fields do not break
// the pin; a changed value of an existing field does.
#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <string>
#include <tuple>
#include <vector>

#include <fmt/format.h>
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "rtplan/framework/record_json.hpp"
#include "test_support.hpp"

#ifndef RTPLAN_PINNED_RECORDS_FILE
#error "RTPLAN_PINNED_RECORDS_FILE must name tests/regression/pinned_records.jsonl"
#endif

namespace rtplan {
namespace {

using Json = nlohmann::json;

struct PinnedCase {
  std::string planner;  ///< registry key
  std::string preset;   ///< "" = the planner's default preset
  std::string scenario;
  int experiment;
  std::size_t samples;
  std::uint64_t seed;

  std::string id() const {
    return fmt::format("{}{}/{}/exp{}/n{}/seed{}", planner, preset.empty() ? "" : ":" + preset,
                       scenario, experiment, samples, seed);
  }
};

std::vector<PinnedCase> pinnedCases() {
  std::vector<PinnedCase> cases;
  const std::vector<std::pair<std::string, std::string>> planners = {
      {"fmt_star", ""},    {"rrt_star", ""},    {"rt_fmt", ""},
      {"rt_fmt", "paper"}, {"rt_rrt_star", ""}, {"rt_rrt_star", "paper"}};
  for (const auto& [planner, preset] : planners) {
    for (const char* scenario : {"maze", "mine"}) {
      for (int experiment = 1; experiment <= 3; ++experiment) {
        for (std::uint64_t seed = 1; seed <= 2; ++seed) {
          cases.push_back({planner, preset, scenario, experiment, 1500, seed});
        }
      }
    }
  }
  // The real-time planners at the paper's largest budget, where the trees are deep.
  for (const char* planner : {"rt_fmt", "rt_rrt_star"}) {
    for (const char* scenario : {"maze", "mine"}) {
      cases.push_back({planner, "", scenario, 3, 4500, 1});
    }
    cases.push_back({planner, "", "dynamic", 3, 1500, 3});
  }
  return cases;
}

/// FNV-1a over doubles and integers.
class Digest {
 public:
  void add(double value) {
    std::uint64_t bits = 0;
    static_assert(sizeof bits == sizeof value);
    std::memcpy(&bits, &value, sizeof bits);
    add(bits);
  }
  void add(std::uint64_t value) {
    for (int i = 0; i < 8; ++i) {
      hash_ = (hash_ ^ ((value >> (8 * i)) & 0xFFU)) * 0x100000001B3ULL;
    }
  }
  void add(const Vec2& p) {
    add(p.x());
    add(p.y());
  }
  std::string hex() const { return fmt::format("{:016x}", hash_); }

 private:
  std::uint64_t hash_ = 0xCBF29CE484222325ULL;
};

/// What the record does not hold: the planned and executed paths, the final tree (as a set of
/// (position, parent position, cost) edges, so that a renumbering of the nodes does not count
/// as a change) and the obstacle tracks.
std::string traceDigest(const TrialResult& result) {
  Digest d;
  d.add(std::uint64_t{result.plannedPath.size()});
  for (const Vec2& p : result.plannedPath) {
    d.add(p);
  }
  d.add(std::uint64_t{result.executedPath.size()});
  for (const Vec2& p : result.executedPath) {
    d.add(p);
  }
  const TreeSnapshot& tree = result.finalTree;
  std::vector<std::tuple<double, double, double, double, double>> edges;
  for (std::size_t i = 0; i < tree.positions.size(); ++i) {
    const std::int32_t parent = tree.parents[i];
    const Vec2 from =
        parent < 0 ? tree.positions[i] : tree.positions[static_cast<std::size_t>(parent)];
    edges.emplace_back(tree.positions[i].x(), tree.positions[i].y(), from.x(), from.y(),
                       tree.costs[i]);
  }
  std::sort(edges.begin(), edges.end());
  d.add(std::uint64_t{edges.size()});
  for (const auto& [x, y, px, py, c] : edges) {
    d.add(x);
    d.add(y);
    d.add(px);
    d.add(py);
    d.add(c);
  }
  for (const auto& track : result.obstacleTracks) {
    d.add(std::uint64_t{track.size()});
    for (const Vec2& p : track) {
      d.add(p);
    }
  }
  return d.hex();
}

Json runCase(const PinnedCase& c) {
  TrialConfig config;
  config.experiment = parseExperiment(c.experiment);
  config.samples = c.samples;
  config.seed = c.seed;
  if (!c.preset.empty()) {
    config.plannerParams["preset"] = c.preset;
  }
  const TrialResult result = testing::runBuiltin(c.scenario, c.planner, config);
  Json record = withoutCpuFields(toJson(result.record));
  record["pinned_case"] = c.id();
  record["trace_digest"] = traceDigest(result);
  return record;
}

std::map<std::string, Json> readPinned() {
  std::map<std::string, Json> pinned;
  std::ifstream file(RTPLAN_PINNED_RECORDS_FILE);
  std::string line;
  while (std::getline(file, line)) {
    if (!line.empty()) {
      Json record = Json::parse(line);
      pinned.emplace(record.at("pinned_case").get<std::string>(), std::move(record));
    }
  }
  return pinned;
}

/// Every field of `pinned` (recursively into objects such as "params") has the same value in
/// `actual`; fields that only `actual` has are new and are not compared.
void expectPinnedFieldsEqual(const Json& pinned, const Json& actual, const std::string& path) {
  for (const auto& [key, want] : pinned.items()) {
    const std::string field = fmt::format("{}/{}", path, key);
    ASSERT_TRUE(actual.contains(key)) << field << ": the record lost this field";
    if (want.is_object() && actual.at(key).is_object()) {
      expectPinnedFieldsEqual(want, actual.at(key), field);
    } else {
      EXPECT_EQ(actual.at(key), want) << field << " changed";
    }
  }
}

TEST(PinnedRecords, EveryPinnedTrialIsUnchanged) {
  const std::vector<PinnedCase> cases = pinnedCases();
  if (const char* update = std::getenv("RTPLAN_UPDATE_PINNED"); update && *update == '1') {
    std::ofstream out(RTPLAN_PINNED_RECORDS_FILE, std::ios::trunc);
    for (const PinnedCase& c : cases) {
      out << runCase(c).dump() << '\n';
    }
    out.close();
    ASSERT_TRUE(out) << "cannot write " << RTPLAN_PINNED_RECORDS_FILE;
    GTEST_SKIP() << "rewrote " << cases.size() << " pinned records";
  }
  const std::map<std::string, Json> pinned = readPinned();
  ASSERT_EQ(pinned.size(), cases.size())
      << RTPLAN_PINNED_RECORDS_FILE << " does not hold one record per pinned case";
  for (const PinnedCase& c : cases) {
    const auto it = pinned.find(c.id());
    ASSERT_NE(it, pinned.end()) << "no pinned record for " << c.id();
    const Json actual = runCase(c);
    expectPinnedFieldsEqual(it->second, actual, c.id());
  }
}

}  // namespace
}  // namespace rtplan
