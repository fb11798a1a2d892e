#include "claim_kit.hpp"

#include <cmath>

#include <fmt/format.h>

namespace rtplan::experiments::claim_kit {

std::string num(double v) { return std::isfinite(v) ? fmt::format("{:.4g}", v) : "n/a"; }

std::string meanText(const metrics::Group& g, std::string_view metric, std::string_view unit) {
  const metrics::Summary& s = g.metrics.at(std::string(metric));
  return fmt::format("{} {} {} (n = {})", g.label, num(s.mean), unit, s.n);
}

std::string bootPair(std::string_view nameA, const metrics::Summary& a, std::string_view nameB,
                     const metrics::Summary& b) {
  return fmt::format("boot95 of the mean: {} [{}, {}], {} [{}, {}]", nameA, num(a.bootstrap95.lo),
                     num(a.bootstrap95.hi), nameB, num(b.bootstrap95.lo), num(b.bootstrap95.hi));
}

metrics::PairedTest pairedClaim(nlohmann::json& claim, std::size_t samples, const metrics::Group& a,
                                const metrics::Group& b, std::string_view metric) {
  metrics::PairedTest test = metrics::pairedTest(a, b, metric);
  claim["samples"] = samples;
  claim["test"] = metrics::pairedTestJson(test);
  return test;
}

std::string testText(const metrics::PairedTest& t, std::string_view unit) {
  if (!t.result) {
    return fmt::format("{} pairs, too few for the test", t.pairs);
  }
  const metrics::WilcoxonResult& w = *t.result;
  return fmt::format("median paired difference {} {}, Wilcoxon p = {}, r = {} ({} pairs)",
                     num(w.medianDifference), unit, num(w.p), num(w.effectR), t.pairs);
}

nlohmann::json claimJson(std::string_view id, const std::string& scenario, std::string_view claim,
                         std::string_view source) {
  return {{"id", id},           {"scenario", scenario}, {"claim", claim},   {"paper", source},
          {"measured", ""},     {"interval", ""},       {"holds", nullptr}, {"note", ""},
          {"samples", nullptr}, {"test", nullptr}};
}

bool isVariantScene(const std::string& scenario) {
  return !scenario.empty() && scenario.back() == ']' && scenario.find('[') != std::string::npos;
}

const metrics::Group* GroupFinder::find(const std::string& scenario, int experiment,
                                        std::string_view config, std::size_t samples) const {
  return summary_.find({scenario, experiment, std::string(config), samples});
}

std::optional<std::size_t> GroupFinder::largestCommon(const std::string& scenario, int expA,
                                                      std::string_view configA, int expB,
                                                      std::string_view configB) const {
  std::optional<std::size_t> best;
  for (const auto& [key, g] : summary_.groups()) {
    if (key.scenario == scenario && key.experiment == expA && key.config == configA &&
        find(scenario, expB, configB, key.samples) != nullptr) {
      best = key.samples;  // the map is ordered by samples within a config
    }
  }
  return best;
}

std::optional<std::size_t> GroupFinder::at4500OrLargest(const std::string& scenario, int expA,
                                                        std::string_view configA, int expB,
                                                        std::string_view configB) const {
  if (find(scenario, expA, configA, 4500) != nullptr &&
      find(scenario, expB, configB, 4500) != nullptr) {
    return 4500;
  }
  return largestCommon(scenario, expA, configA, expB, configB);
}

std::string GroupFinder::labelFor(std::string_view config, std::string_view fallback) const {
  for (const auto& [key, g] : summary_.groups()) {
    if (key.config == config) {
      return g.label;
    }
  }
  return std::string(fallback);
}

}  // namespace rtplan::experiments::claim_kit
