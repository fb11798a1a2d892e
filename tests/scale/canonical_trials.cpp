// Prints a trials.jsonl in canonical form: the records sorted by key, CPU-time fields removed,
// one per line. Two sweeps of one suite (sharded or not, any --jobs) must print the same bytes.
// Reads with rtplan's own reader (experiments::readTrials), so a malformed file fails here.
#include <algorithm>
#include <exception>
#include <iostream>
#include <string>
#include <vector>

#include "rtplan/experiments/runner.hpp"
#include "rtplan/framework/record_json.hpp"

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: rtplan_canonical_trials TRIALS.jsonl\n";
    return 2;
  }
  try {
    std::vector<rtplan::experiments::StoredTrial> trials = rtplan::experiments::readTrials(argv[1]);
    std::vector<std::pair<std::string, std::string>> lines;
    for (const rtplan::experiments::StoredTrial& stored : trials) {
      if (!stored.trial.identity) {
        std::cerr << argv[1] << ": a record has no key\n";
        return 2;
      }
      lines.emplace_back(stored.trial.identity->key, rtplan::withoutCpuFields(stored.json).dump());
    }
    std::sort(lines.begin(), lines.end());
    for (const auto& line : lines) {
      std::cout << line.second << '\n';
    }
  } catch (const std::exception& e) {
    std::cerr << "rtplan_canonical_trials: " << e.what() << '\n';
    return 2;
  }
  return 0;
}
