// The compiled half of `import tessella` (issue 18): the library API (not the CLI) over NumPy
// arrays. Library exceptions become Python ones here, once: InvalidInput (bad input, with the
// CLI's message) → ValueError, IoError (a file or folder that cannot be read or written) → OSError.
#include "binding.h"

#include "core/errors.h"

namespace tessella::python {

PYBIND11_MODULE(_tessella, m) {
  m.doc() = "tessella: congruent panels for freeform roofs and facades, and their fabrication packages. "
            "Lengths are in model units unless a name says mm; tolerances are text with a unit "
            "(\"3mm\", \"0.05%\" of the bounding-box diagonal).";
  m.attr("__version__") = TESSELLA_VERSION;
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InvalidInput& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    } catch (const IoError& e) {
      PyErr_SetString(PyExc_OSError, e.what());
    }
  });
  bind_mesh(m);
  bind_optimize(m);
  bind_package(m);
  bind_sweep(m);
}

}  // namespace tessella::python
