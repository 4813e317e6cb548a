// Candidate bands (candidates.hpp): one integral of the candidate mask, then per band a grid of
// window densities. reference/candidates.py states the same rules in NumPy; the arithmetic here is
// integer except the one comparison n >= density * area, done in double in both.
#include "ahcc/pipeline/candidates.hpp"

#include <algorithm>
#include <climits>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <memory>
#include <stdexcept>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "ahcc/engine/grid_parts.hpp"
#include "ahcc/engine/integral.hpp"

namespace ahcc {

namespace {

// (H + 1) x (W + 1) counts of non-zero pixels above and left of each position. Every element is
// written by the kernel, so the buffer is not cleared first (that took as long as the counting).
std::unique_ptr<uint32_t[]> mask_integral(const cv::Mat& m) {
    const size_t stride = static_cast<size_t>(m.cols) + 1;
    std::unique_ptr<uint32_t[]> s(new uint32_t[stride * (static_cast<size_t>(m.rows) + 1)]);
    count_integral_u32(m.data, m.step[0], m.cols, m.rows, s.get(), stride);
    return s;
}

// The most entries of a band's two rank tables (below): bands of windows up to 18 pixels wide.
constexpr long kMaxRankTable = 1024;

// Buckets of a cell's rank in [-1, 1] (a density, or a density minus a ring's) for the budget's
// selection: non-decreasing in the rank (a higher bucket holds only higher ranks), NaN in bucket 0.
constexpr int kRankBuckets = 2048;
inline uint16_t rank_bucket(double rank) {
    const double u = (rank + 1.0) * (kRankBuckets / 2);
    if (!(u > 0.0)) return 0;
    return static_cast<uint16_t>(u >= kRankBuckets - 1 ? kRankBuckets - 1 : static_cast<int>(u));
}

}  // namespace

double band_cell_windows(int min_size, int max_size, int step, const BandBudget& budget) {
    double per_pixel = 0.0;
    for (double s = min_size; s <= max_size; s *= budget.scale_factor) {
        const double st = std::max(s < 2.0 * budget.window ? 2.0 * s / budget.window : s / budget.window, 1.0);
        per_pixel += 1.0 / (st * st);
    }
    return static_cast<double>(step) * step * per_pixel;
}

std::vector<CandidateBand> candidate_bands(const cv::Mat& cand, int min_size, int max_size, double density,
                                           const BandBudget* budget) {
    if (cand.type() != CV_8UC1 || cand.empty()) throw std::invalid_argument("candidate mask must be a non-empty uint8 (H, W) image");
    if (min_size < 1 || max_size < min_size) throw std::invalid_argument("candidate sizes must satisfy 1 <= min_size <= max_size");
    if (!(density >= 0.0 && density <= 1.0)) throw std::invalid_argument("density must be in [0, 1]");
    const bool capped = budget && budget->max_windows > 0.0;
    if (capped && (budget->window < 1 || !(budget->scale_factor > 1.0))) throw std::invalid_argument("band budget: bad window or scale factor");
    const int H = cand.rows, W = cand.cols;
    const std::unique_ptr<uint32_t[]> S = mask_integral(cand);
    // every count fits an int32 lane (the SSE2 cells below compare them signed)
    [[maybe_unused]] const bool small_counts = static_cast<long long>(H) * W < (1LL << 31);
    const size_t stride = static_cast<size_t>(W) + 1;
    const auto row = [&](int y) { return S.get() + static_cast<size_t>(y) * stride; };
    struct Cell {
        double rank;  // BandBudget: the density, or the density minus the ring's
        int index;    // row-major over the band's grid
        Cell() {}     // left unset: a row's room is made before its cells are written
        Cell(double r, int k) : rank(r), index(k) {}
    };
    std::vector<CandidateBand> out;
    // each band's dense cells, in buffers this thread keeps between calls (grown anew for every
    // frame, they were copied about twice over on the way)
    thread_local std::vector<std::vector<Cell>> dense;
    thread_local std::vector<double> inner_rank, ring_rank, ranks;
    thread_local std::vector<uint32_t> hist;
    thread_local std::vector<uint16_t> slot;
    size_t nbands = 0;
    for (long s = min_size; s <= max_size; s *= 2) {
        CandidateBand b;
        b.min_size = static_cast<int>(s);
        b.max_size = static_cast<int>(std::min<long>(2 * s - 1, max_size));
        const int g = std::max(1, static_cast<int>(s / 4));
        b.step = g;
        const int gw = (W + g - 1) / g;
        const int half = static_cast<int>(s / 2), grow = static_cast<int>(s / 4);
        const bool compact = capped && budget->compact;
        if (dense.size() <= nbands) dense.emplace_back();
        std::vector<Cell>& cells = dense[nbands++];
        cells.clear();
        // The ranks of the cells inside the frame (window s x s, ring s + 2 grow wide) from tables of
        // n / area and ring / ring_area, each entry that very division, made at the first such row: a
        // band of small cells keeps many, and two divisions per cell took longer than the counting.
        const long ring_side = s + 2L * grow;
        const bool tabled = s * s + ring_side * ring_side + 2 <= kMaxRankTable;
        bool tables_made = false;
        for (int i = 0, y0c = 0; y0c < H; ++i, y0c += g) {
            const int cy = std::min(y0c + g / 2, H - 1);
            const int wy0 = std::max(cy - half, 0), wy1 = static_cast<int>(std::min<long>(cy - half + s, H));
            const int oy0 = std::max(cy - half - grow, 0), oy1 = static_cast<int>(std::min<long>(cy - half + s + grow, H));
            const uint32_t *w0 = row(wy0), *w1 = row(wy1), *o0 = row(oy0), *o1 = row(oy1);
            if (w1[W] == w0[W]) continue;  // no candidate pixel in these rows: every cell of the row has n == 0
            // room for every cell of the row, written through `put` and cut to what was kept at the row's
            // end (a push_back per cell was not inlined in the loops below)
            const size_t row_first = cells.size();
            cells.resize(row_first + static_cast<size_t>(gw));
            Cell* put = cells.data() + row_first;
            const auto end_row = [&] { cells.resize(static_cast<size_t>(put - cells.data())); };
            const double wh = static_cast<double>(wy1 - wy0), oh = static_cast<double>(oy1 - oy0);
            // a cell whose window and ring lie inside the mask's columns (j_lo..j_hi below): no clipping
            const double inner_area = static_cast<double>(s) * wh, inner_floor = density * inner_area;
            // for a whole n, n >= inner_floor (compared in double) is n >= ceil(inner_floor); and n > 0
            const uint32_t inner_need = static_cast<uint32_t>(std::max(1.0, std::ceil(inner_floor)));
            const auto keep = [&](int j, uint32_t n, long ox0, long ox1, double area) {
                double rank = static_cast<double>(n) / area;
                if (compact) {
                    const uint32_t ring = o1[ox1] - o0[ox1] - o1[ox0] + o0[ox0] - n;
                    const double ring_area = static_cast<double>(ox1 - ox0) * oh - area;
                    if (ring_area > 0.0) rank -= static_cast<double>(ring) / ring_area;
                }
                *put++ = Cell(rank, i * gw + j);
            };
            // a row whose windows and rings are not cut by the frame's top or bottom: its inner cells
            // have the tables' areas (the same expressions as keep's, so the same doubles)
            const bool row_tabled = tabled && wy1 - wy0 == s && oy1 - oy0 == ring_side;
            if (row_tabled && !tables_made) {
                const double ring_area = static_cast<double>(ring_side) * oh - inner_area;
                inner_rank.resize(static_cast<size_t>(s * s) + 1);
                for (size_t n = 0; n < inner_rank.size(); ++n) inner_rank[n] = static_cast<double>(n) / inner_area;
                ring_rank.assign(static_cast<size_t>(ring_side * ring_side - s * s) + 1, 0.0);
                if (ring_area > 0.0)
                    for (size_t r = 0; r < ring_rank.size(); ++r) ring_rank[r] = static_cast<double>(r) / ring_area;
                tables_made = true;
            }
            const double *rank_n = inner_rank.data(), *rank_ring = ring_rank.data();  // not a thread_local lookup per cell
            // a kept cell of a tabled row, from its count and (for compact) its ring's count
            const auto put_tabled = [&](int j, uint32_t n, uint32_t ring) {
                *put++ = Cell(compact ? rank_n[n] - rank_ring[ring] : rank_n[n], i * gw + j);
            };
            // keep for a cell of the columns j_lo..j_hi: n <= s * s, and its ring's count <= the ring's area
            const auto keep_inner = [&](int j, uint32_t n, long ox0, long ox1) {
                if (!row_tabled) return keep(j, n, ox0, ox1, inner_area);
                put_tabled(j, n, compact ? o1[ox1] - o0[ox1] - o1[ox0] + o0[ox0] - n : 0);
            };
            // the cells j_lo..j_hi have centre j g + g / 2 <= W - 1 and ring columns inside [0, W]
            const long off = g / 2 - half;  // window's first column = j g + off
            const long j_lo = std::max(0L, (grow - off + g - 1) / g);
            const long j_hi = std::min<long>(gw - 1, (W - s - grow - off) >= 0 ? (W - s - grow - off) / g : -1);
            const auto edge = [&](int j) {
                const long cx = std::min(j * g + g / 2, W - 1);
                long wx0 = cx - half, wx1 = wx0 + s, ox0 = wx0 - grow, ox1 = wx1 + grow;
                wx0 = std::max(wx0, 0L), wx1 = std::min<long>(wx1, W), ox0 = std::max(ox0, 0L), ox1 = std::min<long>(ox1, W);
                const double area = static_cast<double>(wx1 - wx0) * wh;
                const uint32_t n = w1[wx1] - w0[wx1] - w1[wx0] + w0[wx0];
                if (n == 0 || static_cast<double>(n) < density * area) return;
                keep(j, n, ox0, ox1, area);
            };
            if (j_lo > j_hi) {
                for (int j = 0; j < gw; ++j) edge(j);
                end_row();
                continue;
            }
            for (int j = 0; j < j_lo; ++j) edge(j);
            long j = j_lo, wx0 = j_lo * g + off;
#if defined(__SSE2__)
            if (g == 1 && small_counts) {  // four neighbouring cells a step (SSE2, every x86-64 CPU has it)
                const __m128i floor4 = _mm_set1_epi32(static_cast<int>(inner_need) - 1);
                const auto load4 = [](const uint32_t* p) { return _mm_loadu_si128(reinterpret_cast<const __m128i*>(p)); };
                const auto count4 = [&](const uint32_t* r0, const uint32_t* r1, long x0, long x1) {
                    return _mm_add_epi32(_mm_sub_epi32(_mm_sub_epi32(load4(r1 + x1), load4(r0 + x1)), load4(r1 + x0)), load4(r0 + x0));
                };
                alignas(16) uint32_t n_lane[4], ring_lane[4];
                for (; j + 3 <= j_hi; j += 4, wx0 += 4) {
                    const __m128i n4 = count4(w0, w1, wx0, wx0 + s);
                    int m = _mm_movemask_ps(_mm_castsi128_ps(_mm_cmpgt_epi32(n4, floor4)));
                    if (!m) continue;
                    if (row_tabled) {  // the lanes' counts and rings at once, the ranks from the tables
                        _mm_store_si128(reinterpret_cast<__m128i*>(n_lane), n4);
                        if (compact)
                            _mm_store_si128(reinterpret_cast<__m128i*>(ring_lane),
                                            _mm_sub_epi32(count4(o0, o1, wx0 - grow, wx0 + s + grow), n4));
                        for (; m; m &= m - 1) {
                            const int k = __builtin_ctz(static_cast<unsigned>(m));
                            put_tabled(static_cast<int>(j + k), n_lane[k], compact ? ring_lane[k] : 0);
                        }
                        continue;
                    }
                    for (; m; m &= m - 1) {
                        const int k = __builtin_ctz(static_cast<unsigned>(m));
                        const long a = wx0 + k, e = a + s;
                        keep(static_cast<int>(j + k), w1[e] - w0[e] - w1[a] + w0[a], a - grow, e + grow, inner_area);
                    }
                }
            }
#endif
            for (; j <= j_hi; ++j, wx0 += g) {
                const long wx1 = wx0 + s;
                const uint32_t n = w1[wx1] - w0[wx1] - w1[wx0] + w0[wx0];
                if (n < inner_need) continue;
                keep_inner(static_cast<int>(j), n, wx0 - grow, wx1 + grow);
            }
            for (int j = static_cast<int>(j_hi) + 1; j < gw; ++j) edge(j);
            end_row();
        }
        out.push_back(std::move(b));
        if (s > max_size / 2) break;  // the next band would start past max_size (and s * 2 may overflow)
    }
    if (capped) {
        // water-filling of the budget over the bands, in order of need
        const size_t nb = out.size();
        std::vector<double> need(nb), cost(nb);
        for (size_t k = 0; k < nb; ++k) {
            cost[k] = band_cell_windows(out[k].min_size, out[k].max_size, out[k].step, *budget);
            need[k] = cost[k] * static_cast<double>(dense[k].size());
        }
        std::vector<size_t> order(nb);
        for (size_t k = 0; k < nb; ++k) order[k] = k;
        std::stable_sort(order.begin(), order.end(), [&](size_t a, size_t b) { return need[a] < need[b]; });
        double left = budget->max_windows;
        for (size_t r = 0; r < nb; ++r) {
            const size_t k = order[r];
            const double share = std::min(need[k], left / static_cast<double>(nb - r));
            left -= share;
            const size_t keep = static_cast<size_t>(std::floor(share / cost[k] + 1e-9));
            std::vector<Cell>& cells = dense[k];
            if (keep >= cells.size()) continue;
            if (keep == 0) {
                cells.clear();
                continue;
            }
            // the first `keep` by rank, descending, ties by index (the order a stable sort gives). A
            // selection of the cells by rank and index took an eighth of a 1920x1080 frame's time, one of
            // the ranks alone still half of that, in mispredicted branches; so: a histogram of the ranks'
            // buckets finds the bucket that holds the keep-th largest rank, a selection among that
            // bucket's ranks finds the rank itself, and one pass keeps every cell above it and the first
            // of those at it, in the cells' own order (which is the index's), all without a branch per cell
            std::vector<uint16_t>& where = slot;  // the thread_local buffers looked up once, not per cell
            std::vector<uint32_t>& count = hist;
            std::vector<double>& pick = ranks;
            where.resize(cells.size());
            // four histograms, cell c counted in the (c % 4)-th: neighbouring cells mostly share a
            // bucket, and one histogram's increments waited on each other
            count.assign(4 * kRankBuckets, 0);
            uint16_t* w = where.data();
            uint32_t* h = count.data();
            for (size_t c = 0; c < cells.size(); ++c) ++h[(c & 3) * kRankBuckets + (w[c] = rank_bucket(cells[c].rank))];
            for (int q = 0; q < kRankBuckets; ++q) h[q] += h[kRankBuckets + q] + h[2 * kRankBuckets + q] + h[3 * kRankBuckets + q];
            size_t above = 0;  // cells in buckets above the one found
            int top = kRankBuckets - 1;
            while (above + count[static_cast<size_t>(top)] < keep) above += count[static_cast<size_t>(top--)];
            // the bucket's ranks, without a branch: every cell writes at the next free place (a place
            // past the last, once the bucket's ranks are in, is dropped after) and only the bucket's move on
            const size_t in_top = count[static_cast<size_t>(top)];
            pick.resize(in_top + 1);
            for (size_t c = 0, m = 0; c < cells.size(); ++c) {
                pick[m] = cells[c].rank;
                m += w[c] == top;
            }
            pick.pop_back();
            const size_t need = keep - above;  // 1..pick.size()
            std::nth_element(pick.begin(), pick.begin() + static_cast<long>(need - 1), pick.end(), std::greater<double>());
            const double last = pick[need - 1];
            size_t ties = need;  // cells at that rank still to keep: need minus the bucket's ranks above it
            for (size_t c = 0; c + 1 < need; ++c) ties -= pick[c] > last;
            size_t kept = 0;
            for (const Cell& c : cells) {
                const bool tie = (c.rank == last) & (ties > 0);
                ties -= tie;
                cells[kept] = c;
                kept += (c.rank > last) | tie;
            }
            cells.resize(kept);
        }
    }
    for (size_t k = 0; k < out.size(); ++k) {  // one mask value per grid cell
        CandidateBand& b = out[k];
        const int g = b.step, gw = (W + g - 1) / g, gh = (H + g - 1) / g;
        b.mask = cv::Mat(gh, gw, CV_8UC1, cv::Scalar(0));
        b.mask_scale = g;
        b.frame = cv::Size(W, H);
        b.cells = static_cast<int>(dense[k].size());
        uint8_t* grid = b.mask.ptr<uint8_t>(0);
        for (const Cell& c : dense[k]) grid[c.index] = 255;  // the mask is continuous: row i at i * gw
    }
    return out;
}

cv::Mat band_frame_mask(const CandidateBand& band) {
    const int s = band.mask_scale;
    if (s == 1 || band.mask.empty()) return band.mask;
    const cv::Size size = band.frame_size();
    cv::Mat out(size, CV_8UC1);
    for (int y = 0; y < size.height; ++y) {
        const uint8_t* src = band.mask_row(y);
        uint8_t* dst = out.ptr<uint8_t>(y);
        if (y % s && y > 0) {  // the row above reads the same mask row
            std::memcpy(dst, out.ptr<uint8_t>(y - 1), static_cast<size_t>(size.width));
            continue;
        }
        for (int x = 0; x < size.width; ++x) dst[x] = src[x / s];
    }
    return out;
}

std::vector<cv::Rect> band_boxes(const CandidateBand& band, int grow) {
    const int H = band.frame_size().height, W = band.frame_size().width, g = band.step, ms = band.mask_scale;
    const int gh = (H + g - 1) / g, gw = (W + g - 1) / g;
    std::vector<uint8_t> grid(static_cast<size_t>(gh) * static_cast<size_t>(gw), 0);
    for (int i = 0; i < gh; ++i) {
        const uint8_t* row = band.mask_row(i * g);
        uint8_t* cell = &grid[static_cast<size_t>(i) * static_cast<size_t>(gw)];
        if (g == ms) {  // one mask value per cell (candidate_bands' own masks)
            for (int j = 0; j < gw; ++j) cell[j] = static_cast<uint8_t>(row[j] != 0);
        } else if (g % ms == 0) {  // cell j reads mask column j * (g / ms): no division per cell
            const int d = g / ms;
            for (int j = 0; j < gw; ++j) cell[j] = row[j * d] != 0;
        } else {
            for (int j = 0; j < gw; ++j) cell[j] = row[(j * g) / ms] != 0;
        }
    }
    std::vector<cv::Rect> boxes;
    for (const CellBox& c : grid_parts(grid, gw, gh)) {
        const int x0 = std::max(c.x0 * g - grow, 0), y0 = std::max(c.y0 * g - grow, 0);
        const int x1 = std::min(std::min((c.x1 + 1) * g, W) + grow, W), y1 = std::min(std::min((c.y1 + 1) * g, H) + grow, H);
        boxes.emplace_back(x0, y0, x1 - x0, y1 - y0);
    }
    for (bool merged = true; merged;) {
        merged = false;
        for (size_t a = 0; a < boxes.size() && !merged; ++a)
            for (size_t b = a + 1; b < boxes.size(); ++b)
                if ((boxes[a] & boxes[b]).area() > 0) {
                    boxes[a] |= boxes[b];
                    boxes.erase(boxes.begin() + static_cast<long>(b));
                    merged = true;
                    break;
                }
    }
    std::sort(boxes.begin(), boxes.end(), [](const cv::Rect& a, const cv::Rect& b) { return a.y != b.y ? a.y < b.y : a.x < b.x; });
    return boxes;
}

std::vector<cv::Rect> box_tiles(const CandidateBand& band, const cv::Rect& box, int tile, int grow) {
    if (tile < 1) throw std::invalid_argument("box_tiles: tile must be >= 1");
    const int H = band.frame_size().height, W = band.frame_size().width, g = band.step, ms = band.mask_scale;
    const int nx = (box.width + tile - 1) / tile, ny = (box.height + tile - 1) / tile;
    struct Extent {
        int x0 = INT_MAX, y0 = INT_MAX, x1 = -1, y1 = -1;
    };
    std::vector<Extent> ext(static_cast<size_t>(nx) * static_cast<size_t>(ny));
    const int i0 = (std::max(box.y, 0) + g - 1) / g, j0 = (std::max(box.x, 0) + g - 1) / g;
    for (int i = i0; i * g < std::min(box.y + box.height, H); ++i) {
        const uint8_t* row = band.mask_row(i * g);
        for (int j = j0; j * g < std::min(box.x + box.width, W); ++j) {
            if (!row[(j * g) / ms]) continue;
            Extent& e = ext[static_cast<size_t>(((i * g - box.y) / tile) * nx + (j * g - box.x) / tile)];
            e.x0 = std::min(e.x0, j * g), e.y0 = std::min(e.y0, i * g);
            e.x1 = std::max(e.x1, std::min((j + 1) * g, W)), e.y1 = std::max(e.y1, std::min((i + 1) * g, H));
        }
    }
    std::vector<cv::Rect> out;
    for (const Extent& e : ext) {
        if (e.x1 < 0) continue;
        const int x0 = std::max(e.x0 - grow, 0), y0 = std::max(e.y0 - grow, 0);
        const int x1 = std::min(e.x1 + grow, W), y1 = std::min(e.y1 + grow, H);
        out.emplace_back(x0, y0, x1 - x0, y1 - y0);
    }
    return out;
}

}  // namespace ahcc
