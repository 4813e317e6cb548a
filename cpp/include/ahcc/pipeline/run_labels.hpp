#pragma once
// run_labels: 8-connected components of a mask from its horizontal runs (union-find over runs), with
// each component's pixel count and bounding box. The components are those of
// cv::connectedComponents(mask, 8); only their numbering differs (here: order of first run, row-major).
#include <cstdint>
#include <vector>

#include <opencv2/core.hpp>

namespace ahcc {

/// One horizontal run of non-zero pixels: row y, columns [x0, x1] inclusive, its component.
struct Run {
    int y, x0, x1, label;
};

/// A component's pixel count and inclusive bounding box.
struct Component {
    int64_t area = 0;
    int x0 = 0, y0 = 0, x1 = -1, y1 = -1;
};

/**
 * @brief Runs of non-zero pixels of `mask` in row-major order and the 8-connected components they form.
 * @param mask CV_8UC1; rows may be strided.
 * @param runs filled with every run; `label` indexes `components`.
 * @param components filled with one entry per component, numbered by their first run.
 * @throws std::invalid_argument on a wrong type.
 */
void run_labels(const cv::Mat& mask, std::vector<Run>& runs, std::vector<Component>& components);

struct BitMask;

/// The same runs and components for a packed mask (morphology.hpp), 64 pixels per word.
void run_labels(const BitMask& mask, std::vector<Run>& runs, std::vector<Component>& components);

}  // namespace ahcc
