#include "starling/sweep/plots.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <sstream>

#include "starling/common/file_text.hpp"
#include "starling/common/number_format.hpp"
#include "starling/metrics/run_schema.hpp"
#include "starling/record/atomic_file.hpp"
#include "starling/report/gnuplot.hpp"
#include "starling/sweep/tables.hpp"

namespace starling::sweep {

namespace {

using report::gp_quote;

bool parse_number(const std::string& s, double& v) {
  const auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
  return ec == std::errc() && end == s.data() + s.size();
}

std::string num(double v) { return std::isfinite(v) ? format_double(v) : "NaN"; }

/// mean, low, high of one figure of a group ("NaN" where undefined; a band of
/// zero width where there is a single run).
std::string figure_cells(const GroupStats& g, const std::string& col, std::size_t c) {
  if (col == "success_rate") {
    if (g.runs == 0) return "NaN NaN NaN";
    const RateInterval w = wilson_interval(g.successes, g.runs);
    return num(w.rate) + " " + num(w.low) + " " + num(w.high);
  }
  if (c == std::size_t(-1) || g.figures[c].n == 0) return "NaN NaN NaN";
  const SampleStats& s = g.figures[c];
  return num(s.mean) + " " + num(s.ci_low.value_or(s.mean)) + " " + num(s.ci_high.value_or(s.mean));
}

/// Runs gnuplot on `script` inside `dir` through the report's launcher.
void run_gnuplot(const std::filesystem::path& dir, const std::string& script) {
  std::string exe;
  try {
    exe = report::gnuplot_executable();
  } catch (const report::GnuplotError& e) {
    throw PlotError(std::string(e.what()) + "; or pass --no-plots");
  }
  const int status = report::run_gnuplot_script(exe, dir, script);
  const std::filesystem::path log = dir / (script + ".stderr");
  const std::string text = read_file_text(log).value_or("");
  std::error_code ec;
  std::filesystem::remove(log, ec);  // on failure its text is in the message
  if (status < 0) throw PlotError("cannot start gnuplot ('" + exe + "')");
  if (status != 0) throw PlotError("gnuplot failed on " + (dir / script).string() + ":\n" + text);
}

/// A summary field's figure, titled by its name and the schema's unit.
MainFigure metric_figure(std::string_view path) {
  const std::string_view unit = schema::summary_field(path).unit;
  const std::string name(path);
  return {name, name + (unit.empty() ? "" : " (" + std::string(unit) + ")")};
}

/// A grid axis as x positions: its values where every one is a number, else
/// 0, 1, 2, ...; `order` lists them ascending (names: in file order), so a
/// grid written [0, 20, 10, 5] is not drawn as a zig-zag.
struct AxisPositions {
  std::vector<double> xs;
  bool numeric = true;
  std::vector<std::size_t> order;
};

AxisPositions axis_positions(const GridAxis& axis) {
  AxisPositions p;
  for (std::size_t v = 0; v < axis.values.size(); ++v) {
    double x = double(v);
    p.numeric = p.numeric && parse_number(axis.values[v], x);
    p.xs.push_back(x);
  }
  if (!p.numeric)
    for (std::size_t v = 0; v < p.xs.size(); ++v) p.xs[v] = double(v);
  p.order.resize(p.xs.size());
  for (std::size_t v = 0; v < p.order.size(); ++v) p.order[v] = v;
  std::stable_sort(p.order.begin(), p.order.end(), [&](std::size_t i, std::size_t j) { return p.xs[i] < p.xs[j]; });
  return p;
}

/// What one figure (a base's scenario against one grid axis) is drawn from.
struct FigureSource {
  const RunList& list;
  const std::vector<RunRow>& rows;
  std::size_t base;
  std::size_t axis_index;
  const GridAxis& axis;
  std::string scenario;
  std::vector<std::string> controllers;  ///< of this base, in run order
};

/// The figure's .dat text: per controller one block of x, then mean, low and high of each panel.
std::string figure_data_text(const FigureSource& f, const AxisPositions& x, const std::vector<MainFigure>& panels,
                             const std::vector<std::string>& columns, const std::vector<std::size_t>& column_of) {
  std::string data = "# " + f.scenario + ": figures against " + f.axis.key +
                     "; per controller block: x, then mean low high of each panel\n";
  for (const auto& c : f.controllers) {
    data += "# controller " + c + "\n";
    for (const std::size_t v : x.order) {
      // Runs of (base, controller) at this value, or all of them where the key does not apply.
      std::vector<const RunRow*> group;
      for (std::size_t i = 0; i < f.list.runs.size(); ++i) {
        const RunSpec& r = f.list.runs[i];
        if (r.base != f.base || r.controller != c) continue;
        if (!r.grid[f.axis_index] || *r.grid[f.axis_index] == f.axis.values[v]) group.push_back(&f.rows[i]);
      }
      const GroupStats g = group_stats(group, columns);
      data += num(x.xs[v]);
      for (std::size_t m = 0; m < panels.size(); ++m) {
        data += ' ';
        data += figure_cells(g, panels[m].column, column_of[m]);
      }
      data += "\n";
    }
    data += "\n\n";  // gnuplot: two blank lines separate data blocks (index)
  }
  return data;
}

/// The figure's gnuplot script: one panel per figure, one band and line per controller.
std::string gnuplot_script(const FigureSource& f, const AxisPositions& x, const std::vector<MainFigure>& panels,
                           const std::string& stem, const std::string& partial) {
  std::ostringstream gp;
  gp << "# Drawn by `starling sweep` (docs/SWEEPS.md); redraw with: gnuplot " << stem << ".gp\n"
     << "set terminal pngcairo noenhanced size 1500," << (panels.size() <= 6 ? 900 : 1300)
     << " font \"DejaVu Sans,10\"\n"
     << "set output " << gp_quote(partial) << "\n"
     << "set datafile missing \"NaN\"\n"
     << "set style fill transparent solid 0.2 noborder\n"
     << "set key top left opaque font \",8\"\n"
     << "set grid\n"
     << "set xlabel " << gp_quote(f.axis.key) << "\n"
     << "set offsets graph 0.05, graph 0.05, graph 0.05, graph 0.05\n";
  if (!x.numeric) {
    gp << "set xtics (";
    for (std::size_t v = 0; v < f.axis.values.size(); ++v) gp << (v ? ", " : "") << gp_quote(f.axis.values[v]) << " " << v;
    gp << ")\n";
  }
  gp << "set multiplot layout " << (panels.size() <= 6 ? "2,3" : "3,3") << " title "
     << gp_quote(f.scenario + ": mean and 95% interval against " + f.axis.key) << "\n";
  for (std::size_t m = 0; m < panels.size(); ++m) {
    gp << "set title " << gp_quote(panels[m].title) << "\n";
    if (panels[m].column == "success_rate") gp << "set yrange [-0.05:1.05]\n";
    else gp << "set autoscale y\n";
    gp << "plot ";
    for (std::size_t c = 0; c < f.controllers.size(); ++c) {
      const std::size_t mean = 2 + 3 * m;
      gp << (c ? ", \\\n     " : "") << gp_quote(stem + ".dat") << " index " << c << " using 1:" << mean + 1 << ":"
         << mean + 2 << " with filledcurves lc " << c + 1 << " notitle, \\\n     " << gp_quote(stem + ".dat")
         << " index " << c << " using 1:" << mean << " with linespoints lc " << c + 1 << " lw 2 pt 7 title "
         << gp_quote(f.controllers[c]);
    }
    gp << "\n";
  }
  gp << "unset multiplot\n";
  return gp.str();
}

/// Writes STEM.dat and STEM.gp into `plots` and draws STEM.png; never leaves a half-drawn figure.
std::filesystem::path draw_figure(const std::filesystem::path& plots, const std::string& stem, const std::string& data,
                                  const std::string& script, const std::string& partial) {
  const std::string png = stem + ".png";
  write_file_atomically(plots / (stem + ".dat"), data);
  write_file_atomically(plots / (stem + ".gp"), script);
  std::error_code ec;
  try {
    run_gnuplot(plots, stem + ".gp");
  } catch (const PlotError&) {
    std::filesystem::remove(plots / partial, ec);
    throw;
  }
  std::filesystem::rename(plots / partial, plots / png, ec);
  if (ec) throw PlotError((plots / png).string() + ": cannot rename into place: " + ec.message());
  return plots / png;
}

}  // namespace

std::vector<std::string> default_plot_fields() {
  return {schema::SummaryKey("safety.min").str(), schema::SummaryKey("order.mean").str(),
          schema::SummaryKey("min_obstacle_clearance.min").str(), schema::SummaryKey("tracking_error.mean").str(),
          schema::SummaryKey("final.tracking_error").str()};
}

std::vector<MainFigure> plot_panels(const SweepSpec& spec) {
  std::vector<MainFigure> panels = {{"success_rate", "success rate (safety.min = 1, no UAV contact)"}};
  for (const std::string& f : spec.plots.empty() ? default_plot_fields() : spec.plots) panels.push_back(metric_figure(f));
  return panels;
}

std::vector<std::filesystem::path> write_plots(const std::filesystem::path& dir, const SweepSpec& spec,
                                               const RunList& list, const std::vector<RunRow>& rows) {
  std::vector<std::filesystem::path> written;
  if (spec.grid.empty()) return written;
  const std::filesystem::path plots = dir / "plots";
  std::error_code ec;
  std::filesystem::create_directories(plots, ec);
  if (ec) throw PlotError(plots.string() + ": cannot create: " + ec.message());

  const auto columns = figure_columns(rows);
  const std::vector<MainFigure> panels = plot_panels(spec);
  std::vector<std::size_t> column_of;
  for (const auto& m : panels) {
    std::size_t c = std::size_t(-1);
    for (std::size_t k = 0; k < columns.size(); ++k)
      if (columns[k] == m.column) c = k;
    column_of.push_back(c);
  }

  for (std::size_t b = 0; b < spec.bases.size(); ++b) {
    std::string scenario;
    std::vector<std::string> controllers;
    for (const auto& r : list.runs)
      if (r.base == b) {
        scenario = r.scenario;
        if (std::find(controllers.begin(), controllers.end(), r.controller) == controllers.end())
          controllers.push_back(r.controller);
      }
    for (std::size_t a = 0; a < spec.grid.size(); ++a) {
      const FigureSource figure{list, rows, b, a, spec.grid[a], scenario, controllers};
      const AxisPositions x = axis_positions(figure.axis);
      const std::string stem = scenario + "__" + figure.axis.key;
      std::string partial = ".";  // built step by step: GCC 12 gives a false -Wrestrict on "." + s + "..."
      partial += stem;
      partial += ".png.partial";
      written.push_back(draw_figure(plots, stem, figure_data_text(figure, x, panels, columns, column_of),
                                    gnuplot_script(figure, x, panels, stem, partial), partial));
    }
  }
  return written;
}

}  // namespace starling::sweep
