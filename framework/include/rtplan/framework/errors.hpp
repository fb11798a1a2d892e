#pragma once

#include <stdexcept>
#include <string>

namespace rtplan {

/// Thrown for every set-up or configuration problem: an unknown planner or scene, a bad
/// parameter value, a malformed scenario file, a start in collision. Planning outcomes are
/// never exceptions; they are values in the trial record. Default visibility, because it is
/// thrown across library boundaries and plugins are built with hidden visibility
/// (docs/packaging.md): it must be one type on both sides.
class __attribute__((visibility("default"))) ConfigError : public std::runtime_error {
 public:
  explicit ConfigError(const std::string& message) : std::runtime_error(message) {}
};

namespace detail {
[[noreturn]] void assertionFailed(const char* condition, const char* message, const char* file,
                                  int line);
}  // namespace detail

}  // namespace rtplan

/// Internal invariant check: active unless NDEBUG is defined (Release and bench builds).
#ifdef NDEBUG
#define RTPLAN_ASSERT(condition, message) static_cast<void>(0)
#else
#define RTPLAN_ASSERT(condition, message) \
  ((condition) ? static_cast<void>(0)     \
               : ::rtplan::detail::assertionFailed(#condition, message, __FILE__, __LINE__))
#endif
