// Bindings of the HSV colour mask (filled in by the AHCC pipeline work).
#include <pybind11/pybind11.h>

namespace py = pybind11;

void bind_color(py::module_& m) { (void)m; }
