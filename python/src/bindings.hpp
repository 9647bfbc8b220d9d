#pragma once
// Shared pieces of the starling._starling extension (docs/PYTHON.md): the
// error types Python sees, the scenario handle, and conversions to Python.

#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "starling/common/errors.hpp"
#include "starling/scenario/load_scenario.hpp"

namespace starling::python {

namespace py = pybind11;

/// A scenario file that does not validate (starling.ScenarioError).
class ScenarioError : public InputError {
 public:
  using InputError::InputError;
};
/// A run directory that cannot be read back (starling.RunDirError).
class RunDirError : public InputError {
 public:
  using InputError::InputError;
};

/// A loaded scenario with where it came from: Simulation(seed=, controller=,
/// sensor=) reloads the same file with the CLI's overrides appended, so the
/// result is exactly what `starling run ... --seed N` would fly.
struct ScenarioHandle {
  std::string path;
  std::vector<Override> overrides;
  std::shared_ptr<const Scenario> scenario;
};

/// load_scenario() with its InputError turned into ScenarioError.
ScenarioHandle load_handle(const std::string& path, std::vector<Override> overrides);

/// JSON (summary.json) as Python objects, through the json module.
py::object to_python(const nlohmann::ordered_json& j);
py::object to_python(const nlohmann::json& j);

void bind_errors(py::module_& m);
void bind_scenario(py::module_& m);
void bind_simulation(py::module_& m);
void bind_run_dir(py::module_& m);

}  // namespace starling::python
