// Bindings of the image kernels (integral, exact resize, grey conversion) and of the SIMD selection.
#include <algorithm>

#include <opencv2/imgproc.hpp>

#include "ahcc/engine/cpu_features.hpp"
#include "ahcc/engine/integral.hpp"
#include "ahcc/engine/resize.hpp"
#include "convert.hpp"

namespace py = pybind11;
using ahcc_py::mat_u8;

void bind_image(py::module_& m) {
    m.def(
        "integral",
        [](const py::array& gray) {
            const cv::Mat g = mat_u8(gray, "gray", 1);
            const auto H = static_cast<py::ssize_t>(g.rows + 1), W = static_cast<py::ssize_t>(g.cols + 1);
            py::array_t<int32_t> sum({H, W}), tilted({H, W});
            py::array_t<double> sq({H, W});
            cv::Mat s(g.rows + 1, g.cols + 1, CV_32SC1, sum.mutable_data());
            cv::Mat q(g.rows + 1, g.cols + 1, CV_64FC1, sq.mutable_data());
            cv::Mat t(g.rows + 1, g.cols + 1, CV_32SC1, tilted.mutable_data());
            {
                py::gil_scoped_release nogil;
                ahcc::integral(g, s, q, t);
            }
            return py::make_tuple(sum, sq, tilted);
        },
        py::arg("gray"));
    // The cascade's step-2 integrals (integral_split_u32), for its tests: (sum, sqsum) as (H + 1, stride)
    // uint32 rows, half = (W + 2) / 2 + pad and stride = half + (W + 1) / 2 + pad; the elements the
    // kernel must not write keep the value 0xA5A5A5A5.
    m.def(
        "_integral_split",
        [](const py::array& gray, int pad) {
            const cv::Mat g = mat_u8(gray, "gray", 1);
            if (pad < 0 || pad > 64) throw py::value_error("pad must be in 0..64");
            if (!g.isContinuous()) throw py::value_error("gray must be C-contiguous");
            const int half = (g.cols + 2) / 2 + pad, stride = half + (g.cols + 1) / 2 + pad;
            const auto H = static_cast<py::ssize_t>(g.rows + 1);
            py::array_t<uint32_t> sum({H, static_cast<py::ssize_t>(stride)}), sq({H, static_cast<py::ssize_t>(stride)});
            std::fill(sum.mutable_data(), sum.mutable_data() + sum.size(), 0xA5A5A5A5u);
            std::fill(sq.mutable_data(), sq.mutable_data() + sq.size(), 0xA5A5A5A5u);
            {
                py::gil_scoped_release nogil;
                ahcc::integral_split_u32(g.data, g.step, g.cols, g.rows, sum.mutable_data(), sq.mutable_data(),
                                         static_cast<size_t>(stride), half);
            }
            return py::make_tuple(sum, sq, half);
        },
        py::arg("gray"), py::arg("pad") = 0);
    m.def(
        "resize_linear_exact",
        [](const py::array& gray, int width, int height) {
            const cv::Mat g = mat_u8(gray, "gray", 1);
            if (width < 1 || height < 1) throw py::value_error("dsize must be positive");
            py::array_t<uint8_t> out({static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width)});
            uint8_t* d = out.mutable_data();
            {
                py::gil_scoped_release nogil;
                ahcc::resize_linear_exact_roi(g, cv::Size(width, height), cv::Rect(0, 0, width, height), d, static_cast<size_t>(width));
            }
            return out;
        },
        py::arg("gray"), py::arg("width"), py::arg("height"));
    m.def(
        "bgr_to_gray",
        [](const py::array& bgr) {
            const cv::Mat c = mat_u8(bgr, "image", 3);
            py::array_t<uint8_t> out({static_cast<py::ssize_t>(c.rows), static_cast<py::ssize_t>(c.cols)});
            cv::Mat g(c.rows, c.cols, CV_8UC1, out.mutable_data());
            {
                py::gil_scoped_release nogil;
                cv::cvtColor(c, g, cv::COLOR_BGR2GRAY);
            }
            return out;
        },
        py::arg("bgr"));
}

// The vector level every kernel dispatches on (one setting for all layers: the top of _core).
void bind_cpu(py::module_& m) {
    m.def("simd_level", []() { return ahcc::simd_level_name(ahcc::simd_level()); });
    m.def("best_simd_level", []() { return ahcc::simd_level_name(ahcc::best_simd_level()); });
    m.def(
        "set_simd_level",
        [](const std::string& name) {
            ahcc::SimdLevel level = ahcc::SimdLevel::scalar;
            if (name == "avx2") {
                level = ahcc::SimdLevel::avx2;
            } else if (name == "avx512") {
                level = ahcc::SimdLevel::avx512;
            } else if (name != "scalar") {
                throw py::value_error("simd level must be 'scalar', 'avx2' or 'avx512'");
            }
            return ahcc::simd_level_name(ahcc::set_simd_level(level));
        },
        py::arg("name"));
}
