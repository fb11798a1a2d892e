// PNG snapshots: the trial SVG rendered by librsvg decodes (libpng) to an image of the SVG's
// size that shows the drawing, not a blank page.
#include "rtplan/metrics/svg_png.hpp"

#include <cstring>
#include <set>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <png.h>

#include "rtplan/framework/errors.hpp"
#include "rtplan/metrics/trial_svg.hpp"
#include "test_support.hpp"

namespace rtplan::metrics {
namespace {

struct Decoded {
  int width = 0;
  int height = 0;
  std::vector<std::uint8_t> rgb;  ///< 3 bytes per pixel, rows from the top

  const std::uint8_t* at(int x, int y) const {
    return &rgb[(static_cast<std::size_t>(y) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(x)) *
                3];
  }
};

Decoded decodePng(const std::string& bytes) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  Decoded out;
  if (!png_image_begin_read_from_memory(&image, bytes.data(), bytes.size())) {
    ADD_FAILURE() << "libpng: " << image.message;
    return out;
  }
  image.format = PNG_FORMAT_RGB;
  out.rgb.resize(PNG_IMAGE_SIZE(image));
  EXPECT_TRUE(png_image_finish_read(&image, nullptr, out.rgb.data(), 0, nullptr)) << image.message;
  out.width = static_cast<int>(image.width);
  out.height = static_cast<int>(image.height);
  return out;
}

TEST(SvgPng, ATrialSnapshotHasTheSvgsSizeAndShowsTheDrawing) {
  TrialConfig config;
  config.samples = 500;
  const Scenario maze = testing::scenario("maze");
  const TrialResult result = testing::runBuiltin("maze", "rt_fmt", config);
  const std::string svg = renderTrialSvg(maze, result);
  const Decoded png = decodePng(renderSvgToPng(svg));
  // The maze is 30 m square drawn 800 px wide with 10 px margins.
  ASSERT_EQ(png.width, 820);
  ASSERT_EQ(png.height, 820);
  std::set<std::uint32_t> colours;
  for (std::size_t i = 0; i + 2 < png.rgb.size(); i += 3) {
    colours.insert(std::uint32_t{png.rgb[i]} << 16 | std::uint32_t{png.rgb[i + 1]} << 8 |
                   png.rgb[i + 2]);
  }
  EXPECT_GT(colours.size(), 20U);  // boxes, tree, paths, anti-aliased edges
  // The start disc is filled #2a2 (green): the pixel at its centre.
  const double scale = 800.0 / 30.0;
  const auto x = static_cast<int>(10 + (maze.start.x() + 15) * scale);
  const auto y = static_cast<int>(10 + (15 - maze.start.y()) * scale);
  const std::uint8_t* start = png.at(x, y);
  EXPECT_EQ(start[0], 0x22);
  EXPECT_EQ(start[1], 0xaa);
  EXPECT_EQ(start[2], 0x22);
  EXPECT_EQ(png.at(2, 2)[0], 255);  // the white margin
}

TEST(SvgPng, ABrokenSvgIsAConfigError) {
  EXPECT_THROW(renderSvgToPng("<svg"), ConfigError);
  EXPECT_THROW(renderSvgToPng("not xml at all"), ConfigError);
  // No size: nothing to size the bitmap by.
  EXPECT_THROW(renderSvgToPng("<svg xmlns=\"http://www.w3.org/2000/svg\"></svg>"), ConfigError);
}

}  // namespace
}  // namespace rtplan::metrics
