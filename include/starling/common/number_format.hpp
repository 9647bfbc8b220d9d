#pragma once
// Shortest round-trip text for doubles (std::to_chars): byte-stable across runs
// and exact when read back, so recorded files and the resolved scenario.yaml
// reproduce a run bit for bit.

#include <string>

namespace starling {

std::string format_double(double v);
void append_double(std::string& out, double v);

}  // namespace starling
