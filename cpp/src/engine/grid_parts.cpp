// grid_parts.hpp: a flood fill from each part's first cell, found by memchr (most cells are empty).
#include "ahcc/engine/grid_parts.hpp"

#include <algorithm>
#include <cstring>

namespace ahcc {

std::vector<CellBox> grid_parts(std::vector<uint8_t>& grid, int gw, int gh) {
    std::vector<CellBox> out;
    std::vector<int> stack;
    uint8_t* const first = grid.data();
    const size_t n = static_cast<size_t>(gw) * static_cast<size_t>(gh);
    for (uint8_t* at = first; (at = static_cast<uint8_t*>(std::memchr(at, 1, n - static_cast<size_t>(at - first))));) {
        const int c0 = static_cast<int>(at - first);
        CellBox b{c0 % gw, c0 / gw, c0 % gw, c0 / gw};
        *at++ = 2;
        stack.assign(1, c0);
        while (!stack.empty()) {
            const int c = stack.back();
            stack.pop_back();
            const int x = c % gw, y = c / gw;
            b.x0 = std::min(b.x0, x), b.x1 = std::max(b.x1, x), b.y0 = std::min(b.y0, y), b.y1 = std::max(b.y1, y);
            for (int dy = -1; dy <= 1; ++dy)
                for (int dx = -1; dx <= 1; ++dx) {
                    const int nx = x + dx, ny = y + dy;
                    if (nx < 0 || ny < 0 || nx >= gw || ny >= gh) continue;
                    uint8_t& v = grid[static_cast<size_t>(ny) * static_cast<size_t>(gw) + static_cast<size_t>(nx)];
                    if (v == 1) v = 2, stack.push_back(ny * gw + nx);
                }
        }
        out.push_back(b);
    }
    return out;
}

}  // namespace ahcc
