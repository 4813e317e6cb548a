// Bindings of the field mask (the hull of an already computed field-colour mask) and of the mask
// kernels under it: row-span morphology and run labelling.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <stdexcept>

#include "ahcc/pipeline/field_mask.hpp"
#include "ahcc/pipeline/morphology.hpp"
#include "ahcc/pipeline/run_labels.hpp"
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

    m.def(
        "morph_binary",
        [](const py::array& src, const py::array& kernel, bool dilate) {
            const cv::Mat s = mat_u8(src, "src", 1), k = mat_u8(kernel, "kernel", 1);
            if (s.empty() || k.empty()) throw std::invalid_argument("src and kernel must not be empty");
            py::array_t<uint8_t> out({static_cast<py::ssize_t>(s.rows), static_cast<py::ssize_t>(s.cols)});
            cv::Mat o;
            {
                py::gil_scoped_release nogil;
                ahcc::morph_binary(s, o, k, dilate);
                o.copyTo(cv::Mat(s.rows, s.cols, CV_8UC1, out.mutable_data()));
            }
            return out;
        },
        py::arg("src"), py::arg("kernel"), py::arg("dilate"));
    m.def(
        "turf_hue",
        [](const py::array& frame) {
            const cv::Mat f = mat_u8(frame, "frame", 3);
            py::gil_scoped_release nogil;
            return ahcc::turf_hue(f);
        },
        py::arg("frame"));
    m.def(
        "run_labels",
        [](const py::array& mask) {
            const cv::Mat g = mat_u8(mask, "mask", 1);
            std::vector<ahcc::Run> runs;
            std::vector<ahcc::Component> comps;
            {
                py::gil_scoped_release nogil;
                ahcc::run_labels(g, runs, comps);
            }
            py::array_t<int32_t> r({static_cast<py::ssize_t>(runs.size()), py::ssize_t{4}});
            auto rv = r.mutable_unchecked<2>();
            for (size_t i = 0; i < runs.size(); ++i) {
                const auto k = static_cast<py::ssize_t>(i);
                rv(k, 0) = runs[i].y, rv(k, 1) = runs[i].x0, rv(k, 2) = runs[i].x1, rv(k, 3) = runs[i].label;
            }
            py::array_t<int64_t> c({static_cast<py::ssize_t>(comps.size()), py::ssize_t{5}});
            auto cv_ = c.mutable_unchecked<2>();
            for (size_t i = 0; i < comps.size(); ++i) {
                const auto k = static_cast<py::ssize_t>(i);
                cv_(k, 0) = comps[i].x0, cv_(k, 1) = comps[i].y0, cv_(k, 2) = comps[i].x1 - comps[i].x0 + 1;
                cv_(k, 3) = comps[i].y1 - comps[i].y0 + 1, cv_(k, 4) = comps[i].area;
            }
            return py::make_tuple(r, c);
        },
        py::arg("mask"));
}
