// The ROS map image reader (environments/src/map_image.cpp: PGM P2/P5 by hand, PNG through
// libpng) on arbitrary bytes. Properties: any input either decodes or is rejected with a
// ConfigError (nothing else escapes, no sanitizer report), and a decoded image is
// consistent: its size within the limits and one grey value (and alpha, if any) per pixel.
#include <cstddef>
#include <cstdint>
#include <string>

#include <fmt/format.h>

#include "fuzz_support.hpp"
#include "map_image.hpp"
#include "rtplan/framework/errors.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using rtplan::environments::detail::decodeMapImage;
  using rtplan::environments::detail::kMaxMapPixels;
  using rtplan::environments::detail::kMaxMapSide;
  rtplan::environments::detail::MapImage image;
  try {
    image = decodeMapImage(std::string(rtplan::fuzz::asText(data, size)), "fuzz.pgm");
  } catch (const rtplan::ConfigError&) {
    return 0;  // rejected with a message: the expected outcome for most inputs
  }
  const auto pixels =
      static_cast<std::uint64_t>(image.width) * static_cast<std::uint64_t>(image.height);
  if (image.width < 1 || image.height < 1 || image.width > kMaxMapSide ||
      image.height > kMaxMapSide || pixels > kMaxMapPixels || image.gray.size() != pixels ||
      (!image.alpha.empty() && image.alpha.size() != pixels)) {
    rtplan::fuzz::violated("a decoded image is inconsistent",
                           fmt::format("{} x {}, {} grey values, {} alpha values", image.width,
                                       image.height, image.gray.size(), image.alpha.size()));
  }
  return 0;
}
