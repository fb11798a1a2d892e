#pragma once

// The image of a ROS map_server map: PGM (P2 and P5, read here; the format is a few lines of
// header) or PNG (decoded by Debian's libpng). Private to environments/.

#include <cstdint>
#include <string>
#include <vector>

namespace rtplan::environments::detail {

/// One 8-bit value per pixel, rows from the top: the average of the colour channels (ROS
/// map_server's color_avg), and the alpha channel when the image has one.
struct MapImage {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> gray;
  std::vector<std::uint8_t> alpha;  ///< empty: opaque
};

/// The largest image accepted, per side and in pixels: a 20000 x 20000 map at 5 cm is a
/// square kilometre; anything bigger is a mistaken file, not a floor plan.
inline constexpr int kMaxMapSide = 20000;
inline constexpr std::uint64_t kMaxMapPixels = std::uint64_t{100} * 1000 * 1000;

/// Reads a PGM or PNG file (told apart by their magic bytes). Problems are ConfigErrors
/// "<path>: <problem>": unreadable file, unknown format, bad header (size, maxval), values
/// above maxval, truncated or trailing pixel data, a PNG that libpng rejects, a 16-bit PNG.
MapImage readMapImage(const std::string& path);

/// The same, from the file's bytes (for tests and the fuzzer); `path` names it in messages.
MapImage decodeMapImage(const std::string& bytes, const std::string& path);

}  // namespace rtplan::environments::detail
