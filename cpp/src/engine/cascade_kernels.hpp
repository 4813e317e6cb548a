#pragma once
// Private to the cascade engine: the prepared model and the per-ISA window kernels.
//
// Invariants every kernel relies on (checked when the model is prepared):
//  * feature, node, leaf and stage indices are in range; tree children point forward;
//  * every rectangle corner lies inside the (W+1) x (H+1) integral of the window, so for a window
//    whose origin is at offset `base` of a level buffer with `stride`, all reads stay inside
//    [base, base + H*stride + W];
//  * the squared-sum integral wraps modulo 2^32; window sums read as unsigned are exact.

#include <cstdint>
#include <vector>

#include "ahcc/engine/cascade.hpp"

namespace ahcc {
namespace detail {

constexpr float kStageEps = 1e-5f;  // OpenCV subtracts this from every stage threshold
constexpr int kLbpWords = 8;

struct HaarFeature {       // offsets relative to the window origin in a buffer of the evaluator's stride
    int ofs[3][4];
    float weight[3];
    bool tilted;
    bool third;            // weight[2] != 0
};

struct LbpFeature {
    int ofs[16];           // the 4 x 4 grid of cell corners, row-major
};

struct Stump {             // a one-node tree with its two leaves
    int feature;
    float threshold;
    float left, right;
    int32_t subset[kLbpWords];  // LBP only
};

struct Node {
    int left, right, feature;
    float threshold;
    int32_t subset[kLbpWords];  // LBP only
};

struct Tree {
    int first_node, first_leaf;
    int num_nodes;
};

// A stump with its Haar feature, in one record for the vector kernels (one read per weak classifier;
// whether the feature has a third rectangle is where the record lies, Evaluator::haar_stumps).
struct HaarStump {
    int ofs[3][4];
    float weight[3];
    float threshold, left, right;
    bool tilted;
};

// A stump whose feature the vector kernels compute in int32 (Evaluator::int_stumps): where a Haar
// feature's weights are integers and every rectangle sum times its weight, and their total, stays
// below 2^24 in magnitude, each float operation of w0 * float(S0) + w1 * float(S1) [+ w2 * float(S2)]
// is exact, so the feature's value before normalisation is the integer sum_k c_k I(o_k) over its
// distinct rectangle corners (shared corners merged). Its terms are stored by |c_k| (1, 2, 3, 4) and
// sign, positive first: IntShape gives how many of each, so a kernel per shape reads each distinct
// corner once and multiplies by shifts. Not for tilted features.
struct IntShape {
    int pos[4], neg[4];    // terms with c_k = +(i + 1) and -(i + 1)
};
constexpr int kIntShapes = 4;
constexpr IntShape kIntShape[kIntShapes] = {
    {{2, 1, 0, 0}, {2, 1, 0, 0}},  // two rectangles, weights -1 and 2, two corners shared (x2, y2)
    {{2, 0, 2, 0}, {2, 0, 2, 0}},  // two rectangles, weights -1 and 3, none shared (x3, y3)
    {{2, 2, 0, 0}, {2, 2, 0, 0}},  // two rectangles, weights -1 and 2, none shared (x4, y4)
    {{4, 0, 0, 1}, {0, 4, 0, 0}},  // three rectangles, weights -1, 2 and 2 on a 3 x 3 grid (x2_y2)
};
constexpr int kIntTerms = 9;

// A feature's int32 terms in window coordinates (Model::int_terms): shape -1 where it has none.
struct IntTerms {
    int shape = -1;
    int x[kIntTerms] = {}, y[kIntTerms] = {};
};

struct IntStump {
    int ofs[kIntTerms];
    float threshold, left, right;
};

// One stage's stumps as the float kernels read them: int_count[i] stumps of shape i from int_stumps
// (shape by shape, from first_int), then from haar_stumps (from first_generic) `two` stumps of two
// rectangles and `three` of three. Each kind keeps the model's order.
struct StumpLayout {
    int first_int = 0;
    int int_count[kIntShapes] = {0, 0, 0, 0};
    int first_generic = 0;
    int two = 0, three = 0;
};

// Trees of at most this many nodes have a vector kernel (all nodes evaluated for eight windows).
constexpr int kMaxVectorTreeNodes = 32;

struct Stage {
    int first_tree, ntrees;
    float threshold;       // file threshold - kStageEps, in float as OpenCV computes it
    // For the vector stump kernels, which sum a stage's leaves in float: where that float sum is
    // below `sure_below` the double sum is below `threshold`, and where it is above `sure_above` it is
    // not, whatever the rounding of either sum (see sure_bounds in cascade.cpp); in between, and for
    // every stage with `float_sum` false, the kernels sum again in double. Not read by the scalar kernels.
    bool float_sum = false;
    float sure_below = 0.0f, sure_above = 0.0f;
};

struct Model {
    FeatureType type = FeatureType::haar;
    int W = 0, H = 0;
    bool stumps = true;    // every tree has exactly one node
    int max_tree_nodes = 0;
    bool has_tilted = false;
    std::vector<Stage> stages;
    std::vector<Tree> trees;
    std::vector<Stump> stump;  // per tree, when `stumps`
    std::vector<Node> nodes;
    std::vector<float> leaves;
    std::vector<int> rects;    // as CascadeData
    std::vector<float> weights;
    std::vector<uint8_t> tilted;
    std::vector<IntTerms> int_terms;  // per Haar feature
    int num_features = 0;
};

// A model's features placed in buffers of one row stride. With `half` > 0 the buffers hold each row
// split by column parity: column x at x / 2 when x is even, at half + x / 2 when odd (the layout of
// the levels scanned at step 2, where eight windows two columns apart then read eight neighbouring
// elements; a window's origin column must be even).
struct Evaluator {
    const Model* m = nullptr;
    int stride = 0;
    int half = 0;
    std::vector<HaarFeature> haar;
    // The stumps of a Haar stump model for the float sums, stage by stage (stump_layouts[s] says where
    // stage s's are): those whose features are computed in int32, then the others. Only the float sums
    // read them; the double sums keep the model's order.
    std::vector<IntStump> int_stumps;
    std::vector<HaarStump> haar_stumps;
    std::vector<StumpLayout> stump_layouts;
    std::vector<LbpFeature> lbp;
    int norm_ofs[4] = {0, 0, 0, 0};   // inner window (1, 1, W-2, H-2)
    double area = 0;

    Evaluator(const Model& model, int stride_elems, int half_elems = 0);
};

// The integrals of one region of a pyramid level; window offsets are relative to `sum` etc.
struct LevelBuffers {
    const int32_t* sum;
    const uint32_t* sqsum;
    const int32_t* tilted;   // null when the model has no tilted feature
};

// First-stage verdicts for n windows whose origins are base, base + step, ..., base + (n-1)*step:
// res[i] = -1 rejected by the variance rule (HAAR only), 0 rejected by stage 0, 1 passed stage 0;
// vnf[i] = the window's variance normalisation factor (1 for LBP).
using FirstStageFn = void (*)(const Evaluator&, const LevelBuffers&, long base, int step, int n, int8_t* res, float* vnf);

void first_stage_scalar(const Evaluator&, const LevelBuffers&, long base, int step, int n, int8_t* res, float* vnf);
// The windows with flags[i] != 0 (which passed stage 0) through stages 1..: flags[i] becomes 1 when
// every stage accepts window i, else 0.
using DeepFn = void (*)(const Evaluator&, const LevelBuffers&, long base, int step, int n, uint8_t* flags, const float* vnf);

void deep_scalar(const Evaluator&, const LevelBuffers&, long base, int step, int n, uint8_t* flags, const float* vnf);
#if defined(AHCC_HAVE_AVX2)
// Stump models only.
void first_stage_avx2(const Evaluator&, const LevelBuffers&, long base, int step, int n, int8_t* res, float* vnf);
void deep_avx2(const Evaluator&, const LevelBuffers&, long base, int step, int n, uint8_t* flags, const float* vnf);
#endif

// Stages first.. for one window: true when every one accepts it.
bool stages_from(const Evaluator&, const LevelBuffers&, long base, float vnf, size_t first);

}  // namespace detail
}  // namespace ahcc
