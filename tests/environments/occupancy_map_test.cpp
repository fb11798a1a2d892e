// ROS map_server maps: the YAML and image readers, the cell merge, rotated origins, the
// free area and the errors for bad maps (docs/ros-maps.md).
#include "rtplan/environments/occupancy_map.hpp"

#include <cstring>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <fmt/format.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>
#include <png.h>
#include <unistd.h>

#include "rtplan/environments/scenario_io.hpp"
#include "rtplan/framework/errors.hpp"

namespace rtplan::environments {
namespace {

using ::testing::AllOf;
using ::testing::HasSubstr;

constexpr const char* kOfficeYaml = "scenarios/maps/office.yaml";

/// A fresh folder per test (ctest runs tests in parallel).
class MapFiles : public ::testing::Test {
 protected:
  void SetUp() override {
    const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
    dir_ = std::filesystem::temp_directory_path() /
           fmt::format("rtplan_map_{}_{}_{}", info->test_suite_name(), info->name(), getpid());
    std::filesystem::remove_all(dir_);
    std::filesystem::create_directories(dir_);
  }
  void TearDown() override { std::filesystem::remove_all(dir_); }

  std::string write(const std::string& name, const std::string& content) const {
    std::string path = (dir_ / name).string();
    std::ofstream(path, std::ios::binary) << content;
    return path;
  }
  /// A map YAML around `image` with the given extra lines replacing the defaults.
  std::string yaml(const std::string& image, const std::string& fields = "") const {
    std::string text = "image: " + image + "\n";
    const auto has = [&](const char* key) { return fields.find(key) != std::string::npos; };
    text += fields;
    if (!has("resolution")) text += "resolution: 0.5\n";
    if (!has("origin")) text += "origin: [1.0, 2.0, 0.0]\n";
    if (!has("negate")) text += "negate: 0\n";
    if (!has("occupied_thresh")) text += "occupied_thresh: 0.65\n";
    if (!has("free_thresh")) text += "free_thresh: 0.196\n";
    return write("map.yaml", text);
  }
  std::string loadError(const std::string& yamlPath) const {
    try {
      loadOccupancyMap(yamlPath);
    } catch (const ConfigError& e) {
      return e.what();
    }
    return "no error";
  }

  std::filesystem::path dir_;
};

/// 3 x 2 pixels: black, white, map_saver grey / 80, 210, 100.
const std::vector<int> kPixels = {0, 254, 205, 80, 210, 100};

std::string pgmP5(const std::vector<int>& values, int width, int height, int maxval = 255) {
  std::string out =
      fmt::format("P5\n# a comment line\n{} {}\n# another\n{}\n", width, height, maxval);
  for (const int v : values) out.push_back(static_cast<char>(v));
  return out;
}

std::string pngBytes(const std::vector<std::uint8_t>& raster, int width, int height,
                     png_uint_32 format) {
  png_image image;
  std::memset(&image, 0, sizeof image);
  image.version = PNG_IMAGE_VERSION;
  image.width = static_cast<png_uint_32>(width);
  image.height = static_cast<png_uint_32>(height);
  image.format = format;
  png_alloc_size_t size = 0;
  EXPECT_TRUE(png_image_write_get_memory_size(image, size, 0, raster.data(), 0, nullptr));
  std::string out(size, '\0');
  EXPECT_TRUE(png_image_write_to_memory(&image, out.data(), &size, 0, raster.data(), 0, nullptr));
  out.resize(size);
  return out;
}

TEST(OfficeMap, CellsFollowTheThresholds) {
  const OccupancyGrid grid = loadOccupancyMap(kOfficeYaml);
  ASSERT_EQ(grid.width, 60);
  ASSERT_EQ(grid.height, 40);
  EXPECT_EQ(grid.at(0, 0), CellState::kOccupied);    // border, 0
  EXPECT_EQ(grid.at(30, 17), CellState::kOccupied);  // 80: p 0.686 > occupied_thresh 0.65
  EXPECT_EQ(grid.at(10, 6), CellState::kUnknown);    // 100: p 0.608, between the thresholds
  EXPECT_EQ(grid.at(50, 34), CellState::kUnknown);   // 205: p 0.196 is not < free_thresh 0.196
  EXPECT_EQ(grid.at(10, 25), CellState::kFree);      // 210: p 0.176 < free_thresh
  EXPECT_EQ(grid.at(30, 30), CellState::kFree);      // 254
  EXPECT_EQ(grid.count(CellState::kUnknown), 4U * 5U + 9U * 14U);
  const Box extent = gridExtent(grid);
  EXPECT_EQ(extent.min, Vec2(-5.0, -3.0));
  EXPECT_EQ(extent.max, Vec2(10.0, 7.0));
}

TEST(OfficeMap, MergedBoxesCoverExactlyTheObstacleCells) {
  const OccupancyGrid grid = loadOccupancyMap(kOfficeYaml);
  for (const bool unknownIsObstacle : {true, false}) {
    std::vector<std::array<int, 4>> ranges;
    const std::vector<Box> boxes = mergeObstacleCells(grid, unknownIsObstacle, &ranges);
    ASSERT_EQ(ranges.size(), boxes.size());
    std::size_t coveredCells = 0;
    for (std::size_t i = 0; i < boxes.size(); ++i) {
      const auto [c0, c1, r0, r1] = ranges[i];
      EXPECT_EQ(boxes[i].min, cellRectangle(grid, c0, c1, r0, r1).min);
      coveredCells += static_cast<std::size_t>((c1 - c0 + 1) * (r1 - r0 + 1));
    }
    // Every cell centre is in a box iff the cell is an obstacle; areas add up, so no overlap.
    for (int r = 0; r < grid.height; ++r) {
      for (int c = 0; c < grid.width; ++c) {
        const Vec2 centre = cellRectangle(grid, c, c, r, r).center();
        const bool inBox = std::any_of(boxes.begin(), boxes.end(),
                                       [&](const Box& b) { return b.contains(centre); });
        const CellState s = grid.at(c, r);
        EXPECT_EQ(inBox,
                  s == CellState::kOccupied || (unknownIsObstacle && s == CellState::kUnknown))
            << c << ", " << r;
      }
    }
    const std::size_t obstacles = grid.count(CellState::kOccupied) +
                                  (unknownIsObstacle ? grid.count(CellState::kUnknown) : 0);
    EXPECT_EQ(coveredCells, obstacles);
    EXPECT_LT(boxes.size(), obstacles / 10);  // runs and blocks, not cells
  }
}

TEST(OfficeMap, AScenarioOnTheMapHasItsBoxesBoundsAndFreeArea) {
  const Scenario s = loadScenarioFile("scenarios/maps/office.json");
  const OccupancyGrid grid = loadOccupancyMap(kOfficeYaml);
  EXPECT_EQ(s.world->boxes().size(), mergeObstacleCells(grid, true).size());
  EXPECT_EQ(s.world->bounds().min, Vec2(-5.0, -3.0));
  EXPECT_EQ(s.world->bounds().max, Vec2(10.0, 7.0));
  ASSERT_TRUE(s.world->freeArea().has_value());
  EXPECT_DOUBLE_EQ(*s.world->freeArea(),
                   0.0625 * static_cast<double>(grid.count(CellState::kFree)));
  // Written out and read back: the boxes and the free area survive without the map.
  const Scenario again = parseScenario(toJson(s).dump(), "again.json");
  EXPECT_EQ(again.world->boxes().size(), s.world->boxes().size());
  EXPECT_EQ(again.world->freeArea(), s.world->freeArea());
}

TEST(OfficeMap, TheFreeAreaIsClippedToTheBoundsAndCountsTheBoundsOutsideTheMap) {
  const OccupancyGrid grid = loadOccupancyMap(kOfficeYaml);
  const double cell = 0.0625;
  const Box extent = gridExtent(grid);
  const double free = cell * static_cast<double>(grid.count(CellState::kFree));
  EXPECT_DOUBLE_EQ(freeAreaWithin(grid, true, extent), free);
  // One metre of empty plane round the map: 17 x 12 - 15 x 10 = 54 m2 more.
  const Box larger{extent.min - Vec2(1, 1), extent.max + Vec2(1, 1)};
  EXPECT_NEAR(freeAreaWithin(grid, true, larger), free + 54.0, 1e-9);
  // The left half, x < 2.5: columns 0..29 exactly.
  std::size_t leftFree = 0;
  for (int r = 0; r < grid.height; ++r) {
    for (int c = 0; c < 30; ++c) leftFree += grid.at(c, r) == CellState::kFree ? 1U : 0U;
  }
  const Box left{extent.min, Vec2(2.5, extent.max.y())};
  EXPECT_NEAR(freeAreaWithin(grid, true, left), cell * static_cast<double>(leftFree), 1e-9);
  // Unknown cells as free space add their area.
  EXPECT_NEAR(freeAreaWithin(grid, false, extent),
              free + cell * static_cast<double>(grid.count(CellState::kUnknown)), 1e-9);
}

TEST_F(MapFiles, P2AndP5AndPngReadTheSameCells) {
  write("a.pgm", pgmP5(kPixels, 3, 2));
  write("b.pgm", "P2\n# CREATOR: hand\n3 2 # width height\n255\n0 254 205\n# row 2\n80 210 100\n");
  std::vector<std::uint8_t> gray(kPixels.begin(), kPixels.end());
  write("c.png", pngBytes(gray, 3, 2, PNG_FORMAT_GRAY));
  std::vector<std::uint8_t> rgb;
  for (const int v : kPixels) {  // a colour image whose channel average is the grey value
    rgb.insert(rgb.end(), {static_cast<std::uint8_t>(v), static_cast<std::uint8_t>(v),
                           static_cast<std::uint8_t>(v)});
  }
  write("d.png", pngBytes(rgb, 3, 2, PNG_FORMAT_RGB));
  const std::vector<CellState> expected = {CellState::kOccupied, CellState::kFree,
                                           CellState::kUnknown,  CellState::kOccupied,
                                           CellState::kFree,     CellState::kUnknown};
  for (const char* image : {"a.pgm", "b.pgm", "c.png", "d.png"}) {
    const OccupancyGrid grid = loadOccupancyMap(yaml(image));
    EXPECT_EQ(grid.cells, expected) << image;
    EXPECT_EQ(grid.width, 3);
  }
}

TEST_F(MapFiles, NegateAndScaleAlphaAndRawModes) {
  write("a.pgm", pgmP5(kPixels, 3, 2));
  const OccupancyGrid negated = loadOccupancyMap(yaml("a.pgm", "negate: 1\n"));
  EXPECT_EQ(negated.at(0, 0), CellState::kFree);      // 0 read as 255
  EXPECT_EQ(negated.at(1, 0), CellState::kOccupied);  // 254 read as 1
  // Scale mode: any transparency is unknown; opaque pixels follow the thresholds.
  write("ga.png", pngBytes({0, 255, 254, 128, 0, 255, 254, 255}, 2, 2, PNG_FORMAT_GA));
  const OccupancyGrid scaled = loadOccupancyMap(yaml("ga.png", "mode: scale\n"));
  EXPECT_EQ(scaled.cells, (std::vector<CellState>{CellState::kOccupied, CellState::kUnknown,
                                                  CellState::kOccupied, CellState::kFree}));
  // Raw: the value is the occupancy in percent, 255 unknown.
  write("raw.pgm", pgmP5({0, 100, 50, 255}, 2, 2));
  const OccupancyGrid raw = loadOccupancyMap(yaml("raw.pgm", "mode: raw\n"));
  EXPECT_EQ(raw.cells, (std::vector<CellState>{CellState::kFree, CellState::kOccupied,
                                               CellState::kUnknown, CellState::kUnknown}));
}

TEST_F(MapFiles, QuarterTurnYawsRotateTheGridAboutTheOrigin) {
  write("a.pgm", pgmP5(kPixels, 3, 2));
  // The lower-left pixel (column 0, image row 1) sits at the origin in every turn.
  const OccupancyGrid turned = loadOccupancyMap(yaml("a.pgm", "origin: [1.0, 2.0, 1.5707963]\n"));
  EXPECT_EQ(turned.quarterTurns, 1);
  const Box cell = cellRectangle(turned, 0, 0, 1, 1);
  EXPECT_EQ(cell.min, Vec2(0.5, 2.0));
  EXPECT_EQ(cell.max, Vec2(1.0, 2.5));
  EXPECT_EQ(gridExtent(turned).min, Vec2(0.0, 2.0));  // 3 columns go up, 2 rows go left
  EXPECT_EQ(gridExtent(turned).max, Vec2(1.0, 3.5));
  const OccupancyGrid back = loadOccupancyMap(yaml("a.pgm", "origin: [1.0, 2.0, -3.14159265]\n"));
  EXPECT_EQ(back.quarterTurns, 2);
  EXPECT_EQ(gridExtent(back).min, Vec2(-0.5, 1.0));
  EXPECT_EQ(gridExtent(back).max, Vec2(1.0, 2.0));
  EXPECT_THAT(loadError(yaml("a.pgm", "origin: [1.0, 2.0, 0.3]\n")),
              AllOf(HasSubstr("map.yaml: origin: yaw 0.3 is not a multiple of 90 degrees")));
}

TEST_F(MapFiles, BadMapsNameTheFileAndTheField) {
  write("a.pgm", pgmP5(kPixels, 3, 2));
  const auto error = [&](const std::string& image, const std::string& fields) {
    return loadError(yaml(image, fields));
  };
  EXPECT_THAT(error("missing.pgm", ""), AllOf(HasSubstr("missing.pgm"), HasSubstr("cannot")));
  EXPECT_THAT(error("a.pgm", "free_thresh: 0.7\n"),
              HasSubstr("map.yaml: free_thresh: must be below occupied_thresh 0.65"));
  EXPECT_THAT(error("a.pgm", "occupied_thresh: 1.5\n"),
              HasSubstr("map.yaml: occupied_thresh: must be in [0, 1]"));
  EXPECT_THAT(error("a.pgm", "mode: fancy\n"), HasSubstr("map.yaml: mode: unknown mode 'fancy'"));
  EXPECT_THAT(error("a.pgm", "resolution: -1\n"), HasSubstr("map.yaml: resolution: must be > 0"));
  EXPECT_THAT(error("a.pgm", "resolution: big\n"),
              HasSubstr("map.yaml: resolution: expected a finite number"));
  EXPECT_THAT(error("a.pgm", "negate: 2\n"), HasSubstr("map.yaml: negate: expected 0 or 1"));
  EXPECT_THAT(error("a.pgm", "colour: red\n"), HasSubstr("map.yaml: colour: unknown key"));
  EXPECT_THAT(loadError(write("map.yaml", "image: a.pgm\nresolution: 0.5\n")),
              HasSubstr("map.yaml: origin: missing"));
  EXPECT_THAT(loadError(write("map.yaml", "image: [a\n")), HasSubstr("malformed YAML"));

  const std::string full = pgmP5(kPixels, 3, 2);
  write("short.pgm", full.substr(0, full.size() - 3));
  EXPECT_THAT(error("short.pgm", ""),
              HasSubstr("short.pgm: truncated PGM: 3 x 2 needs 6 pixel bytes, found 3"));
  write("max0.pgm", pgmP5(kPixels, 3, 2, 0));
  EXPECT_THAT(error("max0.pgm", ""), HasSubstr("max0.pgm: bad PGM maxval 0"));
  write("max16.pgm", "P5\n3 2\n65535\n" + std::string(12, '\0'));
  EXPECT_THAT(error("max16.pgm", ""), HasSubstr("max16.pgm: bad PGM maxval 65535"));
  write("above.pgm", "P2\n2 1\n100\n50 101\n");
  EXPECT_THAT(error("above.pgm", ""), HasSubstr("above.pgm: PGM pixel 1 is 101, above maxval 100"));
  write("fewer.pgm", "P2\n2 2\n255\n1 2 3\n");
  EXPECT_THAT(error("fewer.pgm", ""), HasSubstr("fewer.pgm: truncated PGM"));
  write("zero.pgm", "P5\n0 2\n255\n");
  EXPECT_THAT(error("zero.pgm", ""), HasSubstr("zero.pgm: image size 0 x 2"));
  write("huge.pgm", "P5\n100000 100000\n255\n");
  EXPECT_THAT(error("huge.pgm", ""), HasSubstr("huge.pgm: image size 100000 x 100000"));
  write("text.pgm", "hello");
  EXPECT_THAT(error("text.pgm", ""), HasSubstr("text.pgm: not a PGM (P2 or P5) or PNG image"));
  std::string png = pngBytes({0, 255, 0, 255}, 2, 2, PNG_FORMAT_GRAY);
  write("cut.png", png.substr(0, png.size() / 2));
  EXPECT_THAT(error("cut.png", ""), HasSubstr("cut.png: bad PNG"));
  write("raw.pgm", pgmP5({0, 150}, 2, 1));
  EXPECT_THAT(error("raw.pgm", "mode: raw\n"),
              HasSubstr("raw.pgm: pixel (1, 0) has raw value 150"));
}

TEST_F(MapFiles, AScenarioNamesItsMapFieldAndTheMapsOwnField) {
  write("a.pgm", pgmP5(kPixels, 3, 2));
  yaml("a.pgm", "mode: fancy\n");
  const std::string scenario = write("s.json", R"({"format": "rtplan-scenario/1",
    "map": {"yaml": "map.yaml"}, "start": [1.2, 2.2], "goal": [1.3, 2.3],
    "robot": {"radius": 0.05, "speed": 1}, "blocking_radius": 1, "sensing_range": 1})");
  try {
    loadScenarioFile(scenario);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("s.json: /map/yaml: "), HasSubstr("map.yaml: mode: unknown mode")));
  }
}

TEST_F(MapFiles, ANoiseMapBeyondTheObstacleLimitIsRefused) {
  // A 500 x 500 checkerboard merges into 125000 one-cell boxes, above the 100000 limit.
  std::vector<int> board;
  for (int r = 0; r < 500; ++r) {
    for (int c = 0; c < 500; ++c) board.push_back((r + c) % 2 == 0 ? 0 : 254);
  }
  write("board.pgm", pgmP5(board, 500, 500));
  yaml("board.pgm");
  const std::string scenario = write("s.json", R"({"format": "rtplan-scenario/1",
    "map": {"yaml": "map.yaml"}, "start": [1.2, 2.2], "goal": [1.3, 2.3],
    "robot": {"radius": 0.05, "speed": 1}, "blocking_radius": 1, "sensing_range": 1})");
  try {
    loadScenarioFile(scenario);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()),
                AllOf(HasSubstr("s.json: /map/yaml: more than 100000 static obstacles"),
                      HasSubstr("merged cell boxes")));
  }
}

TEST_F(MapFiles, AStartOnAWallNamesTheMapCells) {
  write("a.pgm", pgmP5(kPixels, 3, 2));
  yaml("a.pgm");
  // Pixel (0, 0) is black: world [1, 1.5] x [2.5, 3].
  const std::string scenario = write("s.json", R"({"format": "rtplan-scenario/1",
    "map": {"yaml": "map.yaml", "unknown_is_obstacle": false}, "start": [1.2, 2.7],
    "goal": [1.7, 2.2], "robot": {"radius": 0.05, "speed": 1}, "blocking_radius": 1,
    "sensing_range": 1})");
  try {
    loadScenarioFile(scenario);
    FAIL() << "no error";
  } catch (const ConfigError& e) {
    EXPECT_THAT(std::string(e.what()),
                HasSubstr("/start: start (1.2, 2.7) is in collision with map "));
    EXPECT_THAT(std::string(e.what()), HasSubstr("cells columns 0..0, rows 0..1"));
  }
}

}  // namespace
}  // namespace rtplan::environments
