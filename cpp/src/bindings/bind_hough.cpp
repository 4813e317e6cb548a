// Bindings of Hough circles: the detector and its edge stage (which the NumPy reference shares).
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include "ahcc/pipeline/hough.hpp"
#include "convert.hpp"

namespace py = pybind11;
using ahcc_py::mat_u8;

void bind_hough(py::module_& m) {
    m.def(
        "hough_circles",
        [](const py::array& gray, double dp, double min_dist, double param1, double param2, int min_radius,
           int max_radius) {
            const cv::Mat g = mat_u8(gray, "gray", 1);
            std::vector<cv::Vec3f> circles;
            {
                py::gil_scoped_release nogil;
                circles = ahcc::hough_circles(g, dp, min_dist, param1, param2, min_radius, max_radius);
            }
            py::array_t<float> out({static_cast<py::ssize_t>(circles.size()), static_cast<py::ssize_t>(3)});
            float* o = out.mutable_data();
            for (size_t i = 0; i < circles.size(); ++i)
                for (int k = 0; k < 3; ++k) o[3 * i + static_cast<size_t>(k)] = circles[i][k];
            return out;
        },
        py::arg("gray"), py::arg("dp"), py::arg("min_dist"), py::arg("param1"), py::arg("param2"), py::arg("min_radius"),
        py::arg("max_radius"));
    m.def(
        "hough_edges",
        [](const py::array& gray, int canny_threshold) {
            const cv::Mat g = mat_u8(gray, "gray", 1);
            const auto H = static_cast<py::ssize_t>(g.rows), W = static_cast<py::ssize_t>(g.cols);
            py::array_t<uint8_t> edges({H, W});
            py::array_t<int16_t> dx({H, W}), dy({H, W});
            cv::Mat e(g.rows, g.cols, CV_8UC1, edges.mutable_data());
            cv::Mat x(g.rows, g.cols, CV_16SC1, dx.mutable_data());
            cv::Mat y(g.rows, g.cols, CV_16SC1, dy.mutable_data());
            {
                py::gil_scoped_release nogil;
                ahcc::hough_edges(g, canny_threshold, e, x, y);
            }
            return py::make_tuple(edges, dx, dy);
        },
        py::arg("gray"), py::arg("canny_threshold"));
    m.def("hough_radius_bins", &ahcc::hough_radius_bins, py::arg("dp"), py::arg("min_radius"), py::arg("max_radius"),
          py::arg("rows"), py::arg("cols"));
}
