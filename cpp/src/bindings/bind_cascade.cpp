// Bindings of the cascade engine and rectangle grouping.
#include <opencv2/imgproc.hpp>

#include "ahcc/engine/cascade.hpp"
#include "ahcc/engine/group_rectangles.hpp"
#include "convert.hpp"

namespace py = pybind11;
using ahcc_py::mat_u8;
using ahcc_py::rects_to_array;
using ahcc_py::to_vector;

namespace {

ahcc::DetectParams detect_params(double scale_factor, int min_neighbors, int min_w, int min_h, int max_w, int max_h, int num_threads) {
    ahcc::DetectParams p;
    p.scale_factor = scale_factor;
    p.min_neighbors = min_neighbors;
    p.min_size = cv::Size(min_w, min_h);
    p.max_size = cv::Size(max_w, max_h);
    p.num_threads = num_threads;
    return p;
}

std::unique_ptr<ahcc::Cascade> make_cascade(const std::string& feature_type, int width, int height, const py::array& stage_thresholds,
                                            const py::array& stage_tree_counts, const py::array& tree_node_counts,
                                            const py::array& node_left, const py::array& node_right, const py::array& node_feature,
                                            const py::array& node_threshold, const py::array& node_subset, const py::array& leaf_values,
                                            const py::array& rects, const py::array& weights, const py::array& tilted) {
    ahcc::CascadeData d;
    if (feature_type == "HAAR") {
        d.feature_type = ahcc::FeatureType::haar;
    } else if (feature_type == "LBP") {
        d.feature_type = ahcc::FeatureType::lbp;
    } else {
        throw py::value_error("feature_type must be 'HAAR' or 'LBP'");
    }
    d.window_width = width;
    d.window_height = height;
    d.stage_thresholds = to_vector<float>(stage_thresholds, "stage_thresholds");
    d.stage_tree_counts = to_vector<int32_t>(stage_tree_counts, "stage_tree_counts");
    d.tree_node_counts = to_vector<int32_t>(tree_node_counts, "tree_node_counts");
    d.node_left = to_vector<int32_t>(node_left, "node_left");
    d.node_right = to_vector<int32_t>(node_right, "node_right");
    d.node_feature = to_vector<int32_t>(node_feature, "node_feature");
    d.node_threshold = to_vector<float>(node_threshold, "node_threshold");
    d.node_subset = to_vector<int32_t>(node_subset, "node_subset");
    d.leaf_values = to_vector<float>(leaf_values, "leaf_values");
    d.rects = to_vector<int32_t>(rects, "rects");
    d.weights = to_vector<float>(weights, "weights");
    auto tv = to_vector<bool>(tilted, "tilted");
    d.tilted.assign(tv.begin(), tv.end());
    return std::make_unique<ahcc::Cascade>(std::move(d));
}

}  // namespace

void bind_cascade(py::module_& m) {
    py::class_<ahcc::Cascade>(m, "Cascade")
        .def(py::init(&make_cascade), py::arg("feature_type"), py::arg("width"), py::arg("height"), py::arg("stage_thresholds"),
             py::arg("stage_tree_counts"), py::arg("tree_node_counts"), py::arg("node_left"), py::arg("node_right"),
             py::arg("node_feature"), py::arg("node_threshold"), py::arg("node_subset"), py::arg("leaf_values"), py::arg("rects"),
             py::arg("weights"), py::arg("tilted"))
        .def_property_readonly("window_size",
                               [](const ahcc::Cascade& c) { return py::make_tuple(c.window_size().width, c.window_size().height); })
        .def_property_readonly("num_stages", &ahcc::Cascade::num_stages)
        .def(
            "detect_in_regions",
            [](const ahcc::Cascade& c, const py::array& gray, double scale_factor, int min_neighbors, int min_w, int min_h, int max_w,
               int max_h, const py::array& regions, int num_threads) {
                const cv::Mat g = mat_u8(gray, "gray", 1);
                const std::vector<int32_t> r = to_vector<int32_t>(regions, "regions");
                if (r.size() % 8) throw py::value_error("regions must have 8 columns: x, y, w, h, min_w, min_h, max_w, max_h");
                std::vector<ahcc::SizedRegion> rs;
                for (size_t i = 0; i < r.size(); i += 8)
                    rs.push_back({cv::Rect(r[i], r[i + 1], r[i + 2], r[i + 3]), cv::Size(r[i + 4], r[i + 5]), cv::Size(r[i + 6], r[i + 7])});
                const ahcc::DetectParams p = detect_params(scale_factor, min_neighbors, min_w, min_h, max_w, max_h, num_threads);
                std::vector<cv::Rect> rects;
                {
                    py::gil_scoped_release nogil;
                    rects = c.detect_in_regions(g, p, rs);
                }
                return rects_to_array(rects);
            },
            py::arg("gray"), py::arg("scale_factor"), py::arg("min_neighbors"), py::arg("min_w"), py::arg("min_h"), py::arg("max_w"),
            py::arg("max_h"), py::arg("regions"), py::arg("num_threads"))
        .def(
            "detect",
            [](const ahcc::Cascade& c, const py::array& image, double scale_factor, int min_neighbors, int min_w, int min_h, int max_w,
               int max_h, const py::object& mask, int num_threads, bool with_stats) {
                const bool color = image.ndim() == 3;
                const cv::Mat src = mat_u8(image, "image", color ? 3 : 1);
                cv::Mat mk;
                if (!mask.is_none()) mk = mat_u8(mask.cast<py::array>(), "mask", 1);
                const ahcc::DetectParams p = detect_params(scale_factor, min_neighbors, min_w, min_h, max_w, max_h, num_threads);
                std::vector<cv::Rect> rects;
                ahcc::DetectStats st;
                {
                    py::gil_scoped_release nogil;
                    cv::Mat gray = src;
                    if (color) cv::cvtColor(src, gray, cv::COLOR_BGR2GRAY);
                    rects = c.detect_multi_scale(gray, p, mk, &st);
                }
                py::array_t<int32_t> out = rects_to_array(rects);
                if (!with_stats) return py::object(out);
                py::dict d;
                d["levels"] = st.levels;
                d["pixels"] = st.pixels;
                d["windows"] = st.windows;
                d["deep_windows"] = st.deep_windows;
                d["pyramid_seconds"] = st.pyramid_seconds;
                return py::object(py::make_tuple(out, d));
            },
            py::arg("image"), py::arg("scale_factor"), py::arg("min_neighbors"), py::arg("min_w"), py::arg("min_h"), py::arg("max_w"),
            py::arg("max_h"), py::arg("mask"), py::arg("num_threads"), py::arg("with_stats") = false);

    m.def(
        "group_rectangles",
        [](const py::array& rects, int min_neighbors, double eps) {
            if (!py::isinstance<py::array_t<int32_t>>(rects) || rects.ndim() != 2 || (rects.shape(0) > 0 && rects.shape(1) != 4))
                throw py::value_error("rects must be an int32 array of shape (N, 4)");
            std::vector<int32_t> v = to_vector<int32_t>(rects, "rects");
            std::vector<cv::Rect> r(v.size() / 4);
            for (size_t i = 0; i < r.size(); ++i) r[i] = cv::Rect(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]);
            {
                py::gil_scoped_release nogil;
                ahcc::group_rectangles(r, min_neighbors, eps);
            }
            return rects_to_array(r);
        },
        py::arg("rects"), py::arg("min_neighbors"), py::arg("eps"));
    m.def(
        "group_greedy",
        [](const py::array& rects, int min_neighbors, double eps) {
            if (!py::isinstance<py::array_t<int32_t>>(rects) || rects.ndim() != 2 || (rects.shape(0) > 0 && rects.shape(1) != 4))
                throw py::value_error("rects must be an int32 array of shape (N, 4)");
            std::vector<int32_t> v = to_vector<int32_t>(rects, "rects");
            std::vector<cv::Rect> r(v.size() / 4);
            for (size_t i = 0; i < r.size(); ++i) r[i] = cv::Rect(v[4 * i], v[4 * i + 1], v[4 * i + 2], v[4 * i + 3]);
            std::vector<cv::Rect> out;
            std::vector<int> counts;
            {
                py::gil_scoped_release nogil;
                out = ahcc::group_greedy(r, min_neighbors, eps, counts);
            }
            py::array_t<int64_t> c(static_cast<py::ssize_t>(counts.size()));
            for (size_t i = 0; i < counts.size(); ++i) c.mutable_at(static_cast<py::ssize_t>(i)) = counts[i];
            return py::make_tuple(rects_to_array(out), c);
        },
        py::arg("rects"), py::arg("min_neighbors"), py::arg("eps"));
}
