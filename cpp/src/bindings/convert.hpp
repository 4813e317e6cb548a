#pragma once
// Array <-> cv::Mat conversion for the bindings: headers over the caller's buffer, never a copy.
#include <cstdint>
#include <string>

#include <opencv2/core.hpp>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "ahcc/pipeline/pipeline.hpp"

namespace ahcc_py {

namespace py = pybind11;

// A uint8 (H, W) or (H, W, C) array whose pixels are contiguous within a row (rows may be strided).
inline cv::Mat mat_u8(const py::array& a, const char* name, int channels) {
    if (!py::isinstance<py::array_t<uint8_t>>(a) || a.dtype().kind() != 'u' || a.itemsize() != 1)
        throw py::type_error(std::string(name) + " must be a uint8 array");
    const int nd = static_cast<int>(a.ndim());
    if ((channels == 1 && nd != 2) || (channels > 1 && (nd != 3 || a.shape(2) != channels)))
        throw py::value_error(std::string(name) + " has the wrong shape");
    if (a.shape(0) < 1 || a.shape(1) < 1) throw py::value_error(std::string(name) + " is empty");
    // strides of length-1 dimensions are meaningless (numpy calls such arrays contiguous whatever they say)
    const py::ssize_t row = a.shape(1) * channels;
    const bool ok = (a.shape(1) == 1 || a.strides(1) == channels) && (nd != 3 || a.strides(2) == 1) &&
                    (a.shape(0) == 1 || a.strides(0) >= row);
    if (!ok) throw py::value_error(std::string(name) + " must have contiguous rows (the Python wrapper copies other layouts)");
    const size_t step = static_cast<size_t>(a.shape(0) == 1 ? row : a.strides(0));
    return cv::Mat(static_cast<int>(a.shape(0)), static_cast<int>(a.shape(1)), CV_8UC(channels), const_cast<void*>(a.data()), step);
}

inline py::array_t<int32_t> rects_to_array(const std::vector<cv::Rect>& rects) {
    py::array_t<int32_t> out({static_cast<py::ssize_t>(rects.size()), static_cast<py::ssize_t>(4)});
    auto v = out.mutable_unchecked<2>();
    for (size_t i = 0; i < rects.size(); ++i) {
        const auto k = static_cast<py::ssize_t>(i);
        v(k, 0) = rects[i].x;
        v(k, 1) = rects[i].y;
        v(k, 2) = rects[i].width;
        v(k, 3) = rects[i].height;
    }
    return out;
}

// Balls as float64 (N, 8): x, y, w, h, cx, cy, r, score.
inline py::array_t<double> balls_to_array(const std::vector<ahcc::BallDetection>& dets) {
    py::array_t<double> out({static_cast<py::ssize_t>(dets.size()), static_cast<py::ssize_t>(8)});
    auto v = out.mutable_unchecked<2>();
    for (size_t i = 0; i < dets.size(); ++i) {
        const auto k = static_cast<py::ssize_t>(i);
        const ahcc::BallDetection& d = dets[i];
        v(k, 0) = d.x, v(k, 1) = d.y, v(k, 2) = d.w, v(k, 3) = d.h;
        v(k, 4) = d.cx, v(k, 5) = d.cy, v(k, 6) = d.r, v(k, 7) = d.score;
    }
    return out;
}

template <typename T>
std::vector<T> to_vector(const py::array& a, const char* name) {
    if (!py::isinstance<py::array_t<T>>(a)) throw py::type_error(std::string(name) + " has the wrong dtype");
    auto c = py::array_t<T, py::array::c_style | py::array::forcecast>::ensure(a);
    if (!c) throw py::type_error(std::string(name) + " cannot be read");
    const T* p = c.data();
    return std::vector<T>(p, p + c.size());
}

}  // namespace ahcc_py
