#include "starling/metrics/run_schema.hpp"

namespace starling::schema {

std::vector<Column> metrics_columns() {
  std::vector<Column> out = {kTime};
  for (const MetricColumn& m : kMetricSeries) out.push_back(m.column);
  return out;
}

std::vector<std::string> names(std::span<const Column> columns) {
  std::vector<std::string> out;
  for (const Column& c : columns) out.emplace_back(c.name);
  return out;
}

std::string header(std::span<const Column> columns) {
  std::string out;
  for (const Column& c : columns) {
    if (!out.empty()) out += ',';
    out += c.name;
  }
  return out;
}

}  // namespace starling::schema
