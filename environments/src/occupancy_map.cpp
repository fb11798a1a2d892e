#include "rtplan/environments/occupancy_map.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>
#include <string_view>

#include <fmt/format.h>
#include <yaml-cpp/yaml.h>

#include "map_image.hpp"
#include "rtplan/framework/errors.hpp"
#include "rtplan/framework/file_io.hpp"

namespace rtplan::environments {
namespace {

constexpr double kHalfPi = 1.57079632679489661923;
/// map_saver writes the yaw with six decimals, so pi/2 comes back as 1.570796.
constexpr double kYawTolerance = 1e-5;

/// Typed access to the YAML's fields; every failure names the file and the key.
class YamlFields {
 public:
  YamlFields(const YAML::Node& root, const std::string& path) : root_(root), path_(path) {}

  [[noreturn]] void fail(std::string_view key, std::string_view problem) const {
    throw ConfigError(fmt::format("{}: {}: {}", path_, key, problem));
  }
  YAML::Node required(const char* key) const {
    const YAML::Node node = root_[key];
    if (!node) {
      fail(key,
           "missing (a map_server map needs image, resolution, origin, negate, "
           "occupied_thresh and free_thresh)");
    }
    return node;
  }
  std::string string(const char* key) const {
    const YAML::Node node = required(key);
    if (!node.IsScalar() || node.Scalar().empty()) {
      fail(key, "expected a non-empty string");
    }
    return node.Scalar();
  }
  double number(const YAML::Node& node, const std::string& key) const {
    double value = 0.0;
    if (!node.IsScalar() || !YAML::convert<double>::decode(node, value) || !std::isfinite(value)) {
      fail(key, fmt::format("expected a finite number, found '{}'",
                            node.IsScalar() ? node.Scalar() : std::string("a non-scalar")));
    }
    return value;
  }
  double number(const char* key) const { return number(required(key), key); }
  /// map_server reads negate as an integer (0 or 1); true/false are accepted too.
  bool flag(const char* key) const {
    const YAML::Node node = required(key);
    if (node.IsScalar()) {
      const std::string& text = node.Scalar();
      if (text == "0" || text == "false" || text == "False") return false;
      if (text == "1" || text == "true" || text == "True") return true;
    }
    fail(key, fmt::format("expected 0 or 1, found '{}'",
                          node.IsScalar() ? node.Scalar() : std::string("a non-scalar")));
  }

 private:
  const YAML::Node& root_;
  const std::string& path_;
};

MapMode parseMode(const YamlFields& in, const YAML::Node& node) {
  if (node.IsScalar()) {
    if (node.Scalar() == "trinary") return MapMode::kTrinary;
    if (node.Scalar() == "scale") return MapMode::kScale;
    if (node.Scalar() == "raw") return MapMode::kRaw;
  }
  in.fail("mode", fmt::format("unknown mode '{}'; known: trinary, scale, raw",
                              node.IsScalar() ? node.Scalar() : std::string("a non-scalar")));
}

/// Map-frame point turned by q quarter turns, exactly (no cos/sin rounding).
Vec2 turn(const Vec2& v, int q) {
  switch (q) {
    case 1:
      return {-v.y(), v.x()};
    case 2:
      return {-v.x(), -v.y()};
    case 3:
      return {v.y(), -v.x()};
    default:
      return v;
  }
}

double overlapArea(const Box& a, const Box& b) {
  const double w = std::min(a.max.x(), b.max.x()) - std::max(a.min.x(), b.min.x());
  const double h = std::min(a.max.y(), b.max.y()) - std::max(a.min.y(), b.min.y());
  return w > 0.0 && h > 0.0 ? w * h : 0.0;
}

}  // namespace

std::size_t OccupancyGrid::count(CellState state) const {
  return static_cast<std::size_t>(std::count(cells.begin(), cells.end(), state));
}

bool classifyPixel(const MapThresholds& t, int gray, int alpha, CellState& out) {
  const int value = t.negate ? 255 - gray : gray;
  if (t.mode == MapMode::kRaw) {
    // The value is the ROS occupancy itself: 0..100 percent, 255 (-1 as int8) unknown.
    if (value == 255) {
      out = CellState::kUnknown;
      return true;
    }
    if (value > 100) {
      return false;
    }
    const double p = value / 100.0;
    out = p > t.occupiedThresh ? CellState::kOccupied
                               : (p < t.freeThresh ? CellState::kFree : CellState::kUnknown);
    return true;
  }
  if (t.mode == MapMode::kScale && alpha < 255) {
    out = CellState::kUnknown;  // scale mode: any transparency is unknown
    return true;
  }
  const double p = (255.0 - value) / 255.0;
  // In scale mode the cells between the thresholds get a probability 1..99 in ROS; a
  // collision world has no partial obstacles, so they are unknown here as in trinary mode.
  out = p > t.occupiedThresh ? CellState::kOccupied
                             : (p < t.freeThresh ? CellState::kFree : CellState::kUnknown);
  return true;
}

OccupancyGrid loadOccupancyMap(const std::string& yamlPath) {
  const std::string text = readRegularFile(yamlPath, "the map YAML file");
  YAML::Node root;
  try {
    root = YAML::Load(text);
  } catch (const YAML::Exception& e) {
    throw ConfigError(fmt::format("{}: line {}, column {}: malformed YAML: {}", yamlPath,
                                  e.mark.line + 1, e.mark.column + 1, e.msg));
  }
  if (!root.IsMap()) {
    throw ConfigError(fmt::format("{}: /: expected a YAML mapping of map_server fields", yamlPath));
  }
  const YamlFields in(root, yamlPath);
  static const std::set<std::string> kKnown = {"image", "resolution",  "origin",         "negate",
                                               "mode",  "free_thresh", "occupied_thresh"};
  for (const auto& entry : root) {
    const std::string key = entry.first.IsScalar() ? entry.first.Scalar() : "?";
    if (kKnown.count(key) == 0) {
      in.fail(key,
              "unknown key; known: image, resolution, origin, negate, occupied_thresh, "
              "free_thresh, mode");
    }
  }
  OccupancyGrid grid;
  grid.yamlPath = yamlPath;
  grid.resolution = in.number("resolution");
  if (!(grid.resolution > 0.0)) {
    in.fail("resolution", fmt::format("must be > 0 metres per pixel, found {}", grid.resolution));
  }
  const YAML::Node origin = in.required("origin");
  if (!origin.IsSequence() || origin.size() != 3) {
    in.fail("origin", "expected [x, y, yaw]");
  }
  grid.origin = Vec2(in.number(origin[0], "origin"), in.number(origin[1], "origin"));
  const double yaw = in.number(origin[2], "origin");
  const double turns = std::round(yaw / kHalfPi);
  if (std::abs(yaw - turns * kHalfPi) > kYawTolerance || std::abs(turns) > 1e6) {
    in.fail("origin", fmt::format("yaw {} is not a multiple of 90 degrees: rtplan's obstacles "
                                  "are axis-aligned boxes, so only yaw 0, pi/2, pi and -pi/2 "
                                  "are exact (rotate the image instead)",
                                  yaw));
  }
  grid.quarterTurns = static_cast<int>(((static_cast<long long>(turns) % 4) + 4) % 4);

  MapThresholds t;
  t.negate = in.flag("negate");
  t.occupiedThresh = in.number("occupied_thresh");
  t.freeThresh = in.number("free_thresh");
  if (!(t.occupiedThresh >= 0.0 && t.occupiedThresh <= 1.0)) {
    in.fail("occupied_thresh", fmt::format("must be in [0, 1], found {}", t.occupiedThresh));
  }
  if (!(t.freeThresh >= 0.0 && t.freeThresh <= 1.0)) {
    in.fail("free_thresh", fmt::format("must be in [0, 1], found {}", t.freeThresh));
  }
  if (!(t.freeThresh < t.occupiedThresh)) {
    in.fail("free_thresh", fmt::format("must be below occupied_thresh {}, found {}",
                                       t.occupiedThresh, t.freeThresh));
  }
  if (const YAML::Node mode = root["mode"]) {
    t.mode = parseMode(in, mode);
  }
  grid.mode = t.mode;

  std::filesystem::path image(in.string("image"));
  if (image.is_relative()) {
    image = std::filesystem::path(yamlPath).parent_path() / image;
  }
  grid.imagePath = image.string();
  const detail::MapImage pixels = detail::readMapImage(grid.imagePath);
  grid.width = pixels.width;
  grid.height = pixels.height;
  grid.cells.resize(pixels.gray.size());
  for (std::size_t i = 0; i < pixels.gray.size(); ++i) {
    const int alpha = pixels.alpha.empty() ? 255 : pixels.alpha[i];
    if (!classifyPixel(t, pixels.gray[i], alpha, grid.cells[i])) {
      throw ConfigError(fmt::format(
          "{}: pixel ({}, {}) has raw value {}: mode raw needs occupancies 0..100 or 255 "
          "(unknown)",
          grid.imagePath, i % static_cast<std::size_t>(grid.width),
          i / static_cast<std::size_t>(grid.width),
          t.negate ? 255 - pixels.gray[i] : pixels.gray[i]));
    }
  }
  return grid;
}

Box cellRectangle(const OccupancyGrid& grid, int c0, int c1, int r0, int r1) {
  // Map frame: x right from the lower-left pixel, y up; image row r is map row height-1-r.
  const double res = grid.resolution;
  const Vec2 lo(static_cast<double>(c0) * res, static_cast<double>(grid.height - 1 - r1) * res);
  const Vec2 hi(static_cast<double>(c1 + 1) * res, static_cast<double>(grid.height - r0) * res);
  const Vec2 a = grid.origin + turn(lo, grid.quarterTurns);
  const Vec2 b = grid.origin + turn(hi, grid.quarterTurns);
  return Box{a.cwiseMin(b), a.cwiseMax(b)};
}

Box gridExtent(const OccupancyGrid& grid) {
  return cellRectangle(grid, 0, grid.width - 1, 0, grid.height - 1);
}

std::vector<Box> mergeObstacleCells(const OccupancyGrid& grid, bool unknownIsObstacle,
                                    std::vector<std::array<int, 4>>* cellRanges,
                                    std::size_t maxBoxes) {
  const auto w = static_cast<std::size_t>(grid.width);
  std::vector<char> open(grid.cells.size(), 0);  // an obstacle cell not yet in a box
  for (std::size_t i = 0; i < grid.cells.size(); ++i) {
    open[i] = static_cast<char>(grid.cells[i] == CellState::kOccupied ||
                                (unknownIsObstacle && grid.cells[i] == CellState::kUnknown));
  }
  const auto isOpen = [&](int c, int r) {
    return open[static_cast<std::size_t>(r) * w + static_cast<std::size_t>(c)] != 0;
  };
  std::vector<Box> boxes;
  for (int r = 0; r < grid.height; ++r) {
    for (int c = 0; c < grid.width; ++c) {
      if (!isOpen(c, r)) {
        continue;
      }
      int c1 = c;
      while (c1 + 1 < grid.width && isOpen(c1 + 1, r)) {
        ++c1;
      }
      int r1 = r;
      while (r1 + 1 < grid.height) {
        bool full = true;
        for (int k = c; k <= c1 && full; ++k) {
          full = isOpen(k, r1 + 1);
        }
        if (!full) {
          break;
        }
        ++r1;
      }
      for (int rr = r; rr <= r1; ++rr) {
        std::fill_n(open.begin() + static_cast<std::ptrdiff_t>(static_cast<std::size_t>(rr) * w +
                                                               static_cast<std::size_t>(c)),
                    c1 - c + 1, 0);
      }
      boxes.push_back(cellRectangle(grid, c, c1, r, r1));
      if (cellRanges != nullptr) {
        cellRanges->push_back({c, c1, r, r1});
      }
      if (boxes.size() > maxBoxes) {
        return boxes;
      }
    }
  }
  return boxes;
}

double freeAreaWithin(const OccupancyGrid& grid, bool unknownIsObstacle, const Box& bounds) {
  const Box extent = gridExtent(grid);
  double area = bounds.area() - overlapArea(bounds, extent);
  const bool allInside = bounds.min.x() <= extent.min.x() && bounds.min.y() <= extent.min.y() &&
                         bounds.max.x() >= extent.max.x() && bounds.max.y() >= extent.max.y();
  const double cellArea = grid.resolution * grid.resolution;
  for (int r = 0; r < grid.height; ++r) {
    for (int c = 0; c < grid.width; ++c) {
      const CellState s = grid.at(c, r);
      if (s == CellState::kOccupied || (unknownIsObstacle && s == CellState::kUnknown)) {
        continue;
      }
      area += allInside ? cellArea : overlapArea(bounds, cellRectangle(grid, c, c, r, r));
    }
  }
  return area;
}

}  // namespace rtplan::environments
