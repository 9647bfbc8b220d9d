// The C++ error types as Python exceptions: user mistakes are ValueErrors
// (InputError, with ScenarioError and RunDirError under it), a numerical
// fault a RuntimeError, an output that cannot be written an OSError.

#include "bindings.hpp"

namespace starling::python {

void bind_errors(py::module_& m) {
  static py::exception<InputError> input(m, "InputError", PyExc_ValueError);
  static py::exception<ScenarioError> scenario(m, "ScenarioError", input.ptr());
  static py::exception<RunDirError> run_dir(m, "RunDirError", input.ptr());
  static py::exception<SimulationFault> fault(m, "SimulationFault", PyExc_RuntimeError);
  static py::exception<OutputError> output(m, "OutputError", PyExc_OSError);
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const ScenarioError& e) {
      PyErr_SetString(scenario.ptr(), e.what());
    } catch (const RunDirError& e) {
      PyErr_SetString(run_dir.ptr(), e.what());
    } catch (const InputError& e) {
      PyErr_SetString(input.ptr(), e.what());
    } catch (const SimulationFault& e) {
      PyErr_SetString(fault.ptr(), e.what());
    } catch (const OutputError& e) {
      PyErr_SetString(output.ptr(), e.what());
    }
  });
}

py::object to_python(const nlohmann::ordered_json& j) { return py::module_::import("json").attr("loads")(j.dump()); }
py::object to_python(const nlohmann::json& j) { return py::module_::import("json").attr("loads")(j.dump()); }

}  // namespace starling::python
