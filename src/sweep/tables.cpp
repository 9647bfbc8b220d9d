#include "starling/sweep/tables.hpp"

#include <charconv>
#include <set>

#include "starling/common/number_format.hpp"
#include "starling/record/atomic_file.hpp"
#include "text.hpp"

namespace starling::sweep {

namespace {

std::string optional_cell(const std::optional<double>& v) { return v ? format_double(*v) : std::string(); }

double parse_cell(const std::string& s) {
  double v = 0.0;
  std::from_chars(s.data(), s.data() + s.size(), v);  // our own shortest round-trip text
  return v;
}

/// scenario,controller,<grid keys...>
std::string identity_header(const SweepSpec& spec) {
  std::string h = "scenario,controller";
  for (const auto& g : spec.grid) h += cat(",", g.key);
  return h;
}

std::string identity_cells(const RunSpec& r) {
  std::string s = cat(r.scenario, ",", r.controller);
  for (const auto& v : r.grid) s += cat(",", v.value_or(""));
  return s;
}

}  // namespace

std::vector<std::string> figure_columns(const std::vector<RunRow>& rows) {
  std::vector<std::string> columns;
  std::set<std::string> seen;
  for (const auto& row : rows)
    for (const auto& [k, v] : row.figures)
      if (seen.insert(k).second) columns.push_back(k);
  return columns;
}

GroupStats group_stats(const std::vector<const RunRow*>& rows, const std::vector<std::string>& figures) {
  GroupStats g;
  g.runs = rows.size();
  std::vector<std::vector<double>> values(figures.size());
  for (const RunRow* row : rows) {
    g.successes += row->success();
    if (row->status != RowStatus::complete) continue;
    ++g.complete;
    for (std::size_t f = 0; f < figures.size(); ++f) {
      const std::string* cell = row->figure(figures[f]);
      if (cell && !cell->empty()) values[f].push_back(parse_cell(*cell));
    }
  }
  for (const auto& v : values) g.figures.push_back(sample_stats(v));
  return g;
}

std::string aggregate_header_tail(const std::vector<std::string>& figures) {
  std::string h = "runs,complete,successes,success_rate,success_ci_low,success_ci_high";
  for (const auto& f : figures) h += cat(",", f, ".n,", f, ".mean,", f, ".std,", f, ".ci_low,", f, ".ci_high");
  return h;
}

std::string aggregate_cells(const GroupStats& g) {
  std::string s = cat(std::to_string(g.runs), ",", std::to_string(g.complete), ",", std::to_string(g.successes));
  if (g.runs > 0) {
    const RateInterval w = wilson_interval(g.successes, g.runs);
    s += cat(",", format_double(w.rate), ",", format_double(w.low), ",", format_double(w.high));
  } else {
    s += ",,,";
  }
  for (const auto& f : g.figures) {
    s += cat(",", std::to_string(f.n), ",", f.n ? format_double(f.mean) : std::string(), ",", optional_cell(f.std), ",",
             optional_cell(f.ci_low), ",", optional_cell(f.ci_high));
  }
  return s;
}

void write_runs_csv(const std::filesystem::path& file, const SweepSpec& spec, const RunList& list,
                    const std::vector<RunRow>& rows) {
  const auto figures = figure_columns(rows);
  AtomicFile out(file);
  std::string line = cat(identity_header(spec), ",seed,run_id,status,success");
  for (const auto& f : figures) line += cat(",", f);
  out.write(cat(line, ",message\n"));
  for (std::size_t i = 0; i < list.runs.size(); ++i) {
    const RunSpec& r = list.runs[i];
    const RunRow& row = rows[i];
    line = cat(identity_cells(r), ",", std::to_string(r.seed), ",", r.id, ",", row_status_name(row.status), ",",
               row.success() ? "1" : "0");
    for (const auto& f : figures) {
      const std::string* cell = row.figure(f);
      line += cat(",", cell ? *cell : std::string());
    }
    out.write(cat(line, ",", row.message, "\n"));
  }
  out.commit();
}

void write_aggregate_csv(const std::filesystem::path& file, const SweepSpec& spec, const RunList& list,
                         const std::vector<RunRow>& rows) {
  const auto figures = figure_columns(rows);
  AtomicFile out(file);
  out.write(cat(identity_header(spec), ",", aggregate_header_tail(figures), "\n"));
  // Runs of a point are consecutive in canonical order (seeds innermost).
  std::size_t i = 0;
  while (i < list.runs.size()) {
    std::vector<const RunRow*> group;
    const std::size_t first = i;
    for (; i < list.runs.size() && list.runs[i].point == list.runs[first].point; ++i) group.push_back(&rows[i]);
    out.write(cat(identity_cells(list.runs[first]), ",", aggregate_cells(group_stats(group, figures)), "\n"));
  }
  out.commit();
}

void write_timing_csv(const std::filesystem::path& file, const RunList& list, const std::vector<RunRow>& rows) {
  AtomicFile out(file);
  out.write("run_id,wall_seconds,worker\n");
  for (std::size_t i = 0; i < list.runs.size(); ++i)
    out.write(cat(list.runs[i].id, ",", format_double(rows[i].wall_seconds), ",", rows[i].worker, "\n"));
  out.commit();
}

}  // namespace starling::sweep
