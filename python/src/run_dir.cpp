// Reading run directories back (starling.read_run): the strict C++ readers
// of `plot`, `compare` and `render`, so Python refuses exactly what they refuse.

#include <pybind11/stl.h>

#include "bindings.hpp"
#include "starling/report/csv_table.hpp"
#include "starling/report/run_data.hpp"
#include "starling/report/run_summary.hpp"

namespace starling::python {

namespace {

template <class F>
auto as_run_dir_error(F&& f) {
  try {
    return f();
  } catch (const RunDirError&) {
    throw;
  } catch (const InputError& e) {
    throw RunDirError(e.what());
  }
}

}  // namespace

void bind_run_dir(py::module_& m) {
  m.attr("RUN_FORMAT_VERSION") = report::kRunFormatVersion;
  m.def(
      "_check_run_dir",
      [](const std::string& dir) { as_run_dir_error([&] { return report::load_run(dir).uav_count; }); },
      py::arg("dir"), "every check of `starling plot`'s reader (summary, scenario, the four CSV files)");
  m.def(
      "_read_summary",
      [](const std::string& file) { return to_python(as_run_dir_error([&] { return report::read_run_summary(file); })); },
      py::arg("file"));
  m.def(
      "_read_table",
      [](const std::string& file, const std::vector<std::string>& numeric, const std::vector<std::string>& text) {
        const report::CsvTable t = as_run_dir_error([&] { return report::read_csv_table(file, numeric, text); });
        py::dict d;
        for (const auto& name : numeric) d[py::str(name)] = py::array_t<double>(static_cast<py::ssize_t>(t.rows()), t.num(name).data());
        for (const auto& name : text) d[py::str(name)] = py::cast(t.text(name));
        return d;
      },
      py::arg("file"), py::arg("numeric"), py::arg("text") = std::vector<std::string>{},
      "the columns of one run CSV file, read strictly (docs/FORMATS.md)");
}

}  // namespace starling::python
