#include <opencv2/core.hpp>
#include <pybind11/pybind11.h>

namespace py = pybind11;

void bind_cascade(py::module_& m);
void bind_image(py::module_& m);
void bind_color(py::module_& m);
void bind_hough(py::module_& m);
void bind_field(py::module_& m);
void bind_train(py::module_& m);
void bind_pipeline(py::module_& m);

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
    bind_cascade(m);
    bind_image(m);
    bind_color(m);
    bind_hough(m);
    bind_field(m);
    bind_train(m);
    bind_pipeline(m);
}
