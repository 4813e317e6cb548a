#include <opencv2/core.hpp>
#include <pybind11/pybind11.h>

namespace py = pybind11;

void bind_cpu(py::module_& m);
void bind_cascade(py::module_& m);
void bind_image(py::module_& m);
void bind_color(py::module_& m);
void bind_hough(py::module_& m);
void bind_field(py::module_& m);
void bind_pipeline(py::module_& m);
void bind_train(py::module_& m);
void bind_stream(py::module_& m);

// One compiled module, one submodule per layer (the same layers as cpp/src/<layer>/ and the Python
// subpackages); the SIMD selection, which every layer's kernels follow, stays at the top.
PYBIND11_MODULE(_core, m) {
    m.doc() = "ahcc_native's compiled kernels (private: use the ahcc_native package)";
    py::register_exception_translator([](std::exception_ptr p) {
        try {
            if (p) std::rethrow_exception(p);
        } catch (const cv::Exception& e) {
            PyErr_SetString(PyExc_ValueError, (std::string("OpenCV: ") + e.what()).c_str());
        }
    });
    // Debian's OpenCV serves only this module: keep its own thread pool out of the way, so that
    // num_threads is the only parallelism and benchmarks are single-threaded when asked.
    cv::setNumThreads(1);
    bind_cpu(m);
    py::module_ engine = m.def_submodule("engine", "cascade files' evaluation, integral images, exact resize, grouping");
    bind_cascade(engine);
    bind_image(engine);
    py::module_ pipeline = m.def_submodule("pipeline", "colour masks, field hull, morphology, Hough, candidates, detect_balls");
    bind_color(pipeline);
    bind_hough(pipeline);
    bind_field(pipeline);
    bind_pipeline(pipeline);
    py::module_ train = m.def_submodule("train", "cascade training: feature pools, boosting, negative mining");
    bind_train(train);
    py::module_ stream = m.def_submodule("stream", "the plan detector and the tracker of the C++ ROS node");
    bind_stream(stream);
}
