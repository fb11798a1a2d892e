#include "rtplan/framework/errors.hpp"

#include <cstdio>
#include <cstdlib>

namespace rtplan::detail {

void assertionFailed(const char* condition, const char* message, const char* file, int line) {
  std::fprintf(stderr, "%s:%d: RTPLAN_ASSERT(%s) failed: %s\n", file, line, condition, message);
  std::abort();
}

}  // namespace rtplan::detail
