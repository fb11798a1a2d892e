#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "rtplan/framework/geometry.hpp"

namespace rtplan::environments {

/// What one map cell is, after the map's thresholds (docs/ros-maps.md).
enum class CellState : std::uint8_t { kFree, kOccupied, kUnknown };

/// How pixel values become cells: ROS map_server's `mode`.
enum class MapMode { kTrinary, kScale, kRaw };

/// A ROS map_server occupancy grid: the image's cells with the YAML's metadata. Cells are
/// stored as in the image, row 0 at the top; origin is the pose of the lower-left pixel's
/// lower-left corner, and the grid is turned by `quarterTurns` x 90 degrees about it
/// (counter-clockwise).
struct OccupancyGrid {
  std::string yamlPath;
  std::string imagePath;
  int width = 0;
  int height = 0;
  double resolution = 1.0;  ///< metres per cell
  Vec2 origin{0.0, 0.0};
  int quarterTurns = 0;  ///< 0..3: the origin's yaw / (pi/2)
  MapMode mode = MapMode::kTrinary;
  std::vector<CellState> cells;  ///< width * height, row-major from the top row

  CellState at(int column, int row) const {
    return cells[static_cast<std::size_t>(row) * static_cast<std::size_t>(width) +
                 static_cast<std::size_t>(column)];
  }
  std::size_t count(CellState state) const;
};

/// The YAML's numbers, applied to 8-bit pixels (what loadOccupancyMap does per cell).
struct MapThresholds {
  bool negate = false;
  double occupiedThresh = 0.65;
  double freeThresh = 0.196;
  MapMode mode = MapMode::kTrinary;
};

/// One pixel's cell: `gray` is the average of its colour channels, `alpha` 255 when opaque.
/// A raw-mode value outside 0..100 and 255 is not a cell (returns false).
bool classifyPixel(const MapThresholds& t, int gray, int alpha, CellState& out);

/// Reads a map_server YAML file and its image (PGM P2/P5 or PNG, path relative to the YAML's
/// folder). Every problem is a ConfigError "<file>: <field>: <problem>" naming the YAML or
/// the image file.
OccupancyGrid loadOccupancyMap(const std::string& yamlPath);

/// The world rectangle of cells [c0, c1] x [r0, r1] (inclusive, image rows from the top).
Box cellRectangle(const OccupancyGrid& grid, int c0, int c1, int r0, int r1);

/// The whole grid's world rectangle.
Box gridExtent(const OccupancyGrid& grid);

/// A cover of the obstacle cells (occupied, and unknown when `unknownIsObstacle`) by
/// disjoint axis-aligned boxes whose union is exactly those cells: a greedy merge that grows
/// each unused obstacle cell into the longest run along its row, then down while every cell
/// of the run is an unused obstacle. `cellRanges`, when given, receives [c0, c1, r0, r1] per
/// box (for messages). The merge stops after `maxBoxes` + 1 boxes (a noise image can have
/// millions), so a caller with a limit sees that it is exceeded without the memory cost.
std::vector<Box> mergeObstacleCells(const OccupancyGrid& grid, bool unknownIsObstacle,
                                    std::vector<std::array<int, 4>>* cellRanges = nullptr,
                                    std::size_t maxBoxes = SIZE_MAX);

/// The measure of the free space inside `bounds`: the free cells (and the unknown ones unless
/// `unknownIsObstacle`) clipped to the bounds, plus the part of the bounds outside the grid.
double freeAreaWithin(const OccupancyGrid& grid, bool unknownIsObstacle, const Box& bounds);

}  // namespace rtplan::environments
