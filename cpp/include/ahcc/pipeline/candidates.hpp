#pragma once
/// @file candidates.hpp
/// Candidate bands: where, and at which window sizes, the ball cascade is worth running.
///
/// A window is a candidate when at least a share `density` of its pixels lies on the candidate
/// mask (ball colour, or not field colour). Measured per size band on a grid, this keeps a ball
/// whose colour falls apart into pieces (a patterned ball's panels) and a ball that touches a robot
/// or a line, and drops long thin structures at the sizes where they fill little of a window.
/// python/ahcc_native/reference/candidates.py is the NumPy specification of the same rules.

#include <vector>

#include <opencv2/core.hpp>

namespace ahcc {

/// One size band: windows of `min_size` .. `max_size` pixels (inclusive) may be scanned where
/// `mask` is non-zero at their centre. The mask is decided cell by cell on a grid of `step` pixels.
struct CandidateBand {
    int min_size = 0, max_size = 0;
    int step = 1;
    /// CV_8UC1 0 / 255: the frame at 1 / mask_scale. candidate_bands gives one value per grid cell
    /// (mask_scale = step); band_frame_mask gives it at the frame's size.
    cv::Mat mask;
    int cells = 0;  ///< dense cells (0: nothing to scan in this band)
    int mask_scale = 1;  ///< frame pixel (y, x) is mask(y / mask_scale, x / mask_scale)
    cv::Size frame;      ///< the frame's size; empty: the mask's

    cv::Size frame_size() const { return frame.empty() ? mask.size() : frame; }
    /// The mask row that frame row y reads.
    const uint8_t* mask_row(int y) const { return mask.ptr<uint8_t>(y / mask_scale); }
};

/// A cap on the windows a frame's bands may ask of the cascade (so that no frame costs much more than
/// the model's budget): the estimated windows of a dense cell of band [s0, s1] with grid step g are
/// g^2 * sum over s = s0, s0 f, s0 f^2, ... <= s1 of 1 / max(1, step(s))^2, step(s) = 2 s / window
/// below twice the window, s / window above (the scan step in frame pixels). The budget is shared out
/// by water-filling: bands in order of need (then band order) each get min(need, left / bands left);
/// a band over its share keeps its best-ranked cells, in double, descending; ties by cell index. The
/// rank is n / area ("dense"), or with `compact` n / area minus the density of the ring around the
/// density window (the square grown by s / 4 on every side, both clipped to the frame; nothing
/// subtracted when the ring is empty): a ball is dense inside and clear around, while a field line,
/// a crowd or a white shirt is as dense around as inside.
struct BandBudget {
    int window = 24;
    double scale_factor = 1.1;
    double max_windows = 0.0;  ///< 0: no cap
    bool compact = false;      ///< rank cells by density minus the ring's density (else by density)
};

/// @brief A band's mask at the frame's size (mask_scale 1): frame pixel (y, x) is mask(y / s, x / s).
cv::Mat band_frame_mask(const CandidateBand& band);

/// @brief The estimated windows of one dense cell of a band (BandBudget).
double band_cell_windows(int min_size, int max_size, int step, const BandBudget& budget);

/// @brief The bands of a candidate mask.
///
/// Bands: [s, min(2 s - 1, max_size)] for s = min_size, 2 min_size, 4 min_size, ... <= max_size.
/// Step g = max(1, s / 4). Cell (i, j) spans columns [j g, min((j + 1) g, W)) and rows likewise;
/// its centre is (min(j g + g / 2, W - 1), min(i g + g / 2, H - 1)). The density window of a cell
/// is the s x s square whose top-left corner is (cx - s / 2, cy - s / 2), clipped to the frame; the
/// cell is dense when the window holds n > 0 candidate pixels and n >= density * area (in double).
/// @param cand     CV_8UC1, non-zero = candidate; rows may be strided.
/// @param density  in [0, 1].
/// @param budget   when not null and max_windows > 0: the cap above.
/// @throws std::invalid_argument on a wrong type, sizes < 1 or min_size > max_size, or density outside [0, 1].
std::vector<CandidateBand> candidate_bands(const cv::Mat& cand, int min_size, int max_size, double density,
                                           const BandBudget* budget = nullptr);

/// @brief Boxes of the 8-connected groups of dense cells of a band (cells as pixel rectangles,
/// clipped to the frame), each grown by `grow` pixels on every side and clipped, then boxes that
/// overlap merged until none do; sorted by (y, x).
std::vector<cv::Rect> band_boxes(const CandidateBand& band, int grow);

/// @brief A box of band_boxes cut into tiles, for a box too long to enlarge whole.
///
/// Tile (ty, tx) takes the dense cells whose top-left pixel (j g, i g) lies in the box and in
/// [box.x + tx tile, box.x + (tx + 1) tile) x [box.y + ty tile, box.y + (ty + 1) tile); its box is
/// the box of those cells (clipped to the frame) grown by `grow` on every side and clipped, as in
/// band_boxes. Tiles without a cell are left out; the rest come row by row (ty, then tx).
/// @throws std::invalid_argument when tile < 1.
std::vector<cv::Rect> box_tiles(const CandidateBand& band, const cv::Rect& box, int tile, int grow);

}  // namespace ahcc
