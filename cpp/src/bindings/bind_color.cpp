// Bindings of the colour kernels: the HSV range mask and the median brightness.
#include <array>
#include <string>

#include <pybind11/stl.h>

#include "ahcc/pipeline/colour_lut.hpp"
#include "ahcc/pipeline/hsv_mask.hpp"
#include "ahcc/pipeline/median_value.hpp"
#include "convert.hpp"

namespace py = pybind11;
using ahcc_py::mat_u8;

namespace {

ahcc::HsvRange to_range(const std::array<int, 3>& lower, const std::array<int, 3>& upper) {
    ahcc::HsvRange r{};
    for (size_t i = 0; i < 3; ++i) {
        if (lower[i] < 0 || lower[i] > 255) throw py::value_error("lower out of range");
        if (upper[i] < 0 || upper[i] > 255) throw py::value_error("upper out of range");
        r.lower[i] = static_cast<uint8_t>(lower[i]);
        r.upper[i] = static_cast<uint8_t>(upper[i]);
    }
    ahcc::check_hsv_range(r);
    return r;
}

}  // namespace

void bind_color(py::module_& m) {
    m.def(
        "hsv_mask",
        [](const py::array& frame, const std::array<int, 3>& lower, const std::array<int, 3>& upper) {
            const cv::Mat c = mat_u8(frame, "frame", 3);
            const ahcc::HsvRange range = to_range(lower, upper);
            py::array_t<uint8_t> out({static_cast<py::ssize_t>(c.rows), static_cast<py::ssize_t>(c.cols)});
            uint8_t* d = out.mutable_data();
            {
                py::gil_scoped_release nogil;
                ahcc::hsv_mask_rows(c.data, c.step[0], c.cols, c.rows, range, d, static_cast<size_t>(c.cols));
            }
            return out;
        },
        py::arg("frame"), py::arg("lower"), py::arg("upper"));
    m.def(
        "hsv_masks",
        [](const py::array& frame, const std::array<int, 3>& lower_a, const std::array<int, 3>& upper_a,
           const std::array<int, 3>& lower_b, const std::array<int, 3>& upper_b) {
            const cv::Mat c = mat_u8(frame, "frame", 3);
            const ahcc::HsvRange a = to_range(lower_a, upper_a), b = to_range(lower_b, upper_b);
            const py::ssize_t H = c.rows, W = c.cols;
            py::array_t<uint8_t> out_a({H, W}), out_b({H, W});
            cv::Mat ma(c.rows, c.cols, CV_8UC1, out_a.mutable_data()), mb(c.rows, c.cols, CV_8UC1, out_b.mutable_data());
            {
                py::gil_scoped_release nogil;
                ahcc::hsv_masks(c, a, ma, b, mb);
            }
            return py::make_tuple(out_a, out_b);
        },
        py::arg("frame"), py::arg("lower_a"), py::arg("upper_a"), py::arg("lower_b"), py::arg("upper_b"));
    m.def(
        "colour_lut_mask",
        [](const py::array& frame, const py::array_t<uint8_t, py::array::c_style>& lut) {
            const cv::Mat c = mat_u8(frame, "frame", 3);
            if (lut.ndim() != 1 || lut.shape(0) != ahcc::kColourLutSize)
                throw py::value_error("lut must be a uint8 array of 32768 cells");
            py::array_t<uint8_t> out({static_cast<py::ssize_t>(c.rows), static_cast<py::ssize_t>(c.cols)});
            cv::Mat m(c.rows, c.cols, CV_8UC1, out.mutable_data());
            {
                py::gil_scoped_release nogil;
                ahcc::colour_lut_mask(c, lut.data(), m);
            }
            return out;
        },
        py::arg("frame"), py::arg("lut").noconvert());
    m.def(
        "median_value",
        [](const py::array& frame) {
            const cv::Mat c = mat_u8(frame, "frame", 3);
            py::gil_scoped_release nogil;
            return ahcc::median_value(c);
        },
        py::arg("frame"));
}
