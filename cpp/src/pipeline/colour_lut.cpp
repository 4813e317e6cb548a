#include "ahcc/pipeline/colour_lut.hpp"

#include <stdexcept>

namespace ahcc {

void colour_lut_mask(const cv::Mat& bgr, const uint8_t* lut, cv::Mat& mask) {
    if (bgr.type() != CV_8UC3 || bgr.empty()) throw std::invalid_argument("frame must be a non-empty uint8 (H, W, 3) image");
    if (!lut) throw std::invalid_argument("colour table is missing");
    mask.create(bgr.rows, bgr.cols, CV_8UC1);
    // one byte per cell, 0 or 255: the loop is a shift, an or and a load per pixel
    uint8_t table[kColourLutSize];
    for (int i = 0; i < kColourLutSize; ++i) table[i] = lut[i] ? 255 : 0;
    for (int y = 0; y < bgr.rows; ++y) {
        const uint8_t* s = bgr.ptr<uint8_t>(y);
        uint8_t* d = mask.ptr<uint8_t>(y);
        for (int x = 0; x < bgr.cols; ++x, s += 3) d[x] = table[colour_cell(s[0], s[1], s[2])];
    }
}

}  // namespace ahcc
