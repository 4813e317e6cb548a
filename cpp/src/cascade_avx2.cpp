// placeholder, replaced below
#include "cascade_kernels.hpp"
namespace ahcc { namespace detail {
void first_stage_avx2(const Evaluator& e, const LevelBuffers& b, long base, int step, int n, int8_t* res, float* vnf) {
    first_stage_scalar(e, b, base, step, n, res, vnf);
}
}}
