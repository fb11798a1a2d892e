#pragma once

// The replay page's template, script and style (metrics/replay_page/), compiled in by
// metrics/CMakeLists.txt so that the binary needs no data path.

#include <string>

namespace rtplan::metrics::detail {
const std::string& replayPageHtml();
const std::string& replayPageJs();
const std::string& replayPageCss();
}  // namespace rtplan::metrics::detail
