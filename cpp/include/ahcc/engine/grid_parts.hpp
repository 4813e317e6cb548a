#pragma once
/// @file grid_parts.hpp
/// The 8-connected parts of a grid of occupied cells, as boxes of cells (the cascade's mask regions
/// and the candidate bands' boxes).

#include <cstdint>
#include <vector>

namespace ahcc {

/// @brief One part's bounding box in cells, both ends inclusive.
struct CellBox {
    int x0, y0, x1, y1;
};

/// @brief The 8-connected parts of the cells of value 1 of a row-major `gw` x `gh` grid, in row-major
/// order of each part's first cell. Cells of any other value are empty; the parts' cells are set to
/// 2 (the grid is the caller's scratch).
std::vector<CellBox> grid_parts(std::vector<uint8_t>& grid, int gw, int gh);

}  // namespace ahcc
