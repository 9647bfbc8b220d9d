#include "starling/sweep/report_table.hpp"

#include <algorithm>
#include <cstdio>

#include "starling/common/errors.hpp"
#include "starling/report/csv_reader.hpp"

namespace starling::sweep {

namespace {

std::string significant(std::string_view cell, int digits, report::CsvReader& in, std::size_t k) {
  if (cell.empty()) return "-";
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*g", digits, in.number(k));
  return buf;
}

std::string percent(double fraction) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.0f", 100.0 * fraction);
  return buf;
}

std::string row_line(const std::vector<std::string>& cells) {
  std::string line = "|";
  for (const std::string& c : cells) line += " " + c + " |";
  return line + "\n";
}

}  // namespace

std::vector<std::string> default_report_figures() {
  return {"safety.min",           "order.mean",          "min_obstacle_clearance.min", "tracking_error.mean",
          "final.tracking_error", "contacts.uav_contact_steps"};
}

std::string aggregate_table(const std::filesystem::path& aggregate, const std::vector<std::string>& figures,
                            int digits) {
  // The identity columns (scenario, controller, grid keys) are those before `runs`.
  std::vector<std::string> identity;
  {
    const report::CsvReader head(aggregate, {"runs"});
    const auto& h = head.header();
    identity.assign(h.begin(), std::find(h.begin(), h.end(), "runs"));
    for (const std::string& f : figures)
      if (std::find(h.begin(), h.end(), f + ".mean") == h.end())
        throw InputError(aggregate.string() + ": no figure '" + f +
                         "' (a figure F has columns F.mean, F.ci_low, F.ci_high; see the header)");
  }
  std::vector<std::string> columns = identity;
  for (const char* c : {"runs", "complete", "success_rate", "success_ci_low", "success_ci_high"}) columns.push_back(c);
  for (const std::string& f : figures)
    for (const char* part : {".mean", ".ci_low", ".ci_high"}) columns.push_back(f + part);
  report::CsvReader in(aggregate, columns);

  std::vector<std::string> head = identity;
  head.push_back("runs");
  head.push_back("success rate [95% CI]");
  for (const std::string& f : figures) head.push_back(f + " [95% CI]");
  std::string table = row_line(head) + "|";
  for (std::size_t k = 0; k < head.size(); ++k) table += "---|";
  table += "\n";
  std::size_t rows = 0;
  while (in.next()) {
    ++rows;
    std::vector<std::string> cells;
    std::size_t k = 0;
    for (; k < identity.size(); ++k) cells.emplace_back(in.text(k).empty() ? "-" : std::string(in.text(k)));
    const std::string runs(in.text(k)), complete(in.text(k + 1));
    cells.push_back(runs == complete ? runs : complete + "/" + runs + " complete");
    cells.push_back(percent(in.number(k + 2)) + "% [" + percent(in.number(k + 3)) + ", " + percent(in.number(k + 4)) +
                    "]");
    k += 5;
    for (std::size_t f = 0; f < figures.size(); ++f, k += 3) {
      std::string cell = significant(in.text(k), digits, in, k);
      if (!in.text(k + 1).empty())
        cell += " [" + significant(in.text(k + 1), digits, in, k + 1) + ", " +
                significant(in.text(k + 2), digits, in, k + 2) + "]";
      cells.push_back(cell);
    }
    table += row_line(cells);
  }
  if (rows == 0) throw InputError(aggregate.string() + ": no rows (is the sweep finished?)");
  return table;
}

}  // namespace starling::sweep
