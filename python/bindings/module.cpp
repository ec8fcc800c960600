// The compiled part of the `morphplan` package (imported as morphplan._morphplan by
// morphplan/__init__.py).
#include "python/bindings/bindings.h"

PYBIND11_MODULE(_morphplan, m) {
  m.doc() = "Shape-adaptive planning and control for a morphing quadrotor (C++ core)";
  morphplan::python::bindErrors(m);
  morphplan::python::bindScene(m);
  morphplan::python::bindCollision(m);
  morphplan::python::bindPlan(m);
  morphplan::python::bindTrack(m);
  morphplan::python::bindRegistry(m);
}
