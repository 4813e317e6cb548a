#pragma once
// field_mask: the region of interest of the AHCC pipeline, from an already computed field-colour mask.
#include <opencv2/core.hpp>

namespace ahcc {

/// Parameters of field_hull; sizes in pixels.
struct FieldMaskParams {
    int open_size = 5;         ///< elliptic opening kernel side (<= 1: no opening)
    int close_size = 5;        ///< elliptic closing kernel side (<= 1: no closing)
    int min_area = 256;        ///< a region smaller than this (after cleanup) is never kept
    double keep_fraction = 0.2;///< regions of at least this fraction of the largest are kept
    int margin = 16;           ///< dilation radius of the filled hull (elliptic kernel 2*margin+1)
};

/**
 * @brief The field's region of interest: cleanup (open, then close), the 8-connected regions whose
 *        area is >= max(min_area, keep_fraction * largest area), one convex hull over all of their
 *        outer contour points filled with 255, dilated by `margin`.
 * @param green CV_8UC1 field-colour mask (non-zero = field colour); rows may be strided.
 * @param out   CV_8UC1 of green's size (allocated if needed): 0 or 255.
 * @param p     parameters.
 * @return whether a region was kept (false: `out` is all zeros).
 * @throws std::invalid_argument on a wrong type, an empty mask or negative parameters.
 */
bool field_hull(const cv::Mat& green, cv::Mat& out, const FieldMaskParams& p);

/// @brief The turf's hue (pipeline/detector.py, turf_hue; Detector.field_profile): the median OpenCV hue
/// (0..179) of the saturated pixels (S > 60, V > 40) among every 4th pixel of every 4th row of the
/// frame's lower half, in NumPy's arithmetic; -1 when fewer than 100 of them are saturated.
/// @throws std::invalid_argument unless `bgr` is a non-empty CV_8UC3 image.
int turf_hue(const cv::Mat& bgr);

}  // namespace ahcc
