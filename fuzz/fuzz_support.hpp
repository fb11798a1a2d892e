#pragma once

// What the fuzz targets share: the input as text, and how a broken property is reported.

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <string_view>

namespace rtplan::fuzz {

inline std::string_view asText(const std::uint8_t* data, std::size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// A property the reader promises does not hold: print what and stop, so libFuzzer keeps the
/// input as a crash (crash-<sha1>) that reproduces the failure.
[[noreturn]] inline void violated(std::string_view property, const std::string& detail) {
  std::fprintf(stderr, "rtplan fuzz: %.*s\n%s\n", static_cast<int>(property.size()),
               property.data(), detail.c_str());
  std::abort();
}

}  // namespace rtplan::fuzz
