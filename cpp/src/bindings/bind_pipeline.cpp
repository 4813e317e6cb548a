// Bindings of the AHCC pipeline: one call per frame, the GIL released for all of it.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <array>

#include "ahcc/pipeline/pipeline.hpp"
#include "convert.hpp"

namespace py = pybind11;
using ahcc_py::balls_to_array;
using ahcc_py::mat_u8;
using ahcc_py::rects_to_array;

namespace {

using Bound = std::array<int, 3>;

ahcc::HsvRange hsv_range(const Bound& lo, const Bound& hi) {
    ahcc::HsvRange r{};
    for (int c = 0; c < 3; ++c) {
        if (lo[static_cast<size_t>(c)] < 0 || lo[static_cast<size_t>(c)] > 255 || hi[static_cast<size_t>(c)] < 0 ||
            hi[static_cast<size_t>(c)] > 255)
            throw py::value_error("HSV bounds must be in 0..255");
        r.lower[c] = static_cast<uint8_t>(lo[static_cast<size_t>(c)]);
        r.upper[c] = static_cast<uint8_t>(hi[static_cast<size_t>(c)]);
    }
    ahcc::check_hsv_range(r);
    return r;
}

py::object mask_or_none(const cv::Mat& m) {
    if (m.empty()) return py::none();
    py::array_t<uint8_t> out({static_cast<py::ssize_t>(m.rows), static_cast<py::ssize_t>(m.cols)});
    cv::Mat dst(m.rows, m.cols, CV_8UC1, out.mutable_data());
    m.copyTo(dst);
    return std::move(out);
}

}  // namespace

void bind_pipeline(py::module_& m) {
    m.def(
        "detect_balls",
        [](const py::array& frame, const ahcc::Cascade* cascade, bool use_hull, bool use_hsv, bool use_cascade, bool use_hough,
           const Bound& ball_lo, const Bound& ball_hi, const Bound& field_lo, const Bound& field_hi, int margin, int min_radius,
           int max_radius, int min_blob_area, double scale_factor, int min_neighbors, int num_threads, double hough_param1,
           double hough_param2, bool cand_colour, bool cand_not_field, double density, double enlarge, double max_windows,
           bool cand_compact, bool cand_tiles,
           const std::vector<double>& score_weights, double score_bias, double min_score, int max_balls, const py::object& colour_lut,
           bool greedy_groups, int analysis_scale, bool debug, bool one_per_ball, bool mean_box) -> py::tuple {
            const cv::Mat img = mat_u8(frame, "frame", 3);
            ahcc::PipelineParams p;
            p.use_hull = use_hull, p.use_hsv = use_hsv, p.use_cascade = use_cascade, p.use_hough = use_hough;
            p.ball = hsv_range(ball_lo, ball_hi);
            p.field = hsv_range(field_lo, field_hi);
            p.field_params.margin = margin;
            p.min_radius = min_radius, p.max_radius = max_radius, p.min_blob_area = min_blob_area;
            p.scale_factor = scale_factor, p.min_neighbors = min_neighbors, p.num_threads = num_threads;
            p.hough_param1 = hough_param1, p.hough_param2 = hough_param2;
            p.candidates.colour = cand_colour, p.candidates.not_field = cand_not_field;
            p.candidates.density = density, p.candidates.enlarge = enlarge, p.candidates.max_windows = max_windows;
            p.candidates.compact = cand_compact, p.candidates.tiles = cand_tiles;
            p.scorer.weights = score_weights, p.scorer.bias = score_bias;
            p.min_score = min_score, p.max_balls = max_balls, p.greedy_groups = greedy_groups, p.one_per_ball = one_per_ball;
            p.mean_box = mean_box;
            p.analysis_scale = analysis_scale;
            py::array_t<uint8_t, py::array::c_style> lut;
            if (!colour_lut.is_none()) {
                lut = colour_lut.cast<py::array_t<uint8_t, py::array::c_style>>();
                if (lut.ndim() != 1 || lut.shape(0) != ahcc::kColourLutSize) throw py::value_error("colour_lut must hold 32768 cells");
                p.colour_lut = lut.data();
            }
            std::vector<ahcc::BallDetection> dets;
            ahcc::PipelineDebug info;
            {
                py::gil_scoped_release nogil;
                dets = ahcc::detect_balls(img, cascade, p, debug ? &info : nullptr);
            }
            py::array_t<double> out = balls_to_array(dets);
            if (!debug) return py::make_tuple(out, py::none()).cast<py::tuple>();
            py::dict d;
            d["ball_mask"] = mask_or_none(info.ball_mask);
            d["field_mask"] = mask_or_none(info.field_mask);
            d["roi"] = info.roi_is_full ? py::none() : mask_or_none(info.roi);
            d["candidates"] = info.candidates_is_full ? py::none() : mask_or_none(info.candidates);
            py::list bands;
            for (const ahcc::CandidateBand& b : info.bands) bands.append(py::make_tuple(b.min_size, b.max_size, b.step, mask_or_none(b.mask)));
            d["bands"] = bands;
            d["blobs"] = rects_to_array(info.blobs);
            d["raw_windows"] = rects_to_array(info.raw_windows);
            d["windows"] = rects_to_array(info.windows);
            py::array_t<double> feats({static_cast<py::ssize_t>(info.features.size()), static_cast<py::ssize_t>(ahcc::kScoreFeatures)});
            auto fv = feats.mutable_unchecked<2>();
            for (size_t i = 0; i < info.features.size(); ++i)
                for (int k = 0; k < ahcc::kScoreFeatures; ++k) fv(static_cast<py::ssize_t>(i), k) = info.features[i][static_cast<size_t>(k)];
            d["features"] = feats;
            return py::make_tuple(out, d).cast<py::tuple>();
        },
        py::arg("frame"), py::arg("cascade").none(true), py::arg("use_hull"), py::arg("use_hsv"), py::arg("use_cascade"),
        py::arg("use_hough"), py::arg("ball_lower"), py::arg("ball_upper"), py::arg("field_lower"), py::arg("field_upper"),
        py::arg("margin"), py::arg("min_radius"), py::arg("max_radius"), py::arg("min_blob_area"), py::arg("scale_factor"),
        py::arg("min_neighbors"), py::arg("num_threads"), py::arg("hough_param1"), py::arg("hough_param2"),
        py::arg("cand_colour"), py::arg("cand_not_field"), py::arg("density"), py::arg("enlarge"), py::arg("max_windows"),
        py::arg("cand_compact"), py::arg("cand_tiles"), py::arg("score_weights"),
        py::arg("score_bias"), py::arg("min_score"), py::arg("max_balls"), py::arg("colour_lut").none(true),
        py::arg("greedy_groups"), py::arg("analysis_scale"), py::arg("debug"), py::arg("one_per_ball") = true,
        py::arg("mean_box") = false);
    m.def(
        "circle_support",
        [](const py::array& patch, double cx, double cy, double r, double param1) {
            const cv::Mat g = mat_u8(patch, "patch", 1);
            py::gil_scoped_release nogil;
            return ahcc::circle_support(g, cx, cy, r, param1);
        },
        py::arg("patch"), py::arg("cx"), py::arg("cy"), py::arg("r"), py::arg("param1"));
    m.def(
        "candidate_bands",
        [](const py::array& cand, int min_size, int max_size, double density, int window, double scale_factor,
           double max_windows, bool compact) {
            const cv::Mat c = mat_u8(cand, "cand", 1);
            std::vector<ahcc::CandidateBand> bands;
            const ahcc::BandBudget budget{window, scale_factor, max_windows, compact};
            {
                py::gil_scoped_release nogil;
                bands = ahcc::candidate_bands(c, min_size, max_size, density, &budget);
                for (ahcc::CandidateBand& b : bands) {  // the masks at the frame's size, as the Python side reads them
                    b.mask = ahcc::band_frame_mask(b);
                    b.mask_scale = 1;
                }
            }
            py::list out;
            for (const ahcc::CandidateBand& b : bands) out.append(py::make_tuple(b.min_size, b.max_size, b.step, mask_or_none(b.mask)));
            return out;
        },
        py::arg("cand"), py::arg("min_size"), py::arg("max_size"), py::arg("density"), py::arg("window") = 24,
        py::arg("scale_factor") = 1.1, py::arg("max_windows") = 0.0,
        py::arg("compact") = false);
    m.def(
        "band_boxes",
        [](const py::array& mask, int step, int grow) {
            ahcc::CandidateBand b;
            b.mask = mat_u8(mask, "mask", 1);
            if (step < 1) throw py::value_error("step must be >= 1");
            b.step = step;
            return rects_to_array(ahcc::band_boxes(b, grow));
        },
        py::arg("mask"), py::arg("step"), py::arg("grow"));
    m.def(
        "box_tiles",
        [](const py::array& mask, int step, const py::array& box, int tile, int grow) {
            ahcc::CandidateBand b;
            b.mask = mat_u8(mask, "mask", 1);
            if (step < 1) throw py::value_error("step must be >= 1");
            if (tile < 1) throw py::value_error("tile must be >= 1");
            const std::vector<int32_t> r = ahcc_py::to_vector<int32_t>(box, "box");
            if (r.size() != 4) throw py::value_error("box must hold 4 values: x, y, w, h");
            const cv::Rect inside = cv::Rect(r[0], r[1], r[2], r[3]) & cv::Rect(0, 0, b.mask.cols, b.mask.rows);
            if (inside != cv::Rect(r[0], r[1], r[2], r[3]) || inside.empty())
                throw py::value_error("box must be a non-empty rectangle inside the mask");
            b.step = step;
            return rects_to_array(ahcc::box_tiles(b, inside, tile, grow));
        },
        py::arg("mask"), py::arg("step"), py::arg("box"), py::arg("tile"), py::arg("grow"));
}
