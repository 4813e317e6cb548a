// Bindings of the field mask: the hull of an already computed field-colour mask.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <stdexcept>

#include "ahcc/field_mask.hpp"
#include "convert.hpp"

namespace py = pybind11;
using ahcc_py::mat_u8;

void bind_field(py::module_& m) {
    m.def(
        "field_hull",
        [](const py::array& green, int margin, int min_area, double keep_fraction, int open_size, int close_size) {
            const cv::Mat g = mat_u8(green, "green", 1);
            ahcc::FieldMaskParams p;
            p.margin = margin;
            p.min_area = min_area;
            p.keep_fraction = keep_fraction;
            p.open_size = open_size;
            p.close_size = close_size;
            py::array_t<uint8_t> out({static_cast<py::ssize_t>(g.rows), static_cast<py::ssize_t>(g.cols)});
            cv::Mat o(g.rows, g.cols, CV_8UC1, out.mutable_data());
            {
                py::gil_scoped_release nogil;
                ahcc::field_hull(g, o, p);  // std::invalid_argument -> ValueError (pybind11)
            }
            return out;
        },
        py::arg("green"), py::arg("margin"), py::arg("min_area"), py::arg("keep_fraction"), py::arg("open_size"),
        py::arg("close_size"));
}
