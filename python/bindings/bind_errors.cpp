// InputError and NoSolutionError become Python exceptions whose str() is the CLI's line
// without its "error: " prefix ("<where>: <what>").
#include <pybind11/pybind11.h>

#include "core/errors.h"
#include "python/bindings/bindings.h"

namespace py = pybind11;

namespace morphplan::python {

void bindErrors(py::module_& m) {
  // ValueError / RuntimeError bases, so generic handlers in user code still catch them.
  static py::exception<InputError> inputError(m, "InputError", PyExc_ValueError);
  static py::exception<NoSolutionError> noSolution(m, "NoSolutionError", PyExc_RuntimeError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      inputError(e.what());
    } catch (const NoSolutionError& e) {
      noSolution(e.what());
    }
  });
}

}  // namespace morphplan::python
