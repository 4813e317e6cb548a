// Bindings of the stream layer's C++ side (plan reader, plan detector, tracker), for the tests that
// hold it equal to the Python Detector and Tracker; the C++ ROS node is their real user.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <string>

#include "ahcc/stream/latency.hpp"
#include "ahcc/stream/plan.hpp"
#include "ahcc/stream/tracker.hpp"
#include "convert.hpp"

namespace py = pybind11;
using ahcc_py::balls_to_array;
using ahcc_py::mat_u8;

namespace {

std::unique_ptr<ahcc::PlanDetector> load(const std::string& path) {
    ahcc::Plan plan;
    try {
        plan = ahcc::read_plan(path);
    } catch (const std::runtime_error& e) {
        throw py::value_error(e.what());
    }
    return std::make_unique<ahcc::PlanDetector>(std::move(plan));
}

py::tuple range_tuple(const ahcc::HsvRange& r) {
    return py::make_tuple(py::make_tuple(r.lower[0], r.lower[1], r.lower[2]), py::make_tuple(r.upper[0], r.upper[1], r.upper[2]));
}

}  // namespace

void bind_stream(py::module_& m) {
    py::class_<ahcc::PlanDetector>(m, "PlanDetector")
        .def(py::init(&load), py::arg("path"))
        .def_property_readonly("name", [](const ahcc::PlanDetector& d) { return d.plan().name; })
        .def(
            "detect",
            [](const ahcc::PlanDetector& d, const py::array& frame) {
                const cv::Mat img = mat_u8(frame, "frame", 3);
                std::vector<ahcc::BallDetection> dets;
                {
                    py::gil_scoped_release nogil;
                    dets = d.detect(img);
                }
                return balls_to_array(dets);
            },
            py::arg("frame"))
        .def(
            "field_for",
            [](const ahcc::PlanDetector& d, const py::array& frame) { return range_tuple(d.field_for(mat_u8(frame, "frame", 3))); },
            py::arg("frame"));
    m.def("analysis_scale_for", &ahcc::analysis_scale_for, py::arg("height"), py::arg("width"), py::arg("min_size") = 0);
    py::class_<ahcc::Tracker>(m, "Tracker")
        .def(py::init([](int max_coast, double gate, double max_distance, double radius_ratio, double measurement_std,
                         double accel_std, double init_velocity_std, double radius_alpha) {
                 ahcc::TrackerParams p;
                 p.max_coast = max_coast, p.gate = gate, p.max_distance = max_distance, p.radius_ratio = radius_ratio;
                 p.measurement_std = measurement_std, p.accel_std = accel_std, p.init_velocity_std = init_velocity_std;
                 p.radius_alpha = radius_alpha;
                 return std::make_unique<ahcc::Tracker>(p);
             }),
             py::arg("max_coast"), py::arg("gate"), py::arg("max_distance"), py::arg("radius_ratio"), py::arg("measurement_std"),
             py::arg("accel_std"), py::arg("init_velocity_std"), py::arg("radius_alpha"))
        .def(
            "update",
            [](ahcc::Tracker& t, const py::array_t<double, py::array::c_style | py::array::forcecast>& dets, double dt) {
                if (dets.ndim() != 2 || dets.shape(1) != 3) throw py::value_error("dets must have shape (N, 3): cx, cy, r");
                std::vector<ahcc::BallDetection> v;
                auto a = dets.unchecked<2>();
                for (py::ssize_t i = 0; i < dets.shape(0); ++i) v.push_back({0, 0, 0, 0, a(i, 0), a(i, 1), a(i, 2), 0.0});
                const ahcc::TrackOut o = t.update(v, dt);
                return py::make_tuple(ahcc::track_state_name(o.state), o.x, o.y, o.vx, o.vy, o.r, o.matched, o.hits, o.misses, o.frame);
            },
            py::arg("dets"), py::arg("dt"));
    py::class_<ahcc::LatencyStats>(m, "LatencyStats")
        .def(py::init<>())
        .def("add", &ahcc::LatencyStats::add, py::arg("ms"))
        .def_property_readonly("count", &ahcc::LatencyStats::count)
        .def("percentile", &ahcc::LatencyStats::percentile, py::arg("q"));
}
