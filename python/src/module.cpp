// starling._starling: the compiled half of the `starling` package; the
// package's __init__.py re-exports it (docs/PYTHON.md).

#include "bindings.hpp"

PYBIND11_MODULE(_starling, m) {
  m.doc() = "Starling fixed-wing UAV swarm simulator (C++ core); see docs/PYTHON.md";
  m.attr("__version__") = STARLING_VERSION;
  starling::python::bind_errors(m);
  starling::python::bind_scenario(m);
  starling::python::bind_simulation(m);
  starling::python::bind_run_dir(m);
}
