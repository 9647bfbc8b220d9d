#pragma once
// Error types. User mistakes (bad scenario, bad flag) throw InputError and the
// CLI exits with code 2; numerical faults during a run throw SimulationFault
// (exit 3); an output that cannot be written throws OutputError (exit 4). Programming errors are asserts, not exceptions.

#include <stdexcept>
#include <string>

namespace starling {

/// A problem with something the user gave us: scenario file, override, flag.
/// what() is the full message, already formatted as `file:line:col: key.path: ...`.
class InputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// An output file that could not be written (disk full, no permission): what()
/// names the file and the system's reason. The CLI exits with code 4; the file
/// is left under its temporary name, so nothing claims to be complete.
class OutputError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A non-finite state or command during stepping. Names the UAV, time and quantity.
class SimulationFault : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

}  // namespace starling
