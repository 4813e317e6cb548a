// Bindings of the cascade trainer: array conversion, GIL release, nothing else.
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <stdexcept>
#include <tuple>

#include "ahcc/train/train.hpp"
#include "convert.hpp"

namespace py = pybind11;

namespace {

using FeatureArrays = std::tuple<py::array_t<int32_t>, py::array_t<float>, py::array_t<bool>>;
using TreeTuple = std::tuple<std::vector<int>, std::vector<int>, std::vector<int>, std::vector<float>,
                             std::vector<std::array<int32_t, 8>>, std::vector<float>>;
using StageTuple = std::tuple<float, std::vector<TreeTuple>>;

FeatureArrays to_arrays(const std::vector<ahcc::TrainFeature>& fs) {
    const auto F = static_cast<py::ssize_t>(fs.size());
    py::array_t<int32_t> rects({F, py::ssize_t(3), py::ssize_t(4)});
    py::array_t<float> weights({F, py::ssize_t(3)});
    py::array_t<bool> tilted(F);
    auto r = rects.mutable_unchecked<3>();
    auto w = weights.mutable_unchecked<2>();
    auto t = tilted.mutable_unchecked<1>();
    for (py::ssize_t i = 0; i < F; ++i) {
        const auto& f = fs[static_cast<size_t>(i)];
        for (py::ssize_t k = 0; k < 3; ++k) {
            for (py::ssize_t c = 0; c < 4; ++c) r(i, k, c) = f.rect[static_cast<size_t>(k)][static_cast<size_t>(c)];
            w(i, k) = f.weight[static_cast<size_t>(k)];
        }
        t(i) = f.tilted;
    }
    return {rects, weights, tilted};
}

std::vector<ahcc::TrainFeature> from_arrays(const py::array& rects, const py::array& weights, const py::array& tilted) {
    const auto r = ahcc_py::to_vector<int32_t>(rects, "rects");
    const auto w = ahcc_py::to_vector<float>(weights, "weights");
    const auto t = ahcc_py::to_vector<bool>(tilted, "tilted");
    const size_t F = t.size();
    if (r.size() != F * 12 || w.size() != F * 3) throw py::value_error("rects, weights and tilted disagree in length");
    std::vector<ahcc::TrainFeature> out(F);
    for (size_t i = 0; i < F; ++i) {
        for (size_t k = 0; k < 3; ++k) {
            for (size_t c = 0; c < 4; ++c) out[i].rect[k][c] = r[i * 12 + k * 4 + c];
            out[i].weight[k] = w[i * 3 + k];
        }
        out[i].tilted = t[i];
    }
    return out;
}

// (N, H, W) uint8 C-contiguous samples.
const uint8_t* samples_ptr(const py::array& a, int& n, int& h, int& w) {
    if (!py::isinstance<py::array_t<uint8_t>>(a) || a.itemsize() != 1) throw py::type_error("samples must be a uint8 array");
    if (a.ndim() != 3) throw py::value_error("samples must have shape (N, H, W)");
    if (!(a.flags() & py::array::c_style)) throw py::value_error("samples must be C-contiguous");
    n = static_cast<int>(a.shape(0));
    h = static_cast<int>(a.shape(1));
    w = static_cast<int>(a.shape(2));
    return static_cast<const uint8_t*>(a.data());
}

bool any_tilted(const std::vector<ahcc::TrainFeature>& fs) {
    for (const auto& f : fs)
        if (f.tilted) return true;
    return false;
}

StageTuple stage_to_tuple(const ahcc::TrainStage& st) {
    std::vector<TreeTuple> trees;
    for (const auto& t : st.trees) trees.emplace_back(t.left, t.right, t.feature, t.threshold, t.subset, t.leaves);
    return {st.threshold, trees};
}

ahcc::TrainStage tuple_to_stage(const StageTuple& s) {
    ahcc::TrainStage st;
    st.threshold = std::get<0>(s);
    for (const auto& t : std::get<1>(s)) {
        ahcc::TrainTree tr;
        std::tie(tr.left, tr.right, tr.feature, tr.threshold, tr.subset, tr.leaves) = t;
        st.trees.push_back(std::move(tr));
    }
    return st;
}

using NegTuple = std::tuple<int64_t, int64_t, int, int, int, int, int, int, float>;

}  // namespace

void bind_train(py::module_& m) {
    m.def("haar_features", [](int w, int h, int mode) {
        if (mode < 0 || mode > 2) throw py::value_error("mode must be 0 (BASIC), 1 (CORE) or 2 (ALL)");
        return to_arrays(ahcc::haar_features(w, h, static_cast<ahcc::HaarMode>(mode)));
    });
    m.def("lbp_features", [](int w, int h) { return to_arrays(ahcc::lbp_features(w, h)); });
    m.def(
        "feature_values",
        [](const py::array& samples, const py::array& rects, const py::array& weights, const py::array& tilted, bool lbp,
           int threads) {
            int n, h, w;
            const uint8_t* p = samples_ptr(samples, n, h, w);
            const auto fs = from_arrays(rects, weights, tilted);
            py::array_t<float> out({static_cast<py::ssize_t>(fs.size()), static_cast<py::ssize_t>(n)});
            float* o = out.mutable_data();
            {
                py::gil_scoped_release nogil;
                const ahcc::TrainSamples s(p, n, w, h, lbp, any_tilted(fs));
                ahcc::train_feature_values(fs, s, o, threads);
            }
            return out;
        },
        py::arg("samples"), py::arg("rects"), py::arg("weights"), py::arg("tilted"), py::arg("lbp"), py::arg("threads"));
    m.def(
        "best_split",
        [](const py::array& samples, const py::array& rects, const py::array& weights, const py::array& tilted, bool lbp,
           const py::array& y, const py::array& sw, int threads) {
            int n, h, w;
            const uint8_t* p = samples_ptr(samples, n, h, w);
            const auto fs = from_arrays(rects, weights, tilted);
            const auto yy = ahcc_py::to_vector<float>(y, "y");
            const auto ww = ahcc_py::to_vector<double>(sw, "w");
            if (yy.size() != static_cast<size_t>(n) || ww.size() != static_cast<size_t>(n))
                throw py::value_error("y and w must have one value per sample");
            ahcc::TrainSplit r;
            {
                py::gil_scoped_release nogil;
                const ahcc::TrainSamples s(p, n, w, h, lbp, any_tilted(fs));
                r = ahcc::train_best_split(fs, s, yy.data(), ww.data(), threads);
            }
            return std::make_tuple(r.feature, r.threshold, r.score, r.left, r.right);
        },
        py::arg("samples"), py::arg("rects"), py::arg("weights"), py::arg("tilted"), py::arg("lbp"), py::arg("y"),
        py::arg("w"), py::arg("threads"));

    py::class_<ahcc::CascadeTrainer>(m, "CascadeTrainer")
        .def(py::init([](const py::array& rects, const py::array& weights, const py::array& tilted, bool lbp, int width,
                         int height, int boost, double min_hit_rate, double max_false_alarm, double weight_trim_rate,
                         int max_depth, int max_weak, int threads) {
                 if (boost < 0 || boost > 2) throw py::value_error("boost must be 0 (GAB), 1 (DAB) or 2 (RAB)");
                 ahcc::BoostParams p;
                 p.boost = static_cast<ahcc::BoostType>(boost);
                 p.min_hit_rate = min_hit_rate;
                 p.max_false_alarm = max_false_alarm;
                 p.weight_trim_rate = weight_trim_rate;
                 p.max_depth = max_depth;
                 p.max_weak = max_weak;
                 return new ahcc::CascadeTrainer(from_arrays(rects, weights, tilted), lbp, width, height, p, threads);
             }),
             py::arg("rects"), py::arg("weights"), py::arg("tilted"), py::arg("lbp"), py::arg("width"), py::arg("height"),
             py::arg("boost"), py::arg("min_hit_rate"), py::arg("max_false_alarm"), py::arg("weight_trim_rate"),
             py::arg("max_depth"), py::arg("max_weak"), py::arg("threads"))
        .def("add_stage", [](ahcc::CascadeTrainer& t, const StageTuple& s) { t.add_stage(tuple_to_stage(s)); })
        .def("stages",
             [](const ahcc::CascadeTrainer& t) {
                 std::vector<StageTuple> out;
                 for (const auto& s : t.stages()) out.push_back(stage_to_tuple(s));
                 return out;
             })
        .def("passes",
             [](const ahcc::CascadeTrainer& t, const py::array& samples) {
                 int n, h, w;
                 const uint8_t* p = samples_ptr(samples, n, h, w);
                 if (h != t.height() || w != t.width()) throw py::value_error("samples must have the trainer's window size");
                 std::vector<uint8_t> r;
                 {
                     py::gil_scoped_release nogil;
                     r = t.passes(p, n);
                 }
                 py::array_t<bool> out(static_cast<py::ssize_t>(r.size()));
                 for (size_t i = 0; i < r.size(); ++i) out.mutable_data()[i] = r[i] != 0;
                 return out;
             })
        .def("set_backgrounds",
             [](ahcc::CascadeTrainer& t, const std::vector<py::array>& images) {
                 std::vector<cv::Mat> mats;
                 for (const auto& a : images) mats.push_back(ahcc_py::mat_u8(a, "background image", 1));
                 t.set_backgrounds(mats);
             })
        .def("neg_state",
             [](const ahcc::CascadeTrainer& t) {
                 const auto s = t.neg_state();
                 return NegTuple{s.image, s.round, s.offset_x, s.offset_y, s.point_x, s.point_y, s.level_w, s.level_h, s.scale};
             })
        .def("set_neg_state",
             [](ahcc::CascadeTrainer& t, const NegTuple& v) {
                 ahcc::NegReaderState s;
                 std::tie(s.image, s.round, s.offset_x, s.offset_y, s.point_x, s.point_y, s.level_w, s.level_h, s.scale) = v;
                 t.set_neg_state(s);
             })
        .def("mine",
             [](ahcc::CascadeTrainer& t, int count, double min_acceptance) {
                 const int width = t.width(), height = t.height();
                 std::vector<uint8_t> buf;
                 int64_t consumed = 0;
                 int got;
                 {
                     py::gil_scoped_release nogil;
                     got = t.mine(count, min_acceptance, buf, consumed);
                 }
                 py::array_t<uint8_t> out({static_cast<py::ssize_t>(got), static_cast<py::ssize_t>(height), static_cast<py::ssize_t>(width)});
                 std::copy(buf.begin(), buf.end(), out.mutable_data());
                 return std::make_tuple(out, consumed);
             })
        .def("train_stage", [](ahcc::CascadeTrainer& t, const py::array& pos, const py::array& neg, const py::object& progress) {
            int np_, nn, h, w, h2, w2;
            const uint8_t* pp = samples_ptr(pos, np_, h, w);
            const uint8_t* pn = samples_ptr(neg, nn, h2, w2);
            if (h != t.height() || w != t.width() || h2 != t.height() || w2 != t.width())
                throw py::value_error("positives and negatives must have the trainer's window size");
            ahcc::StageProgress cb;
            if (!progress.is_none()) {
                cb = [progress](int k, double hr, double fa) {
                    py::gil_scoped_acquire gil;
                    progress(k, hr, fa);
                };
            }
            double hr = 0, fa = 0;
            ahcc::TrainStage st;
            {
                py::gil_scoped_release nogil;
                st = t.train_stage(pp, np_, pn, nn, cb, hr, fa);
            }
            return std::make_tuple(stage_to_tuple(st), hr, fa);
        });
}
