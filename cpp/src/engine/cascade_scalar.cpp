// Scalar window kernels: the exact arithmetic of OpenCV's HaarEvaluator / LBPEvaluator.
//
// Float discipline (must not change, or windows flip): a Haar feature is
// float(w0 * float(S0) + w1 * float(S1)) [+ w2 * float(S2)], times the float variance factor;
// stage sums accumulate float leaves in double; a node goes left when value < threshold.
#include <algorithm>
#include <cmath>
#include <vector>

#include "cascade_kernels.hpp"

namespace ahcc {
namespace detail {

Evaluator::Evaluator(const Model& model, int stride_elems, int half_elems) : m(&model), stride(stride_elems), half(half_elems) {
    const int s = stride, hf = half;
    const auto at = [s, hf](int x, int y) { return y * s + (hf > 0 ? (x & 1) * hf + x / 2 : x); };
    if (model.type == FeatureType::haar) {
        haar.resize(static_cast<size_t>(model.num_features));
        for (size_t f = 0; f < haar.size(); ++f) {
            HaarFeature& hf = haar[f];
            hf.tilted = model.tilted[f] != 0;
            for (int r = 0; r < 3; ++r) {
                const int* q = &model.rects[f * 12 + static_cast<size_t>(r) * 4];
                const int x = q[0], y = q[1], w = q[2], h = q[3];
                hf.weight[r] = model.weights[f * 3 + static_cast<size_t>(r)];
                if (hf.tilted) {
                    hf.ofs[r][0] = at(x, y);
                    hf.ofs[r][1] = at(x - h, y + h);
                    hf.ofs[r][2] = at(x + w, y + w);
                    hf.ofs[r][3] = at(x + w - h, y + w + h);
                } else {
                    hf.ofs[r][0] = at(x, y);
                    hf.ofs[r][1] = at(x + w, y);
                    hf.ofs[r][2] = at(x, y + h);
                    hf.ofs[r][3] = at(x + w, y + h);
                }
            }
            hf.third = hf.weight[2] != 0.0f;
        }
        if (model.stumps) {
            // Per stage: the stumps computed in int32, shape by shape, then the others, those of two
            // rectangles before those of three; each kind in the model's order. The float kernels run
            // one loop per kind, with no branch per stump.
            haar_stumps.reserve(model.stump.size());
            stump_layouts.reserve(model.stages.size());
            std::vector<int> shape(model.stump.size());
            std::vector<IntStump> as_int(model.stump.size());
            for (size_t t = 0; t < model.stump.size(); ++t) {
                const Stump& sp = model.stump[t];
                const IntTerms& it = model.int_terms[static_cast<size_t>(sp.feature)];
                shape[t] = it.shape;
                for (int k = 0; k < kIntTerms; ++k) as_int[t].ofs[k] = it.shape >= 0 ? at(it.x[k], it.y[k]) : 0;
                as_int[t].threshold = sp.threshold;
                as_int[t].left = sp.left;
                as_int[t].right = sp.right;
            }
            for (const Stage& st : model.stages) {
                StumpLayout L;
                L.first_int = static_cast<int>(int_stumps.size());
                for (int i = 0; i < kIntShapes; ++i)
                    for (int t = st.first_tree; t < st.first_tree + st.ntrees; ++t)
                        if (shape[static_cast<size_t>(t)] == i) {
                            int_stumps.push_back(as_int[static_cast<size_t>(t)]);
                            ++L.int_count[i];
                        }
                L.first_generic = static_cast<int>(haar_stumps.size());
                for (const bool third : {false, true}) {
                    for (int t = st.first_tree; t < st.first_tree + st.ntrees; ++t) {
                        const Stump& sp = model.stump[static_cast<size_t>(t)];
                        const HaarFeature& f = haar[static_cast<size_t>(sp.feature)];
                        if (shape[static_cast<size_t>(t)] >= 0 || f.third != third) continue;
                        HaarStump r{};
                        std::copy(&f.ofs[0][0], &f.ofs[0][0] + 12, &r.ofs[0][0]);
                        std::copy(f.weight, f.weight + 3, r.weight);
                        r.threshold = sp.threshold;
                        r.left = sp.left;
                        r.right = sp.right;
                        r.tilted = f.tilted;
                        haar_stumps.push_back(r);
                        ++(third ? L.three : L.two);
                    }
                }
                stump_layouts.push_back(L);
            }
        }
        const int W = model.W, H = model.H;
        norm_ofs[0] = at(1, 1);
        norm_ofs[1] = at(W - 1, 1);
        norm_ofs[2] = at(1, H - 1);
        norm_ofs[3] = at(W - 1, H - 1);
        area = static_cast<double>((W - 2) * (H - 2));
    } else {
        lbp.resize(static_cast<size_t>(model.num_features));
        for (size_t f = 0; f < lbp.size(); ++f) {
            const int* q = &model.rects[f * 4];
            for (int j = 0; j < 4; ++j)
                for (int i = 0; i < 4; ++i) lbp[f].ofs[j * 4 + i] = at(q[0] + i * q[2], q[1] + j * q[3]);
        }
    }
}

namespace {

inline int rect_sum(const int32_t* p, const int* o) { return p[o[0]] - p[o[1]] - p[o[2]] + p[o[3]]; }

inline float haar_value(const HaarFeature& f, const LevelBuffers& b, long base, float vnf) {
    const int32_t* p = (f.tilted ? b.tilted : b.sum) + base;
    float v = f.weight[0] * static_cast<float>(rect_sum(p, f.ofs[0])) + f.weight[1] * static_cast<float>(rect_sum(p, f.ofs[1]));
    if (f.third) v += f.weight[2] * static_cast<float>(rect_sum(p, f.ofs[2]));
    return v * vnf;
}

inline int lbp_code(const LbpFeature& f, const int32_t* p) {
    const int* o = f.ofs;
    const auto cell = [p, o](int a, int b, int c, int d) { return p[o[a]] - p[o[b]] - p[o[c]] + p[o[d]]; };
    const int c = cell(5, 6, 9, 10);
    return (cell(0, 1, 4, 5) >= c ? 128 : 0) | (cell(1, 2, 5, 6) >= c ? 64 : 0) | (cell(2, 3, 6, 7) >= c ? 32 : 0) |
           (cell(6, 7, 10, 11) >= c ? 16 : 0) | (cell(10, 11, 14, 15) >= c ? 8 : 0) | (cell(9, 10, 13, 14) >= c ? 4 : 0) |
           (cell(8, 9, 12, 13) >= c ? 2 : 0) | (cell(4, 5, 8, 9) >= c ? 1 : 0);
}

inline bool subset_has(const int32_t* subset, int code) {
    return (static_cast<uint32_t>(subset[code >> 5]) >> (code & 31)) & 1u;
}

// Variance rule of OpenCV's HaarEvaluator::setWindow, in its double/float arithmetic.
inline bool variance_ok(const Evaluator& e, const LevelBuffers& b, long base, float& vnf) {
    const int32_t* s = b.sum + base;
    const uint32_t* q = b.sqsum + base;
    const int* o = e.norm_ofs;
    const int valsum = s[o[0]] - s[o[1]] - s[o[2]] + s[o[3]];
    const uint32_t valsq = q[o[0]] - q[o[1]] - q[o[2]] + q[o[3]];
    double nf = e.area * static_cast<double>(valsq) - static_cast<double>(valsum) * static_cast<double>(valsum);
    if (nf > 0.0) {
        nf = std::sqrt(nf);
        vnf = static_cast<float>(1.0 / nf);
        return e.area * static_cast<double>(vnf) < 0.1;
    }
    vnf = 1.0f;
    return false;
}

inline double stage_sum(const Evaluator& e, const Stage& st, const LevelBuffers& b, long base, float vnf) {
    const Model& m = *e.m;
    double sum = 0.0;
    if (m.stumps) {
        const Stump* sp = &m.stump[static_cast<size_t>(st.first_tree)];
        if (m.type == FeatureType::haar) {
            for (int t = 0; t < st.ntrees; ++t) {
                const float v = haar_value(e.haar[static_cast<size_t>(sp[t].feature)], b, base, vnf);
                sum += v < sp[t].threshold ? sp[t].left : sp[t].right;
            }
        } else {
            for (int t = 0; t < st.ntrees; ++t) {
                const int c = lbp_code(e.lbp[static_cast<size_t>(sp[t].feature)], b.sum + base);
                sum += subset_has(sp[t].subset, c) ? sp[t].left : sp[t].right;
            }
        }
        return sum;
    }
    for (int t = st.first_tree; t < st.first_tree + st.ntrees; ++t) {
        const Tree& tr = m.trees[static_cast<size_t>(t)];
        const Node* nodes = &m.nodes[static_cast<size_t>(tr.first_node)];
        int idx = 0;
        do {
            const Node& nd = nodes[idx];
            bool left;
            if (m.type == FeatureType::haar) {
                left = haar_value(e.haar[static_cast<size_t>(nd.feature)], b, base, vnf) < nd.threshold;
            } else {
                left = subset_has(nd.subset, lbp_code(e.lbp[static_cast<size_t>(nd.feature)], b.sum + base));
            }
            idx = left ? nd.left : nd.right;
        } while (idx > 0);
        sum += m.leaves[static_cast<size_t>(tr.first_leaf - idx)];
    }
    return sum;
}

}  // namespace

void first_stage_scalar(const Evaluator& e, const LevelBuffers& b, long base, int step, int n, int8_t* res, float* vnf) {
    const Stage& st0 = e.m->stages[0];
    for (int i = 0; i < n; ++i) {
        const long at = base + static_cast<long>(i) * step;
        float f = 1.0f;
        if (e.m->type == FeatureType::haar && !variance_ok(e, b, at, f)) {
            res[i] = -1;
            vnf[i] = f;
            continue;
        }
        vnf[i] = f;
        res[i] = stage_sum(e, st0, b, at, f) < st0.threshold ? 0 : 1;
    }
}

bool stages_from(const Evaluator& e, const LevelBuffers& b, long base, float vnf, size_t first) {
    const std::vector<Stage>& stages = e.m->stages;
    for (size_t s = first; s < stages.size(); ++s) {
        if (stage_sum(e, stages[s], b, base, vnf) < stages[s].threshold) return false;
    }
    return true;
}

void deep_scalar(const Evaluator& e, const LevelBuffers& b, long base, int step, int n, uint8_t* flags, const float* vnf) {
    for (int i = 0; i < n; ++i) {
        if (flags[i]) flags[i] = stages_from(e, b, base + static_cast<long>(i) * step, vnf[i], 1) ? 1 : 0;
    }
}

}  // namespace detail
}  // namespace ahcc
